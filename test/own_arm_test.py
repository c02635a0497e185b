#!/usr/bin/python3
"""docs/own-arm.md as a user follows it: every command of its sh blocks runs
for real (not dry), in a folder of its own that holds the checkout's
models/ and examples/, with the built elbench; each exits 0, and what the
page says of the run holds in the summary it writes."""
import json
import os
import re
import shlex
import subprocess
import tempfile

from pycheck import build, check, finish, source

page = open(os.path.join(source, "docs", "own-arm.md"), encoding="utf-8").read()
commands = [line.strip() for block in re.findall(r"^```sh\n(.*?)^```", page, re.S | re.M)
            for line in block.splitlines() if line.strip()]
check(len(commands) >= 4, f"the page shows {len(commands)} commands")
elbench = os.path.join(build, "apps", "elbench", "elbench")
with tempfile.TemporaryDirectory() as here:
    for folder in ("models", "examples"):
        os.symlink(os.path.join(source, folder), os.path.join(here, folder))
    for command in commands:
        argv = shlex.split(command)
        check(argv[0] == "elbench", f"an elbench command: {command}")
        done = subprocess.run([elbench] + argv[1:], cwd=here, capture_output=True, text=True, timeout=120)
        check(done.returncode == 0, f"exit 0: {command}" + (f"\n{done.stderr}" if done.returncode else ""))
        if argv[1] == "inspect" and "--tip" in argv:
            check("chain: 7 moving joints" in done.stdout and "folded" in done.stdout and "stood in for" in done.stdout,
                  "inspect --tip names the chain, the folded fingers and the stood-in meshes")
        if argv[1] == "check":
            rows = [line.split()[0] for line in done.stdout.splitlines() if re.match(r"  \w+ +[0-9.e+-]+ ", line)]
            check("no joint is stiff" in done.stdout and all(law in rows for law in
                                                             ("computed_torque", "pd_gravity", "proposed", "ablf")),
                  "check finds no stiff joint and lists every law's loop")
    summary = json.load(open(os.path.join(here, "panda.json")))
    laws = {c["name"]: c for c in summary["controllers"]}
    for name in ("computed_torque", "pd_gravity", "proposed"):
        check(laws[name]["constraint"]["kept"] and laws[name]["end"]["reason"] == "completed",
              f"{name} completes inside the bound, as the page says")
    ablf = laws["ablf"]["end"]
    check(ablf["reason"] == "step_floor" and abs(ablf["t"] - 0.21) < 0.005,
          f"ablf stops at its step floor at 0.21 s, as the page says (at {ablf['t']:.4g} s)")
    # The page's last step, its report: a 7-joint arm's metrics fold to a row per law, the joints on
    # demand, and each law's arm is drawn moving.
    page = os.path.join(here, "panda.html")
    done = subprocess.run([elbench, "report", os.path.join(here, "panda.json"), "-o", page], capture_output=True, text=True)
    text = open(page, encoding="utf-8").read() if done.returncode == 0 else ""
    check("each figure its worst joint" in text and "<details><summary>Every joint (7 per controller)</summary>" in text,
          "the report folds the 7-joint metrics to a row per law, the joints on demand")
    check(text.count("<g class=\"frame\"") == sum(len(c["motion"]["t"]) for c in summary["controllers"]),
          "the report draws every law's frames")
finish()
