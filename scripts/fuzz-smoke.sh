#!/usr/bin/env bash
# Builds every libFuzzer target (fuzz/fuzz_*.cpp) in a separate clang build
# directory and runs each for a bounded time on a copy of its seed corpus
# (fuzz/corpus/<name without the fuzz_ prefix>/, if it exists). Nothing is
# written into the repository except the build directory.
#
# usage: scripts/fuzz-smoke.sh [SECONDS_PER_TARGET]   (default: $FGC_FUZZ_SECONDS, else 20)
# environment: FGC_FUZZ_SECONDS, FUZZ_BUILD_DIR (default <repo>/build-fuzz), FUZZ_JOBS (default 2)
# The long run of docs/performance.md ("Fuzzing"): scripts/fuzz-smoke.sh 900
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-${FGC_FUZZ_SECONDS:-20}}"
[[ "$seconds" =~ ^[0-9]+$ && "$seconds" -ge 1 ]] || { echo "fuzz-smoke.sh: SECONDS must be a positive integer" >&2; exit 2; }
build="${FUZZ_BUILD_DIR:-$here/build-fuzz}"
jobs="${FUZZ_JOBS:-2}"
command -v clang++ >/dev/null || { echo "fuzz-smoke.sh: clang++ not found" >&2; exit 2; }

# ccache, when installed, is picked up by the top-level CMakeLists.txt.
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DFGC_BUILD_FUZZERS=ON -DFGC_BUILD_TESTS=OFF -DFGC_BUILD_GUI=OFF -DFGC_BUILD_BENCHMARKS=OFF >/dev/null
status=0
if ! cmake --build "$build" --target fuzzers -j "$jobs"; then
  # Run what did build, but fail at the end.
  echo "!! some fuzz targets did not build" >&2
  status=1
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/fgc-fuzz.XXXXXX")"
trap 'rm -rf "$work"' EXIT
for bin in "$build"/fuzz/fuzz_*; do
  [[ -x "$bin" && -f "$bin" ]] || continue
  name="$(basename "$bin")"
  corpus="$work/$name/corpus"
  artifacts="$work/$name/artifacts"
  mkdir -p "$corpus" "$artifacts"
  seeds="$here/fuzz/corpus/${name#fuzz_}"
  if [[ -d "$seeds" ]]; then
    cp -R "$seeds"/. "$corpus"/
  fi
  echo "== $name: ${seconds}s, seeds $( [[ -d "$seeds" ]] && ls "$seeds" | wc -l || echo 0)"
  if "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$artifacts/" "$corpus" >"$work/$name/log" 2>&1; then
    grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$work/$name/log" | sed "s/^/   /" || true
  else
    status=1
    echo "!! $name FAILED; the end of its log:"
    tail -n 40 "$work/$name/log"
    for a in "$artifacts"/*; do
      [[ -f "$a" ]] || continue
      mkdir -p "$build/fuzz-artifacts"
      cp "$a" "$build/fuzz-artifacts/"
      echo "   crashing input kept in $build/fuzz-artifacts/$(basename "$a")"
    done
  fi
done
exit $status
