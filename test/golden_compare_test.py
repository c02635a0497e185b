#!/usr/bin/python3
"""golden_compare must fail on what it guards: a lost or reordered
controller, a changed verdict (the run's end, its detail or time, the true
constraint kept or its crossing), a metric past its tolerance; and pass
on the golden itself and on a fresh run with a controller the golden lacks."""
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

if failures:
    sys.exit(1)
