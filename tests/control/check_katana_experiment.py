#!/usr/bin/env python3
"""Runs the katana-ik example with fgcontrol-cli on a copy of its setup and
checks the results against what §3.7.4 states and what a converged numeric
solver must reach:
 - the factor-graph controller's fraction_stopped_early <= 0.2 (the
   dissertation saw 10-20 % of its runs stopped early by the filter);
 - the controller makes real progress: its median final error is below half
   the median distance between consecutive targets (where each trial starts);
 - every exported final tip is KNI's forward kinematics of the exported
   final angles (the trial file can be checked without FGControl);
 - the KDL baseline's median final error <= 1 mm (a converged solver lies far
   below the encoder resolution; its failures are convergence failures and
   filter stops, not imprecision);
 - with MIN_WITHIN_ONE_BIN, the controller's fraction_within_one_bin is at
   least that (the experiment's goal).
usage: check_katana_experiment.py CLI SETUP.xml WORKDIR [MIN_WITHIN_ONE_BIN]"""
import csv, json, math, os, shutil, subprocess, sys

cli, setup, work = sys.argv[1:4]
min_within_one_bin = float(sys.argv[4]) if len(sys.argv) > 4 else None
os.makedirs(work, exist_ok=True)
base = os.path.splitext(setup)[0]
copy = os.path.join(work, os.path.basename(setup))
shutil.copy(base + ".xml", copy)
shutil.copy(base + ".data", os.path.splitext(copy)[0] + ".data")
results, trials = os.path.join(work, "results.json"), os.path.join(work, "trials.csv")
run = subprocess.run([cli, "run", copy, "--quiet", "--results", results, "--export-trials", trials],
                     capture_output=True, text=True)
if run.returncode != 0:
    sys.exit("fgcontrol-cli run failed (%d): %s" % (run.returncode, run.stderr))
m = json.load(open(results))["experiments"][0]["metrics"]
kdl = m["baseline_kdl"]
print("median error %.1f mm, within one bin %.3f, stopped early %.3f; KDL median %.4f mm, within one bin %.3f"
      % (m["median_final_error_mm"], m["fraction_within_one_bin"], m["fraction_stopped_early"],
         kdl["median_final_error_mm"], kdl["fraction_within_one_bin"]))


def tip(a1, a2, a3, a4):
    """KNI's direct kinematics of the 6M180's first four joints (mm)."""
    q2 = a2 - math.pi / 2
    q23 = q2 + a3 - math.pi
    q234 = q23 + math.pi - a4
    r = 190 * math.sin(q2) + 139 * math.sin(q23) + 302.8 * math.sin(q234)
    z = 190 * math.cos(q2) + 139 * math.cos(q23) + 302.8 * math.cos(q234)
    return r * math.cos(a1), r * math.sin(a1), z


rows = [[float(v) for v in row] for row in list(csv.reader(open(trials)))[1:]]
failures = []
for k, row in enumerate(rows):
    if math.dist(tip(*row[3:7]), row[7:10]) > 0.01:
        failures.append("trial %d: the final tip is not the forward kinematics of the final angles" % (k + 1))
gaps = sorted(math.dist(rows[k][0:3], rows[k - 1][0:3]) for k in range(1, len(rows)))
median_gap = gaps[len(gaps) // 2]
if m["fraction_stopped_early"] > 0.2:
    failures.append("stopped early %.3f > 0.2" % m["fraction_stopped_early"])
if m["median_final_error_mm"] >= median_gap / 2:
    failures.append("median error %.1f mm >= half the median distance between targets (%.1f mm)"
                    % (m["median_final_error_mm"], median_gap / 2))
if min_within_one_bin is not None and m["fraction_within_one_bin"] < min_within_one_bin:
    failures.append("within one bin %.3f < %.3f" % (m["fraction_within_one_bin"], min_within_one_bin))
if kdl["median_final_error_mm"] > 1:
    failures.append("KDL median error %.3f mm > 1 mm" % kdl["median_final_error_mm"])
if failures:
    sys.exit("; ".join(failures))
