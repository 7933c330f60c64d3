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
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "poise setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "poise setup: done"
