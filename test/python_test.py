#!/usr/bin/python3
"""The Python module (python/elbench) against independent facts: a scenario
from a file and from a dict give the same summary; overrides reach it; a bad
value raises ValueError with elbench's location; traces are numpy arrays
that agree with the summary; a PD law written in Python equals the C++
pd_gravity law on an arm without gravity (where its Ĝ is zero) to
round-off; a bad gain or a Python exception is an error naming the
controller; a Python law's tunable gains tune as the C++ law it equals; a
sweep from Python is byte-identical to `elbench sweep`."""
import os
import sys
import subprocess
import tempfile

import numpy as np

from pycheck import build, check, finish, source  # noqa: E402  (also puts the module on sys.path)

import elbench  # noqa: E402


config = os.path.join(source, "configs", "pick_place.yaml")
short = {"simulation.duration": 25, "metrics.window": [20, 25]}

# A file and the same scenario as a dict (JSON of its YAML) give one summary.
scenario = elbench.load(config, short)
summary, traces = elbench.run(scenario, controllers=["ablf", "pd_gravity"], traces=True)
import yaml  # noqa: E402  (python3-yaml, for the dict only)
with open(config) as f:
    as_dict = yaml.safe_load(f)
from_dict = elbench.run(elbench.load(as_dict, short), controllers=["ablf", "pd_gravity"])
check([c["metrics"] for c in summary["controllers"]] == [c["metrics"] for c in from_dict["controllers"]],
      "a dict scenario gives the file's metrics")
check(summary["duration_s"] == 25, "overrides reach the scenario")

# Traces: numpy arrays whose RMS over the window is the summary's.
ablf = traces["ablf"]
window = (ablf["t"] >= 20) & (ablf["t"] <= 25)
rms = float(np.sqrt(np.mean(ablf["e1"][window] ** 2)))
check(isinstance(ablf["e1"], np.ndarray) and abs(rms - summary["controllers"][0]["metrics"]["rms_e_deg"][0]) < 1e-3,
      f"trace RMS e1 {rms:.6f} = summary's {summary['controllers'][0]['metrics']['rms_e_deg'][0]:.6f}")

# A bad value: ValueError with the --set's location.
try:
    elbench.load(config, {"payloads.1.mass": -2})
    check(False, "a negative payload is refused")
except ValueError as e:
    check("--set payloads.1.mass=-2: payloads.1.mass: must be >= 0" in str(e), f"ValueError located: {e}")


class PythonPd:
    """τ = −Kp e − Kd ė, in Python."""

    def __init__(self, gains, dofs):
        self.kp = np.broadcast_to(np.asarray(gains.get("Kp", 100.0), dtype=float), (dofs,))
        self.kd = np.broadcast_to(np.asarray(gains.get("Kd", 20.0), dtype=float), (dofs,))
        if np.any(self.kp <= 0):
            raise ValueError("Kp must be > 0")

    def torque(self, t, q, qd, q_ref, qd_ref, qdd_ref, b):
        return -self.kp * (q - q_ref) - self.kd * (qd - qd_ref)


elbench.register_controller("python_pd", PythonPd, "test: PD in Python")
# A lambda: the registry holds its last reference until exit, after the
# interpreter is gone (this script's exit status checks that it leaves cleanly).
elbench.register_controller("python_pd_lambda", lambda gains, dofs: PythonPd(gains, dofs))
check(elbench.run(elbench.load(config, dict(short, **{"controllers.9": {"type": "python_pd_lambda"}})),
                  controllers=["python_pd_lambda"])["controllers"][0]["status"] == "ok", "a lambda factory runs")
# Without gravity pd_gravity's Ĝ is 0: the same PD, so the same run to round-off.
flat = elbench.load(config, dict(short, **{"plant.gravity": 0,
                                           "controllers.9": {"type": "python_pd", "Kp": [100, 100], "Kd": [20, 20]}}))
both = elbench.run(flat, controllers=["pd_gravity", "python_pd"])
c_law, py_law = both["controllers"]
worst = max(abs(a - b) / max(abs(a), 1e-12)
            for key in ("rms_e_deg", "peak_e_deg", "rms_tau")
            for a, b in zip(c_law["metrics"][key], py_law["metrics"][key]))
check(py_law["status"] == "ok" and worst < 1e-9, f"python_pd equals pd_gravity without gravity (worst relative {worst:.1e})")


# However the torques come back (a float64 array, a list of floats, a
# strided view, integers, float32), the run is the same: the fast paths
# that read an array or a list directly agree with the general conversion.
class AsGiven(PythonPd):
    def torque(self, t, q, qd, q_ref, qd_ref, qdd_ref, b):
        return self.shape(super().torque(t, q, qd, q_ref, qd_ref, qdd_ref, b))


shapes = {"list": lambda tau: [float(x) for x in tau], "strided": lambda tau: np.repeat(tau, 2)[::2],
          "float32": lambda tau: tau.astype(np.float32), "tuple": lambda tau: tuple(float(x) for x in tau)}
reference = py_law["metrics"]
for name, shape in shapes.items():
    law = type("AsGiven_" + name, (AsGiven,), {"shape": staticmethod(shape)})
    elbench.register_controller("python_pd_" + name, law, "test: PD returning " + name)
    got = elbench.run(elbench.load(config, dict(short, **{"plant.gravity": 0, "controllers.9": {
        "type": "python_pd_" + name, "Kp": [100, 100], "Kd": [20, 20]}})), controllers=["python_pd_" + name])
    metrics = got["controllers"][0]["metrics"]
    exact = name != "float32"  # float32 rounds each torque to 7 digits
    same = all((a == b) if exact else abs(a - b) <= 1e-4 * max(abs(a), 1e-9)
               for key in ("rms_e_deg", "peak_e_deg") for a, b in zip(reference[key], metrics[key]))
    check(same, f"torques returned as {name} give the array's run" + ("" if exact else " to float32's precision"))


# The arrays a law is handed are refilled at every call: one that keeps one
# sees it change (documented: copy what you keep); one that copies does not.
class Keeper(PythonPd):
    def __init__(self, gains, dofs):
        super().__init__(gains, dofs)
        self.first, self.first_copy = None, None

    def torque(self, t, q, qd, q_ref, qd_ref, qdd_ref, b):
        if self.first is None:
            self.first, self.first_copy = q, q.copy()
            Keeper.last = self
        return super().torque(t, q, qd, q_ref, qd_ref, qdd_ref, b)


elbench.register_controller("python_keeper", Keeper, "test: keeps its first q")
elbench.run(elbench.load(config, dict(short, **{"controllers.9": {"type": "python_keeper"}})),
            controllers=["python_keeper"])
check(not np.array_equal(Keeper.last.first, Keeper.last.first_copy),
      "an input array kept past its call has been refilled (laws copy what they keep)")

# Its cost per right-hand-side evaluation, for the docs (printed, not asserted: this machine is shared).
for c in both["controllers"]:
    print(f"     {c['name']}: {1e6 * c['wall_s'] / c['steps']['rhs_evaluations']:.2f} us per rhs evaluation "
          f"({c['steps']['rhs_evaluations']} evaluations)")

try:
    elbench.load(config, {"controllers.9": {"type": "python_pd", "Kp": [-1, 100]}})
    check(False, "a bad Python gain is refused")
except ValueError as e:
    check("controllers.python_pd.type: the Python controller 'python_pd' refused its gains" in str(e),
          f"bad Python gain located: {e}")


class Broken:
    def __init__(self, gains, dofs):
        pass

    def torque(self, *args):
        raise ZeroDivisionError("oops")


elbench.register_controller("broken", Broken)
try:
    elbench.run(elbench.load(config, dict(short, **{"controllers.9": {"type": "broken"}})), controllers=["broken"])
    check(False, "a Python exception in torque() is an error")
except RuntimeError as e:
    check("controller 'broken'" in str(e) and "oops" in str(e), f"a Python exception names the controller: {e}")


sys.path.insert(0, os.path.join(source, "examples", "python_law"))
from python_asmc import PythonAsmc  # noqa: E402  (shared with bench/python_law.py)


class PythonComputedTorque:
    """computed_torque in Python through its model: τ = M̂(q)(q̈_d − Kd ė − Kp e) + Ĉq̇ + Ĝ + F̂."""

    def __init__(self, gains, dofs, model):
        self.model = model
        self.kp, self.kd = 100.0, 20.0

    def torque(self, t, q, qd, q_ref, qd_ref, qdd_ref, b):
        v = qdd_ref - self.kd * (qd - qd_ref) - self.kp * (q - q_ref)
        return self.model.plant.inverse_dynamics(q, qd, v, payload=self.model.payload(t))


# A law with adaptive state and one with a model, each against the C++ law it
# restates: the same run to round-off means z was integrated as the C++ law's
# and the model is the one a C++ law gets, with its payload assumption.
elbench.register_controller("python_asmc", PythonAsmc, "test: asmc in Python")
elbench.register_controller("python_ct", PythonComputedTorque, "test: computed torque in Python", uses_model=True,
                            model_payload="true")
pairs = {"controllers.9": {"type": "python_asmc"}, "controllers.10": {"type": "python_ct"},
         "controllers.11": {"type": "computed_torque", "name": "ct_nominal", "model_payload": 0.5},
         "controllers.12": {"type": "python_ct", "name": "python_ct_nominal", "model_payload": 0.5}}
laws = {c["name"]: c for c in elbench.run(elbench.load(config, dict(short, **pairs)),
                                          controllers=["asmc", "python_asmc", "computed_torque", "python_ct",
                                                       "ct_nominal", "python_ct_nominal"])["controllers"]}
for cpp, python in (("asmc", "python_asmc"), ("computed_torque", "python_ct"), ("ct_nominal", "python_ct_nominal")):
    a, b = laws[cpp], laws[python]
    gap = max(abs(x - y) / max(abs(x), 1e-12) for key in ("rms_e_deg", "peak_e_deg", "rms_tau")
              for x, y in zip(a["metrics"][key], b["metrics"][key]))
    check(b["status"] == "ok" and a["steps"]["rhs_evaluations"] == b["steps"]["rhs_evaluations"] and gap < 1e-9,
          f"{python} equals {cpp} (worst relative difference {gap:.1e}, "
          f"{b['steps']['rhs_evaluations']} evaluations each)")
check(laws["computed_torque"]["metrics"]["rms_e_deg"] != laws["ct_nominal"]["metrics"]["rms_e_deg"],
      "a nominal payload changes what the model-based law does (the model's payload reaches Python)")


class WrongRate(PythonAsmc):
    def torque(self, t, q, qd, q_ref, qd_ref, qdd_ref, b, z):
        return -q, [0.0, 0.0]


class BadZ0(PythonPd):
    z0 = [1.0, float("nan")]


class ScalarZ0(PythonPd):
    z0 = 0.5


elbench.register_controller("wrong_rate", WrongRate)
elbench.register_controller("bad_z0", BadZ0)
elbench.register_controller("scalar_z0", ScalarZ0)
for law, why in (("wrong_rate", "controller 'wrong_rate': torque()'s z_rate must be a list or 1-d array of length 1"),
                 ("bad_z0", "the Python controller 'bad_z0': z0 must be finite"),
                 ("scalar_z0", "the Python controller 'scalar_z0': z0 must be a list or 1-d array of numbers, got float")):
    try:
        elbench.run(elbench.load(config, dict(short, **{"controllers.9": {"type": law}})), controllers=[law])
        check(False, f"{law} is refused")
    except (RuntimeError, ValueError) as e:
        check(why in str(e) and str(e).count(f"'{law}'") == 1, f"{law} is refused, named once: {e}")
for payload, why in (("maybe", "model_payload must be 'none' or 'true'"), (0.5, "model_payload must be 'none' or 'true'"),
                     ("true", "needs uses_model=True")):
    try:
        elbench.register_controller("bad_payload", PythonPd, model_payload=payload)
        check(False, f"model_payload={payload!r} without a model is refused")
    except ValueError as e:
        check(why in str(e), f"model_payload={payload!r} is refused: {e}")

# A Python law declares its tunable gains as a C++ law does, and tunes alike:
# python_pd with pd_gravity's declaration, without gravity, is pd_gravity.
pd_space = [{"key": "Kp", "default": 100, "low": 10, "high": 10000, "per_joint": True},  # `elbench tune --list`
            {"key": "Kd", "default": 20, "low": 2, "high": 2000, "per_joint": True}]
elbench.register_controller("python_pd_tunable", PythonPd, "test: a tunable PD", tunable=pd_space)
tune_small = os.path.join(source, "test", "data", "tune_small.yaml")
flat_tune = {"plant.gravity": 0, "controllers": [{"type": "pd_gravity"}, {"type": "python_pd_tunable"}]}
with tempfile.TemporaryDirectory() as d:
    tuned = elbench.tune(tune_small, os.path.join(d, "t"), 4 * 10, overrides=flat_tune, threads=1)
    c_law, py_law = tuned["laws"]
    gap = max(abs(a["tuned"] - b["tuned"]) / a["tuned"] for a, b in zip(c_law["gains"], py_law["gains"]))
    check(py_law["name"] == "python_pd_tunable" and py_law["evaluations"] == c_law["evaluations"] and gap < 1e-6
          and any(g["tuned"] != g["default"] for g in py_law["gains"]),
          f"a Python law tunes as the C++ law it equals ({py_law['evaluations']} evaluations, tuned gains within {gap:.1e})")
    check(os.path.exists(os.path.join(d, "t", "evaluations-python_pd_tunable.csv")) and
          os.path.exists(os.path.join(d, "t", "tuned_sets.txt")), "elbench.tune writes the journal and the outputs")
for bad, why in (({"key": "Kp", "default": 100, "low": 1000, "high": 10}, "low < high"),
                 ({"key": "Kp", "default": 5, "low": 10, "high": 100}, "its default must lie in its range"),
                 ({"key": "Kp", "default": 1, "low": 0, "high": 10}, "a log-scaled range must be above 0"),
                 ({"key": "Kp", "default": 1, "low": 0.1, "high": 10, "scale": "log"}, "unknown key 'scale'")):
    try:
        elbench.register_controller("python_pd_bad", PythonPd, tunable=[bad])
        check(False, f"a bad tunable declaration is refused ({why})")
    except ValueError as e:
        check(why in str(e) and "python_pd_bad" in str(e), f"a bad tunable declaration is refused: {e}")

# A sweep from Python writes what `elbench sweep` writes, byte for byte.
small = os.path.join(source, "test", "data", "sweep_small.yaml")
with tempfile.TemporaryDirectory() as d:
    result = elbench.sweep(small, os.path.join(d, "py"))
    subprocess.run([os.path.join(build, "apps", "elbench", "elbench"), "sweep", small, "--out", os.path.join(d, "cli"),
                    "--quiet"], check=True)
    same = all(open(os.path.join(d, "py", f), "rb").read() == open(os.path.join(d, "cli", f), "rb").read()
               for f in ("runs.csv", "summary.json"))
    check(same and len(result["groups"]) > 0, "a sweep from Python is byte-identical to elbench sweep")

# --npy writes the CSV's columns as a NumPy structured array: np.load reads
# it, and every column equals the CSV's to its 9 significant digits.
with tempfile.TemporaryDirectory() as d:
    cli = os.path.join(build, "apps", "elbench", "elbench")
    args = [cli, "run", config, "--controllers", "proposed,ablf", "--set", "simulation.duration=21",
            "--set", "metrics.window=[20,21]", "--quiet", "--no-progress"]
    subprocess.run(args + ["--csv", os.path.join(d, "csv")], check=True)
    subprocess.run(args + ["--npy", os.path.join(d, "npy")], check=True)
    worst, same_columns = 0.0, True  # over both laws: each must have the CSV's columns
    for law in ("proposed", "ablf"):
        npy = np.load(os.path.join(d, "npy", law + ".npy"))
        csv = np.genfromtxt(os.path.join(d, "csv", law + ".csv"), delimiter=",", names=True)
        same_columns = same_columns and npy.dtype.names == csv.dtype.names and npy.shape == csv.shape
        for name in npy.dtype.names:
            worst = max(worst, float(np.max(np.abs(npy[name] - csv[name]) / np.maximum(np.abs(csv[name]), 1e-300))))
    check(same_columns and worst < 1e-8, f"--npy traces equal --csv's to {worst:.1e} (9 significant digits: 5e-9)")

# A law that raises in a sweep loses its rows, not the sweep: they are
# recorded as invalid, naming it, and the other laws' rows are there.
with tempfile.TemporaryDirectory() as d:
    elbench.sweep(small, os.path.join(d, "b"), overrides={"controllers.3": {"type": "broken"}})
    rows = open(os.path.join(d, "b", "runs.csv")).read().splitlines()
    broken = [r for r in rows if ",broken,invalid," in r]
    others = [r for r in rows[1:] if ",broken," not in r and ",completed," in r]
    check(any("controller 'broken': ZeroDivisionError: oops" in r for r in broken)
          and len(others) > 0,
          f"a law's exception in a sweep is its rows ({len(broken)} invalid, naming it), not the sweep's end")

finish()
