#!/usr/bin/python3
"""One fingerprint for the CLI and Python (issue 33, experiment::identity):
the same sweep and the same tune give the same fingerprint from either, an
override written as YAML or as a Python dict is the same override, the
scenario's path does not count (x.yaml, ./x.yaml), and an edit of the URDF
file the plant reads changes it. A journal one side wrote is resumed by
the other.
Usage: identity_test.py BUILD SOURCE"""
import json
import os
import shutil
import subprocess
import tempfile

from pycheck import build, check, finish, source

import elbench

cli = os.path.join(build, "apps", "elbench", "elbench")
work = tempfile.mkdtemp(prefix="elbench-identity-")
shutil.copy(os.path.join(source, "test", "data", "tune_small.yaml"), work)
shutil.copy(os.path.join(source, "models", "two_link.urdf"), work)
scenario = os.path.join(work, "tune_small.yaml")
plant_yaml = "plant={model: urdf, file: two_link.urdf, tip: tool}"
plant_dict = {"plant": {"model": "urdf", "file": "two_link.urdf", "tip": "tool"}}


def run(*args):
    p = subprocess.run([cli, *args, "--quiet", "--no-progress"], capture_output=True, text=True, cwd=work)
    check(p.returncode == 0 or "journal of another" in p.stderr, f"elbench {args[0]} ran ({p.stderr.strip()[-300:]})")
    return p


def journal_line(folder):
    with open(os.path.join(work, folder, "evaluations-asmc.csv")) as f:
        return f.readline()


def sweep_fingerprint(folder):
    with open(os.path.join(work, folder, "meta.json")) as f:
        return json.load(f)["fingerprint"]


run("tune", "tune_small.yaml", "--budget", "2", "--set", plant_yaml, "--out", "cli_tune")
elbench.tune(scenario, os.path.join(work, "py_tune"), 2, overrides=plant_dict)
check(journal_line("cli_tune") == journal_line("py_tune"),
      "a tune from the CLI and from Python (the override as YAML and as a dict) have one fingerprint")
with open(os.path.join(work, "cli_tune", "summary.json")) as f:
    by_cli = json.load(f)
resumed = elbench.tune(scenario, os.path.join(work, "cli_tune"), 2, overrides=plant_dict)
check([law["gains"] for law in resumed["laws"]] == [law["gains"] for law in by_cli["laws"]],
      "Python resumes the CLI's journals to the same tuned gains")
run("tune", "./tune_small.yaml", "--budget", "2", "--set", plant_yaml, "--out", "cli_tune_dot")
check(journal_line("cli_tune") == journal_line("cli_tune_dot"), "x.yaml and ./x.yaml are one scenario")

run("sweep", "tune_small.yaml", "--set", plant_yaml, "--set", "sweep.runs=2", "--out", "cli_sweep")
elbench.sweep(scenario, os.path.join(work, "py_sweep"), overrides=dict(plant_dict, **{"sweep.runs": 2}))
check(sweep_fingerprint("cli_sweep") == sweep_fingerprint("py_sweep"), "a sweep from the CLI and from Python have one fingerprint")

urdf = os.path.join(work, "two_link.urdf")
text = open(urdf).read()
edited = text.replace('<mass value="', '<mass value="1', 1)
check(edited != text, "the URDF edit applies")
with open(urdf, "w") as f:
    f.write(edited)
p = run("tune", "tune_small.yaml", "--budget", "2", "--set", plant_yaml, "--out", "cli_tune")
check(p.returncode != 0 and "a journal of another tune or law" in p.stderr,
      "after a URDF edit, the tune's journal is another tune's: refused, not replayed")
run("sweep", "tune_small.yaml", "--set", plant_yaml, "--set", "sweep.runs=2", "--out", "cli_sweep_edited")
check(sweep_fingerprint("cli_sweep") != sweep_fingerprint("cli_sweep_edited"), "and a URDF edit changes a sweep's fingerprint")
shutil.rmtree(work)
finish()
