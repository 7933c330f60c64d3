# libpoise: the shared library behind the one C header. Only poise_* symbols are exported
# (hidden visibility plus a version script), SONAME libpoise.so.<major>.
add_library(poise_shared SHARED
  src/version_api.cpp
  src/settings_api.cpp
  src/context_api.cpp
  src/clip_api.cpp
  src/scene_api.cpp
  src/export_api.cpp
  src/cleanup_api.cpp
  src/windows_api.cpp
  src/validate_api.cpp
  src/html_api.cpp
  src/edit_api.cpp
  src/capi_objects.cpp
  src/handle_registry.cpp
)
target_include_directories(poise_shared PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(poise_shared PRIVATE poise_importers poise_sdk)
target_compile_definitions(poise_shared PRIVATE POISE_BUILDING_LIBRARY)
# Files are read by poise-import-worker (importers/), found beside the library: building the
# library builds it.
add_dependencies(poise_shared poise_import_worker)
set_target_properties(poise_shared PROPERTIES
  OUTPUT_NAME poise
  VERSION ${PROJECT_VERSION}
  SOVERSION ${POISE_ABI_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libpoise.map)
target_link_options(poise_shared PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libpoise.map -Wl,--no-undefined)

# Installation: the header, the library (with its SONAME link), the import worker (a helper
# program, in libexec/poise: the library finds it there from its own folder), a CMake package
# (find_package(Poise) -> Poise::poise) and a pkg-config file (poise.pc).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
target_include_directories(poise_shared PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(poise_shared PROPERTIES EXPORT_NAME poise)
install(TARGETS poise_shared EXPORT PoiseTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS poise_import_worker RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/poise)
install(FILES include/poise.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(POISE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Poise)
install(EXPORT PoiseTargets NAMESPACE Poise:: DESTINATION ${POISE_CMAKE_DIR})
configure_package_config_file(cmake/PoiseConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/PoiseConfig.cmake
                              INSTALL_DESTINATION ${POISE_CMAKE_DIR})
# The same rule as poise_check_version() and the SONAME: same major, this minor or newer.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/PoiseConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/PoiseConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/PoiseConfigVersion.cmake
        DESTINATION ${POISE_CMAKE_DIR})
file(RELATIVE_PATH POISE_PC_UP /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
configure_file(cmake/poise.pc.in ${CMAKE_CURRENT_BINARY_DIR}/poise.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/poise.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
