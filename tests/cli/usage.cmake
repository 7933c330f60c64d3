# The command line itself, without solving: help per command and for all of them (generated
# from the command table), the version, an unknown command, an option refused by a command
# whose table does not have it, and values that are not numbers. Bad usage exits 2 and
# writes nothing.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(run want)
  execute_process(COMMAND ${POISE} ${ARGN} WORKING_DIRECTORY ${OUT}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${want})
    message(FATAL_ERROR "poise ${ARGN}: exit ${rc}, expected ${want}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: expected /${regex}/ in:\n${text}")
  endif()
endfunction()

# The list of commands, with their summaries, on stdout.
set(commands clean edit transition retarget info validate batch window-solve window-join version help)
run(0 --help)
set(list "${out}")
foreach(cmd IN LISTS commands)
  expect_match("${list}" "\n  ${cmd}[ \n]" "poise --help lists ${cmd}")
endforeach()
expect_match("${list}" "exit codes" "poise --help")
run(0 help)
if(NOT out STREQUAL list)
  message(FATAL_ERROR "poise help differs from poise --help")
endif()
run(0 -h)

# Each command's help: its usage and its own options, on stdout, exit 0 (-h the same).
foreach(cmd IN LISTS commands)
  run(0 ${cmd} --help)
  expect_match("${out}" "^usage: poise ${cmd}" "poise ${cmd} --help")
  if(NOT err STREQUAL "")
    message(FATAL_ERROR "poise ${cmd} --help wrote to stderr: ${err}")
  endif()
  set(help "${out}")
  run(0 ${cmd} -h)
  if(NOT out STREQUAL help)
    message(FATAL_ERROR "poise ${cmd} -h differs from --help")
  endif()
  run(0 help ${cmd})
  if(NOT out STREQUAL help)
    message(FATAL_ERROR "poise help ${cmd} differs from poise ${cmd} --help")
  endif()
endforeach()
run(0 clean --help)
expect_match("${out}" "--max-iterations N" "clean --help")
expect_match("${out}" "--friction MU" "clean --help")
run(0 transition --help)
expect_match("${out}" "--gap N" "transition --help")
expect_match("${out}" "--friction MU" "transition --help (transitions take friction since 0.2)")
if(out MATCHES "--cyclic")
  message(FATAL_ERROR "transition --help offers --cyclic, which a transition cannot be:\n${out}")
endif()

# The version, from the library.
run(0 --version)
expect_match("${out}" "^poise [0-9]+\\.[0-9]+\\.[0-9]+" "poise --version")
set(version "${out}")
run(0 version)
if(NOT out STREQUAL version)
  message(FATAL_ERROR "poise version differs from poise --version")
endif()

# An unknown command.
run(2 frobnicate)
expect_match("${err}" "poise: unknown command: frobnicate" "unknown command")
expect_match("${err}" "poise --help" "unknown command's hint")

# An option the command's table does not have is refused, even one another command takes.
run(2 transition ${CLIP} ${CLIP} --cyclic)
expect_match("${err}" "poise: transition: unknown option --cyclic \\(see poise transition --help\\)"
             "transition --cyclic")
run(2 clean ${CLIP} --weight nonsense=1)
expect_match("${err}" "--weight takes NAME=W" "clean --weight with an unknown name")
run(2 info ${CLIP} --validate)
expect_match("${err}" "poise: info: unknown option --validate" "info --validate")
run(2 retarget ${CLIP} --html page.html)
expect_match("${err}" "poise: retarget: unknown option --html" "retarget --html")
run(2 clean ${CLIP} --gap 5)
expect_match("${err}" "poise: clean: unknown option --gap" "clean --gap")
run(2 validate ${CLIP} --schedule 1e3)
run(2 clean ${CLIP} --bogus)
expect_match("${err}" "unknown option --bogus" "clean --bogus")

# Numbers are read strictly: the whole value, finite.
run(2 clean ${CLIP} --max-iterations 12x)
expect_match("${err}" "poise: clean: --max-iterations .*'12x'" "--max-iterations 12x")
foreach(bad "--max-iterations;1.5" "--mass;70kg" "--mass;nan" "--max-seconds;inf" "--range;0:1x" "--range; 0:1"
            "--friction;0.5,0.6" "--cycles;2.5" "--cyclic-offset;0,0,0x" "--schedule;1e3,,1e5" "--coarse-fps;30x"
            "--coarse-fps;0" "--coarse-fps;on")
  run(2 clean ${CLIP} ${bad})
  list(GET bad 0 option)
  expect_match("${err}" "poise: clean: ${option} " "clean ${bad}")
endforeach()
run(2 transition ${CLIP} ${CLIP} --gap 5x)
expect_match("${err}" "poise: transition: --gap" "transition --gap 5x")
run(2 edit ${CLIP} --slope 5deg)
expect_match("${err}" "poise: edit: --slope" "edit --slope 5deg")
run(2 batch ${OUT} -o ${OUT}/batch --max-iterations 12x)
expect_match("${err}" "poise: batch: --max-iterations" "batch --max-iterations 12x")

# A missing value and a missing argument.
run(2 clean --max-iterations)
expect_match("${err}" "--max-iterations needs a value" "clean --max-iterations")
run(2 retarget)
run(2 version extra)

# Nothing was written by any refusal.
file(GLOB written ${OUT}/*)
if(written)
  message(FATAL_ERROR "bad usage wrote files: ${written}")
endif()
message(STATUS "cli usage: all checks passed")
