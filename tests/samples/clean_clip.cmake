# The samples run on a tiny range: the C one solves and writes its report, and cancels on
# Ctrl-C (SIGINT once it is solving) with the best point still reported; the C++ one solves and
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

# Ctrl-C: one SIGINT, sent once the progress bar shows the solve running. (The earlier
# `timeout -s INT` signalled the child and then its process group: two signals, and the
# sample's strict-C99 signal() handler reset itself in between, so the second one killed it
# now and then, exit 130. The sample now uses sigaction on POSIX.)
execute_process(COMMAND sh -c "
  \"$0\" \"$1\" 0 0.5 \"$2/cancel.json\" >\"$2/cancel.out\" 2>\"$2/cancel.err\" & pid=$!
  for i in $(seq 1 1200); do
    grep -q iteration \"$2/cancel.err\" 2>/dev/null && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.1
  done
  kill -INT $pid 2>/dev/null; wait $pid" ${SAMPLE_C} ${CLIP} ${OUT}
                RESULT_VARIABLE rc TIMEOUT 600)
file(READ ${OUT}/cancel.out out)
file(READ ${OUT}/cancel.err err)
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
