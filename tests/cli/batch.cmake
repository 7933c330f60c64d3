# `poise batch` end to end over a temporary folder: two tiny clips (copies of the default
# clip, cleaned on a short range) and one corrupt file that must fail alone; then a rerun
# that skips the clips already done, and --force that redoes them. Each clip's cleaned motion
# is written beside its reports, whole (the range in place), and linked from the index.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/in)
file(COPY_FILE ${CLIP} ${OUT}/in/a.bvh)
file(COPY_FILE ${CLIP} ${OUT}/in/b.bvh)
file(WRITE ${OUT}/in/corrupt.bvh "HIERARCHY\nROOT Hips\n{\n OFFSET 1 2\n")
file(WRITE ${OUT}/in/notes.txt "not a motion file: ignored\n")
file(SHA256 ${OUT}/in/a.bvh input_hash)
# Three frames: the smallest window with dynamics, solved in seconds.
set(opts --range 0:0.034)

execute_process(COMMAND ${POISE} batch ${OUT}/in -o ${OUT}/out -j 2 --progress json ${opts}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "first run (${rc}):\n${out}")
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "a batch with a corrupt file must exit 1, got ${rc}: ${out} ${err}")
endif()

# Progress: one JSON object per line, a start and a done event per clip run, an end event.
string(REGEX MATCHALL "[^\n]+" lines "${err}")
set(starts 0)
set(dones 0)
foreach(line IN LISTS lines)
  string(JSON event ERROR_VARIABLE bad GET "${line}" event)
  if(bad)
    message(FATAL_ERROR "progress line is not JSON: ${line}")
  endif()
  if(event STREQUAL "start")
    math(EXPR starts "${starts} + 1")
  elseif(event STREQUAL "done")
    math(EXPR dones "${dones} + 1")
  endif()
endforeach()
if(NOT starts EQUAL 3 OR NOT dones EQUAL 3 OR NOT event STREQUAL "end")
  message(FATAL_ERROR "expected 3 start, 3 done and a final end event: ${err}")
endif()

function(check_summary expect_skipped)
  file(READ ${OUT}/out/summary.json json)
  string(JSON total GET "${json}" total)
  string(JSON failed GET "${json}" failed)
  if(NOT total EQUAL 3 OR NOT failed EQUAL 1)
    message(FATAL_ERROR "summary: total ${total}, failed ${failed} (want 3, 1)")
  endif()
  foreach(i RANGE 2)
    string(JSON clip GET "${json}" clips ${i} clip)
    string(JSON status GET "${json}" clips ${i} status)
    string(JSON skipped GET "${json}" clips ${i} skipped)
    string(JSON iterations GET "${json}" clips ${i} iterations)
    string(JSON error GET "${json}" clips ${i} error)
    if(clip STREQUAL "corrupt.bvh")
      if(NOT status STREQUAL "failed" OR skipped OR NOT error MATCHES "POISE_ERROR_IMPORT_FAILED")
        message(FATAL_ERROR "corrupt.bvh: status ${status}, skipped ${skipped}, error '${error}'")
      endif()
      if(EXISTS ${OUT}/out/corrupt.bvh.report.json)
        message(FATAL_ERROR "a failed import must not leave a report")
      endif()
    else()
      string(JSON hog GET "${json}" clips ${i} input_hand_of_god_max_bw)
      string(JSON hog_mean GET "${json}" clips ${i} input_hand_of_god_mean_bw)
      string(JSON force GET "${json}" clips ${i} output_force_residual_max_bw)
      string(JSON dev GET "${json}" clips ${i} deviation_link_position_rms_mm)
      if(NOT status STREQUAL "solved" OR NOT iterations GREATER 0 OR force GREATER 0.001 OR NOT hog GREATER 0
         OR hog_mean GREATER hog OR NOT dev GREATER 0)
        message(FATAL_ERROR "${clip}: status ${status}, iterations ${iterations}, residual ${force}, "
                            "hand of god ${hog}/${hog_mean}, deviation ${dev}")
      endif()
      if(NOT skipped STREQUAL expect_skipped)
        message(FATAL_ERROR "${clip}: skipped is ${skipped}, want ${expect_skipped}")
      endif()
      string(JSON motion GET "${json}" clips ${i} motion)
      if(NOT motion STREQUAL "${OUT}/out/${clip}.clean.glb" OR NOT EXISTS "${motion}")
        message(FATAL_ERROR "${clip}: motion '${motion}', want ${OUT}/out/${clip}.clean.glb, written")
      endif()
    endif()
  endforeach()
endfunction()
check_summary(OFF)
# index.html: one row per clip linking its HTML report (or nothing for the failed import), a
# sortable table, and the same numbers as the summary.
# (A build without three.js writes no pages: the index links the JSON reports then.)
file(READ ${OUT}/out/index.html index)
set(page html)
if(NOT HTML)
  set(page json)
endif()
foreach(needle "<a href=\"a.bvh.report.${page}\">" "<a href=\"b.bvh.report.${page}\">" "<td>corrupt.bvh</td>"
               "<a href=\"a.bvh.clean.glb\">" "<a href=\"b.bvh.clean.glb\">"
               "th.addEventListener('click'" "POISE_ERROR_IMPORT_FAILED")
  string(FIND "${index}" "${needle}" at)
  if(at LESS 0)
    message(FATAL_ERROR "index.html lacks '${needle}'")
  endif()
endforeach()
string(REGEX MATCHALL "<tr[ >]" index_rows "${index}")
list(LENGTH index_rows index_rows)
if(NOT index_rows EQUAL 4 OR NOT EXISTS ${OUT}/out/a.bvh.report.${page} OR EXISTS ${OUT}/out/corrupt.bvh.report.html)
  message(FATAL_ERROR "index.html: ${index_rows} rows (want a head and 3 clips), or the per-clip pages are wrong")
endif()
if(NOT out MATCHES "a.bvh +solved" OR NOT out MATCHES "corrupt.bvh +failed")
  message(FATAL_ERROR "summary table lacks rows: ${out}")
endif()
file(SHA256 ${OUT}/in/a.bvh after_hash)
if(NOT after_hash STREQUAL input_hash OR EXISTS ${OUT}/in/summary.json)
  message(FATAL_ERROR "batch touched its input folder")
endif()
# The cleaned motion is the whole clip (the three cleaned frames in place), as `clean -o`
# writes it: its duration is the clip's, read back by `poise info`.
execute_process(COMMAND ${POISE} retarget ${CLIP} -o ${OUT}/reference.glb OUTPUT_QUIET)
execute_process(COMMAND ${POISE} info ${OUT}/reference.glb --json OUTPUT_VARIABLE clip_info RESULT_VARIABLE rc)
execute_process(COMMAND ${POISE} info ${OUT}/out/a.bvh.clean.glb --json OUTPUT_VARIABLE motion_info RESULT_VARIABLE rc2)
string(JSON clip_seconds GET "${clip_info}" animations 0 duration)
string(JSON motion_seconds GET "${motion_info}" animations 0 duration)
if(NOT rc EQUAL 0 OR NOT rc2 EQUAL 0 OR NOT clip_seconds STREQUAL motion_seconds)
  message(FATAL_ERROR "the cleaned motion lasts ${motion_seconds} s, the clip ${clip_seconds} s")
endif()

# Rerun: the two clips with reports are skipped (their reports untouched), the corrupt one is
# tried again and fails again.
file(TIMESTAMP ${OUT}/out/a.bvh.report.json stamp_a "%s")
file(TIMESTAMP ${OUT}/out/a.bvh.clean.glb stamp_motion_a "%s")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
execute_process(COMMAND ${POISE} batch ${OUT}/in -o ${OUT}/out --progress none ${opts}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "rerun: exit ${rc}, want 1: ${out} ${err}")
endif()
check_summary(ON)
file(TIMESTAMP ${OUT}/out/a.bvh.report.json stamp_a2 "%s")
file(TIMESTAMP ${OUT}/out/a.bvh.clean.glb stamp_motion_a2 "%s")
if(NOT stamp_a STREQUAL stamp_a2 OR NOT stamp_motion_a STREQUAL stamp_motion_a2)
  message(FATAL_ERROR "rerun rewrote a skipped clip's report or motion")
endif()
# --progress none draws nothing: no bar, no per-clip lines.
if(err MATCHES "running" OR err MATCHES "\\[#" OR err MATCHES "poise batch: \\[")
  message(FATAL_ERROR "--progress none still drew progress: ${err}")
endif()

# A clip interrupted between its report and its page is not done: the rerun runs it again and
# completes its outputs, and leaves the complete clip alone.
if(HTML)
  file(REMOVE ${OUT}/out/a.bvh.report.html)
  file(TIMESTAMP ${OUT}/out/b.bvh.report.json stamp_b "%s")
  execute_process(COMMAND ${POISE} batch ${OUT}/in -o ${OUT}/out --progress none ${opts}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(READ ${OUT}/out/summary.json json)
  string(JSON a_skipped GET "${json}" clips 0 skipped)
  string(JSON a_status GET "${json}" clips 0 status)
  string(JSON b_skipped GET "${json}" clips 1 skipped)
  file(TIMESTAMP ${OUT}/out/b.bvh.report.json stamp_b2 "%s")
  if(a_skipped OR NOT a_status STREQUAL "solved" OR NOT EXISTS ${OUT}/out/a.bvh.report.html OR NOT b_skipped
     OR NOT stamp_b STREQUAL stamp_b2)
    message(FATAL_ERROR "a clip without its page: skipped ${a_skipped}, status ${a_status}, page "
                        "exists: see ${OUT}/out; b skipped ${b_skipped}: ${out} ${err}")
  endif()
endif()

# A clip whose cleaned motion is missing is not done either: run again, its motion comes back.
file(REMOVE ${OUT}/out/b.bvh.clean.glb)
execute_process(COMMAND ${POISE} batch ${OUT}/in -o ${OUT}/out --progress none ${opts}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${OUT}/out/summary.json json)
string(JSON b_skipped GET "${json}" clips 1 skipped)
string(JSON b_status GET "${json}" clips 1 status)
if(b_skipped OR NOT b_status STREQUAL "solved" OR NOT EXISTS ${OUT}/out/b.bvh.clean.glb)
  message(FATAL_ERROR "a clip without its motion: skipped ${b_skipped}, status ${b_status}: ${out} ${err}")
endif()

# --format: glb is the default, fbx and bvh are tested below; anything else is refused with
# exit 2 and nothing written. OUT_DIR = IN_DIR is refused (the motions written there would be
# clips to the next run).
foreach(format obj gltf)
  execute_process(COMMAND ${POISE} batch ${OUT}/in -o ${OUT}/fmt_${format} --format ${format} ${opts}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "--format" OR EXISTS ${OUT}/fmt_${format})
    message(FATAL_ERROR "--format ${format}: exit ${rc} (want 2), folder written or no message: ${err}")
  endif()
endforeach()
execute_process(COMMAND ${POISE} batch ${OUT}/in -o ${OUT}/in/ ${opts} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "another folder than IN_DIR" OR EXISTS ${OUT}/in/a.bvh.report.json)
  message(FATAL_ERROR "OUT_DIR = IN_DIR: exit ${rc}, want 2: ${err}")
endif()

# --force redoes a done clip (one clip only, to keep the test short); --range-only reaches the
# clip's `poise clean`: its motion is the three cleaned frames alone.
file(MAKE_DIRECTORY ${OUT}/one)
file(COPY_FILE ${CLIP} ${OUT}/one/a.bvh)
file(MAKE_DIRECTORY ${OUT}/one_out)
file(COPY_FILE ${OUT}/out/a.bvh.report.json ${OUT}/one_out/a.bvh.report.json)
file(COPY_FILE ${OUT}/out/a.bvh.clean.glb ${OUT}/one_out/a.bvh.clean.glb)
execute_process(COMMAND ${POISE} batch ${OUT}/one -o ${OUT}/one_out --force --progress none ${opts} --range-only
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${OUT}/one_out/summary.json json)
string(JSON skipped GET "${json}" clips 0 skipped)
string(JSON status GET "${json}" clips 0 status)
if(NOT rc EQUAL 0 OR skipped OR NOT status STREQUAL "solved")
  message(FATAL_ERROR "--force: exit ${rc}, skipped ${skipped}, status ${status}: ${out} ${err}")
endif()
execute_process(COMMAND ${POISE} info ${OUT}/one_out/a.bvh.clean.glb --json OUTPUT_VARIABLE motion_info)
string(JSON motion_seconds GET "${motion_info}" animations 0 duration)
if(motion_seconds GREATER 0.05)
  message(FATAL_ERROR "batch --range-only: the motion lasts ${motion_seconds} s, want the range's 0.033 s")
endif()

# --format bvh: the child cleans with -o <file>.clean.bvh, a BVH of the whole clip (the range
# in place), named as the motion in summary.json.
execute_process(COMMAND ${POISE} batch ${OUT}/one -o ${OUT}/one_bvh --format bvh --no-html --progress none ${opts}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/one_bvh/a.bvh.clean.bvh)
  message(FATAL_ERROR "--format bvh: exit ${rc}, no a.bvh.clean.bvh: ${out} ${err}")
endif()
file(READ ${OUT}/one_bvh/a.bvh.clean.bvh bvh_head LIMIT 9)
file(READ ${OUT}/one_bvh/summary.json json)
string(JSON motion GET "${json}" clips 0 motion)
execute_process(COMMAND ${POISE} info ${OUT}/one_bvh/a.bvh.clean.bvh --json OUTPUT_VARIABLE motion_info RESULT_VARIABLE rc)
string(JSON motion_seconds GET "${motion_info}" animations 0 duration)
if(NOT rc EQUAL 0 OR NOT bvh_head MATCHES "^HIERARCHY" OR NOT motion MATCHES "a\\.bvh\\.clean\\.bvh$"
   OR motion_seconds LESS 1.7 OR motion_seconds GREATER 1.85)
  message(FATAL_ERROR "--format bvh: '${bvh_head}', motion '${motion}', ${motion_seconds} s (want the whole clip, 1.79 s at its 120 Hz)")
endif()

# Bad usage exits 2 and writes nothing.
execute_process(COMMAND ${POISE} batch ${OUT}/in -o ${OUT}/bad --report x.json RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 2 OR EXISTS ${OUT}/bad)
  message(FATAL_ERROR "batch --report must be refused with 2, got ${rc}")
endif()
execute_process(COMMAND ${POISE} batch ${OUT}/no_such_dir -o ${OUT}/bad2 RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "a missing IN_DIR must exit 2, got ${rc}")
endif()
execute_process(COMMAND ${POISE} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help)
if(NOT rc EQUAL 0 OR NOT help MATCHES "exit codes" OR NOT help MATCHES "batch IN_DIR")
  message(FATAL_ERROR "poise --help must document batch and the exit codes")
endif()

# A clip whose process crashes (SIGABRT, what a failed assertion or std::terminate raises, sent
# from outside while it solves; not SIGSEGV, which ASan catches and turns into an exit code) is recorded as
# crashed with its signal, and the clip after it still runs (a corrupt file, which fails at
# once): -j 1, the victim first by name.
file(MAKE_DIRECTORY ${OUT}/crash_in)
file(COPY_FILE ${CLIP} ${OUT}/crash_in/a_victim.bvh)
file(WRITE ${OUT}/crash_in/b_after.bvh "HIERARCHY\nROOT Hips\n")  # fails at once: the run goes on
# The whole jump with no limits runs for minutes: long enough to be found and killed. The
# pattern's [c] keeps pkill from matching the shell that runs it; the shell then drains the
# pipe batch writes to, so batch does not die of SIGPIPE.
execute_process(
  COMMAND ${POISE} batch ${OUT}/crash_in -o ${OUT}/crash_out -j 1 --progress none --no-html --max-iterations 3000
  COMMAND sh -c "for i in $(seq 1 300); do pkill -ABRT -f '[c]lean .*crash_in/a_victim[.]bvh' && { cat >/dev/null; exit 0; }; sleep 0.1; done; exit 1"
  RESULTS_VARIABLE rcs OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 900)
list(GET rcs 0 rc)
list(GET rcs 1 killer)
if(NOT killer EQUAL 0)
  message(FATAL_ERROR "the victim's process was never found to kill (${rcs}): ${out} ${err}")
endif()
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "a batch with a crashed clip must exit 1, got ${rc}: ${out} ${err}")
endif()
file(READ ${OUT}/crash_out/summary.json summary)
string(JSON n LENGTH "${summary}" clips)
set(seen_crash FALSE)
set(seen_after FALSE)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON file GET "${summary}" clips ${i} clip)
  string(JSON status GET "${summary}" clips ${i} status)
  if(file MATCHES "a_victim")
    string(JSON sig GET "${summary}" clips ${i} signal)
    if(NOT status STREQUAL "crashed" OR NOT sig EQUAL 6)
      message(FATAL_ERROR "the killed clip: status ${status}, signal ${sig}")
    endif()
    set(seen_crash TRUE)
  elseif(file MATCHES "b_after")
    set(seen_after TRUE)
  endif()
endforeach()
if(NOT seen_crash OR NOT seen_after)
  message(FATAL_ERROR "summary must list the crashed clip and the one after it: ${summary}")
endif()
