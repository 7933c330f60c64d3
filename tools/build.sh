#!/usr/bin/env bash
# Configures and builds Poise into build/ (Release, warnings as errors), after set-up.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/setup.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DPOISE_WERROR=ON "$@" >/dev/null
cmake --build "$root/build" -j2 | grep -E "error|warning|Error" || true
test -x "$root/build/bin/poise" || { echo "build failed" >&2; exit 1; }
