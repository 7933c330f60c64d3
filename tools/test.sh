#!/usr/bin/env bash
# The test suite in one command: set up, build (warnings are errors), run every test; then
# the same suite again in an AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan).
# POISE_SKIP_SANITIZERS=1 skips the second part (a quick local run).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
cd "$root/build"
# Two tests run at once on two cores: OpenBLAS's own threads would only spin against them.
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}"
ctest --output-on-failure -j2 --timeout 600

[ "${POISE_SKIP_SANITIZERS:-0}" = 1 ] && exit 0
bash "$root/tools/sanitize.sh"
