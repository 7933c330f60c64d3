#!/usr/bin/env bash
# Solver benchmark (not a test): the chapter's three kinds of case through `poise clean`,
# printing per continuation step iterations, seconds, objective and complementarity, the
# problem size and where the time goes. Reports land in build/bench/.
#   bash tools/benchmark.sh [penalty|relaxation] [case ...]    cases: jump walk jog
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
method="${1:-penalty}"; shift || true
cases=("${@:-jump walk jog}")
[ ${#cases[@]} -eq 1 ] && read -r -a cases <<<"${cases[0]}"
data="$root/../shared/data"
out="$root/build/bench"; mkdir -p "$out"
bash "$root/tools/build.sh"
limit="${POISE_BENCH_SECONDS:-1800}"

run() {  # name file range cyclic
  local name="$1" file="$2" range="$3" cyclic="$4"
  if [ ! -f "$file" ]; then echo "$name: skipped, $file not found"; return; fi
  local args=(clean "$file" --method "$method" --report "$out/$name-$method.json" --max-seconds "$limit" --quiet)
  [ -n "$range" ] && args+=(--range "$range")
  [ "$cyclic" = 1 ] && args+=(--cyclic)
  echo "## $name ($method): poise ${args[*]}"
  "$root/build/bin/poise" "${args[@]}" >"$out/$name-$method.log" 2>&1 || true
  python3 - "$out/$name-$method.json" <<'PY'
import json, sys
try:
    r = json.load(open(sys.argv[1]))
except Exception as e:
    print("no report:", e); sys.exit(0)
s = r["solver"]
z = s["size"]
print(f"frames {r['frames']}, cyclic {r['cyclic']}, status {r['status']}")
print(f"variables {z['variables']}, constraints {z['constraints']}, jacobian nnz {z['jacobian_nonzeros']}, hessian nnz {z['hessian_nonzeros']}")
sc = s["scaling"]
print(f"scaling {'on' if sc['enabled'] else 'off'}: {sc['mass_kg']:.3g} kg, {sc['length_m']:.3g} m, {sc['time_s']:.3g} s")
print("| param | iterations | seconds | objective | complementarity | s / iteration |")
print("|---|---|---|---|---|---|")
for st in s["steps"]:
    it = max(st["iterations"], 1)
    print(f"| {st['param']:g} | {st['iterations']} | {st['seconds']:.1f} | {st['objective']:.5g} | {st['complementarity_max']:.2g} | {st['seconds']/it:.3f} |")
tot = s["total_seconds"]
print(f"total {tot:.1f} s, {s['total_iterations']} iterations; evaluations {100*s['eval_seconds']/max(tot,1e-9):.0f} %, Ipopt+MUMPS {100*s['linear_solver_seconds']/max(tot,1e-9):.0f} %")
res, d, h = r["residuals"], r["deviation"], r["input_residuals"]
print(f"residuals: force {res['force_max_bw']:.2g} bw, torque {res['torque_max_bwm']:.2g} bwm, joint gap {res['joint_gap_max_mm']:.3g} mm, penetration {res['penetration_max_mm']:.3g} mm, complementarity {res['complementarity_max']:.2g}")
print(f"hand of god: input max {h['hand_of_god_max_bw']:.3f} bw (mean {h['hand_of_god_mean_bw']:.3f}), output {res['hand_of_god_max_bw']:.2g} bw")
print(f"deviation: link position {d['link_position_rms_mm']:.1f} mm, COM {d['com_rms_mm']:.2f} mm, orientation {d['orientation_rms_deg']:.2f} deg")
print()
PY
}

for c in "${cases[@]}"; do
  case "$c" in
    jump) run jump "$root/tests/data/cmu_01_01_jump.bvh" "" 0 ;;
    # One gait cycle of 02_01 from 120 Hz frame 102 (60 Hz frame 51) to the next cycle's first
    # frame, 67 frames later (the period is 134 frames at 120 Hz).
    walk) run walk "$data/cmu_02_01_walk_mb.bvh" "0.85:1.9667" 1 ;;
    # One jog cycle of 02_03 from 120 Hz frame 46 (60 Hz 23), period 90 frames at 120 Hz.
    jog) run jog "$data/cmu_02_03_runjog_daz.bvh" "0.3833:1.1333" 1 ;;
    *) echo "unknown case $c" ;;
  esac
done
