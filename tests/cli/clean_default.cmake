# `poise clean` with no input runs on the default clip and writes a parseable report.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${POISE} clean --report ${OUT}/jump.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "poise clean failed (${rc}): ${out} ${err}")
endif()
if(NOT out MATCHES "report: ${OUT}/jump.json")
  message(FATAL_ERROR "poise clean did not say where the report is: ${out}")
endif()
file(READ ${OUT}/jump.json json)
string(JSON frames GET "${json}" frames)
string(JSON links LENGTH "${json}" rig links)
string(JSON bone_map GET "${json}" source bone_map)
if(NOT frames EQUAL 108 OR NOT links EQUAL 20 OR NOT bone_map STREQUAL "cmu_motionbuilder")
  message(FATAL_ERROR "unexpected report: frames=${frames} links=${links} bone_map=${bone_map}")
endif()
# A missing input is an error with a message and exit code 1, and writes nothing.
execute_process(COMMAND ${POISE} clean ${OUT}/missing.bvh --report ${OUT}/missing.json
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "no such file" OR EXISTS ${OUT}/missing.json)
  message(FATAL_ERROR "missing input not reported properly (${rc}): ${err}")
endif()
# Bad usage exits 2.
execute_process(COMMAND ${POISE} clean --bogus RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "bad usage should exit 2, got ${rc}")
endif()
