"""elbench from Python: load a scenario (a file or a dict), override it, run
it, get the summary as a dict and the traces as numpy arrays; run sweeps
and tunes; and write a controller in Python that runs in the simulator beside the C++
laws.

    import elbench
    s = elbench.load("configs/pick_place.yaml", {"simulation.duration": 30, "metrics.window": [20, 30]})
    summary, traces = elbench.run(s, controllers=["proposed", "ablf"], traces=True)
    print(summary["controllers"][0]["metrics"]["rms_e_deg"])
    print(traces["proposed"]["e1"][:5])          # deg, at the log rate

A bad scenario raises ValueError with elbench's FILE:LINE:COL message.
"""
import json
import os
import tempfile

import numpy as np

from . import _elbench

__all__ = ["Scenario", "load", "run", "sweep", "tune", "register_controller", "plant", "Plant", "LawModel", "version"]
version = _elbench.version


def _override_texts(overrides):
    """{"path": value} or ["path=value"] as the --set texts (values in YAML flow / JSON)."""
    if isinstance(overrides, dict):
        return [f"{path}={value if isinstance(value, str) else json.dumps(value)}" for path, value in overrides.items()]
    return list(overrides)


class Scenario:
    """A checked scenario: its text, where it came from, and its overrides."""

    def __init__(self, text, file, overrides):
        self.text, self.file, self.overrides = text, file, overrides
        _elbench.check(text, file, overrides)

    def with_overrides(self, overrides):
        """The same scenario with more overrides (the later win)."""
        return Scenario(self.text, self.file, self.overrides + _override_texts(overrides))

    def plant(self):
        """The plant this scenario simulates, as a Plant."""
        return _elbench.scenario_plant(self.text, self.file, self.overrides)


Plant = _elbench.Plant
LawModel = _elbench.LawModel


def plant(model="urdf", **params):
    """A plant's model as a scenario's `plant:` section describes it, e.g.
    elbench.plant("urdf", file="arm.urdf", tip="tool", locked_joints={"finger": 0.02})
    or elbench.plant("two_link"). Its methods take numpy arrays in SI units and
    radians and a payload in kg: mass_matrix(q), coriolis_matrix(q, qd),
    gravity(q), friction(qd), potential_energy(q), inverse_dynamics(q, qd, qdd),
    forward_dynamics(q, qd, tau); dofs and joint_names. Bad parameters raise
    ValueError naming the key."""
    if "file" in params:
        params["file"] = os.fspath(params["file"])
    return _elbench.make_plant(model, params)


def load(source, overrides=()):
    """A scenario from a YAML file's path or from a dict (written as JSON, which
    YAML reads; a dict's relative paths, such as a URDF file, are relative to
    the working directory), with overrides as {"key.path": value} or
    ["key.path=value"], the --set of the command line."""
    if isinstance(source, dict):
        return Scenario(json.dumps(source), "<dict>", _override_texts(overrides))
    path = os.fspath(source)
    return Scenario(_elbench.read_scenario_file(path), path, _override_texts(overrides))


def _read_trace(path):
    """A .npy trace as {column: numpy array} (empty arrays for a run that never started)."""
    data = np.load(path)
    return {name: np.array(data[name]) for name in data.dtype.names}


def run(scenario, controllers=(), traces=False, threads=0):
    """Runs the scenario's controllers (all, or these names in this order).
    Returns the JSON summary as a dict, or (summary, traces) with traces
    {controller: {column: numpy array}} when traces=True (the columns of
    `elbench run --csv`: t, q1.., q_ref1.., e1.., ed1.., b1.., tau1.., khat0..;
    angles in deg)."""
    if isinstance(scenario, (str, os.PathLike, dict)):
        scenario = load(scenario)
    if not traces:
        return json.loads(_elbench.run(scenario.text, scenario.file, scenario.overrides, list(controllers), "", threads))
    with tempfile.TemporaryDirectory() as folder:
        summary = json.loads(
            _elbench.run(scenario.text, scenario.file, scenario.overrides, list(controllers), folder, threads))
        arrays = {c["name"]: _read_trace(os.path.join(folder, c["name"] + ".npy")) for c in summary["controllers"]}
    return summary, arrays


def sweep(scenario, out_dir, overrides=(), threads=0):
    """Runs the scenario's `sweep:` block into out_dir, as `elbench sweep`
    (runs.csv, summary.json, meta.json), and returns summary.json as a dict."""
    if isinstance(scenario, (str, os.PathLike, dict)):
        scenario = load(scenario, overrides)
    elif overrides:
        scenario = scenario.with_overrides(overrides)
    return json.loads(_elbench.sweep(scenario.text, scenario.file, scenario.overrides, os.fspath(out_dir), threads))


def register_controller(name, factory, summary="a controller written in Python", tunable=(), uses_model=False,
                        model_payload="none"):
    """Adds controller type `name`. A scenario entry {type: name, gains...}
    calls factory(gains: dict, dofs: int) once per run (a class works:
    its __init__ takes them); the object it returns must have
    torque(t, q, qd, q_ref, qd_ref, qdd_ref, b) -> n torques (N·m), all
    arrays of n in rad, rad/s, rad/s² and s. It runs in the simulator like
    a C++ law, only slower (docs/api.md gives the measured cost per
    right-hand-side call).

    Adaptive state: a law object with an attribute z0 (m numbers) keeps a
    state z that the simulator integrates with the arm's, as a C++ law's
    (its accuracy is the integrator's; the law is called at every stage,
    so z, not attributes it changes, is where state belongs): torque()
    then gets z as an eighth argument and returns (torques, z_rate).

    A model: with uses_model=True the factory is called as factory(gains,
    dofs, model), model a LawModel: model.plant is the Plant (mass_matrix,
    gravity, inverse_dynamics...) and model.payload(t) the payload mass it
    assumes at t, which a scenario entry sets by model_payload: none, true
    or a mass in kg (the default is the model_payload given here, "none" or
    "true").

    tunable lists the gains `tune` may search, as a C++ law declares its
    own: dicts {"key": "Kp", "default": 100, "low": 10, "high": 1000,
    "log": True, "per_joint": True} ("log" defaults to True, "per_joint"
    to False: a per-joint gain is searched as one value every joint takes,
    and reaches the factory as a list of n). A bad declaration raises
    ValueError."""
    if not isinstance(model_payload, str):
        raise ValueError(f"'{name}': model_payload must be 'none' or 'true' (a scenario entry may give a mass), "
                         f"got {model_payload!r}")
    _elbench.register_controller(name, summary, factory, list(tunable), bool(uses_model), model_payload)


def tune(scenario, out_dir, budget, controllers=(), overrides=(), threads=0, seed=1):
    """Tunes the scenario's laws as `elbench tune SCENARIO --budget B --out
    out_dir --seed S` does (its `tune:` and `sweep:` blocks; docs/tuning.md),
    writes what that writes into out_dir (summary.json, tuned_sets.txt, a
    journal per law) and returns summary.json as a dict. A rerun into the
    same out_dir resumes from the journals: after editing a Python law's
    code, choose another out_dir (its code is not part of the journal's
    fingerprint, only its name)."""
    if isinstance(scenario, (str, os.PathLike, dict)):
        scenario = load(scenario, overrides)
    elif overrides:
        scenario = scenario.with_overrides(overrides)
    return json.loads(_elbench.tune(scenario.text, scenario.file, scenario.overrides, os.fspath(out_dir), budget,
                                    list(controllers), threads, seed))
