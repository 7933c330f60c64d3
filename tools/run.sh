#!/usr/bin/env bash
# The main job in one command: set up, build, and clean the default clip (or the file given),
# writing the JSON and HTML reports under build/out/ and printing where they are; the result
# is also played on the Bullet ragdoll (the page's ragdoll section).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
mkdir -p "$root/build/out"
input="${1:-$root/tests/data/cmu_01_01_jump.bvh}"
name="$(basename "${input%.*}")"
# A whole clip is still slow to solve (docs/solver.md): bound the wall time, 10 minutes by
# default (POISE_MAX_SECONDS=0 for none). On the limit the report holds the best point found.
# --validate plays the result on the Bullet ragdoll, so the page has its ragdoll section.
exec "$root/build/bin/poise" clean "$input" --report "$root/build/out/$name.report.json" \
  --html "$root/build/out/$name.report.html" --max-seconds "${POISE_MAX_SECONDS:-600}" --validate
