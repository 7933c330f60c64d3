# Small programs that use only the public C API.
add_executable(sample_describe_rig describe_rig.c)
target_link_libraries(sample_describe_rig PRIVATE poise_shared)
set_target_properties(sample_describe_rig PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")

add_executable(sample_retarget_to_gltf retarget_to_gltf.c)
target_link_libraries(sample_retarget_to_gltf PRIVATE poise_shared)
set_target_properties(sample_retarget_to_gltf PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
