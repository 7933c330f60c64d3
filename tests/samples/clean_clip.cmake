# The samples run on a tiny range: the C one solves and writes its report, and cancels on
# Ctrl-C (SIGINT from `timeout`) with the best point still reported; the C++ one solves and
# finds the whole-body Newton balance in the arrays it read back.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

execute_process(COMMAND ${SAMPLE_C} ${CLIP} 0 0.034 ${OUT}/tiny.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "solved after" OR NOT EXISTS ${OUT}/tiny.json)
  message(FATAL_ERROR "sample_clean_clip on 0:0.034 (${rc}): ${out} ${err}")
endif()
if(NOT err MATCHES "\\[#+\\.*\\] +[0-9]+%")
  message(FATAL_ERROR "no progress bar: ${err}")
endif()

# Ctrl-C: a window long enough to be still solving when SIGINT comes after 3 s.
execute_process(COMMAND timeout --preserve-status -s INT -k 120 3 ${SAMPLE_C} ${CLIP} 0 0.5 ${OUT}/cancel.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 3 OR NOT out MATCHES "cancelled: the report holds the best point")
  message(FATAL_ERROR "Ctrl-C should cancel with exit 3 (${rc}): ${out} ${err}")
endif()
file(READ ${OUT}/cancel.json json)
string(JSON status GET "${json}" status)
string(JSON frames GET "${json}" frames)
if(NOT status STREQUAL "cancelled" OR NOT frames EQUAL 31)
  message(FATAL_ERROR "cancelled report: status ${status}, frames ${frames}")
endif()

execute_process(COMMAND ${SAMPLE_CPP} ${CLIP} 0 0.034 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "whole-body Newton balance")
  message(FATAL_ERROR "sample_clean_clip_cpp (${rc}): ${out} ${err}")
endif()
message(STATUS "${out}")
