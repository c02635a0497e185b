#!/usr/bin/python3
"""Ctrl-C stops elbench.run, sweep and tune from Python within about a
second (they ran to the end before: with the GIL released, Python never
looked at its signals): a child interpreter starts a long run, gets SIGINT,
and must raise KeyboardInterrupt promptly and exit cleanly. Leaving Python
with such work in flight on a daemon thread stops it and exits 0 (it
aborted, exit 134: the thread was cut down mid-C++ at finalization)."""
import os
import shutil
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

tune_dir = os.path.join(build, "test", "python_interrupt_tune")
for stale in (tune_dir, tune_dir.replace("python_interrupt_tune", "python_exit_tune")):
    shutil.rmtree(stale, ignore_errors=True)  # a journal from an earlier run would be resumed
tune_call = (f'elbench.tune(s.with_overrides({{"sweep": {{"draws": {{"payloads.*.mass": {{"uniform": [0.5, 2]}}}}}}, '
             f'"tune": {{"train": {{"runs": 2}}, "test": {{"runs": 2, "seed": 5}}}}}}), {tune_dir!r}, budget=200, '
             f'controllers=["asmc"])')
child = subprocess.Popen([sys.executable, "-c", long_run.replace("{call}", tune_call)], env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
assert child.stdout.readline().strip() == "started"
time.sleep(1.0)
sent = time.monotonic()
child.send_signal(signal.SIGINT)
out, err = child.communicate(timeout=60)
took = time.monotonic() - sent
check(child.returncode == 0 and out.strip() == "interrupted" and took < 3.0,
      f"Ctrl-C stops elbench.tune in {took:.2f} s (exit {child.returncode}, {out.strip()!r} {err.strip()[-200:]!r})")

leave = f"""
import elbench, threading, time
s = elbench.load({os.path.join(source, 'configs/pick_place.yaml')!r}, {{"simulation.duration": 5000}})
threading.Thread(target=lambda: {{call}}, daemon=True).start()
time.sleep(1.0)
print("leaving", flush=True)
"""
for what, call in [("run", 'elbench.run(s, controllers=["proposed"])'),
                   ("tune", tune_call.replace("python_interrupt_tune", "python_exit_tune"))]:
    started = time.monotonic()
    done = subprocess.run([sys.executable, "-c", leave.replace("{call}", call)], env=env, capture_output=True,
                          text=True, timeout=60)
    took = time.monotonic() - started
    check(done.returncode == 0 and done.stdout.strip() == "leaving" and "terminate" not in done.stderr and took < 5.0,
          f"leaving Python with elbench.{what} in flight stops it and exits 0 in {took:.2f} s "
          f"(exit {done.returncode}, {done.stderr.strip()[-200:]!r})")

finish()
