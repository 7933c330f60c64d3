#!/usr/bin/env bash
# The test suite in one command: set up, build (warnings are errors), run every test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
cd "$root/build"
ctest --output-on-failure -j2 --timeout 600
