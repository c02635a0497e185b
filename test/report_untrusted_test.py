#!/usr/bin/python3
"""elbench report on folders someone sent (issue 33): nothing an input says
becomes markup, a path outside its folder, or a page without bound, and the
report never writes over what it reads.

- Every summary field of a sweep, a tune and a suite holding a <script>
  element comes out escaped; the page's Content-Security-Policy allows no
  script but its own, by the SHA-256 of that script (hashlib's, computed
  here independently of elbench's).
- A controller or law name that is a path (../x, /abs) is refused; a trace
  that is a link out of its folder is refused.
- A suite of 2000 laws (a 14 kB input, a 4-million-cell win matrix) is
  refused with the bound, quickly.
- -o naming an input file, or a summary.json of an input folder, is
  refused and the file left as it was.
Usage: report_untrusted_test.py ELBENCH WORK"""
import base64
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import time

elbench, work = sys.argv[1], sys.argv[2]
failures = []
SCRIPT = "<script>alert(1)</script>"


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def folder(name, files):
    """A fresh folder under WORK holding `files` {name: text or JSON value}."""
    path = os.path.join(work, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    for file, content in files.items():
        with open(os.path.join(path, file), "w") as f:
            f.write(content if isinstance(content, str) else json.dumps(content))
    return path


def report(*inputs, out=None, timeout=60):
    out = out or os.path.join(work, "page.html")
    if os.path.exists(out) and out.endswith("page.html"):
        os.remove(out)
    p = subprocess.run([elbench, "report", *inputs, "-o", out], capture_output=True, text=True, timeout=timeout)
    page = open(out).read() if os.path.exists(out) and out.endswith(".html") else ""
    return p, page


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

# Eleven fields that were written raw, each a script.
sweep = folder("sweep", {"summary.json": {"scenario": "s", "runs": SCRIPT, "replicas": SCRIPT, "seed": SCRIPT,
                                          "groups": [], "grid": [], "draws": []},
                         "runs.csv": "controller,rms_e1_deg\n"})
tune = folder("tune", {"summary.json": {"scenario": "t", "laws": [], "budget_simulations": SCRIPT,
                                        "train": {"draws": SCRIPT, "seed": SCRIPT},
                                        "test": {"draws": SCRIPT, "seed": SCRIPT}}})
suite = folder("suite", {"summary.json": {"suite": "u", "metric": "rms_e_deg", "laws": [], "scenarios": [],
                                          "replicas": SCRIPT, "ran": SCRIPT, "reused": SCRIPT, "ranking": {},
                                          "profile": {"tau": [], "rho": []}, "scores": {}}})
p, page = report(sweep, tune, suite)
check(p.returncode == 0, f"a sweep, a tune and a suite with scripts in 11 fields make a page (exit {p.returncode}: {p.stderr.strip()})")
check("<script>alert" not in page, "no injected <script> element is in the page")
check(page.count("&lt;script&gt;alert(1)&lt;/script&gt;") == 11, "each of the 11 fields is shown, escaped")
scripts = re.findall(r"<script>(.*?)</script>", page, re.S)
check(len(scripts) == 1, "the page holds one script element, its own")
policy = re.search(r'http-equiv="Content-Security-Policy" content="([^"]*)"', page)
script_src = re.search(r"script-src ([^;]*)", policy.group(1) if policy else "")
digest = base64.b64encode(hashlib.sha256(scripts[0].encode()).digest()).decode() if scripts else "?"
check(script_src is not None and script_src.group(1).strip() == f"'sha256-{digest}'",
      "the policy's script-src is the own script's SHA-256 and nothing else (no 'unsafe-inline')")

# Names that are paths.
for name in ["../outside", "/etc/hostname", "..", "a\x1b[2Jb"]:
    run = folder("run_named", {"summary.json": {"scenario": "r", "joints": ["a"], "controllers": [{"name": name}]}})
    p, _ = report(run)
    shown = name.replace("\x1b", "\\x1b")
    check(p.returncode == 2 and f"the name '{shown}' cannot name a file in its folder" in p.stderr,
          f"a controller named {shown!r} is refused, its name shown escaped (exit {p.returncode}: {p.stderr.strip()})")
tune_named = folder("tune_named", {"summary.json": {"scenario": "t", "laws": [{"name": "../../x"}], "budget_simulations": 1,
                                                    "train": {}, "test": {}}})
p, _ = report(tune_named)
check(p.returncode == 2 and "cannot name a file in its folder" in p.stderr, f"a law named ../../x is refused ({p.stderr.strip()})")
outside = folder("outside", {"secret.csv": "t,e1\n0,1\n"})
linked = folder("run_linked", {"summary.json": {"scenario": "r", "joints": ["a"], "controllers": [{"name": "law"}]}})
os.symlink(os.path.join(outside, "secret.csv"), os.path.join(linked, "law.csv"))
p, page = report(linked)
check(p.returncode == 2 and "leads outside its folder" in p.stderr, f"a trace linked out of its folder is refused ({p.stderr.strip()})")

# Values of the wrong kind: refused naming the input (exit 2), never a library's bare message.
odd = folder("run_odd", {"summary.json": {"scenario": 5, "joints": ["a"], "controllers": [{"name": "x"}]}})
p, _ = report(odd)
check(p.returncode == 0, f"a scenario name that is a number is shown as what it is, not a crash (exit {p.returncode}: {p.stderr.strip()})")
for what, summary in [("a controller name that is a list", {"scenario": "r", "joints": ["a"], "controllers": [{"name": [1]}]}),
                      ("a controller that is a number", {"scenario": "r", "joints": ["a"], "controllers": [7]})]:
    odd = folder("run_odd", {"summary.json": summary})
    p, _ = report(odd)
    check(p.returncode == 2 and "run_odd" in p.stderr and "not a" in p.stderr,
          f"{what} is refused naming the input, exit 2 (exit {p.returncode}: {p.stderr.strip()})")

# A page without bound.
laws = [f"l{i}" for i in range(2000)]
big = folder("suite_big", {"summary.json": {"suite": "u", "metric": "rms_e_deg", "laws": laws, "scenarios": ["s"],
                                            "replicas": 1, "ran": 1, "reused": 0, "ranking": {},
                                            "profile": {"tau": [], "rho": []}, "scores": {}}})
start = time.monotonic()
p, _ = report(big)
took = time.monotonic() - start
check(p.returncode == 2 and "would pass 1000000 cells" in p.stderr,
      f"a suite of 2000 laws ({os.path.getsize(os.path.join(big, 'summary.json'))} bytes) is refused with the bound ({p.stderr.strip()})")
check(took < 20, f"and refused in {took:.1f} s, not after building the page")

# Outputs over inputs.
run = folder("run_ok", {"summary.json": {"scenario": "r", "joints": ["a"], "controllers": [{"name": "x"}]}})
summary = os.path.join(run, "summary.json")
before = open(summary).read()
p, _ = report(summary, out=summary)
check(p.returncode == 1 and "which this command reads" in p.stderr and open(summary).read() == before,
      f"report X.json -o X.json is refused, X.json unchanged ({p.stderr.strip()})")
p, _ = report(run, out=summary)
check(p.returncode == 1 and "a file of the input folder" in p.stderr and open(summary).read() == before,
      f"report DIR -o DIR/summary.json is refused, the summary unchanged ({p.stderr.strip()})")
p, page = report(run, out=os.path.join(run, "report.html"))
check(p.returncode == 0, "report DIR -o DIR/report.html is fine: a page beside its input")

sys.exit(f"{len(failures)} check(s) failed" if failures else 0)
