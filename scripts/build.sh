#!/usr/bin/env bash
# Configures and builds one FGControl build tree.
#   scripts/build.sh [release|sanitize] [extra cmake args...]
# release  -> build/          (optimised; what run.sh uses)
# sanitize -> build-sanitize/ (AddressSanitizer + UndefinedBehaviorSanitizer)
set -euo pipefail
cd "$(dirname "$0")/.."

kind="${1:-release}"
shift || true
case "$kind" in
  release)  dir=build;          args=(-DCMAKE_BUILD_TYPE=Release) ;;
  sanitize) dir=build-sanitize; args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DFGC_SANITIZE=ON -DFGC_BUILD_BENCHMARKS=OFF) ;;
  *) echo "usage: scripts/build.sh [release|sanitize] [cmake args...]" >&2; exit 2 ;;
esac

jobs="${FGC_JOBS:-2}"
cmake -S . -B "$dir" -DFGC_WERROR=ON "${args[@]}" "$@" > "$dir.configure.log" 2>&1 \
  || { cat "$dir.configure.log"; exit 1; }
cmake --build "$dir" -j "$jobs"
