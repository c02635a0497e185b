#include "python_controller.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <set>
#include <stdexcept>

#include "elbench/control/controller_types.hpp"

namespace py = pybind11;

namespace elbench::python {
namespace {

/// The controller types registered from Python (from the main thread, before any run).
std::set<std::string>& python_types() {
  static std::set<std::string> names;
  return names;
}


py::array_t<double> array_of(ConstVecRef v) { return py::array_t<double>(v.size(), v.data()); }

/// The law: a Python object, called under the GIL (the study runs laws on
/// worker threads with the GIL released).
class PythonController final : public control::Controller {
 public:
  PythonController(std::string type, py::object law, int n) : type_(std::move(type)), law_(std::move(law)), n_(n) {}
  ~PythonController() override {
    py::gil_scoped_acquire gil;
    law_ = py::object();
  }

  std::string type() const override { return type_; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    return std::nullopt;
  }

  control::ControlStatus evaluate(const control::ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    py::gil_scoped_acquire gil;
    try {
      const py::array_t<double, py::array::c_style | py::array::forcecast> out = law_.attr("torque")(
          in.t, array_of(in.q), array_of(in.qd), array_of(in.q_ref), array_of(in.qd_ref), array_of(in.qdd_ref),
          array_of(in.b));
      if (out.ndim() != 1 || out.shape(0) != n_) {
        throw std::runtime_error("controller '" + type_ + "': torque() must return " + std::to_string(n_) +
                                 " torques as one list or 1-d array, got an array of shape (" +
                                 (out.ndim() ? std::to_string(out.shape(0)) : std::string("")) +
                                 (out.ndim() > 1 ? ", ..." : "") + ")");
      }
      for (int i = 0; i < n_; ++i) tau[i] = out.at(i);
    } catch (const py::error_already_set& e) {  // carried out of the worker thread as a C++ error
      throw std::runtime_error("controller '" + type_ + "': " + e.what());
    }
    return control::ControlStatus::ok;
  }

 private:
  std::string type_;
  py::object law_;
  int n_;
};

/// A gain as Python sees it: a number, a list of numbers, or text.
py::object python_value(const ParameterValue& v) {
  if (v.is_text) return py::str(v.text);
  if (!v.text.empty()) return py::float_(v.numbers[0]);  // one number as written; a list has no text
  return py::cast(v.numbers);
}

/// One tunable gain from its dict; raises ValueError for a missing or unknown key.
control::TunableGain tunable_gain(const std::string& law, const py::handle& item) {
  if (!py::isinstance<py::dict>(item)) throw py::value_error("'" + law + "': each tunable gain is a dict");
  const auto entry = py::reinterpret_borrow<py::dict>(item);
  for (const auto& [k, v] : entry) {
    const std::string key = py::str(k);
    if (key != "key" && key != "default" && key != "low" && key != "high" && key != "log" && key != "per_joint") {
      throw py::value_error("'" + law + "' tunable gain: unknown key '" + key +
                            "'; valid keys: key, default, low, high, log, per_joint");
    }
  }
  for (const char* required : {"key", "default", "low", "high"}) {
    if (!entry.contains(required)) throw py::value_error("'" + law + "' tunable gain: no '" + required + "'");
  }
  control::TunableGain g;
  g.key = py::str(entry["key"]);
  g.default_value = entry["default"].cast<double>();
  g.low = entry["low"].cast<double>();
  g.high = entry["high"].cast<double>();
  g.log = entry.contains("log") ? entry["log"].cast<bool>() : true;
  g.per_joint = entry.contains("per_joint") ? entry["per_joint"].cast<bool>() : false;
  return g;
}

}  // namespace

void register_controller(const std::string& name, const std::string& summary, py::object factory,
                         const py::list& tunable) {
  std::vector<control::TunableGain> declared;
  for (const py::handle item : tunable) declared.push_back(tunable_gain(name, item));
  try {
    control::check_tunable(name, declared);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  // The registry is a static: it is destroyed at exit, after the interpreter
  // is finalized, when a reference may no longer be released (a lambda's
  // last one would free it through a dead interpreter). Then it is left.
  const std::shared_ptr<py::object> shared(new py::object(std::move(factory)), [](py::object* o) {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      delete o;
    } else {
      o->release();
      delete o;
    }
  });
  python_types().insert(name);
  control::controller_types().add(
      {name, summary, false, control::PayloadKnowledge::Kind::none,
       [name, shared](ParameterReader& gains, const control::ControllerContext& ctx)
           -> std::unique_ptr<const control::Controller> {
         py::gil_scoped_acquire gil;
         py::dict values;
         for (const auto& [key, value] : gains.take_all()) values[py::str(key)] = python_value(value);
         try {
           return std::make_unique<PythonController>(name, (*shared)(values, ctx.dofs), ctx.dofs);
         } catch (const py::error_already_set& e) {
           // Located like a built-in law's bad gain: at the entry's `type`.
           throw ParameterError("type", "the Python controller '" + name + "' refused its gains: " + e.what());
         }
       },
       declared});
}

bool is_python_controller(const std::string& name) { return python_types().count(name) > 0; }

}  // namespace elbench::python
