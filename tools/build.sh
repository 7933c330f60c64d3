#!/usr/bin/env bash
# Configures and builds Poise into build/ (Release, warnings as errors), after set-up.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/setup.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DPOISE_WERROR=ON "$@" >/dev/null
# A failed build stops here: testing the binaries of an earlier build would prove nothing.
log="$root/build/build.log"
if ! cmake --build "$root/build" -j2 >"$log" 2>&1; then
  grep -E "error|Error" "$log" | head -40 >&2
  echo "build failed (whole log: $log)" >&2
  exit 1
fi
