# libFuzzer harness (clang only): configured by tools/fuzz.sh with POISE_FUZZ=ON.
add_executable(poise_import_fuzzer import_fuzzer.cpp mutators.cpp)
target_link_libraries(poise_import_fuzzer PRIVATE poise_importers poise_sdk)
target_link_options(poise_import_fuzzer PRIVATE -fsanitize=fuzzer)
