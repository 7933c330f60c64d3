# `poise batch --scheduler slurm` through the local one-node cluster (tools/slurm/
# local-cluster.sh, started by the slurm.cluster_start fixture): a 3-clip batch (two copies
# of the default clip on three frames, one corrupt file) gives the same rows as the same batch
# run locally; a failed task is resubmitted once; a rerun leaves finished clips alone;
# --no-wait and --collect; a task killed twice (scancel) is reported killed, with why.
cmake_minimum_required(VERSION 3.20)
include(${CMAKE_CURRENT_LIST_DIR}/../cli/cli_helpers.cmake)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/in)
file(COPY_FILE ${CLIP} ${OUT}/in/a.bvh)
file(COPY_FILE ${CLIP} ${OUT}/in/b.bvh)
file(WRITE ${OUT}/in/corrupt.bvh "HIERARCHY\nROOT Hips\n{\n OFFSET 1 2\n")
set(opts --range 0:0.034)
# The cluster is up (the fixture started it); start again is a no-op that says how to use it.
execute_process(COMMAND bash ${CLUSTER} start RESULT_VARIABLE rc ERROR_VARIABLE started)
execute_process(COMMAND bash ${CLUSTER} status RESULT_VARIABLE status_rc OUTPUT_VARIABLE status)
if(NOT rc EQUAL 0 OR NOT started MATCHES "SLURM_CONF=" OR NOT status_rc EQUAL 0 OR NOT status MATCHES "idle|mix")
  message(FATAL_ERROR "local-cluster.sh start again: ${rc} ${started}; status ${status_rc}: ${status}")
endif()
cmake_host_system_information(RESULT host QUERY HOSTNAME)
string(REGEX REPLACE "\\..*" "" host "${host}")

run(1 batch ${OUT}/in -o ${OUT}/local --progress none ${opts})
run(1 batch ${OUT}/in -o ${OUT}/slurm --scheduler slurm --progress json ${opts})
message(STATUS "slurm run:\n${out}\n${err}")
foreach(event "\"event\": \"start\", \"clip\": \"a.bvh\", \"host\": \"${host}\"" "\"event\": \"resubmit\", \"clip\": \"corrupt.bvh\""
              "\"event\": \"done\", \"clip\": \"b.bvh\"" "\"event\": \"end\"")
  expect_in("${err}" "${event}")
endforeach()

file(READ ${OUT}/local/summary.json local)
file(READ ${OUT}/slurm/summary.json slurm)
string(JSON scheduler GET "${slurm}" scheduler)
string(JSON total GET "${slurm}" total)
string(JSON failed GET "${slurm}" failed)
if(NOT scheduler STREQUAL "slurm" OR NOT total EQUAL 3 OR NOT failed EQUAL 1)
  message(FATAL_ERROR "slurm summary: scheduler ${scheduler}, total ${total}, failed ${failed}: ${slurm}")
endif()
# Row by row against the local run: the same clips, statuses and ok; iterations and deviations
# close (solves differ slightly from run to run).
foreach(i RANGE 2)
  foreach(field clip status ok)
    string(JSON l GET "${local}" clips ${i} ${field})
    string(JSON s GET "${slurm}" clips ${i} ${field})
    if(NOT l STREQUAL s)
      message(FATAL_ERROR "row ${i}: ${field} is '${s}' through Slurm, '${l}' locally")
    endif()
  endforeach()
  string(JSON clip GET "${slurm}" clips ${i} clip)
  string(JSON attempts GET "${slurm}" clips ${i} attempts)
  string(JSON task_host GET "${slurm}" clips ${i} host)
  string(JSON error GET "${slurm}" clips ${i} error)
  if(clip STREQUAL "corrupt.bvh")
    # Failed without a report: resubmitted once, then reported with the reason.
    if(NOT attempts EQUAL 2 OR NOT error MATCHES "POISE_ERROR_IMPORT_FAILED")
      message(FATAL_ERROR "corrupt.bvh through Slurm: attempts ${attempts}, error '${error}'")
    endif()
    continue()
  endif()
  if(NOT attempts EQUAL 1 OR NOT task_host STREQUAL host OR NOT EXISTS ${OUT}/slurm/${clip}.clean.glb
     OR NOT EXISTS ${OUT}/slurm/${clip}.log)
    message(FATAL_ERROR "${clip} through Slurm: attempts ${attempts}, host '${task_host}' (want ${host}), or outputs missing")
  endif()
  foreach(field iterations deviation_link_position_rms_mm)
    string(JSON l GET "${local}" clips ${i} ${field})
    string(JSON s GET "${slurm}" clips ${i} ${field})
    # |s - l| <= 30 % of l (+1) for iterations, 10 % (+1 mm) for the deviation.
    set(tol 0.3)
    if(field MATCHES "deviation")
      set(tol 0.1)
    endif()
    execute_process(COMMAND python3 -c "import sys; l,s,t=map(float,sys.argv[1:]); sys.exit(0 if abs(s-l)<=t*l+1 else 1)"
                            ${l} ${s} ${tol} RESULT_VARIABLE close)
    if(NOT close EQUAL 0)
      message(FATAL_ERROR "${clip}: ${field} ${s} through Slurm, ${l} locally")
    endif()
  endforeach()
  string(JSON force GET "${slurm}" clips ${i} output_force_residual_max_bw)
  if(force GREATER 0.001)
    message(FATAL_ERROR "${clip}: residual ${force} through Slurm")
  endif()
endforeach()
file(READ ${OUT}/slurm/index.html index)
foreach(needle "<a href=\"a.bvh.clean.glb\">" "<a href=\"b.bvh.clean.glb\">" "<td>corrupt.bvh</td>")
  expect_in("${index}" "${needle}")
endforeach()
# What ran is readable: the sbatch script names poise by its absolute path and each clip.
file(READ ${OUT}/slurm/slurm/batch.sbatch script)
foreach(needle "#SBATCH --output=" "${POISE}' batch" "clip='a.bvh'" "clip='corrupt.bvh'" "--task-clip")
  expect_in("${script}" "${needle}")
endforeach()

# Rerun: finished clips are not submitted and none of their outputs is rewritten; the failed
# clip is tried again.
file(TIMESTAMP ${OUT}/slurm/a.bvh.report.json stamp "%s")
file(TIMESTAMP ${OUT}/slurm/a.bvh.clean.glb stamp_motion "%s")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
run(1 batch ${OUT}/in -o ${OUT}/slurm --scheduler slurm --progress none ${opts})
file(READ ${OUT}/slurm/summary.json slurm)
string(JSON a_skipped GET "${slurm}" clips 0 skipped)
string(JSON c_attempts GET "${slurm}" clips 2 attempts)
file(TIMESTAMP ${OUT}/slurm/a.bvh.report.json stamp2 "%s")
file(TIMESTAMP ${OUT}/slurm/a.bvh.clean.glb stamp_motion2 "%s")
if(NOT a_skipped OR NOT c_attempts EQUAL 2 OR NOT stamp STREQUAL stamp2 OR NOT stamp_motion STREQUAL stamp_motion2)
  message(FATAL_ERROR "rerun: a.bvh skipped ${a_skipped}, corrupt attempts ${c_attempts}, a.bvh rewritten?")
endif()

# --no-wait prints the job id and returns; --collect waits and writes the summary.
file(MAKE_DIRECTORY ${OUT}/one)
file(COPY_FILE ${CLIP} ${OUT}/one/a.bvh)
# --partition and --time-limit reach the script's #SBATCH lines.
run(0 batch ${OUT}/one -o ${OUT}/nowait --scheduler slurm --no-wait --no-html --partition local --time-limit 10 ${opts})
string(STRIP "${out}" job)
if(NOT job MATCHES "^[0-9]+$" OR EXISTS ${OUT}/nowait/summary.json)
  message(FATAL_ERROR "--no-wait: printed '${out}' (want the job id), or wrote a summary already")
endif()
file(READ ${OUT}/nowait/slurm/batch.sbatch script)
expect_in("${script}" "#SBATCH --partition=local\n#SBATCH --time=10\n")
run(0 batch --collect ${OUT}/nowait --progress none)
file(READ ${OUT}/nowait/summary.json json)
string(JSON ok GET "${json}" ok)
string(JSON task GET "${json}" clips 0 slurm_task)
if(NOT ok EQUAL 1 OR NOT task STREQUAL "${job}_0")
  message(FATAL_ERROR "--collect: ok ${ok}, task ${task} (want ${job}_0)")
endif()
run(2 batch --collect ${OUT}/one)
expect_in("${err}" "no submitted Slurm batch")
# sbatch's refusal (a partition the cluster lacks) fails the batch with sbatch's message.
run(1 batch ${OUT}/one -o ${OUT}/badpart --scheduler slurm --partition no_such_partition ${opts})
expect_in("${err}" "sbatch failed")
expect_in("${err}" "partition")

# A task killed while it solves (scancel; the whole clip runs for minutes) is resubmitted
# once; killed again, it is reported killed with Slurm's reason, and nothing is left running.
run(0 batch ${OUT}/one -o ${OUT}/killed --scheduler slurm --no-wait --no-html --max-iterations 3000)
string(STRIP "${out}" job)
execute_process(
  COMMAND ${POISE} batch --collect ${OUT}/killed --progress none
  COMMAND sh -c "n=0; for i in $(seq 1 600); do for id in $(squeue -h -t RUNNING -n poise-batch -o %i); do scancel $id && n=$((n+1)); done; [ $n -ge 2 ] && { cat >/dev/null; exit 0; }; sleep 0.5; done; exit 1"
  RESULTS_VARIABLE rcs OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
list(GET rcs 0 rc)
list(GET rcs 1 killer)
file(READ ${OUT}/killed/summary.json json)
string(JSON status GET "${json}" clips 0 status)
string(JSON attempts GET "${json}" clips 0 attempts)
string(JSON error GET "${json}" clips 0 error)
if(NOT killer EQUAL 0 OR NOT rc EQUAL 1 OR NOT status STREQUAL "killed" OR NOT attempts EQUAL 2
   OR NOT error MATCHES "CANCELLED")
  message(FATAL_ERROR "killed task: killer ${killer}, exit ${rc}, status ${status}, attempts ${attempts}, "
                      "error '${error}': ${out} ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 2)
execute_process(COMMAND pgrep -f "[c]lean ${OUT}/one/a.bvh" RESULT_VARIABLE left OUTPUT_VARIABLE pids)
if(left EQUAL 0)
  message(FATAL_ERROR "a cancelled task's poise clean is still running: ${pids}")
endif()
