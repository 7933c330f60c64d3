# No output of the command replaces one of its inputs, by any path that reaches it: refused
# before any solve (exit 1, the input named), the input byte for byte as it was.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(COPY_FILE ${CLIP} ${OUT}/take.bvh)
file(CREATE_LINK ${OUT}/take.bvh ${OUT}/symlink.bvh SYMBOLIC)
file(CREATE_LINK ${OUT}/take.bvh ${OUT}/hardlink.bvh)
file(SHA256 ${OUT}/take.bvh original)

function(refused what)
  execute_process(COMMAND ${POISE} ${ARGN} WORKING_DIRECTORY ${OUT}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(SHA256 ${OUT}/take.bvh now)
  if(rc EQUAL 0 OR NOT err MATCHES "it is the input file" OR NOT now STREQUAL original)
    message(FATAL_ERROR "${what}: rc=${rc}, input changed: ${original} -> ${now}: ${out} ${err}")
  endif()
endfunction()

foreach(alias take.bvh ./take.bvh ../never_overwrites/take.bvh symlink.bvh hardlink.bvh ${OUT}/take.bvh)
  refused("clean --report ${alias}" clean take.bvh --report ${alias} --quiet)
endforeach()
refused("clean -o" clean take.bvh -o ./take.bvh --quiet)
refused("clean --html" clean take.bvh --html hardlink.bvh --quiet)
refused("retarget --report" retarget take.bvh --report ./take.bvh)
refused("retarget -o" retarget take.bvh -o symlink.bvh)
refused("validate --report" validate take.bvh --report take.bvh)
refused("edit -o" edit take.bvh --range 0:0.5 --slope 5 -o ./take.glb --report take.bvh --quiet)
refused("transition -o" transition ${CLIP} take.bvh --gap 5 -o take.bvh --quiet)

# A cleanup's report read back: neither it nor the source it names is replaced.
execute_process(COMMAND ${POISE} clean take.bvh --range 0:0.2 --max-iterations 2 --report r.json --quiet
                WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT EXISTS ${OUT}/r.json)
  message(FATAL_ERROR "no report written (${rc}): ${out} ${err}")
endif()
file(SHA256 ${OUT}/r.json report)
refused("validate REPORT --report SOURCE" validate r.json --cycles 1 --report ./take.bvh)
refused("validate REPORT --html SOURCE" validate r.json --cycles 1 --report again.json --html symlink.bvh)
execute_process(COMMAND ${POISE} validate r.json --cycles 1 --report ./r.json WORKING_DIRECTORY ${OUT}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
file(SHA256 ${OUT}/r.json report_now)
if(rc EQUAL 0 OR NOT report STREQUAL report_now)
  message(FATAL_ERROR "validate wrote over the report it read (rc=${rc})")
endif()
