#!/usr/bin/env bash
# Sets up (Debian packages), builds, and runs the whole test suite:
#  1. the optimised build and every CTest test in it (GUI tests offscreen),
#  2. the same suite in the AddressSanitizer + UndefinedBehaviorSanitizer build,
#  3. a short, bounded fuzz run of every file reader (clang/libFuzzer).
# Long experiments carry the CTest label "slow" and are not run here:
# run them with  ctest --test-dir build -L slow
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup-deps.sh

export QT_QPA_PLATFORM=offscreen
export CTEST_OUTPUT_ON_FAILURE=1
jobs="${FGC_JOBS:-2}"

echo "== release build and tests"
scripts/build.sh release
ctest --test-dir build -j "$jobs" -LE slow --timeout 600

echo "== sanitizer build and tests"
scripts/build.sh sanitize
ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  ctest --test-dir build-sanitize -j "$jobs" -LE slow --timeout 1200

echo "== fuzz smoke run"
FGC_FUZZ_SECONDS="${FGC_FUZZ_SECONDS:-20}" scripts/fuzz-smoke.sh

echo "== all tests passed"
