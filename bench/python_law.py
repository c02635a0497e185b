#!/usr/bin/python3
"""What a law written in Python costs per call, beside the same law in C++.

Zero torque in Python (returning a preallocated array, so the law's own
arithmetic is nothing) against pd_gravity with Kp = Kd = 1e-12 on an arm
without gravity (zero torque to 1e-12 N·m): the same run, the same right-hand-side
evaluations, one thread. The overhead per call is the difference of their
wall times over the evaluations; the Python ASMC of examples/python_law
(adaptive state, a handful of NumPy operations) is timed the same way
against the C++ asmc.
Medians of 5 runs. Not a test: speed is measured here, not asserted.

  bench/python_law.py [BUILD]   (default build/)
"""
import os
import statistics
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build"), "python"))
import elbench  # noqa: E402

sys.path.insert(0, os.path.join(ROOT, "examples", "python_law"))
from python_asmc import PythonAsmc  # noqa: E402  (the law test/python_test.py checks against asmc)


class Zero:
    def __init__(self, gains, dofs):
        self.tau = np.zeros(dofs)

    def torque(self, t, q, qd, q_ref, qd_ref, qdd_ref, b):
        return self.tau


elbench.register_controller("python_zero", Zero, "bench: zero torque in Python")
elbench.register_controller("python_asmc", PythonAsmc, "bench: asmc in Python")
config = os.path.join(ROOT, "configs", "pick_place.yaml")
duration = {"simulation.duration": 150, "metrics.window": [20, 150]}


def timed(sets, law, repeats=5):
    """(median wall s, rhs evaluations) of `law` alone on one thread."""
    scenario = elbench.load(config, dict(duration, **sets))
    walls, calls = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        summary = elbench.run(scenario, controllers=[law], threads=1)
        walls.append(time.perf_counter() - start)
        calls = summary["controllers"][0]["steps"]["rhs_evaluations"]
    return statistics.median(walls), calls


def compare(title, cpp_sets, cpp, python_sets, python):
    (a, n), (b, m) = timed(cpp_sets, cpp), timed(python_sets, python)
    assert n == m, f"{cpp} and {python} must make the same evaluations ({n}, {m})"
    print(f"{title}: {n} evaluations; C++ {a:.4f} s, Python {b:.4f} s; "
          f"{1e6 * (b - a) / n:.2f} µs per call more ({1e6 * b / n:.2f} µs per evaluation in all)")


flat = {"plant.gravity": 0}
# pd_gravity's gains must be positive: 1e-12 gives torques of 1e-12 N·m, the same run's steps.
compare("zero torque", dict(flat, **{"controllers.9": {"type": "pd_gravity", "name": "zero_cpp", "Kp": [1e-12, 1e-12],
                                                       "Kd": [1e-12, 1e-12]}}), "zero_cpp",
        dict(flat, **{"controllers.9": {"type": "python_zero"}}), "python_zero")
compare("asmc", {}, "asmc", {"controllers.9": {"type": "python_asmc"}}, "python_asmc")
