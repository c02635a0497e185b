// The plant's model from Python: M, C, G, friction, energies, inverse and
// forward dynamics of any plant elbench builds (a URDF arm, the two-link
// arm), so a user can check an arm and write a model-based law in Python.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "elbench/model/plant.hpp"

namespace elbench::python {

/// pybind11 holds a class by a pointer to non-const; every bound method is const.
using PlantHandle = std::shared_ptr<model::Plant>;

/// A plant as the Python class Plant holds it.
inline PlantHandle held(std::shared_ptr<const model::Plant> p) {
  return std::const_pointer_cast<model::Plant>(std::move(p));
}

/// Adds class Plant and make_plant(type, params) and scenario_plant(text,
/// file, overrides) to the module.
void bind_plant(pybind11::module_& m);

}  // namespace elbench::python
