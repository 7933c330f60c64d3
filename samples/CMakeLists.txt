# Small programs that use only the public C API.
add_executable(sample_describe_rig describe_rig.c)
target_link_libraries(sample_describe_rig PRIVATE poise_shared)
set_target_properties(sample_describe_rig PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")

add_executable(sample_retarget_to_gltf retarget_to_gltf.c)
target_link_libraries(sample_retarget_to_gltf PRIVATE poise_shared)
set_target_properties(sample_retarget_to_gltf PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")

# Cleans a clip with a progress bar; Ctrl-C cancels (C99, the C API only).
add_executable(sample_clean_clip clean_clip.c)
target_link_libraries(sample_clean_clip PRIVATE poise_shared)
set_target_properties(sample_clean_clip PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib" C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(sample_clean_clip PRIVATE -pedantic)

# The same from C++, reading the result arrays back and checking them.
add_executable(sample_clean_clip_cpp clean_clip.cpp)
target_link_libraries(sample_clean_clip_cpp PRIVATE poise_shared)
set_target_properties(sample_clean_clip_cpp PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")

# C# P/Invoke bindings and their sample (Mono's mcs, as Unity's scripts), plus the C program
# that prints the header's struct layouts they are checked against.
add_executable(sample_struct_layout csharp/struct_layout.c)
target_link_libraries(sample_struct_layout PRIVATE poise_shared)
set_target_properties(sample_struct_layout PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(sample_struct_layout PRIVATE -pedantic)
find_program(POISE_MCS mcs)
if(POISE_MCS)
  set(_cs ${CMAKE_CURRENT_SOURCE_DIR}/csharp/Poise.cs ${CMAKE_CURRENT_SOURCE_DIR}/csharp/CleanClip.cs)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/bin/CleanClip.exe
                     COMMAND ${POISE_MCS} -warnaserror -out:${CMAKE_BINARY_DIR}/bin/CleanClip.exe ${_cs}
                     DEPENDS ${_cs} COMMENT "mcs CleanClip.exe")
  add_custom_target(sample_csharp ALL DEPENDS ${CMAKE_BINARY_DIR}/bin/CleanClip.exe)
else()
  message(WARNING "mcs not found (tools/setup.sh installs mono-mcs): the C# sample is not built")
endif()
