#!/usr/bin/env bash
# Solver benchmark (not a test). Runs the chapter's cases through `poise clean`, each with the
# MUMPS timer preloaded, then regenerates docs/benchmarks.md from the reports
# (tools/bench/tables.py). Reports, logs and timings land in build/bench/.
#   bash tools/benchmark.sh [RUN ...]
# RUN: walk-penalty walk-penalty-chapter jump-penalty-chapter walk-penalty-noscaling walk-relaxation jog-penalty jog-relaxation
#      jump-penalty scale-64 scale-128 scale-256 (default: all), or "tables" to only rebuild the
#      document from the reports there are.
# POISE_BENCH_SECONDS: time limit per run (default 1800); POISE_BENCH_JOBS: runs at once
# (default 1; each is single-threaded, so 2 fits this machine's 2 cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="${POISE_DATA:-$root/../shared/data}"  # the example motion files (tests/data/README.md)
out="$root/build/bench"
limit="${POISE_BENCH_SECONDS:-1800}"
jobs="${POISE_BENCH_JOBS:-1}"
all=(walk-penalty walk-penalty-chapter jump-penalty-chapter walk-penalty-noscaling walk-relaxation jog-penalty jog-relaxation jump-penalty
     scale-64 scale-128 scale-256)
runs=("$@")
[ ${#runs[@]} -eq 0 ] && runs=("${all[@]}")

args_for() {  # the clean options of one run
  case "$1" in
    # One gait cycle of 02_01 from 120 Hz frame 102 (60 Hz frame 51) to the next cycle's first
    # frame, 67 frames later (the period is 134 frames at 120 Hz).
    walk-*) echo "$data/cmu_02_01_walk_mb.bvh --range 0.85:1.9667 --cyclic" ;;
    # One jog cycle of 02_03 from 120 Hz frame 46 (60 Hz 23), period 90 frames at 120 Hz.
    jog-*) echo "$data/cmu_02_03_runjog_daz.bvh --range 0.3833:1.1333 --cyclic" ;;
    jump-*) echo "$root/tests/data/cmu_01_01_jump.bvh" ;;
    # Open segments of 131_01 from 2 s: 64, 128, 256 frames at 60 Hz; a few iterations only.
    scale-64) echo "$data/cmu_131_01_start_walk_stop_max.bvh --range 2:3.05 --max-iterations 12" ;;
    scale-128) echo "$data/cmu_131_01_start_walk_stop_max.bvh --range 2:4.1167 --max-iterations 12 --window off" ;;
    scale-256) echo "$data/cmu_131_01_start_walk_stop_max.bvh --range 2:6.25 --max-iterations 12 --window off" ;;
    *) return 1 ;;
  esac
}

run_one() {
  local name="$1" extra
  extra="$(args_for "$name")" || { echo "unknown run $name" >&2; return 0; }
  case "$name" in
    *-relaxation) extra="$extra --method relaxation" ;;
    *-noscaling) extra="$extra --no-scaling" ;;
    *-chapter) extra="$extra --schedule 1e5,1e6,1e7" ;;  # the chapter's penalty schedule
  esac
  local file="${extra%% *}"
  if [ ! -f "$file" ]; then echo "$name: skipped, $file not found"; return 0; fi
  # shellcheck disable=SC2086
  local cmd="poise clean $extra --report $out/$name.json --max-seconds $limit --quiet"
  echo "$cmd" >"$out/$name.cmd"
  echo "## $name: $cmd"
  rm -f "$out/$name.json" "$out/$name.mumps.json"
  # shellcheck disable=SC2086
  OPENBLAS_NUM_THREADS=1 POISE_MUMPS_STATS="$out/$name.mumps.json" LD_PRELOAD="$root/build/lib/poise_mumps_timer.so" \
    "$root/build/bin/poise" clean $extra --report "$out/$name.json" --max-seconds "$limit" --quiet \
    >"$out/$name.log" 2>&1 || true
  tail -n 4 "$out/$name.log"
}

mkdir -p "$out"
if [ "${runs[0]}" != tables ]; then
  bash "$root/tools/build.sh"
  pids=()
  for r in "${runs[@]}"; do
    run_one "$r" &
    pids+=($!)
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 2; done
  done
  wait
fi
python3 "$root/tools/bench/tables.py" "$out" "$root/docs/benchmarks.md"
