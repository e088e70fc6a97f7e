#!/usr/bin/env bash
# Runs a serial example setup end to end over a serial line: the device's
# emulator plays it on a pseudo-terminal, fgcontrol-cli run connects to it
# on demand, records or explores, trains and evaluates 2 targets.
# usage: RunSerialExample.sh EMULATOR CLI SETUP.xml WORKDIR DEVICE [EMULATOR OPTIONS...]
#   DEVICE: the name of the setup's serial object ("pendulum", "arm")
set -euo pipefail
emulator=$1 cli=$2 setup=$3 work=$4 device=$5
shift 5
rm -rf "$work" && mkdir -p "$work"
link="$work/device-tty"
# The example's device path is the emulator's usual link; point a copy at ours.
sed "s|<string name=\"devicePath\">[^<]*</string>|<string name=\"devicePath\">$link</string>|" "$setup" > "$work/setup.xml"
cp "${setup%.xml}.data" "$work/setup.data"
"$emulator" --link "$link" "$@" > "$work/emulator.log" 2>&1 &
emulator_pid=$!
trap 'kill "$emulator_pid" 2>/dev/null || true; wait "$emulator_pid" 2>/dev/null || true' EXIT
for _ in $(seq 50); do [[ -e "$link" ]] && break; sleep 0.1; done
[[ -e "$link" ]] || { echo "the emulator did not create $link" >&2; exit 1; }
"$cli" run "$work/setup.xml" --targets 2 --results "$work/results.json" 2> "$work/run.log" | tee "$work/run.out"
grep -q "connecting to '$device'" "$work/run.log" || { echo "the run did not connect" >&2; cat "$work/run.log" >&2; exit 1; }
python3 - "$work/results.json" <<'PY'
import json, math, sys
m = json.load(open(sys.argv[1]))["experiments"][0]["metrics"]
# Two targets with little training data: only sanity bounds (a finite
# figure, the baseline ran too, the training data came over the line).
if "average_angle_deviation_deg" in m:
    d = m["average_angle_deviation_deg"]
    print("average angle deviation over the serial line:", d)
    assert math.isfinite(d) and 0 <= d <= 180, d
    assert math.isfinite(m["pid_average_angle_deviation_deg"])
else:
    e = m["median_final_error_mm"]
    print("median final error over the serial line:", e, "mm; KDL:", m["baseline_kdl"]["median_final_error_mm"], "mm")
    assert math.isfinite(e) and 0 <= e <= 2000, e
    assert m["targets"] == 2 and m["baseline_kdl"]["targets"] == 2
    assert m["training_points"] > 0
PY
