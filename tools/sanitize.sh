#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/.
# Any report fails the run: UBSan halts on the first finding, ASan (leaks included) exits
# non-zero. Third-party suppressions, each with its reason: tools/sanitizers/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/setup.sh"
# -O1 -g1 (ASan's advice, line tables for the reports): the heaviest file, cleanup_problem.cpp,
# compiles in 24 s of CPU against 113 s with RelWithDebInfo's -O2 -g.
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOISE_WERROR=ON -DPOISE_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
log="$root/build-asan/build.log"
if ! cmake --build "$root/build-asan" -j2 >"$log" 2>&1; then
  grep -E "error|Error" "$log" | head -40 >&2
  echo "sanitizer build failed (whole log: $log)" >&2
  exit 1
fi
sup="$root/tools/sanitizers"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$sup/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$sup/ubsan.supp"
# Left out, measured on the 2-core machine under load (ASan makes the solver about 4.5x slower):
# the three long solves (Cleanup.ShortStandingWindowSolvesAndValidates 709 s,
# Cleanup.RelaxationMethodSolvesAShortWindow and cli.clean_default_clip of the same order);
# the tiny solves of the threading tests, the conformance test, cli.batch and the samples run
# the same pipeline (formulation, Ipopt, validation, report) with the penalty method on open
# clips; relaxation and cyclic terms are evaluated by the derivative tests, not solved. Also left out: the
# packaging test (its consumer programs are not ASan builds, so they cannot load an ASan
# libpoise); packaging is not a memory-safety question. The ragdoll test and CLI check that
# first solve a 12-frame window fully (Ragdoll.CleanedWindow..., cli.validate) are left out
# for the same reason as the long solves; every other Ragdoll test and the conformance
# test's validation checks run the Bullet code here. So are the two edit tests that solve
# increments (254 s and 85 s in the normal build, over ASan's 900 s limit for the first);
# the edit formulation's derivative tests and the short transition solve run here.
slow='^(Cleanup\.ShortStandingWindowSolvesAndValidates|Cleanup\.RelaxationMethodSolvesAShortWindow|cli\.clean_default_clip|Ragdoll\.CleanedWindowWithFeedforwardTracksBetterThanTheInput|cli\.validate|Edit\.HeadingEditChangesTheCyclicYawInIncrements|Edit\.SlopeEditSatisfiesTheCheckWithRotatedGravity|install\..*)$'
cd "$root/build-asan"
ctest --output-on-failure -j2 --timeout 900 -E "$slow"
