#!/usr/bin/python3
"""Ctrl-C stops elbench.run and elbench.sweep from Python within about a
second (they ran to the end before: with the GIL released, Python never
looked at its signals): a child interpreter starts a long run, gets SIGINT,
and must raise KeyboardInterrupt promptly and exit cleanly; a Python law's
default thread count is one."""
import os
import signal
import subprocess
import sys
import time

from pycheck import build, check, finish, source

env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))


long_run = f"""
import elbench, sys
s = elbench.load({os.path.join(source, 'configs/pick_place.yaml')!r}, {{"simulation.duration": 5000}})
print("started", flush=True)
try:
    {{call}}
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""
sweep_dir = os.path.join(build, "test", "python_interrupt_sweep")
for what, call in [("run", 'elbench.run(s, controllers=["proposed"])'),
                   ("sweep", f'elbench.sweep(s.with_overrides({{"sweep.runs": 1000}}), {sweep_dir!r})')]:
    child = subprocess.Popen([sys.executable, "-c", long_run.replace("{call}", call)], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "started"
    time.sleep(1.0)  # well into the work (a 5000 s run takes minutes)
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=60)
    took = time.monotonic() - sent
    check(child.returncode == 0 and out.strip() == "interrupted" and took < 3.0,
          f"Ctrl-C stops elbench.{what} in {took:.2f} s (exit {child.returncode}, {out.strip()!r} {err.strip()[-200:]!r})")

finish()
