#!/usr/bin/env bash
# Installs, from Debian's packages only, exactly what Poise needs to build, test and run.
# Idempotent: when everything is present it prints nothing and changes nothing.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config      # compiler and build system
  libeigen3-dev                         # linear algebra (sdk)
  coinor-libipopt-dev                   # the NLP solver (with sequential MUMPS)
  libopenblas0-pthread                  # BLAS for MUMPS: ~4x faster than reference BLAS (README)
  libbullet-dev                         # ragdoll playback (validation)
  libassimp-dev                         # FBX / glTF / BVH import
  libgtest-dev                          # tests
  assimp-testmodels                     # real CMU motion capture (default clip source, tests)
  valgrind                              # memcheck run of the C conformance test
  mono-mcs mono-runtime                 # C# bindings sample (Unity's scripts run on Mono)
  chromium chromium-driver              # headless browser test of the HTML report
  blender python3-numpy                 # Blender import tests of the exports (tests/blender/)
  slurm-wlm munge                       # the one-node Slurm cluster of the slurm.* tests (tools/slurm/)
)

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js runs the Khronos glTF-Validator in the export tests; Debian's when there is none.
command -v node >/dev/null && command -v npm >/dev/null || missing+=(nodejs npm)

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "poise setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "poise setup: done"
fi

# The validator itself, pinned in tools/gltf-validator/package.json (npm registry). Without it
# the export tests still run and say that validation was skipped.
validator="$root/tools/gltf-validator"
if [ ! -d "$validator/node_modules/gltf-validator" ] && command -v npm >/dev/null; then
  echo "poise setup: npm install gltf-validator"
  (cd "$validator" && npm install --no-audit --no-fund --silent) ||
    echo "poise setup: warning: npm install failed; glTF validation will be skipped"
fi

# three.js (vendored into the HTML report at build time) and playwright-core (drives the
# headless Chromium of the report's browser test), pinned in tools/report-viewer/package.json.
# Without three.js the build still succeeds and HTML reports fail with POISE_ERROR_UNAVAILABLE.
viewer="$root/tools/report-viewer"
if { [ ! -d "$viewer/node_modules/three" ] || [ ! -d "$viewer/node_modules/playwright-core" ]; } &&
   command -v npm >/dev/null; then
  echo "poise setup: npm install three playwright-core"
  (cd "$viewer" && npm ci --no-audit --no-fund --silent) ||
    echo "poise setup: warning: npm install failed; HTML reports and their browser test will be unavailable"
fi
