#!/usr/bin/env bash
# Sets up (Debian packages), builds, and runs the main job:
#   scripts/run.sh             opens the editor on the default example setup
#   scripts/run.sh --headless  does the same without a display, through fgcontrol-cli
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup-deps.sh
scripts/build.sh release

example=examples/default.xml
if [ "${1:-}" = "--headless" ]; then
  build/src/cli/fgcontrol-cli info "$example" --params
  build/src/cli/fgcontrol-cli infer "$example"
else
  if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    echo "run.sh: no display; use 'scripts/run.sh --headless', or run under xvfb-run" >&2
    exit 2
  fi
  exec build/src/gui/fgcontrol "$example"
fi
