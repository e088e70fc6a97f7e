#!/usr/bin/env python3
"""Runs experiment (f) or (g) of Chapter 3 with fgcontrol-cli on a copy of
its example setup and checks the results against what the dissertation
states (§3.6.2, Figs. 3.16 and 3.18 for (f); §3.2.5 for (g)), not against
our own earlier runs.

(f), six models trained with EM on their own 10^4 explored points:
 - every model's log-likelihood never decreases from round to round
   (Fig. 3.16: "monotonously increases"; EM guarantees it up to rounding);
 - the models with mapping nodes converge more slowly: after 10 rounds they
   are below the hidden-variable models on the same data (Fig. 3.16);
 - they end higher than the model without mapping nodes at the resolution
   they map to (the "coarse" models, whose observed variables have the
   mapping's hidden sizes), compared as log densities (the
   log-likelihood per point minus log_bin_width_sum): at normal gravity at
   least as high (Fig. 3.16: "slightly higher"), at high gravity higher,
   and by more than at normal gravity (Fig. 3.18: "significantly better";
   §3.6.2: the mapping adapts its resolution to where the data are);
 - the hidden-variable model at normal gravity is the setup of (e) trained
   longer: it must reach (e)'s 12.5° (§3.6.1).
(g), the five-variable model: the dissertation gives no figure, only the
aim (come to rest at the target). The bound is that the controller uses the
target at all: its average deviation stays below the 90° of a controller
that ignores it (uniform targets on a circle).

usage: check_pendulum_experiment.py f|g CLI SETUP.xml WORKDIR"""
import json
import os
import shutil
import subprocess
import sys

which, cli, setup, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
base = os.path.splitext(setup)[0]
copy = os.path.join(work, os.path.basename(setup))
shutil.copy(base + ".xml", copy)
shutil.copy(base + ".data", os.path.splitext(copy)[0] + ".data")
results = os.path.join(work, "results.json")
run = subprocess.run([cli, "run", copy, "--quiet", "--results", results], capture_output=True, text=True)
if run.returncode != 0:
    sys.exit("fgcontrol-cli run failed (%d): %s" % (run.returncode, run.stderr))
experiments = {e["name"]: e["metrics"] for e in json.load(open(results))["experiments"]}
failures = []

if which == "f":
    hidden, mapping = "pendulum-f-hidden", "pendulum-f-mapping"
    for name in (hidden, mapping, "pendulum-f-coarse", hidden + "-high-gravity", mapping + "-high-gravity",
                 "pendulum-f-coarse-high-gravity"):
        ll = experiments[name]["log_likelihood_per_round"]
        print("%s: LL round 10 %.1f, round %d %.1f, control %.2f deg"
              % (name, ll[9], len(ll), ll[-1], experiments[name]["average_angle_deviation_deg"]))
        for r in range(1, len(ll)):
            if ll[r] < ll[r - 1] - 1e-9 * abs(ll[r - 1]):
                failures.append("%s: the log-likelihood fell from round %d to %d (%.6f -> %.6f)"
                                % (name, r, r + 1, ll[r - 1], ll[r]))
                break
    def density(name):
        m = experiments[name]
        return m["log_likelihood_per_round"][-1] / m["training_points"] - m["log_bin_width_sum"]

    gaps = {}
    for suffix, gravity in (("", "normal gravity"), ("-high-gravity", "high gravity")):
        h = experiments[hidden + suffix]["log_likelihood_per_round"]
        m = experiments[mapping + suffix]["log_likelihood_per_round"]
        if not m[9] < h[9]:
            failures.append("%s: after 10 rounds the mapping model (%.1f) is not below the hidden-variable "
                            "model (%.1f): it should converge more slowly (Fig. 3.16)" % (gravity, m[9], h[9]))
        gaps[gravity] = density(mapping + suffix) - density("pendulum-f-coarse" + suffix)
        print("%s: log density per point, mapping minus coarse: %+.3f" % (gravity, gaps[gravity]))
    if not gaps["normal gravity"] >= 0:
        failures.append("normal gravity: the mapping model's log density is %.3f per point below the coarse "
                        "model's (Fig. 3.16: slightly higher)" % -gaps["normal gravity"])
    if not gaps["high gravity"] > max(0.0, gaps["normal gravity"]):
        failures.append("high gravity: the mapping model's advantage over the coarse model (%+.3f per point) is "
                        "not larger than at normal gravity (%+.3f; Fig. 3.18)"
                        % (gaps["high gravity"], gaps["normal gravity"]))
    control = experiments[hidden]["average_angle_deviation_deg"]
    if not control <= 12.5:
        failures.append("%s: %.2f deg is above (e)'s 12.5 deg" % (hidden, control))
elif which == "g":
    control = experiments["pendulum-g"]["average_angle_deviation_deg"]
    print("pendulum-g: %.2f deg" % control)
    if not control < 90:
        failures.append("pendulum-g: %.2f deg is no better than ignoring the target (90 deg)" % control)
else:
    sys.exit("check_pendulum_experiment.py: unknown experiment '%s' (f or g)" % which)

for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
