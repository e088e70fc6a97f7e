#!/usr/bin/env bash
# Compares fgcontrol-cli infer with the libDAI reference results in
# tests/data/libdai/reference and tests/data/uai/reference (layout:
# the reference TSV layout of tests/data/libdai/README.md) and prints a Markdown table.
#
# usage: scripts/compare-libdai.sh [FGCONTROL-CLI]   (default: build/src/cli/fgcontrol-cli)
#
# Rows per model:
#   exact      --method exact (our junction tree) vs libDAI JTREE (sum-product)
#   bp_seqfix  --schedule seq --loopy      vs libDAI BP SEQFIX
#   bp_parall  --schedule parallel --loopy vs libDAI BP PARALL
#   maxprod    --method maxprod (forests: exact two-pass schedule with
#              backtracking): |logScore ours - JTREE MAP logScore| (the exact
#              optimum); max-marginals and states are not compared (ties)
#   exact-map  --method exact-map (max-product on our junction tree) vs JTREE
#              MAP: max-marginals and log score
# --loopy makes our BP iterate on trees as libDAI does (otherwise trees get
# the exact two-pass schedule and 1 "iteration"), so sweep counts compare.
# Marginal differences are only meaningful where both converged.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cli="${1:-$here/build/src/cli/fgcontrol-cli}"
[[ -x "$cli" ]] || { echo "compare-libdai.sh: $cli is not an executable (build fgcontrol-cli first)" >&2; exit 2; }

python3 - "$cli" "$here/tests/data" <<'PY'
import math, os, subprocess, sys, glob

cli, data = sys.argv[1], sys.argv[2]

def read_ref(path):
    ref = {"meta": {}, "var": {}, "logZ": None, "logScore": None}
    with open(path) as f:
        for line in f:
            p = line.rstrip("\n").split("\t")
            if p[0].startswith("# ") and len(p) >= 2:
                ref["meta"][p[0][2:]] = p[1]
            elif p[0] == "logZ":
                ref["logZ"] = None if p[1] == "NA" else float(p[1])
            elif p[0] == "logScore":
                ref["logScore"] = float(p[1])
            elif p[0] == "var":
                ref["var"][p[1]] = [float(x) for x in p[2].split(",")]
    return ref

def run(model, *args):
    r = subprocess.run([cli, "infer", model, *args], capture_output=True, text=True)
    if r.returncode != 0:
        return {"error": r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "exit %d" % r.returncode}
    out = {"var": {}, "error": None}
    for line in r.stdout.splitlines():
        p = line.split("\t")
        if p[0] == "logZ":
            out["logZ"] = float(p[1])
        elif p[0] == "converged":
            out["converged"], out["iters"] = p[1], int(p[2])
        elif p[0] == "map":
            out["map"] = p[1]
        else:
            out["var"][p[0]] = [float(x) for x in p[1].split()]
    return out

def fmt(x):
    return "n/a" if x is None else ("%.1e" % x)

def maxdiff(ours, ref):
    d = 0.0
    for label, p in ref["var"].items():
        q = ours["var"].get(label)
        if q is None or len(q) != len(p):
            return float("inf")
        d = max(d, max(abs(a - b) for a, b in zip(p, q)))
    return d

rows = []
models = sorted(glob.glob(os.path.join(data, "libdai", "*.fg"))) + sorted(glob.glob(os.path.join(data, "uai", "fg", "*.fg")))
for model in models:
    name = os.path.splitext(os.path.basename(model))[0]
    refdir = os.path.join(os.path.dirname(model), "reference") if "/libdai/" in model else os.path.join(data, "uai", "reference")
    where = "libdai" if "/libdai/" in model else "uai"
    def ref(tag):
        p = os.path.join(refdir, "%s.%s.tsv" % (name, tag))
        return read_ref(p) if os.path.exists(p) else None
    jt = ref("jtree") or ref("exact")
    if jt is not None:
        o = run(model, "--method", "exact")
        if o.get("error"):
            rows.append((where, name, "exact", "error: " + o["error"], "", "", ""))
        else:
            rows.append((where, name, "exact vs JTREE", fmt(maxdiff(o, jt)), fmt(abs(o["logZ"] - jt["logZ"])), "1 / 1", "yes / NA"))
    for tag, sched in (("bp_seqfix", "seq"), ("bp_parall", "parallel")):
        r = ref(tag)
        failed = os.path.exists(os.path.join(refdir, "%s.%s.FAILED.txt" % (name, tag)))
        if r is None and not failed:
            continue
        o = run(model, "--schedule", sched, "--loopy")
        if o.get("error"):
            rows.append((where, name, tag, "ours: " + o["error"], "", "", "libDAI: " + ("failed" if failed else r["meta"].get("converged", "?"))))
            continue
        if r is None:
            rows.append((where, name, tag, "libDAI failed", "", "%d / -" % o["iters"], "%s / failed" % o["converged"]))
            continue
        rows.append((where, name, tag, fmt(maxdiff(o, r)), fmt(abs(o["logZ"] - r["logZ"])),
                     "%d / %s" % (o["iters"], r["meta"].get("iters", "?")),
                     "%s / %s" % (o["converged"], r["meta"].get("converged", "?"))))
    m = ref("jtree_map")
    if m is not None and m["logScore"] is not None:
        o = run(model, "--method", "maxprod")
        if o.get("error"):
            rows.append((where, name, "maxprod vs JTREE MAP", "ours: " + o["error"], "", "", ""))
        else:
            rows.append((where, name, "maxprod vs JTREE MAP", "", "logScore %s" % fmt(abs(o["logZ"] - m["logScore"])),
                         "%d / -" % o["iters"], "%s / -" % o["converged"]))
        o = run(model, "--method", "exact-map")
        if o.get("error"):
            rows.append((where, name, "exact-map vs JTREE MAP", "ours: " + o["error"], "", "", ""))
        else:
            rows.append((where, name, "exact-map vs JTREE MAP", fmt(maxdiff(o, m)), "logScore %s" % fmt(abs(o["logZ"] - m["logScore"])),
                         "1 / 1", "yes / NA"))

print("| set | model | run | max \\|Δ marginal\\| | \\|Δ logZ\\| | iterations ours / libDAI | converged ours / libDAI |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    print("| " + " | ".join(r) + " |")
PY
