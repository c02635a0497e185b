#!/usr/bin/python3
"""elbench tune on the PUMA 560 (six joints, a URDF plant) as a user runs
it, checked against a second path: the tuned gains of tuned_sets.txt,
given to `elbench sweep` on the test seed's draws, score each test draw as
summary.json says (the test draws are the sweep's draws of that seed)."""
import csv
import json
import os
import subprocess
import sys
import tempfile

elbench, source = sys.argv[1], sys.argv[2]
scenario = os.path.join(source, "configs", "puma560_pick_place.yaml")
law = "ablf"  # keeps the PUMA's bound at its defaults: the tuned gains are feasible too
sets = ["--set", "tune.train.runs=1", "--set", "tune.test.runs=2"]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "tune")
    subprocess.run([elbench, "tune", scenario, "--budget", "6", "--controllers", law, "--out", out, "--quiet"] + sets,
                   check=True, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    tuned = summary["laws"][0]
    check(tuned["name"] == law and tuned["evaluations"] >= 2 and summary["test"]["draws"] == 2,
          f"a PUMA tune of {law}: {tuned['evaluations']} evaluations, {summary['test']['draws']} test draws")
    with open(os.path.join(out, "tuned_sets.txt")) as f:
        lines = [line.strip() for line in f if not line.startswith("#")]
    per_joint = [line for line in lines if line.endswith("]")]
    check(per_joint and all(line.count(",") == 5 for line in per_joint), "per-joint gains carry six values")

    # The second path: a sweep of the test seed's draws with those gains.
    sweep = os.path.join(d, "sweep")
    cmd = [elbench, "sweep", scenario, "--out", sweep, "--quiet", "--controllers", law,
           "--set", f"sweep.seed={summary['test']['seed']}", "--set", "sweep.runs=2"]
    for line in lines:
        cmd += ["--set", line]
    subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL)
    with open(os.path.join(sweep, "runs.csv")) as f:
        rows = list(csv.DictReader(f))
    worst = [max(float(r[f"rms_e{j}_deg"]) for j in range(1, 7)) for r in rows]
    expected = tuned["test"]["tuned"]["worst_joint_rms_e_deg"]
    gap = max(abs(a - b) / b for a, b in zip(worst, expected))
    check(len(worst) == 2 and gap < 1e-9, f"the sweep scores the test draws as the tune did (relative gap {gap:.1e})")

sys.exit(1 if failures else 0)
