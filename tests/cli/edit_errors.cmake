# `poise edit` and `poise transition`: bad usage is exit code 2, bad values a clear error
# (exit 1) before any solve, never a crash.
function(expect_rc want)
  execute_process(COMMAND ${POISE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${want})
    message(FATAL_ERROR "poise ${ARGN}: exit ${rc}, expected ${want}: ${out} ${err}")
  endif()
  set(last_err "${err}" PARENT_SCOPE)
endfunction()

expect_rc(2 edit)                                             # no input
expect_rc(2 edit ${CLIP} --sweep bogus=1:2:1)                 # unknown sweep parameter
expect_rc(2 edit ${CLIP} --sweep slope=5:1:1)                 # empty range
expect_rc(2 edit ${CLIP} --sweep slope=0:10:0)                # zero step
expect_rc(2 edit ${CLIP} --slope)                             # missing value
expect_rc(2 edit ${CLIP} --frames 2.5)                        # not an integer
expect_rc(2 transition ${CLIP})                               # one input
expect_rc(2 transition ${CLIP} --gap x ${CLIP})
expect_rc(2 transition ${CLIP} ${CLIP} --gap-angular-velocity -1)  # a weight: >= 0
if(NOT last_err MATCHES "--gap-angular-velocity must be >= 0")
  message(FATAL_ERROR "transition should refuse a negative --gap-angular-velocity by name: ${last_err}")
endif()
expect_rc(2 transition ${CLIP} ${CLIP} --gap-angular-velocity nan)
expect_rc(2 edit ${CLIP} --slope nan)                        # not finite
expect_rc(2 edit ${CLIP} --heading inf)
expect_rc(2 edit ${CLIP} --slope 75)                         # out of range
expect_rc(2 edit ${CLIP} --frames 2)
expect_rc(2 edit ${CLIP} --increment-schedule 0)             # rho must be positive
if(last_err MATCHES "unknown option")                        # refused as a value, not as an option
  message(FATAL_ERROR "--increment-schedule is not an option of edit: ${last_err}")
endif()
expect_rc(2 edit ${CLIP} --increment-schedule 1e5,,1e7)
expect_rc(2 clean ${CLIP} --increment-schedule 1e7)         # a cleanup has no increments
if(NOT last_err MATCHES "clean uses --schedule")
  message(FATAL_ERROR "clean should refuse --increment-schedule by name: ${last_err}")
endif()

# A transition solves with the friction it is given (before 0.2 it was accepted and ignored):
# one iteration is enough for the report to say which friction the solve used.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
expect_rc(1 transition ${CLIP} --range 0.2:0.3 ${CLIP} --range 1.0:1.1 --gap 4 --max-iterations 1
          --friction 0.6 -o ${OUT}/t.glb --report ${OUT}/t.json --quiet)
file(READ ${OUT}/t.json report)
string(JSON friction GET "${report}" physics friction)
if(NOT friction EQUAL 0.6)
  message(FATAL_ERROR "transition --friction 0.6 solved with friction ${friction}")
endif()
expect_rc(1 transition ${CLIP} ${CLIP} --friction -1)        # out of range: the library says so
if(NOT last_err MATCHES "settings.friction must be finite and > 0")
  message(FATAL_ERROR "transition --friction -1 should be refused naming the field: ${last_err}")
endif()
