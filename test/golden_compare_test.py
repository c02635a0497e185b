#!/usr/bin/python3
"""golden_compare must fail on what it guards: a lost or reordered
controller, a changed verdict (the run's end, its detail or time, the true
constraint kept or its crossing), a metric past its tolerance, a metric
zeroed (however small: the floor never accepts 0) or its sign flipped, a
bursting torque outside its factor-of-two band, a metric the golden lacks;
and pass on the golden itself, inside each bar, and on a fresh run with a
controller the golden lacks."""
import copy
import json
import os
import subprocess
import sys
import tempfile

compare, golden_path = sys.argv[1], sys.argv[2]
with open(golden_path) as f:
    golden = json.load(f)
failures = []


def outcome(doc, reference):
    with tempfile.TemporaryDirectory() as d:
        paths = [os.path.join(d, "golden.json"), os.path.join(d, "fresh.json")]
        for path, content in zip(paths, [reference, doc]):
            with open(path, "w") as f:
                json.dump(content, f)
        return subprocess.run([compare] + paths, capture_output=True, text=True).returncode


def expect(rc, doc, what, reference=golden):
    got = outcome(doc, reference)
    print(("ok   " if got == rc else "FAIL ") + what + f" (exit {got}, expected {rc})")
    if got != rc:
        failures.append(what)


names = [c["name"] for c in golden["controllers"]]
expect(0, golden, "the golden itself passes")

extra = copy.deepcopy(golden)
extra["controllers"].append(dict(golden["controllers"][-1], name="newcomer"))
expect(0, extra, "a controller the golden lacks is named, not compared")

lost = copy.deepcopy(golden)
del lost["controllers"][1]
expect(1, lost, f"a lost controller ({names[1]}) fails")

swapped = copy.deepcopy(golden)
swapped["controllers"][0], swapped["controllers"][1] = swapped["controllers"][1], swapped["controllers"][0]
expect(1, swapped, "controllers out of the golden's order fail")

with_detail = copy.deepcopy(golden)
with_detail["controllers"][0]["end"].update(reason="law_domain_exit", t=1.5, detail="position bound left")
expect(0, with_detail, "the same end passes", with_detail)
for what, change in [("a changed end reason", {"reason": "step_floor"}),
                     ("a changed end detail", {"detail": "velocity funnel left"}),
                     ("an end 2 ms later", {"t": 1.502})]:
    changed = copy.deepcopy(with_detail)
    changed["controllers"][0]["end"].update(change)
    expect(1, changed, what + " fails", with_detail)
later = copy.deepcopy(with_detail)
later["controllers"][0]["end"]["t"] = 1.5004
expect(0, later, "an end 0.4 ms later passes (the 1 ms bar)", with_detail)

violated = copy.deepcopy(golden)
violated["controllers"][0]["constraint"].update(kept=False, violated_at=2.0, joint=1)
expect(0, violated, "the same crossing passes", violated)
for what, change in [("a kept constraint", {"kept": True, "violated_at": None, "joint": None}),
                     ("a crossing on another joint", {"joint": 2}),
                     ("a crossing 2 ms later", {"violated_at": 2.002})]:
    changed = copy.deepcopy(violated)
    changed["controllers"][0]["constraint"].update(change)
    expect(1, changed, what + " fails", violated)

moved = copy.deepcopy(golden)
moved["controllers"][1]["metrics"]["rms_e_deg"][0] *= 1.02  # past the 1 % bar
expect(1, moved, "an error metric 2 % off fails")

by_name = {c["name"]: i for i, c in enumerate(golden["controllers"])}


def with_metric(law, metric, joint, value, reference=golden):
    doc = copy.deepcopy(reference)
    doc["controllers"][by_name[law]]["metrics"][metric][joint] = value
    return doc


# Zeroed and flipped, on tiny values too (where a 1e-6 floor once let 0 pass).
tiny = copy.deepcopy(golden)
tiny["controllers"][by_name["ablf"]]["metrics"]["rms_e_deg"][0] = 4e-7
expect(0, tiny, "a tiny golden error passes itself", tiny)
expect(1, with_metric("ablf", "rms_e_deg", 0, 0.0, tiny), "a tiny error (4e-7 deg) zeroed fails", tiny)
expect(1, with_metric("ablf", "rms_e_deg", 0, 0.0), "an error metric zeroed fails")
expect(0, with_metric("ablf", "rms_e_deg", 0, golden["controllers"][by_name["ablf"]]["metrics"]["rms_e_deg"][0] * 1.005),
       "an error metric 0.5 % off passes (the 1 % bar)")
share = copy.deepcopy(golden)
share["controllers"][by_name["ablf"]]["metrics"]["saturated_share"][0] = 0.003
expect(0, share, "a small share passes itself", share)
expect(1, with_metric("ablf", "saturated_share", 0, 0.0, share), "a share of 0.003 zeroed fails (the ±0.005 floor is capped)", share)
expect(0, with_metric("ablf", "saturated_share", 0, 0.004, share), "a share of 0.003 read as 0.004 passes", share)
margin = copy.deepcopy(golden)
margin["controllers"][by_name["ablf"]]["metrics"]["bound_margin"][0] = 0.3
expect(1, with_metric("ablf", "bound_margin", 0, -0.3, margin), "a bound margin with its sign flipped fails", margin)
expect(0, with_metric("ablf", "bound_margin", 0, 0.305, margin), "a bound margin 0.005 off passes (its ±0.01 bar)", margin)
# The bursting law's peak torque: within a factor of two, not outside it.
peak = golden["controllers"][by_name["proposed"]]["metrics"]["peak_tau"][0]
expect(0, with_metric("proposed", "peak_tau", 0, peak * 1.9), "proposed's peak τ 1.9× passes (its factor-of-two band)")
expect(1, with_metric("proposed", "peak_tau", 0, peak * 2.1), "proposed's peak τ 2.1× fails")
expect(1, with_metric("proposed", "peak_tau", 0, peak / 2.1), "proposed's peak τ / 2.1 fails")
expect(1, with_metric("proposed", "peak_tau", 0, 0.0), "proposed's peak τ zeroed fails")
# A metric the fresh run has and the golden lacks.
lacking = copy.deepcopy(golden)
del lacking["controllers"][0]["metrics"]["rms_e_deg"]
expect(1, golden, "a metric the golden lacks fails (it would go unguarded)", lacking)

if failures:
    sys.exit(1)
