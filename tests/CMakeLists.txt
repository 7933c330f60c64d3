find_package(GTest REQUIRED CONFIG)
find_package(Threads REQUIRED)
include(GoogleTest)

# The example motion files (tests/data/README.md, "Example motion files"): not redistributed;
# tests that need them skip with a message when POISE_DATA_DIR does not hold them. The
# default is the developers' folder beside the checkout.
set(POISE_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "folder of the example motion files")
get_filename_component(POISE_SHARED_DATA "${POISE_DATA_DIR}" ABSOLUTE)

add_executable(poise_tests
  sdk/rig_test.cpp
  sdk/motion_test.cpp
  sdk/json_writer_test.cpp
  sdk/output_file_test.cpp
  sdk/html_report_test.cpp
  sdk/formulation_test.cpp
  sdk/problem_layout_test.cpp
  sdk/cleanup_test.cpp
  sdk/coarse_to_fine_test.cpp
  sdk/edit_test.cpp
  sdk/validation_test.cpp
  sdk/nnls_test.cpp
  sdk/ragdoll_test.cpp
  sdk/tracking_controller_test.cpp
  sdk/in_place_test.cpp
  sdk/window_plan_test.cpp
  importers/import_test.cpp
  importers/retarget_test.cpp
  importers/bone_map_names_test.cpp
  importers/formats_test.cpp
  importers/export_test.cpp
  importers/export_formats_test.cpp
  importers/export_skeleton_test.cpp
  importers/range_blend_test.cpp
  importers/bad_input_test.cpp
  importers/hostile_input_test.cpp
  importers/interpolation_test.cpp
  importers/animations_test.cpp
  importers/scene_wire_test.cpp
)
target_include_directories(poise_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sdk/src
                                               ${PROJECT_SOURCE_DIR}/importers/src)
target_link_libraries(poise_tests PRIVATE poise_importers poise_sdk GTest::gtest_main)
target_compile_definitions(poise_tests PRIVATE
  POISE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  POISE_SHARED_DATA="${POISE_SHARED_DATA}"
  POISE_TESTMODELS="/usr/share/assimp/models"
  POISE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/test_out"
  POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One OpenBLAS thread: the dense kernels then sum in one order, so a solve takes the same
# iterations every run (with threads, a loaded machine can tip an edit increment from
# "solved" to "acceptable"), and two tests at once do not oversubscribe the two cores.
gtest_discover_tests(poise_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")

# Evaluation without allocation: its own binary, as it replaces the global operator new.
add_executable(poise_eval_alloc_tests sdk/evaluation_alloc_test.cpp)
target_include_directories(poise_eval_alloc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sdk/src)
target_link_libraries(poise_eval_alloc_tests PRIVATE poise_importers poise_sdk GTest::gtest_main)
target_compile_definitions(poise_eval_alloc_tests PRIVATE
  POISE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" POISE_SHARED_DATA="${POISE_SHARED_DATA}")
# GCC sees the replaced operator delete free() what `new` returned (through the replaced
# operator new's malloc) and calls it a mismatch.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(poise_eval_alloc_tests PRIVATE -Wno-mismatched-new-delete)
endif()
gtest_discover_tests(poise_eval_alloc_tests DISCOVERY_TIMEOUT 60)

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

# The same binary under valgrind's memcheck: no invalid access, no use of uninitialised
# values, no leak. capi/valgrind.supp lists third-party noise only, each entry with its
# reason. Not in the sanitizer build (valgrind cannot run ASan binaries).
find_program(POISE_VALGRIND valgrind)
if(POISE_VALGRIND AND NOT POISE_SANITIZE)
  add_test(NAME capi.conformance_valgrind
    COMMAND ${POISE_VALGRIND} --error-exitcode=1 --leak-check=full
            --errors-for-leak-kinds=definite,indirect,possible --show-leak-kinds=definite,indirect,possible
            --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/capi/valgrind.supp --num-callers=40
            $<TARGET_FILE:poise_capi_conformance> --memcheck)
  # One BLAS thread: valgrind serializes threads anyway, and the run stays reproducible.
  set_tests_properties(capi.conformance_valgrind PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
                       TIMEOUT 1200 LABELS valgrind)
elseif(NOT POISE_SANITIZE)
  message(WARNING "valgrind not found (tools/setup.sh installs it): capi.conformance_valgrind not registered")
endif()

# The threading rules of poise.h, through the public C API only (GoogleTest, std::thread).
add_executable(poise_capi_threading_tests capi/threading_test.cpp)
target_link_libraries(poise_capi_threading_tests PRIVATE poise_shared GTest::gtest_main Threads::Threads)
set_target_properties(poise_capi_threading_tests PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
target_compile_definitions(poise_capi_threading_tests PRIVATE POISE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(poise_capi_threading_tests DISCOVERY_TIMEOUT 60)

# Reading files in a child process: provoked reader crashes, hangs and garbage, through the
# public C API only. Named capi.isolation.* so that `ctest -R capi` runs them.
add_executable(poise_capi_isolation_tests capi/isolation_test.cpp)
target_link_libraries(poise_capi_isolation_tests PRIVATE poise_shared GTest::gtest_main)
set_target_properties(poise_capi_isolation_tests PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
target_compile_definitions(poise_capi_isolation_tests PRIVATE POISE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                           POISE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/test_out")
gtest_discover_tests(poise_capi_isolation_tests TEST_PREFIX capi.isolation. DISCOVERY_TIMEOUT 60)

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

# MUMPS's figures reach a host that dlopens libpoise (a few iterations of a short solve).
add_executable(poise_capi_dlopen_host capi/dlopen_host.c)
set_target_properties(poise_capi_dlopen_host PROPERTIES C_STANDARD 99)
target_include_directories(poise_capi_dlopen_host PRIVATE ${PROJECT_SOURCE_DIR}/capi/include)
target_link_libraries(poise_capi_dlopen_host PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(poise_capi_dlopen_host poise_shared)
add_test(NAME capi.dlopen_host_counts_factorizations
  COMMAND poise_capi_dlopen_host $<TARGET_FILE:poise_shared> ${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh)
set_tests_properties(capi.dlopen_host_counts_factorizations PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")

# MUMPS's figures in the report and the summary of `poise clean` (a few iterations).
add_test(NAME cli.solver_counts
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_solver_counts
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/solver_counts.cmake)

# The command line without solving: help, version, unknown commands and options, bad numbers.
add_test(NAME cli.usage
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_usage
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/usage.cmake)

# The command-line tool end to end on the default clip.
add_test(NAME cli.clean_default_clip
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_out
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/clean_default.cmake)

# No command writes over one of its inputs, by any name.
add_test(NAME cli.never_overwrites_inputs
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/never_overwrites
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/never_overwrites.cmake)

# `poise validate` and `clean --validate`: the Bullet ragdoll through the command line.
add_test(NAME cli.validate
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_validate
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/validate.cmake)
# The HTML report: written by the CLI and checked as a file, then opened in headless Chromium
# (Debian's chromium driven by playwright-core, both installed by tools/setup.sh; the browser
# test skips, exit 77, when either is missing). Screenshots land in build/artifacts/report/.
add_test(NAME cli.html_report
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/html_out
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/html_report.cmake)
set_tests_properties(cli.html_report PROPERTIES FIXTURES_SETUP html_report)
find_program(POISE_NODE node)
if(POISE_NODE AND NOT POISE_SANITIZE)
  add_test(NAME browser.html_report
    COMMAND ${POISE_NODE} ${PROJECT_SOURCE_DIR}/tools/report-viewer/browser_test.js
            ${CMAKE_CURRENT_BINARY_DIR}/html_out/jump.html ${CMAKE_BINARY_DIR}/artifacts/report)
  set_tests_properties(browser.html_report PROPERTIES FIXTURES_REQUIRED html_report SKIP_RETURN_CODE 77
                       TIMEOUT 180)
elseif(NOT POISE_SANITIZE)
  message(WARNING "node not found (tools/setup.sh installs it): browser.html_report not registered")
endif()

# `--load-spread` end to end on the default clip's standing cycle (two short solves).
add_test(NAME cli.load_spread
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_load_spread
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/load_spread.cmake)

# In-place input end to end: detected, cleaned travelling, exported in place (one short solve).
add_test(NAME cli.in_place
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_in_place
          -DWALK=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_03_walk_in_place.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/in_place.cmake)

# The command-line tool on import, bone maps, export and bad input.
add_test(NAME cli.edit_errors
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_edit_errors -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/edit_errors.cmake)

# `poise retarget -o X.fbx` imported in Blender (headless, Debian's blender from
# tools/setup.sh): one armature with a bone per joint, one action of the clip's duration at its
# rate, bone heads within 1 mm of the same retarget written as .glb at three times. A missing
# Blender fails the test with its reason.
add_test(NAME blender.fbx_import
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/blender/check_fbx_import.py $<TARGET_FILE:poise_cli>
          ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_import.py ${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          ${CMAKE_CURRENT_BINARY_DIR}/blender_fbx_out)
set_tests_properties(blender.fbx_import PROPERTIES TIMEOUT 300)

add_test(NAME cli.importers_and_export
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_importers
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -DSPIDER=/usr/share/assimp/models/FBX/spider.fbx
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/importers.cmake)

# Bone maps read from names (the IK-foot character), --map-template round trips, mass.
add_test(NAME cli.bone_map
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_bone_map
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -DIK=${CMAKE_CURRENT_SOURCE_DIR}/data/ik_feet_character.glb
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bone_map.cmake)
# Frame rates and every animation of a file (--fps, --solve-fps, --anim all, --split-anims),
# and Blender's import of the result when Blender is installed.
find_program(POISE_BLENDER blender)
add_test(NAME cli.animations
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_animations
          -DBLENDER=${POISE_BLENDER}
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -DMULTI=${CMAKE_CURRENT_SOURCE_DIR}/data/multi_anim_morph.glb
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/animations.cmake)

# The C sample that lists animations and exports glTF, end to end.
add_test(NAME samples.retarget_to_gltf
  COMMAND sample_retarget_to_gltf ${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          ${CMAKE_CURRENT_BINARY_DIR}/test_out/sample_jump.glb 0)
set_tests_properties(samples.retarget_to_gltf PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*sample_jump.glb")

# Exports through `poise` imported in Blender (headless, Debian's blender from tools/setup.sh):
# one armature with a bone per joint, one action, the clip's duration, bone heads within 1 mm
# at three times. A missing Blender fails the test with its reason.
add_test(NAME blender.gltf_import
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/blender/check_gltf_import.py $<TARGET_FILE:poise_cli>
          ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_import.py ${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          ${CMAKE_CURRENT_BINARY_DIR}/blender_out ${POISE_SHARED_DATA})
set_tests_properties(blender.gltf_import PROPERTIES TIMEOUT 900)

# `poise batch` over a temporary folder: two tiny clips, one corrupt file, a resumed rerun.
add_test(NAME cli.batch
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/batch_out
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh -DHTML=${POISE_HAVE_THREE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/batch.cmake)

# A cleaned range exported in its whole clip, and alone with --range-only (two short solves).
add_test(NAME cli.range_export
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_range_export
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/range_export.cmake)

# A take cleaned in three windows, joined, resumed, and with a window made to fail (short solves).
add_test(NAME cli.windows
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_windows
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/windows.cmake)

# Packaging: install into a temporary prefix, build a separate C project against it with
# find_package(Poise) and with pkg-config, and run both.
add_test(NAME install.find_package_and_pkg_config
  COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/install_test
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer -DCC=${CMAKE_C_COMPILER}
          -DVERSION=${PROJECT_VERSION} -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_consume.cmake)

# The samples, run on tiny ranges (and the C one cancelled by SIGINT).
add_test(NAME samples.clean_clip
  COMMAND ${CMAKE_COMMAND} -DSAMPLE_C=$<TARGET_FILE:sample_clean_clip> -DSAMPLE_CPP=$<TARGET_FILE:sample_clean_clip_cpp>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/samples_out -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/samples/clean_clip.cmake)

# The C# bindings under Mono (not in the sanitizer build: Mono cannot load an ASan library).
find_program(POISE_MONO mono)
if(POISE_MONO AND POISE_MCS AND NOT POISE_SANITIZE)
  add_test(NAME samples.csharp
    COMMAND ${CMAKE_COMMAND} -DLAYOUT=$<TARGET_FILE:sample_struct_layout> -DMONO=${POISE_MONO}
            -DEXE=${CMAKE_BINARY_DIR}/bin/CleanClip.exe -DLIBDIR=${CMAKE_BINARY_DIR}/lib
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/csharp -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
            -P ${CMAKE_CURRENT_SOURCE_DIR}/samples/csharp.cmake)
elseif(NOT POISE_SANITIZE)
  message(WARNING "mono or mcs not found (tools/setup.sh installs them): samples.csharp not registered")
endif()

# The one-node Slurm cluster of tools/slurm/local-cluster.sh, started once for the slurm.*
# tests and stopped after them even when one fails; a daemon that cannot start fails
# slurm.cluster_start with its log lines (and the tests needing it do not run). Its own folder
# and ports, so a cluster started by hand is left alone.
set(POISE_TEST_SLURM_ENV POISE_SLURM_DIR=/tmp/poise-slurm-ctest POISE_SLURM_PORT=6837)
add_test(NAME slurm.cluster_start COMMAND bash ${CMAKE_SOURCE_DIR}/tools/slurm/local-cluster.sh start)
add_test(NAME slurm.cluster_stop
  COMMAND sh -c "bash '${CMAKE_SOURCE_DIR}/tools/slurm/local-cluster.sh' stop && ! pgrep -f '^/usr/sbin/(slurmctld|slurmd|munged) .*/tmp/poise-slurm-ctest/'")
set_tests_properties(slurm.cluster_start PROPERTIES FIXTURES_SETUP slurm_cluster RESOURCE_LOCK slurm_cluster
  ENVIRONMENT "${POISE_TEST_SLURM_ENV}")
set_tests_properties(slurm.cluster_stop PROPERTIES FIXTURES_CLEANUP slurm_cluster RESOURCE_LOCK slurm_cluster
  ENVIRONMENT "${POISE_TEST_SLURM_ENV}")
# `poise batch --scheduler slurm` against the same batch run locally, resubmission, a rerun,
# --no-wait and --collect, a task cancelled twice.
add_test(NAME slurm.batch
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/slurm_batch
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -DCLUSTER=${CMAKE_SOURCE_DIR}/tools/slurm/local-cluster.sh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/slurm/batch.cmake)
set_tests_properties(slurm.batch PROPERTIES FIXTURES_REQUIRED slurm_cluster RESOURCE_LOCK slurm_cluster TIMEOUT 900
  ENVIRONMENT "${POISE_TEST_SLURM_ENV};SLURM_CONF=/tmp/poise-slurm-ctest/slurm.conf;POISE_SLURM_POLL_SECONDS=1")
# `poise clean --scheduler slurm`: a take in two windows, an array task per window and the join
# after them, against the same take cleaned locally.
add_test(NAME slurm.windows
  COMMAND ${CMAKE_COMMAND} -DPOISE=$<TARGET_FILE:poise_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/slurm_windows
          -DCLIP=${CMAKE_CURRENT_SOURCE_DIR}/data/cmu_01_01_jump.bvh
          -P ${CMAKE_CURRENT_SOURCE_DIR}/slurm/windows.cmake)
set_tests_properties(slurm.windows PROPERTIES FIXTURES_REQUIRED slurm_cluster RESOURCE_LOCK slurm_cluster TIMEOUT 900
  ENVIRONMENT "SLURM_CONF=/tmp/poise-slurm-ctest/slurm.conf;POISE_SLURM_POLL_SECONDS=1")
