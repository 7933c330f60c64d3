# poise_importers: assimp in (the only assimp include), bone maps, retargeting; later glTF out.
add_library(poise_importers STATIC
  src/assimp_import.cpp
  src/bone_map.cpp
  src/bone_map_presets.cpp
  src/units.cpp
  src/retarget.cpp
)
target_include_directories(poise_importers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poise_importers PUBLIC poise_sdk PRIVATE assimp::assimp)
