#!/usr/bin/env bash
# Solver benchmark (not a test). Runs the chapter's cases through `poise clean`, each with the
# MUMPS timer preloaded, then regenerates docs/benchmarks.md from the reports
# (tools/bench/tables.py). Reports, logs and timings land in build/bench/.
#   bash tools/benchmark.sh [RUN ...]
# RUN: walk-penalty walk-penalty-chapter jump-penalty-chapter walk-penalty-noscaling walk-relaxation jog-penalty jog-relaxation
#      jump-penalty scale-64 scale-128 scale-256 (default: all), or "tables" to only rebuild the
#      document from the reports there are.
#   bash tools/benchmark.sh --against REV [CASE ...]
# compares this checkout with the commit REV (docs/benchmarks.md, "Comparing two builds"):
# builds REV in a temporary git worktree (build/against-<commit>, its own build folder, with
# ccache when installed), runs the two builds alternately on the same cases and prints, per
# case, each figure of both and the ratio new/old (also in build/bench/against-<commit>/).
# CASE: any RUN above, or the cheap ones: window (the default clip's 10-frame --range
# 1.0:1.15), window-6 (6 frames), walk-30 (the walk's first 30 iterations), jog-30 (the
# jog's); default: window. POISE_BENCH_REPEAT=N runs each pair N times (default 1);
# POISE_BENCH_KEEP=1 keeps the worktree for the next comparison; POISE_BENCH_JOBS=2 runs the
# two builds of a pair at once, each on one core, instead of one after the other.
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
    # Cheap cases for comparisons: a window of the default clip, the first iterations of a cycle.
    window) echo "$root/tests/data/cmu_01_01_jump.bvh --range 1.0:1.15" ;;
    window-6) echo "$root/tests/data/cmu_01_01_jump.bvh --range 1.0:1.1" ;;
    walk-30) echo "$data/cmu_02_01_walk_mb.bvh --range 0.85:1.9667 --cyclic --max-iterations 30" ;;
    jog-30) echo "$data/cmu_02_03_runjog_daz.bvh --range 0.3833:1.1333 --cyclic --max-iterations 30" ;;
    # Open segments of 131_01 from 2 s: 64, 128, 256 frames at 60 Hz; a few iterations only.
    scale-64) echo "$data/cmu_131_01_start_walk_stop_max.bvh --range 2:3.05 --max-iterations 12" ;;
    scale-128) echo "$data/cmu_131_01_start_walk_stop_max.bvh --range 2:4.1167 --max-iterations 12 --window off" ;;
    scale-256) echo "$data/cmu_131_01_start_walk_stop_max.bvh --range 2:6.25 --max-iterations 12 --window off" ;;
    *) return 1 ;;
  esac
}

full_args() {  # the clean options of one run, with its variant's
  local name="$1" extra
  extra="$(args_for "$name")" || return 1
  case "$name" in
    *-relaxation) extra="$extra --method relaxation" ;;
    *-noscaling) extra="$extra --no-scaling" ;;
    *-chapter) extra="$extra --schedule 1e5,1e6,1e7" ;;  # the chapter's penalty schedule
  esac
  echo "$extra"
}

# run_one NAME [POISE DIR]: one run with the build's poise (default: this checkout's) into DIR.
run_one() {
  local name="$1" poise="${2:-$root/build/bin/poise}" dir="${3:-$out}" extra
  extra="$(full_args "$name")" || { echo "unknown run $name" >&2; return 0; }
  local file="${extra%% *}"
  if [ ! -f "$file" ]; then echo "$name: skipped, $file not found"; return 0; fi
  # shellcheck disable=SC2086
  local cmd="poise clean $extra --report $dir/$name.json --max-seconds $limit --quiet"
  echo "$cmd" >"$dir/$name.cmd"
  echo "## $name: $cmd"
  rm -f "$dir/$name.json" "$dir/$name.mumps.json"
  # The timer of this checkout for both builds of a comparison: the same counts for an old build too.
  # shellcheck disable=SC2086
  OPENBLAS_NUM_THREADS=1 POISE_MUMPS_STATS="$dir/$name.mumps.json" LD_PRELOAD="$root/build/lib/poise_mumps_timer.so" \
    "$poise" clean $extra --report "$dir/$name.json" --max-seconds "$limit" --quiet \
    >"$dir/$name.log" 2>&1 || true
  tail -n 4 "$dir/$name.log"
}

# --against REV: this checkout (new) against REV (old), built in a worktree of its own.
compare_against() {
  local rev="$1"
  shift
  local cases=("$@")
  [ ${#cases[@]} -eq 0 ] && cases=(window)
  local sha
  sha="$(git -C "$root" rev-parse --verify "$rev^{commit}")" || { echo "benchmark: no commit $rev" >&2; exit 2; }
  local short="${sha:0:12}"
  local tree="$root/build/against-$short" dir="$out/against-$short"
  for c in "${cases[@]}"; do full_args "$c" >/dev/null || { echo "benchmark: unknown case $c" >&2; exit 2; }; done
  # ccache when installed (the worktree's sources sit at the same depth as this checkout's,
  # so with CCACHE_BASEDIR set the unchanged files hit the cache).
  local launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  if [ ! -d "$tree" ]; then
    git -C "$root" worktree add --detach "$tree" "$sha" >/dev/null
  fi
  if [ "${POISE_BENCH_KEEP:-0}" != 1 ]; then
    # shellcheck disable=SC2064  # expanded now: $tree is local to this function
    trap "git -C '$root' worktree remove --force '$tree' >/dev/null 2>&1 || true" EXIT
  fi
  echo "benchmark: building this checkout and $rev ($short) in $tree"
  bash "$root/tools/build.sh"
  mkdir -p "$tree/build"
  if ! cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >"$tree/build/configure.log" 2>&1; then
    tail -n 20 "$tree/build/configure.log" >&2
    echo "benchmark: $rev did not configure (log: $tree/build/configure.log)" >&2
    exit 1
  fi
  if ! cmake --build "$tree/build" -j2 --target poise_cli >"$tree/build/build.log" 2>&1; then
    tail -n 20 "$tree/build/build.log" >&2
    echo "benchmark: $rev did not build (log: $tree/build/build.log)" >&2
    exit 1
  fi
  local repeat="${POISE_BENCH_REPEAT:-1}" pair=0
  mkdir -p "$dir"
  git -C "$root" describe --always --dirty >"$dir/new.rev"
  echo "$short" >"$dir/old.rev"
  for ((k = 1; k <= repeat; ++k)); do
    for c in "${cases[@]}"; do
      mkdir -p "$dir/new-$k" "$dir/old-$k"
      # Alternate which build goes first, so that a drift in the machine's load hits both.
      local first=new second=old
      if [ $((pair % 2)) -eq 1 ]; then first=old second=new; fi
      pair=$((pair + 1))
      for which in $first $second; do
        local bin="$root/build/bin/poise"
        [ "$which" = old ] && bin="$tree/build/bin/poise"
        echo "## $c ($which, round $k)"
        if [ "$jobs" -ge 2 ]; then
          run_one "$c" "$bin" "$dir/$which-$k" >/dev/null &
        else
          run_one "$c" "$bin" "$dir/$which-$k" | tail -n 1
        fi
      done
      wait
    done
  done
  python3 "$root/tools/bench/tables.py" --compare "$dir" "$repeat" "${cases[@]}" | tee "$dir/compare.md"
}

mkdir -p "$out"
if [ "${runs[0]:-}" = --against ]; then
  [ ${#runs[@]} -ge 2 ] || { echo "usage: bash tools/benchmark.sh --against REV [CASE ...]" >&2; exit 2; }
  compare_against "${runs[@]:1}"
  exit 0
fi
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
