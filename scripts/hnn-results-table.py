#!/usr/bin/env python3
"""Prints the table of docs/results-hnn.md from `fgcontrol-cli run --results`
files (standard library only).

usage: scripts/hnn-results-table.py RESULTS.json [...]
"""
import json
import math
import sys

GROUPS = ["1", "2", "3-4", "5-8", "9-12", "13-16", "17+"]


def fmt(x):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    if isinstance(x, str):
        return x
    return f"{x:.3g}" if x < 1000 else f"{x:.3g}"


def main():
    if len(sys.argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    header = ["experiment", "runs", "converged", "final_penalty", "median_penalty"] + [f"d {g}" for g in GROUPS] + ["seconds"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    notes = []
    for path in sys.argv[1:]:
        with open(path) as f:
            doc = json.load(f)
        for e in doc["experiments"]:
            m = e.get("metrics", {})
            if "final_penalty" not in m:
                continue
            by = m.get("final_penalty_by_distance", {})
            row = [e["name"], str(m["runs"]), str(m["runs_converged"]), fmt(m["final_penalty"]),
                   fmt(m.get("median_penalty"))] + [fmt(by.get(g)) for g in GROUPS] + [f"{m['seconds']:.0f}"]
            print("| " + " | ".join(row) + " |")
        # The distribution of the runs' mean penalties.
        for e in doc["experiments"]:
            worlds = e.get("worlds", [])
            means = sorted(w["mean_penalty"] if not isinstance(w["mean_penalty"], str) else math.inf
                           for w in worlds)
            if not means:
                continue
            n = len(means)
            def below(b):
                return sum(1 for x in means if x <= b)
            q = lambda p: means[min(n - 1, int(p * n))]
            notes.append(f"{e['name']}: runs with mean penalty <= 1.05: {below(1.05)}, <= 1.1: {below(1.1)}, "
                  f"<= 1.5: {below(1.5)}, <= 2: {below(2)}, <= 10: {below(10)} of {n}; "
                  f"quartiles {fmt(q(0.25))}, {fmt(q(0.5))}, {fmt(q(0.75))}")
    for note in notes:
        print("\n" + note)
    return 0


if __name__ == "__main__":
    sys.exit(main())
