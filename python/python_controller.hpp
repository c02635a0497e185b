// A controller written in Python, run by the simulator beside the C++ laws.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace elbench::python {

/// Registers controller type `name`: a scenario entry {type: NAME, gains...}
/// calls `factory(gains: dict, dofs: int)` once per run (with `uses_model`,
/// `factory(gains, dofs, model)`, model a LawModel), and the simulator
/// calls the object it returns, `law.torque(t, q, qd, q_ref, qd_ref,
/// qdd_ref, b)` (numpy arrays of n, rad and s), at every stage; it returns
/// n torques (N·m). A law with an attribute `z0` (m numbers) has adaptive
/// state: torque() gets z as an eighth argument and returns (τ, ż).
/// A Python exception in either is an error of the run (raised again in
/// Python, with the controller named), never a crash. `model_payload`
/// ("none" or "true") is what its model assumes when a scenario does not say.
/// `tunable` lists the gains `elbench tune` may search, each a dict {key,
/// default, low, high, log (default true), per_joint (default false)};
/// a bad declaration raises ValueError before the law is registered.
void register_controller(const std::string& name, const std::string& summary, pybind11::object factory,
                         const pybind11::list& tunable, bool uses_model, const std::string& model_payload);

/// Adds class LawModel (plant, payload(t), payload_kind) to the module.
void bind_law_model(pybind11::module_& m);

/// Whether controller type `name` was registered from Python.
bool is_python_controller(const std::string& name);

}  // namespace elbench::python
