#!/usr/bin/env bash
# Fuzzes the import entry point (tests/fuzz/import_fuzzer.cpp) with libFuzzer for a bounded
# time: `bash tools/fuzz.sh [SECONDS]` (default 300). Not part of CI. Needs clang (Debian's
# `clang` package); builds into build-fuzz/ with ASan and UBSan; the corpus grows in
# build-fuzz/corpus, seeded from the repository's own files (tests/data and its hostile
# corpus) and Debian's assimp-testmodels (/usr/share/assimp/models). One niced process
# (-jobs=1, its log in build-fuzz/fuzz-<run>.log); after a finding the next run resumes on the
# grown corpus until the time is up. Findings (crash-*, timeout-*, oom-*) land in
# build-fuzz/findings/. Leak detection is off: assimp 5.2 leaks zlib state on some broken
# compressed input (inflateInit2 without inflateEnd), which is not ours to fix and would stop
# every run within seconds.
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
for f in "$root"/tests/data/*.bvh; do seed 0 "$f"; done
for f in "$root"/tests/data/*.glb; do seed 2 "$f"; done
# Every hostile file under its manifest's hint (.txt is read by signature: as BVH here).
while read -r name hint _; do
  case "$name" in '#'* | '') continue ;; esac
  case "$hint" in bvh | txt) h=0 ;; fbx) h=1 ;; glb) h=2 ;; gltf) h=3 ;; dae) h=4 ;; *) continue ;; esac
  seed "$h" "$root/tests/data/hostile/$name"
done < "$root/tests/data/hostile/expected.txt"
models=/usr/share/assimp/models
for f in "$models"/FBX/*.fbx "$models"/FBX/*.FBX; do seed 1 "$f"; done
seed 2 "$models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"
seed 3 "$models/glTF2/simple_skin/simple_skin.gltf"
seed 4 "$models/Collada/duck.dae"
start=$(date +%s)
run=0
rc=0
set +e
while :; do
  left=$((seconds - ($(date +%s) - start)))
  [ "$left" -gt 5 ] || break
  run=$((run + 1))
  # Leaks off at exit too, or LSan's exit report of assimp's leaks is taken for a crash.
  (cd "$build" && ASAN_OPTIONS="detect_leaks=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}" nice -n 15 "$build/bin/poise_import_fuzzer" \
    "$build/corpus" -jobs=1 -max_total_time="$left" -max_len=200000 -timeout=20 -rss_limit_mb=4096 -detect_leaks=0 \
    -artifact_prefix="$build/findings/" -print_final_stats=1 >/dev/null 2>&1)
  rc=$?
  mv "$build/fuzz-0.log" "$build/fuzz-$run.log" 2>/dev/null
  tail -25 "$build/fuzz-$run.log" 2>/dev/null
  [ "$rc" -eq 0 ] && break  # the time ran out with no finding
done
set -e
echo "fuzz.sh: ran $(($(date +%s) - start)) s in $run run(s), last exit $rc; corpus: $(ls "$build/corpus" | wc -l) file(s);" \
  "findings: $(ls "$build/findings" | wc -l) file(s) in $build/findings"
exit "$rc"
