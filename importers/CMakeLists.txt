# poise_importers: assimp in (only assimp_import.cpp includes assimp), bone maps, retargeting,
# glTF out (our own writer).
add_library(poise_importers STATIC
  src/assimp_import.cpp
  src/bvh_guard.cpp
  src/fbx_guard.cpp
  src/gltf_channels.cpp
  src/gltf_guard.cpp
  src/json_value.cpp
  src/report_reader.cpp
  src/sample_clip.cpp
  src/bone_map.cpp
  src/bone_map_presets.cpp
  src/bone_map_topology.cpp
  src/bone_map_json.cpp
  src/units.cpp
  src/retarget.cpp
  src/rig_to_source.cpp
  src/gltf_writer.cpp
  src/rig_gltf.cpp
)
target_include_directories(poise_importers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# zlib: the FBX guard reads compressed skin-cluster indices (assimp links it too).
find_package(ZLIB REQUIRED)
target_link_libraries(poise_importers PUBLIC poise_sdk PRIVATE assimp::assimp ZLIB::ZLIB)
