# The `poise` command-line tool; it links only the shared library and its C header.
add_executable(poise_cli poise/main.cpp poise/command_table.cpp poise/command_line.cpp poise/help_text.cpp
  poise/context.cpp poise/clip_input.cpp poise/solve_options.cpp poise/outputs.cpp poise/ragdoll_check.cpp
  poise/result_printing.cpp poise/json_text.cpp
  poise/clean_command.cpp poise/edit_command.cpp poise/transition_command.cpp poise/retarget_command.cpp
  poise/info_command.cpp poise/validate_command.cpp poise/batch_command.cpp poise/batch_index.cpp poise/windows_command.cpp
  poise/batch_slurm.cpp poise/slurm_client.cpp poise/windows_slurm.cpp
  poise/version_command.cpp poise/help_command.cpp common/openblas_kernel.cpp)
set_target_properties(poise_cli PROPERTIES OUTPUT_NAME poise
  BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
target_link_libraries(poise_cli PRIVATE poise_shared ${CMAKE_DL_LIBS})
target_compile_definitions(poise_cli PRIVATE
  POISE_DEFAULT_CLIP="${PROJECT_SOURCE_DIR}/tests/data/cmu_01_01_jump.bvh")

# Benchmarks (not tests): they use the C++ core directly to report where time goes.
add_executable(poise_cleanup_bench bench/cleanup_bench.cpp common/openblas_kernel.cpp)
target_link_libraries(poise_cleanup_bench PRIVATE poise_importers poise_sdk ${CMAKE_DL_LIBS})

# Benchmark aid: times the MUMPS calls of a run it is preloaded into (tools/benchmark.sh).
find_path(POISE_DMUMPS_INCLUDE dmumps_c.h)
if(POISE_DMUMPS_INCLUDE)
  add_library(poise_mumps_timer MODULE bench/mumps_timer.c)
  target_include_directories(poise_mumps_timer PRIVATE ${POISE_DMUMPS_INCLUDE})
  target_link_libraries(poise_mumps_timer PRIVATE ${CMAKE_DL_LIBS})
  set_target_properties(poise_mumps_timer PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
endif()

# Benchmark (not a test): poise_clip_load in a child process against in-process, C API only
# (docs/benchmarks.md, "Import in a child process").
add_executable(poise_import_isolation_bench bench/import_isolation_bench.cpp)
target_link_libraries(poise_import_isolation_bench PRIVATE poise_shared)
set_target_properties(poise_import_isolation_bench PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
