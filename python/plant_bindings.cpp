#include "plant_bindings.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "elbench/model/parameters.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/scenario/load_scenario.hpp"

namespace py = pybind11;

namespace elbench::python {
namespace {

/// A vector argument of the plant's size, or ValueError naming it.
void check_size(const PlantHandle& p, const Vector& v, const char* name) {
  if (v.size() != p->dofs()) {
    throw py::value_error(std::string(name) + ": needs " + std::to_string(p->dofs()) + " values, one per joint, got " +
                          std::to_string(v.size()));
  }
  if (!v.allFinite()) throw py::value_error(std::string(name) + ": must be finite");
}

/// A Python dict of parameters ({name: number, list, text or nested dict})
/// as the plant readers take them, nested dicts as dotted keys.
void flatten(const py::dict& d, const std::string& prefix, ParameterValues& out) {
  for (const auto& [key, value] : d) {
    const std::string name = prefix + py::cast<std::string>(key);
    ParameterValue v;
    if (py::isinstance<py::dict>(value)) {
      flatten(py::reinterpret_borrow<py::dict>(value), name + ".", out);
      continue;
    }
    if (py::isinstance<py::bool_>(value)) {
      // As YAML writes it, and text: a switch reads it, a number refuses it
      // (Python's True is also the integer 1, which a mass must not become).
      v.text = py::cast<bool>(value) ? "true" : "false";
      v.is_text = true;
    } else if (py::isinstance<py::str>(value)) {
      v.text = py::cast<std::string>(value);
      v.is_text = true;
    } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      v.numbers = py::cast<std::vector<double>>(value);
    } else {
      v.numbers = {py::cast<double>(value)};
      v.text = py::str(value);
    }
    out[name] = std::move(v);
  }
}

PlantHandle make_plant(const std::string& type, const py::dict& params) {
  const model::PlantType* t = model::plant_types().find(type);
  if (!t) throw py::value_error("unknown plant model '" + type + "'; valid models: " + model::plant_types().names());
  ParameterValues values;
  flatten(params, "", values);
  try {
    ParameterReader reader(values);
    auto plant = t->make(reader);
    reader.reject_unused();
    return held(std::move(plant));
  } catch (const ParameterError& e) {
    throw py::value_error(e.key() + ": " + e.what());
  }
}

PlantHandle scenario_plant(const std::string& text, const std::string& file, const std::vector<std::string>& sets) {
  return held(scenario::parse_scenario(text, file, sets).plant);
}

}  // namespace

void bind_plant(py::module_& m) {
  py::class_<model::Plant, PlantHandle>(m, "Plant", "a plant's model: SI units, radians, payload m_p in kg")
      .def_property_readonly("dofs", &model::Plant::dofs)
      .def_property_readonly("joint_names", &model::Plant::joint_names)
      .def_property_readonly("type", &model::Plant::type)
      .def("mass_matrix",
           [](const PlantHandle& p, const Vector& q, double payload) {
             check_size(p, q, "q");
             Matrix out(p->dofs(), p->dofs());
             p->mass_matrix(q, payload, out);
             return out;
           },
           py::arg("q"), py::arg("payload") = 0.0, "M(q) (n×n, kg·m²)")
      .def("coriolis_matrix",
           [](const PlantHandle& p, const Vector& q, const Vector& qd, double payload) {
             check_size(p, q, "q");
             check_size(p, qd, "qd");
             Matrix out(p->dofs(), p->dofs());
             p->coriolis_matrix(q, qd, payload, out);
             return out;
           },
           py::arg("q"), py::arg("qd"), py::arg("payload") = 0.0, "C(q, q̇), the Christoffel matrix (n×n)")
      .def("gravity",
           [](const PlantHandle& p, const Vector& q, double payload) {
             check_size(p, q, "q");
             Vector out(p->dofs());
             p->gravity(q, payload, out);
             return out;
           },
           py::arg("q"), py::arg("payload") = 0.0, "G(q) (N·m)")
      .def("friction",
           [](const PlantHandle& p, const Vector& qd) {
             check_size(p, qd, "qd");
             Vector out(p->dofs());
             p->friction(qd, out);
             return out;
           },
           py::arg("qd"), "F(q̇) (N·m)")
      .def("potential_energy",
           [](const PlantHandle& p, const Vector& q, double payload) {
             check_size(p, q, "q");
             return p->potential_energy(q, payload);
           },
           py::arg("q"), py::arg("payload") = 0.0, "V(q) (J)")
      .def("inverse_dynamics",
           [](const PlantHandle& p, const Vector& q, const Vector& qd, const Vector& qdd, double payload) {
             check_size(p, q, "q");
             check_size(p, qd, "qd");
             check_size(p, qdd, "qdd");
             Vector out(p->dofs());
             p->inverse_dynamics(q, qd, qdd, payload, out);
             return out;
           },
           py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("payload") = 0.0,
           "τ = M q̈ + C q̇ + G + F (N·m)")
      .def("forward_dynamics",
           [](const PlantHandle& p, const Vector& q, const Vector& qd, const Vector& tau, double payload) {
             check_size(p, q, "q");
             check_size(p, qd, "qd");
             check_size(p, tau, "tau");
             Vector out(p->dofs());
             p->forward_dynamics(q, qd, tau, payload, out);
             return out;
           },
           py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("payload") = 0.0, "q̈ (rad/s²)");
  m.def("make_plant", &make_plant);
  m.def("scenario_plant", &scenario_plant);
}

}  // namespace elbench::python
