# The `poise` command-line tool; it links only the shared library and its C header.
add_executable(poise_cli poise/main.cpp poise/batch.cpp poise/json_read.cpp common/openblas_kernel.cpp)
set_target_properties(poise_cli PROPERTIES OUTPUT_NAME poise
  BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
target_link_libraries(poise_cli PRIVATE poise_shared ${CMAKE_DL_LIBS})
target_compile_definitions(poise_cli PRIVATE
  POISE_DEFAULT_CLIP="${PROJECT_SOURCE_DIR}/tests/data/cmu_01_01_jump.bvh")

# Benchmarks (not tests): they use the C++ core directly to report where time goes.
add_executable(poise_cleanup_bench bench/cleanup_bench.cpp common/openblas_kernel.cpp)
target_link_libraries(poise_cleanup_bench PRIVATE poise_importers poise_sdk ${CMAKE_DL_LIBS})
