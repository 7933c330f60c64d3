# `poise clean --range 1.0:1.15 -o`: the cleaned range comes back in its whole clip (as long
# as the clip, read back by `poise info`), `--range-only` as the range alone from time 0.
# The frames themselves are compared in tests/importers/range_blend_test.cpp.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
function(duration_of file var)
  execute_process(COMMAND ${POISE} info ${file} --json RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "poise info ${file} (${rc}): ${err}")
  endif()
  string(JSON d GET "${json}" animations 0 duration)
  set(${var} ${d} PARENT_SCOPE)
endfunction()

# The reference: the whole clip exported as it is (same frame times).
execute_process(COMMAND ${POISE} retarget ${CLIP} -o ${OUT}/reference.glb RESULT_VARIABLE rc OUTPUT_QUIET)
duration_of(${OUT}/reference.glb whole_seconds)

execute_process(COMMAND ${POISE} clean ${CLIP} --range 1.0:1.15 --quiet -o ${OUT}/whole.glb --report ${OUT}/whole.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "clean --range -o (${rc}): ${out} ${err}")
endif()
duration_of(${OUT}/whole.glb seconds)
if(NOT seconds STREQUAL whole_seconds)
  message(FATAL_ERROR "clean --range -o: ${seconds} s, want the whole clip's ${whole_seconds} s")
endif()

execute_process(COMMAND ${POISE} clean ${CLIP} --range 1.0:1.15 --quiet --range-only -o ${OUT}/range.glb
                        --report ${OUT}/range.json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "clean --range --range-only -o (${rc}): ${out} ${err}")
endif()
duration_of(${OUT}/range.glb seconds)
if(seconds LESS 0.1499 OR seconds GREATER 0.1501)
  message(FATAL_ERROR "--range-only: ${seconds} s, want the range's 0.15 s (10 frames)")
endif()

# Documented where a user looks: clean's and edit's help.
foreach(command clean edit)
  execute_process(COMMAND ${POISE} ${command} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT help MATCHES "--range-only")
    message(FATAL_ERROR "poise ${command} --help does not document --range-only")
  endif()
endforeach()
