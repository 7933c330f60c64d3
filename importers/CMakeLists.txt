# poise_importers: assimp in (only assimp_import.cpp includes assimp), bone maps, retargeting,
# glTF out (our own writer).
add_library(poise_importers STATIC
  src/assimp_import.cpp
  src/bvh_guard.cpp
  src/fbx_guard.cpp
  src/gltf_channels.cpp
  src/gltf_guard.cpp
  src/format_sniff.cpp
  src/sample_clip.cpp
  src/bone_map.cpp
  src/bone_map_presets.cpp
  src/bone_map_names.cpp
  src/bone_map_topology.cpp
  src/bone_map_json.cpp
  src/units.cpp
  src/retarget.cpp
  src/retarget_report.cpp
  src/rig_to_source.cpp
  src/export_skeleton.cpp
  src/export_animation.cpp
  src/range_blend.cpp
  src/gltf_writer.cpp
  src/rig_gltf.cpp
  src/motion_export.cpp
  src/bvh_writer.cpp
  src/fbx_writer.cpp
  src/scene_wire.cpp
  src/isolated_import.cpp
)
target_include_directories(poise_importers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# zlib: the FBX guard reads compressed skin-cluster indices (assimp links it too).
find_package(ZLIB REQUIRED)
target_link_libraries(poise_importers PUBLIC poise_sdk PRIVATE assimp::assimp ZLIB::ZLIB)

# Reading files in a child process (isolated_import.cpp): the worker's name and where it is
# installed, relative to the library (so an installed tree can move) and absolute.
include(GNUInstallDirs)
file(RELATIVE_PATH _poise_worker_from_libdir ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_LIBEXECDIR}/poise)
set_property(SOURCE src/isolated_import.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  POISE_WORKER_NAME="poise-import-worker"
  POISE_WORKER_FROM_LIBDIR="${_poise_worker_from_libdir}"
  POISE_WORKER_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBEXECDIR}/poise")
target_link_libraries(poise_importers PRIVATE ${CMAKE_DL_LIBS})

# poise-import-worker: one read per process. It lands beside libpoise.so (build/lib), where
# the library looks first; capi/CMakeLists.txt installs it. --as-needed keeps the solver's
# libraries, which poise_sdk brings to the link line, out of every start.
add_executable(poise_import_worker worker/import_worker.cpp)
target_include_directories(poise_import_worker PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(poise_import_worker PRIVATE poise_importers poise_sdk)
target_link_options(poise_import_worker PRIVATE -Wl,--as-needed)
set_target_properties(poise_import_worker PROPERTIES OUTPUT_NAME poise-import-worker
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
