#!/usr/bin/env python3
"""Writes the generated tables of docs/results-pendulum.md from the results
files of `fgcontrol-cli run --results` (standard library only).

usage: scripts/pendulum-results.py RESULTS_DIR DOC.md [--seconds S] [--check]

RESULTS_DIR holds one JSON per example setup, named after it
(pendulum-a.json ... pendulum-g.json, pendulum-f.json,
pendulum-energy-coding.json), as scripts/reproduce.sh writes them. Every
block between `<!-- generated: NAME -->` and `<!-- end generated -->` in
DOC.md is replaced; the rest of the document is kept as it is. With
--check, nothing is written and the exit status says whether DOC.md is up
to date. A missing results file or experiment is an error naming it.
"""
import json
import os
import re
import sys

# The dissertation's figures for (a)-(e) (§3.2.8 and §3.6.1, on the real
# pendulum) and what each experiment is.
EXPERIMENTS = [
    ("a", "one factor, single-state inputs, default command 0", "49°"),
    ("b", "as (a), highest torque (+1) as default", "11.2°"),
    ("c", "as (a), exponential population codes as inputs", "15.9°"),
    ("d", "as (c), factor normalised along M (CPD)", "9.5°"),
    ("e", "F(A,A+1,H) G(H,S,M), 36/36/21/11/11 states, EM (80 rounds)", "12.5°"),
]
F_MODELS = [
    ("pendulum-f-hidden", "hidden variable (36/36/11/21), 1 g"),
    ("pendulum-f-mapping", "mapping nodes (36/36/11/21 → 12/12/6/7), 1 g"),
    ("pendulum-f-coarse", "hidden variable at 12/12/6/7, 1 g"),
    ("pendulum-f-hidden-high-gravity", "hidden variable (36/36/11/21), 4 g"),
    ("pendulum-f-mapping-high-gravity", "mapping nodes (36/36/11/21 → 12/12/6/7), 4 g"),
    ("pendulum-f-coarse-high-gravity", "hidden variable at 12/12/6/7, 4 g"),
]
F_ROUNDS = [1, 10, 30, 80, 300]


class ResultsError(Exception):
    pass


def load(results_dir, setup):
    path = os.path.join(results_dir, setup + ".json")
    try:
        with open(path) as f:
            doc = json.load(f)
    except OSError as e:
        raise ResultsError(f"{path}: cannot read it ({e.strerror})")
    except json.JSONDecodeError as e:
        raise ResultsError(f"{path}:{e.lineno}:{e.colno}: not JSON ({e.msg})")
    return {e["name"]: e["metrics"] for e in doc.get("experiments", [])}, path


def metrics(results, path, name):
    if name not in results:
        raise ResultsError(f"{path}: no experiment '{name}'")
    return results[name]


def deg(x):
    return f"{x:.2f}°"


def kilo(x):
    return f"{x / 1000:.1f}k"


def main_table(results_dir):
    rows = [
        "| | experiment | dissertation (real pendulum) | ours, rigid blade (`SimulatedPendulum`) | ours, "
        "Fig. 2.4's simulator (`EnergyCodingSimulatedPendulumModel`) | PID, rigid / Fig. 2.4 | setup |",
        "|---|---|---|---|---|---|---|",
    ]
    energy, energy_path = load(results_dir, "pendulum-energy-coding")
    for x, what, dissertation in EXPERIMENTS:
        rigid, rigid_path = load(results_dir, f"pendulum-{x}")
        r = metrics(rigid, rigid_path, f"pendulum-{x}")
        e = metrics(energy, energy_path, f"energy-coding-{x}")
        rows.append(f"| ({x}) | {what} | {dissertation} | **{deg(r['average_angle_deviation_deg'])}** | "
                    f"**{deg(e['average_angle_deviation_deg'])}** | "
                    f"{deg(r['pid_average_angle_deviation_deg'])} / {deg(e['pid_average_angle_deviation_deg'])} | "
                    f"`examples/pendulum-{x}.xml`, `pendulum-energy-coding.xml` |")
    f, f_path = load(results_dir, "pendulum-f")
    fm = {name: metrics(f, f_path, name) for name, _ in F_MODELS}
    rows.append("| (f) | mapping nodes vs (e), normal and 4 g, 300 EM rounds | LL curves only (Figs. 3.16, 3.18) | "
                f"hidden {deg(fm['pendulum-f-hidden']['average_angle_deviation_deg'])}, "
                f"mapping {deg(fm['pendulum-f-mapping']['average_angle_deviation_deg'])}; 4 g: hidden "
                f"{deg(fm['pendulum-f-hidden-high-gravity']['average_angle_deviation_deg'])}, mapping "
                f"{deg(fm['pendulum-f-mapping-high-gravity']['average_angle_deviation_deg'])} | — | "
                f"{deg(fm['pendulum-f-hidden']['pid_average_angle_deviation_deg'])} (1 g), "
                f"{deg(fm['pendulum-f-hidden-high-gravity']['pid_average_angle_deviation_deg'])} (4 g) | "
                "`examples/pendulum-f.xml` |")
    g, g_path = load(results_dir, "pendulum-g")
    gm = metrics(g, g_path, "pendulum-g")
    rows.append("| (g) | five variables (S+1 = 0 at the target), population codes, CPD | — | "
                f"**{deg(gm['average_angle_deviation_deg'])}** | — | {deg(gm['pid_average_angle_deviation_deg'])} | "
                "`examples/pendulum-g.xml` |")
    return "\n".join(rows)


def f_table(results_dir):
    f, f_path = load(results_dir, "pendulum-f")
    header = " / ".join(str(r) for r in F_ROUNDS)
    rows = [f"| model | LL after round {header} | LL per point at {F_ROUNDS[-1]} | log density per point | "
            "control | PID |",
            "|---|---|---|---|---|---|"]
    for name, label in F_MODELS:
        m = metrics(f, f_path, name)
        ll = m["log_likelihood_per_round"]
        if len(ll) < F_ROUNDS[-1]:
            raise ResultsError(f"{f_path}: '{name}' has {len(ll)} rounds, the table needs {F_ROUNDS[-1]}")
        curve = " / ".join(kilo(ll[r - 1]) for r in F_ROUNDS)
        per_point = ll[F_ROUNDS[-1] - 1] / m["training_points"]
        density = per_point - m["log_bin_width_sum"]
        rows.append(f"| {label} | {curve} | {per_point:.2f} | {density:.2f} | "
                    f"{deg(m['average_angle_deviation_deg'])} | {deg(m['pid_average_angle_deviation_deg'])} |")
    return "\n".join(rows)


def timing_line(seconds):
    if seconds is None:
        return "Generated by `scripts/reproduce.sh pendulum`."
    return f"Generated by `scripts/reproduce.sh pendulum` ({seconds / 60:.1f} minutes on 2 cores)."


GENERATED = re.compile(r"(<!-- generated: ([a-z-]+) -->\n)(.*?)(<!-- end generated -->)", re.S)


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    check = "--check" in argv
    seconds = None
    if "--seconds" in argv:
        i = argv.index("--seconds")
        if i + 1 >= len(argv):
            print("pendulum-results.py: --seconds needs a value", file=sys.stderr)
            return 2
        seconds = float(argv[i + 1])
        args.remove(argv[i + 1])
    if len(args) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    results_dir, doc_path = args
    try:
        blocks = {"pendulum-table": main_table(results_dir), "pendulum-f-table": f_table(results_dir)}
    except ResultsError as e:
        print(f"pendulum-results.py: {e}", file=sys.stderr)
        return 2
    except (KeyError, TypeError, IndexError) as e:
        print(f"pendulum-results.py: {results_dir}: a results file lacks {e}", file=sys.stderr)
        return 2
    with open(doc_path) as f:
        text = f.read()
    found = set()

    def replace(match):
        name = match.group(2)
        if name == "pendulum-timing":
            body = timing_line(seconds) if seconds is not None else match.group(3).rstrip("\n")
        elif name in blocks:
            body = blocks[name]
        else:
            raise ResultsError(f"{doc_path}: unknown generated block '{name}'")
        found.add(name)
        return match.group(1) + body + "\n" + match.group(4)

    try:
        new_text = GENERATED.sub(replace, text)
    except ResultsError as e:
        print(f"pendulum-results.py: {e}", file=sys.stderr)
        return 2
    missing = sorted(set(blocks) - found)
    if missing:
        print(f"pendulum-results.py: {doc_path}: no generated block '{missing[0]}'", file=sys.stderr)
        return 2
    if check:
        return 0 if new_text == text else 1
    if new_text != text:
        tmp = doc_path + ".tmp"
        with open(tmp, "w") as f:
            f.write(new_text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, doc_path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
