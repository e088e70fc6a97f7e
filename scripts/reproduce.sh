#!/usr/bin/env bash
# Reruns the experiments of one results page and regenerates it from their
# output: the results JSON, the figures (docs/images) and the generated
# tables of the page. Nothing in those tables is written by hand.
#
#   scripts/reproduce.sh pendulum [--jobs N] [--out DIR]
#
# pendulum: experiments (a)-(g) of Chapter 3 on the rigid-blade simulator,
# (a)-(e) on the dissertation's own simulator (Fig. 2.4), 500 targets each;
# about 5 minutes on 2 cores. Results go to DIR (default
# build/reproduce/pendulum): one JSON per setup and the per-step series;
# docs/results-pendulum.md and docs/images/results-*.svg are rewritten.
# The experiments run on copies of the example setups, so examples/ stays
# untrained.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { echo "usage: scripts/reproduce.sh pendulum [--jobs N] [--out DIR]" >&2; exit 2; }
[[ $# -ge 1 ]] || usage
subject="$1"
shift
jobs="${FGC_JOBS:-2}"
out=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) [[ $# -ge 2 ]] || usage; jobs="$2"; shift 2 ;;
    --out)  [[ $# -ge 2 ]] || usage; out="$2"; shift 2 ;;
    *) usage ;;
  esac
done
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "reproduce.sh: --jobs must be a positive number, not '$jobs'" >&2; exit 2; }

case "$subject" in
  pendulum) ;;
  *) echo "reproduce.sh: unknown subject '$subject' (known: pendulum)" >&2; exit 2 ;;
esac

start=$(date +%s)
build_log=$(mktemp)
trap 'rm -f "$build_log"' EXIT
scripts/build.sh release > "$build_log" 2>&1 || { cat "$build_log" >&2; exit 1; }
cli=build/src/cli/fgcontrol-cli
plot=build/tools/plot/fgc-plot
export QT_QPA_PLATFORM=offscreen

out="${out:-build/reproduce/$subject}"
setups=(pendulum-f pendulum-e pendulum-energy-coding pendulum-a pendulum-b pendulum-c pendulum-d pendulum-g)
mkdir -p "$out/setups" "$out/series" "$out/logs"
for s in "${setups[@]}"; do
  cp "examples/$s.xml" "examples/$s.data" "$out/setups/"
done

# Longest first, $jobs at a time; each writes its own JSON and log.
echo "reproduce.sh: running ${#setups[@]} setups, $jobs at a time (logs in $out/logs)"
printf '%s\n' "${setups[@]}" | xargs -P "$jobs" -I{} sh -c \
  '"$1" run "$2/setups/$3.xml" --results "$2/$3.json" --series "$2/series" > "$2/logs/$3.log" 2>&1 \
     && echo "  $3 done" || { echo "reproduce.sh: $3 failed, see $2/logs/$3.log" >&2; exit 255; }' \
  sh "$cli" "$out" {}

img=docs/images
for x in a b c d e; do
  "$plot" deviation "$out/series/pendulum-$x-series.csv" "$img/results-deviation-$x.svg" --to 50 \
    --title "Experiment ($x): deviation from the target over time (first 20 targets)"
done
"$plot" deviation "$out/series/energy-coding-d-series.csv" "$img/results-deviation-energy-coding-d.svg" --to 50 \
  --title "Experiment (d) on Fig. 2.4's simulator: deviation from the target over time (first 20 targets)"
for x in a d; do
  "$plot" field "$out/series/pendulum-$x-field.csv" "$img/results-field-$x.svg" \
    --title "($x): inferred motor command at speed 0"
done
"$plot" likelihood "$img/results-likelihood-normal.svg" "$out/pendulum-f.json:pendulum-f-hidden,pendulum-f-mapping" \
  --per-point 10000 --title "(f) normal gravity: log-likelihood per EM round (Fig. 3.16)"
"$plot" likelihood "$img/results-likelihood-high-gravity.svg" \
  "$out/pendulum-f.json:pendulum-f-hidden-high-gravity,pendulum-f-mapping-high-gravity" \
  --per-point 10000 --title "(f) high gravity (4 g): log-likelihood per EM round (Fig. 3.18)"
"$plot" likelihood "$img/results-likelihood-all.svg" "$out/pendulum-e.json" "$out/pendulum-f.json" \
  --per-point 10000 --title "(e) and (f): log-likelihood per EM round"

seconds=$(( $(date +%s) - start ))
python3 scripts/pendulum-results.py "$out" docs/results-pendulum.md --seconds "$seconds"
echo "reproduce.sh: pendulum: ${#setups[@]} setups in ${seconds} s; results in $out, tables in docs/results-pendulum.md, figures in $img"
