#!/usr/bin/env bash
# The main job in one command: set up, build, and clean the default clip (or the file given),
# writing the report under build/out/ and printing where it is.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
mkdir -p "$root/build/out"
input="${1:-$root/tests/data/cmu_01_01_jump.bvh}"
name="$(basename "${input%.*}")"
exec "$root/build/bin/poise" clean "$input" --report "$root/build/out/$name.report.json"
