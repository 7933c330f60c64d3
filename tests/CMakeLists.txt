find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# Where the real motion-capture files live (../shared/data beside the checkout). Tests that
# need them skip with a message when the folder is absent.
get_filename_component(POISE_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

add_executable(poise_tests
  sdk/rig_test.cpp
  sdk/motion_test.cpp
  sdk/json_writer_test.cpp
  sdk/formulation_test.cpp
  sdk/cleanup_test.cpp
  sdk/validation_test.cpp
  sdk/nnls_test.cpp
  importers/import_test.cpp
  importers/retarget_test.cpp
  importers/formats_test.cpp
  importers/export_test.cpp
  importers/bad_input_test.cpp
  importers/interpolation_test.cpp
)
target_include_directories(poise_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sdk/src)
target_link_libraries(poise_tests PRIVATE poise_importers poise_sdk GTest::gtest_main)
target_compile_definitions(poise_tests PRIVATE
  POISE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  POISE_SHARED_DATA="${POISE_SHARED_DATA}"
  POISE_TESTMODELS="/usr/share/assimp/models"
  POISE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/test_out"
  POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(poise_tests DISCOVERY_TIMEOUT 60)

# The C conformance test: compiled as C99, pedantic, warnings as errors, against the public
# header and the shared library only.
add_executable(poise_capi_conformance capi/conformance.c)
set_target_properties(poise_capi_conformance PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF
  BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
target_compile_options(poise_capi_conformance PRIVATE -pedantic -Werror)
target_link_libraries(poise_capi_conformance PRIVATE poise_shared)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_out)
target_compile_definitions(poise_capi_conformance PRIVATE
  POISE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  POISE_SHARED_DATA="${POISE_SHARED_DATA}"
  POISE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/test_out")
add_test(NAME capi.conformance COMMAND poise_capi_conformance)

# The header must also compile as C++.
add_executable(poise_capi_header_cxx capi/header_cxx.cpp)
target_link_libraries(poise_capi_header_cxx PRIVATE poise_shared)
set_target_properties(poise_capi_header_cxx PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
add_test(NAME capi.header_compiles_as_cxx COMMAND poise_capi_header_cxx)

# The shared library exports exactly the committed symbol list, and has the right SONAME.
add_test(NAME capi.exported_symbols
  COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:poise_shared>
          -DEXPECTED=${PROJECT_SOURCE_DIR}/capi/poise.symbols
          -DSONAME=libpoise.so.${POISE_ABI_MAJOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/capi/check_symbols.cmake)

# The command-line tool end to end on the default clip.
add_test(NAME cli.clean_default_clip
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_out
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/clean_default.cmake)

# The command-line tool on import, bone maps, export and bad input.
add_test(NAME cli.importers_and_export
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_importers
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -DSPIDER=/usr/share/assimp/models/FBX/spider.fbx
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/importers.cmake)

# The C sample that lists animations and exports glTF, end to end.
add_test(NAME samples.retarget_to_gltf
  COMMAND sample_retarget_to_gltf ${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          ${CMAKE_CURRENT_BINARY_DIR}/test_out/sample_jump.glb 0)
set_tests_properties(samples.retarget_to_gltf PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*sample_jump.glb")
