#!/usr/bin/env bash
# Fuzzes the import entry point (tests/fuzz/import_fuzzer.cpp) with libFuzzer for a bounded
# time: `bash tools/fuzz.sh [SECONDS]` (default 300). Not part of CI. Needs clang (Debian's
# `clang` package); builds into build-fuzz/ with ASan and UBSan; the corpus grows in
# build-fuzz/corpus, seeded from the project's and ../shared/data's small motion files.
# Findings (crash-*, timeout-*, oom-*) land in build-fuzz/findings/. Leak detection is off:
# assimp 5.2 leaks zlib state on some broken compressed input (inflateInit2 without
# inflateEnd), which is not ours to fix and would stop every run within seconds.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-300}"
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang)"; exit 2; }
build="$root/build-fuzz"
cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOISE_FUZZ=ON -DPOISE_BUILD_TESTS=OFF >/dev/null
nice -n 15 cmake --build "$build" --target poise_import_fuzzer -j1
mkdir -p "$build/corpus" "$build/findings"
# Seeds: the first byte picks the reader (0 bvh, 1 fbx, 2 glb, 3 gltf, 4 dae).
seed() { local hint=$1 file=$2; [ -f "$file" ] && [ "$(stat -c %s "$file")" -lt 600000 ] || return 0
  { printf "\\x0$hint"; cat "$file"; } > "$build/corpus/seed_$(basename "$file")"; }
seed 0 "$root/tests/data/cmu_01_01_jump.bvh"
seed 1 "$root/../shared/data/cmu_07_01_walk_isaacgym.fbx"
seed 2 "$root/../shared/data/CesiumMan.glb"
seed 2 "$root/../shared/data/RobotExpressive.glb"
seed 3 /usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf
seed 0 /usr/share/assimp/models/BVH/Boxing_Toes.bvh
seed 4 /usr/share/assimp/models/Collada/duck.dae
start=$(date +%s)
set +e
# Leaks off at exit too, or LSan's exit report of assimp's leaks is taken for a crash.
ASAN_OPTIONS="detect_leaks=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}" "$build/bin/poise_import_fuzzer" "$build/corpus" -max_total_time="$seconds" -max_len=200000 -timeout=20 \
  -rss_limit_mb=4096 -detect_leaks=0 -artifact_prefix="$build/findings/" -print_final_stats=1 2>&1 | tail -25
rc=${PIPESTATUS[0]}
set -e
echo "fuzz.sh: ran $(( $(date +%s) - start )) s, exit $rc; findings: $(ls "$build/findings" | wc -l) file(s) in $build/findings"
exit "$rc"
