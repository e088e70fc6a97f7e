#!/usr/bin/env bash
# One-shot timings of fgcontrol-cli (a fresh process per run), build trees
# alternating, medians. Each BUILD is a build tree (its src/cli/fgcontrol-cli
# and its libraries are used).
#   bench/oneshot_runs.sh bp ROUNDS GRID.fg BUILD...   parallel schedule, 1 and 2 threads
#   bench/oneshot_runs.sh exact ROUNDS UAIDIR BUILD... DBN_11 and Grids_11, --method exact
set -euo pipefail
mode=$1 rounds=$2 input=$3
shift 3
log=$(mktemp)
err=$(mktemp)
trap 'rm -f "$log" "$err"' EXIT
cli() {
    local b=$1
    shift
    LD_LIBRARY_PATH=$b/src/trainers:$b/src/datasources:$b/src/factorgraph:$b/src/control:$b/src/framework \
        "$b/src/cli/fgcontrol-cli" "$@"
}
for _ in $(seq "$rounds"); do
    for b in "$@"; do
        if [ "$mode" = bp ]; then
            for t in 1 2; do
                s=$(date +%s.%N)
                cli "$b" infer "$input" --schedule parallel --threads "$t" --timing >/dev/null 2>"$err"
                e=$(date +%s.%N)
                echo "$b ${t}t $(awk '$2=="run"{print $3}' "$err") $(echo "$e - $s" | bc)" >>"$log"
            done
        else
            for n in DBN_11 Grids_11; do
                s=$(date +%s.%N)
                cli "$b" infer "$input/$n.uai" --evid "$input/$n.uai.evid" --method exact --timing >/dev/null 2>"$err"
                e=$(date +%s.%N)
                echo "$b $n $(awk '$2=="run"{print $3}' "$err") $(echo "$e - $s" | bc)" >>"$log"
            done
        fi
    done
done
python3 - "$log" <<'PY'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    build, case, run, whole = line.split()
    runs.setdefault((build, case), []).append((float(run), float(whole)))
for (build, case), v in sorted(runs.items()):
    r = [x[0] for x in v]
    w = [x[1] for x in v]
    print(f"{build} {case}: run phase median {statistics.median(r) * 1e3:.1f} ms (min {min(r) * 1e3:.1f}), "
          f"whole process median {statistics.median(w) * 1e3:.0f} ms, n={len(v)}")
PY
