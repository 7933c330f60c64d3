# libpoise: the shared library behind the one C header. Only poise_* symbols are exported
# (hidden visibility plus a version script), SONAME libpoise.so.<major>.
add_library(poise_shared SHARED
  src/version_api.cpp
  src/context_api.cpp
  src/clip_api.cpp
  src/scene_api.cpp
  src/export_api.cpp
  src/cleanup_api.cpp
  src/capi_objects.cpp
  src/handle_registry.cpp
)
target_include_directories(poise_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(poise_shared PRIVATE poise_importers poise_sdk)
target_compile_definitions(poise_shared PRIVATE POISE_BUILDING_LIBRARY)
set_target_properties(poise_shared PROPERTIES
  OUTPUT_NAME poise
  VERSION ${PROJECT_VERSION}
  SOVERSION ${POISE_ABI_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libpoise.map)
target_link_options(poise_shared PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libpoise.map -Wl,--no-undefined)
