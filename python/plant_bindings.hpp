// The plant's model from Python: M, C, G, friction, energies, inverse and
// forward dynamics of any plant elbench builds (a URDF arm, the two-link
// arm), so a user can check an arm and write a model-based law in Python.
#pragma once

#include <pybind11/pybind11.h>

namespace elbench::python {

/// Adds class Plant and make_plant(type, params) and scenario_plant(text,
/// file, overrides) to the module.
void bind_plant(pybind11::module_& m);

}  // namespace elbench::python
