#!/usr/bin/python3
"""What a command reads from disk is checked before it is trusted, and what it
writes never replaces what it reads (issue 33); each check here failed
before its fix.

- Outputs over inputs: run S.yaml --json S.yaml; a sweep, tune or suite
  --out folder holding another command's results, or a user's summary.json.
- Tune journals: a row edited (a cost of -5), another law's journal under
  this law's name, a FIFO: refused naming the file (and the row).
- Suite cells: two cell files swapped, a FIFO: refused naming the file.
- A --set value with a line break; ELBENCH_DRY_RUN beyond 1/true/yes/on and
  0/false/no/off.
Usage: untrusted_inputs_test.py ELBENCH SOURCE WORK"""
import json
import os
import shutil
import subprocess
import sys

elbench, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
data = os.path.join(source, "test", "data")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def elb(*args, env=None, timeout=120):
    full = {k: v for k, v in os.environ.items() if k != "ELBENCH_DRY_RUN"}
    full.update(ELBENCH_PROGRESS="0", **(env or {}))
    return subprocess.run([elbench, *args], capture_output=True, text=True, timeout=timeout, env=full, cwd=work)


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
for name in ["tune_small.yaml", "sweep_small.yaml", "suite_small.yaml"]:
    shutil.copy(os.path.join(data, name), work)
short = ["--set", "simulation.duration=0.5", "--set", "metrics.window=[0,0.5]"]

# run --json over its own scenario.
scenario = os.path.join(work, "tune_small.yaml")
before = open(scenario).read()
p = elb("run", scenario, "--json", scenario, *short)
check(p.returncode == 1 and "which this command reads" in p.stderr and open(scenario).read() == before,
      f"run S.yaml --json S.yaml is refused before the work, S.yaml unchanged ({p.stderr.strip()})")

# --out folders of other commands, and a user's summary.json.
p = elb("tune", "tune_small.yaml", "--budget", "2", "--out", "tuned", "--quiet")
check(p.returncode == 0 and os.path.exists(os.path.join(work, "tuned", ".elbench-tune")),
      f"a tune marks its folder ({p.stderr.strip()[-200:]})")
tuned_summary = open(os.path.join(work, "tuned", "summary.json")).read()
for command in (["sweep", "sweep_small.yaml"], ["suite", "suite_small.yaml"]):
    p = elb(*command, "--out", "tuned", "--quiet")
    check(p.returncode == 1 and "holds the results of elbench tune" in p.stderr and
          open(os.path.join(work, "tuned", "summary.json")).read() == tuned_summary,
          f"{command[0]} --out into a tune's folder is refused, its summary kept ({p.stderr.strip()})")
    p = elb(*command, "--out", "tuned", "--quiet", env={"ELBENCH_DRY_RUN": "1"})
    check(p.returncode == 1 and "holds the results of elbench tune" in p.stderr,
          f"and so is its dry run ({p.stderr.strip()})")
os.makedirs(os.path.join(work, "mine"))
with open(os.path.join(work, "mine", "summary.json"), "w") as f:
    f.write('{"my": "notes"}')
p = elb("tune", "tune_small.yaml", "--budget", "2", "--out", "mine", "--quiet")
check(p.returncode == 1 and "holds a summary.json that elbench tune did not write" in p.stderr,
      f"a folder with a user's summary.json is refused ({p.stderr.strip()})")
p = elb("tune", "tune_small.yaml", "--budget", "2", "--out", "tuned", "--quiet")
check(p.returncode == 0, f"a tune's own folder is resumed ({p.stderr.strip()[-200:]})")
os.remove(os.path.join(work, "tuned", ".elbench-tune"))  # as an earlier elbench left it: no marker
p = elb("tune", "tune_small.yaml", "--budget", "2", "--out", "tuned", "--quiet")
check(p.returncode == 0 and os.path.exists(os.path.join(work, "tuned", ".elbench-tune")),
      f"a tune folder an earlier elbench wrote (summary.json and tuned_sets.txt, no marker) is resumed and marked ({p.stderr.strip()[-200:]})")

# Journals: an edited row, another law's journal, a FIFO.
journal = os.path.join(work, "tuned", "evaluations-asmc.csv")
rows = open(journal).read().splitlines()
fields = rows[2].split(",")
fields[2] = "-5"
with open(journal, "w") as f:
    f.write("\n".join(rows[:2] + [",".join(fields)] + rows[3:]) + "\n")
p = elb("tune", "tune_small.yaml", "--budget", "2", "--out", "tuned", "--quiet")
check(p.returncode != 0 and "evaluations-asmc.csv:3: evaluation 0 does not match its check" in p.stderr,
      f"a journal row edited to a cost of -5 is refused, naming the file and line ({p.stderr.strip()})")
shutil.copy(os.path.join(work, "tuned", "evaluations-pd_gravity.csv"), journal)
p = elb("tune", "tune_small.yaml", "--budget", "2", "--out", "tuned", "--quiet")
check(p.returncode != 0 and "evaluations-asmc.csv: a journal of another tune or law" in p.stderr,
      f"another law's journal under this law's name is refused ({p.stderr.strip()})")
os.remove(journal)
os.mkfifo(journal)
try:
    p = elb("tune", "tune_small.yaml", "--budget", "2", "--out", "tuned", "--quiet", timeout=30)
    check(p.returncode != 0 and "not a regular file" in p.stderr, f"a FIFO as a journal is refused at once ({p.stderr.strip()})")
except subprocess.TimeoutExpired:
    check(False, "a FIFO as a journal is refused at once (it hung)")

# Suite cells: swapped, and a FIFO.
p = elb("suite", "suite_small.yaml", "--out", "ranked", "--quiet")
check(p.returncode == 0, f"a suite runs ({p.stderr.strip()[-200:]})")
keys = [c["key"] for c in json.load(open(os.path.join(work, "ranked", "summary.json")))["cells"]]
cells = os.path.join(work, "ranked", "cells")
a, b = os.path.join(cells, keys[0] + ".json"), os.path.join(cells, keys[-1] + ".json")
os.rename(a, a + ".x")
os.rename(b, a)
os.rename(a + ".x", b)
p = elb("suite", "suite_small.yaml", "--out", "ranked", "--quiet")
check(p.returncode == 1 and "another cell's result (its key is not its name's" in p.stderr,
      f"swapped cell files are refused, not reused ({p.stderr.strip()})")
os.remove(a)
os.mkfifo(a)
try:
    p = elb("suite", "suite_small.yaml", "--out", "ranked", "--quiet", timeout=30)
    check(p.returncode == 1 and "not a regular file" in p.stderr, f"a FIFO as a cell is refused at once ({p.stderr.strip()})")
except subprocess.TimeoutExpired:
    check(False, "a FIFO as a cell is refused at once (it hung)")

# --set with a line break; ELBENCH_DRY_RUN's words.
p = elb("run", "tune_small.yaml", "--set", "controllers.asmc.lambda=[2, 2]\npayloads.0.mass=0")
check(p.returncode == 2 and "a line break: a --set is one line" in p.stderr, f"a --set with a line break is refused ({p.stderr.strip()})")
for word, dry in [("1", True), ("yes", True), ("ON", True), ("false", False), ("no", False), ("off", False), ("0", False)]:
    p = elb("run", "tune_small.yaml", "--controllers", "pd_gravity", *short, "--quiet", env={"ELBENCH_DRY_RUN": word})
    said_dry = "checked (ELBENCH_DRY_RUN is set)" in p.stderr
    check(p.returncode == 0 and said_dry == dry, f"ELBENCH_DRY_RUN={word} is {'a dry run' if dry else 'a real run'}")
p = elb("run", "tune_small.yaml", env={"ELBENCH_DRY_RUN": "flase"})
check(p.returncode == 2 and "ELBENCH_DRY_RUN: expected 1, true, yes or on" in p.stderr,
      f"ELBENCH_DRY_RUN=flase is refused ({p.stderr.strip()})")

sys.exit(f"{len(failures)} check(s) failed" if failures else 0)
