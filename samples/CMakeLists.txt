# Small programs that use only the public C API.
add_executable(sample_describe_rig describe_rig.c)
target_link_libraries(sample_describe_rig PRIVATE poise_shared)
set_target_properties(sample_describe_rig PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")

# Cleans a clip with a progress bar; Ctrl-C cancels (C99, the C API only).
add_executable(sample_clean_clip clean_clip.c)
target_link_libraries(sample_clean_clip PRIVATE poise_shared)
set_target_properties(sample_clean_clip PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib" C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(sample_clean_clip PRIVATE -pedantic)

# The same from C++, reading the result arrays back and checking them.
add_executable(sample_clean_clip_cpp clean_clip.cpp)
target_link_libraries(sample_clean_clip_cpp PRIVATE poise_shared)
set_target_properties(sample_clean_clip_cpp PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
