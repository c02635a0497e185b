#!/usr/bin/python3
"""scripts/count-bursts on a synthetic trace whose bursts are known: a slow
torque (moves, disturbance) with three 3-ms pulses that jump the velocity
error, one pulse before the start time, one torque step at a payload change,
and one shallow dip without a velocity jump. It must count exactly the
three (test/burst_test.cpp gives elbench's counter the same trace).

Given elbench and the source folder too, it then runs pick_place's proposed
law, whose trace has some 200 bursts, and the script with --joint J must
count, per joint, exactly what elbench's `bursts` metric reports: the same
definition written twice, once streaming in C++ and once on the file."""
import json
import math
import os
import subprocess
import sys
import tempfile

script = sys.argv[1]
n, rate = 2, 1000.0
pulses = [25.0, 31.5, 40.25]  # s: bursts after the start (20 s)
early = 12.0                  # s: a pulse before the start, not counted
dip = 35.0                    # s: a 10 N·m pulse with no velocity jump: a dip
attach = 30.0                 # s: the torque steps by 8 N·m when a payload attaches

with tempfile.TemporaryDirectory() as d:
    header = ["t"] + [f"{g}{j}" for g in ["q", "q_ref", "e", "ed", "b", "tau"] for j in range(1, n + 1)]
    rows = []
    for k in range(int(45 * rate) + 1):
        t = k / rate
        tau = 10 * math.sin(0.1 * t) + (8.0 if t >= attach else 0.0)
        ed = 0.01 * math.sin(0.5 * t)
        for p in pulses + [early]:
            if p <= t < p + 0.003:
                tau += 300.0
                ed += 1.5  # deg/s within a millisecond
        if dip <= t < dip + 0.003:
            tau += 10.0
        rows.append([t] + [0.0] * 6 + [ed, ed] + [1.0, 1.0] + [tau, 0.5 * tau])
    with open(os.path.join(d, "proposed.csv"), "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(f"{v:.9g}" for v in r) + "\n")
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"payloads": [{"attach": attach, "detach": 50.0, "mass": 1.0}]}, f)
    out = subprocess.run([script, os.path.join(d, "proposed.csv")], capture_output=True, text=True, check=True).stdout
print(out)
first = out.splitlines()[0]
if ": 3 bursts at t >= 20 s" not in first or "1 more groups" not in out:
    sys.exit("expected exactly 3 bursts and 1 dip")

if len(sys.argv) > 2:
    elbench, source = sys.argv[2], sys.argv[3]
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([elbench, "run", os.path.join(source, "configs", "pick_place.yaml"), "--controllers",
                        "proposed", "--csv", d, "--json", os.path.join(d, "run.json"), "--quiet"], check=True)
        with open(os.path.join(d, "run.json")) as f:
            counts = json.load(f)["controllers"][0]["metrics"]["bursts"]
        for j, expected in enumerate(counts, start=1):
            out = subprocess.run([script, os.path.join(d, "proposed.csv"), "--joint", str(j), "--start", "20",
                                  "--end", "150"], capture_output=True,
                                 text=True, check=True).stdout.splitlines()[0]
            found = int(out.split(": ")[1].split(" ")[0])
            print(f"joint {j}: elbench {expected:g}, script {found}")
            if found != expected or expected < 10:
                sys.exit(f"joint {j}: elbench counts {expected:g} bursts, scripts/count-bursts {found}")
