# `poise clean --window`: 0.5 s of the default clip cut into two windows (two processes at
# once), joined; the report's windows[] and seams[], the seam as clean as the windows' insides,
# every frame of the range; window-solve of a solved window solves nothing; a window made to
# fail (POISE_WINDOW_MAX_ITERATIONS) is retried, reported, and fails the take, whose other
# window is reused from the first run; window-join of that folder solves no window again.
cmake_minimum_required(VERSION 3.20)
include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(take ${CLIP} --range 1.0:1.5 --window 0.35 --overlap 0.1 --quiet)

run(0 clean ${take} -j 2 -o ${OUT}/take.glb --report ${OUT}/take.json)
expect_in("${out}" "in 2 windows")
if(NOT EXISTS ${OUT}/take.glb OR NOT EXISTS ${OUT}/take.windows/plan.json)
  message(FATAL_ERROR "no take.glb or take.windows/plan.json beside the output")
endif()
file(READ ${OUT}/take.json report)
string(JSON status GET "${report}" status)
string(JSON frames GET "${report}" frames)
string(JSON nw LENGTH "${report}" windows)
string(JSON ns LENGTH "${report}" seams)
if(NOT status STREQUAL "solved" OR NOT frames EQUAL 31 OR NOT nw EQUAL 2 OR NOT ns EQUAL 1)
  message(FATAL_ERROR "status ${status}, ${frames} frames, ${nw} windows, ${ns} seams; want solved, 31, 2, 1")
endif()
string(JSON whole_force GET "${report}" residuals force_max_bw)
string(JSON jump_max GET "${report}" window_settings reference_velocity_jump_max_m_s)
# Inside a window: the largest residual any window's own solve left.
set(inside 0)
foreach(k 0 1)
  file(READ ${OUT}/take.windows/window_${k}.report.json w)
  string(JSON f GET "${w}" residuals force_max_bw)
  if(f GREATER inside)
    set(inside ${f})
  endif()
  string(JSON st GET "${report}" windows ${k} status)
  string(JSON first GET "${report}" windows ${k} first_frame)
  string(JSON host GET "${report}" windows ${k} host)
  if(NOT st STREQUAL "solved" OR host STREQUAL "")
    message(FATAL_ERROR "window ${k}: ${st} on '${host}'")
  endif()
endforeach()
math(EXPR seams_end "${ns} - 1")
foreach(k RANGE ${seams_end})
  string(JSON force GET "${report}" seams ${k} force_max_bw)
  string(JSON torque GET "${report}" seams ${k} torque_max_bwm)
  string(JSON jump GET "${report}" seams ${k} velocity_jump_m_s)
  string(JSON frame GET "${report}" seams ${k} frame)
  # At machine precision like the windows' insides (1e-9 bw is a thousandth of a gram-force
  # on this 70-kg rig), and no jump larger than the input motion's own largest.
  if(force GREATER 1e-6 OR torque GREATER 1e-6 OR (force GREATER 1e-9 AND force GREATER "${inside}"))
    message(FATAL_ERROR "seam at ${frame}: residuals ${force} bw, ${torque} bwm; inside the windows ${inside}")
  endif()
  if(jump GREATER jump_max)
    message(FATAL_ERROR "seam at ${frame}: velocity jump ${jump} m/s above the input motion's largest, ${jump_max}")
  endif()
endforeach()
message(STATUS "whole take ${whole_force} bw, inside windows ${inside} bw, input's largest velocity change ${jump_max} m/s")

# The stage commands: a solved window is not solved again.
run(0 window-solve ${OUT}/take.windows 1)
expect_in("${out}" "(reused)")
run(1 window-solve ${OUT}/take.windows 7)
expect_in("${err}" "no window 7")
# Another take's options in the same folder are refused, nothing overwritten.
run(1 clean ${CLIP} --range 1.0:1.45 --window 0.35 --overlap 0.1 --quiet --work-dir ${OUT}/take.windows
    --report ${OUT}/other.json)
expect_in("${err}" "another take or other options")

# Window 1 given one iteration: retried once from its neighbour, still failing; the take fails
# and says which window and why. Window 0's files, copied from the first take, are reused (the
# same plan: the iteration limit is not part of it); the seam next to the failed window is not
# re-solved.
file(MAKE_DIRECTORY ${OUT}/fail)
foreach(f window_0.json window_0.report.json)
  file(COPY ${OUT}/take.windows/${f} DESTINATION ${OUT}/fail)
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E env POISE_WINDOW_MAX_ITERATIONS=1=1
                        ${POISE} clean ${take} --max-iterations 20 --work-dir ${OUT}/fail --report ${OUT}/fail.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "a failing window: exit ${rc}, want 1\n${out}\n${err}")
endif()
expect_in("${out}" "1 of 2 windows failed")
expect_in("${out}" "(reused)")
file(READ ${OUT}/fail.json report)
string(JSON st GET "${report}" windows 1 status)
string(JSON attempts GET "${report}" windows 1 attempts)
string(JSON why GET "${report}" windows 1 first_failure)
string(JSON message GET "${report}" message)
string(JSON r0 GET "${report}" windows 0 reused)
string(JSON seam GET "${report}" seams 0 status)
if(NOT st STREQUAL "max_iterations" OR NOT attempts EQUAL 2 OR why STREQUAL "" OR NOT r0 OR NOT seam STREQUAL "skipped")
  message(FATAL_ERROR "failed window: status ${st}, ${attempts} attempts, first failure '${why}', window 0 reused ${r0}, seam ${seam}")
endif()
expect_in("${message}" "window 1 (frames 73+18) max_iterations")

# window-join of that folder: the same failure from the files alone, no window solved again
# (the records untouched).
file(TIMESTAMP ${OUT}/fail/window_1.json before)
run(1 window-join ${OUT}/fail)
file(TIMESTAMP ${OUT}/fail/window_1.json after)
file(READ ${OUT}/fail.json again)
string(JSON it_before GET "${report}" windows 1 iterations)
string(JSON it_after GET "${again}" windows 1 iterations)
string(JSON f2 GET "${again}" frames)
if(NOT before STREQUAL after OR NOT it_before EQUAL it_after OR NOT f2 EQUAL 31)
  message(FATAL_ERROR "window-join: record ${before} -> ${after}, iterations ${it_before} -> ${it_after}, ${f2} frames")
endif()

# Documented where a user looks.
run(0 clean --help)
expect_in("${out}" "--window")
expect_in("${out}" "--work-dir")
run(0 window-solve --help)
expect_in("${out}" "WORK_DIR K")
