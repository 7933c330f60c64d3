# Helpers shared by the command-line tests (included by their scripts).
#
# run(EXPECT_RC args...): runs `${POISE} args...` (in RUN_DIR when set, else the current
# folder), fails unless it exits with EXPECT_RC, and leaves its stdout and stderr in `out` and
# `err`.
function(run expect_rc)
  if(DEFINED RUN_DIR)
    set(dir WORKING_DIRECTORY ${RUN_DIR})
  endif()
  execute_process(COMMAND ${POISE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err ${dir})
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "poise ${ARGN}: exit ${rc}, expected ${expect_rc}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# expect_in(TEXT WHAT): fails unless WHAT occurs in TEXT.
function(expect_in text what)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${what}' in:\n${text}")
  endif()
endfunction()
