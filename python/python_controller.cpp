#include "python_controller.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <memory>
#include <set>
#include <stdexcept>

#include "elbench/control/controller_types.hpp"
#include "plant_bindings.hpp"

namespace py = pybind11;

namespace elbench::python {
namespace {

/// Bounds a law's declared z0: beyond it a mistake, not a law.
constexpr long kMaxAdaptiveState = 100000;

/// The controller types registered from Python (from the main thread, before any run).
std::set<std::string>& python_types() {
  static std::set<std::string> names;
  return names;
}


/// What a Python law returns as a vector: `size` numbers (a list or a 1-d
/// array of integers or floats), or a runtime_error saying `what` it should
/// have been. Text ("1") and booleans are refused, though numpy would cast them.
py::array_t<double, py::array::c_style | py::array::forcecast> vector_of(const py::handle& value, py::ssize_t size,
                                                                         const std::string& what) {
  const py::array as_given = py::array::ensure(value);
  if (as_given) {
    const char kind = as_given.dtype().kind();
    if (kind != 'i' && kind != 'u' && kind != 'f') {
      const char* named = kind == 'b' ? "booleans" : kind == 'U' || kind == 'S' ? "text" : "values that are not numbers";
      throw std::runtime_error(what + " must be numbers (integers or floats), got " + named);
    }
  }
  const auto out = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!out || out.ndim() != 1 || out.shape(0) != size) {
    throw std::runtime_error(what + " must be a list or 1-d array of length " +
                             std::to_string(size) + ", got " +
                             (out ? "an array of shape (" + (out.ndim() ? std::to_string(out.shape(0)) : std::string()) +
                                        (out.ndim() > 1 ? ", ...)" : ")")
                                  : std::string(py::str(py::type::of(value).attr("__name__")))));
  }
  return out;
}

/// The adaptive state a law declares by its attribute `z0` (none without
/// one), read once when it is built.
Vector initial_state(const py::object& law) {
  if (!py::hasattr(law, "z0")) return Vector(0);
  const py::object declared = law.attr("z0");
  if (!py::isinstance<py::sequence>(declared) && !py::isinstance<py::array>(declared)) {
    throw std::runtime_error("z0 must be a list or 1-d array of numbers, got " +
                             std::string(py::str(py::type::of(declared).attr("__name__"))));
  }
  const auto n = py::len(declared);
  if (n < 1 || n > kMaxAdaptiveState) {
    throw std::runtime_error("z0 must hold 1 to " + std::to_string(kMaxAdaptiveState) + " numbers, got " +
                             std::to_string(n));
  }
  const auto values = vector_of(declared, static_cast<py::ssize_t>(n), "z0");
  Vector z(n);
  for (py::ssize_t i = 0; i < static_cast<py::ssize_t>(n); ++i) z[i] = values.at(i);
  if (!z.allFinite()) throw std::runtime_error("z0 must be finite");
  return z;
}

/// This thread's Python thread state, kept from its first law call until
/// the thread ends. For a thread Python did not start, taking the GIL makes
/// a thread state and giving it back frees it: about 50 µs a call
/// (bench/python_law.py). Held by one more PyGILState_Ensure, it stays.
class KeptThreadState {
 public:
  KeptThreadState() : gil_(PyGILState_Ensure()), saved_(PyEval_SaveThread()) {}
  ~KeptThreadState() {
    if (!Py_IsInitialized()) return;  // Python has gone (a thread outliving it): nothing to give back
    PyEval_RestoreThread(saved_);
    PyGILState_Release(gil_);
  }
  KeptThreadState(const KeptThreadState&) = delete;
  KeptThreadState& operator=(const KeptThreadState&) = delete;

 private:
  PyGILState_STATE gil_;
  PyThreadState* saved_;
};

/// Keeps this thread's state (above), on a thread that does not hold the
/// GIL: one that holds it (Python's own, calling in) has a state already.
void keep_thread_state() {
  if (PyGILState_Check()) return;
  thread_local KeptThreadState kept;
}

/// The law: a Python object, called under the GIL (the study runs laws on
/// worker threads with the GIL released). A law with `z0` keeps adaptive
/// state z that the simulator integrates with the plant's state, as a C++
/// law's: it is handed z and returns (τ, ż).
class PythonController final : public control::Controller {
 public:
  PythonController(std::string type, py::object law, int n)
      : type_(std::move(type)), law_(std::move(law)), n_(n), z0_(initial_state(law_)) {}
  ~PythonController() override {
    py::gil_scoped_acquire gil;
    torque_ = py::object();
    for (auto& a : inputs_) a = py::object();
    z_in_ = py::object();
    law_ = py::object();
  }

  std::string type() const override { return type_; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return static_cast<int>(z0_.size()); }
  Vector z0() const override { return z0_; }
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    return std::nullopt;
  }

  control::ControlStatus evaluate(const control::ControlInput& in, ConstVecRef z, VecRef tau,
                                  VecRef z_rate) const override {
    keep_thread_state();
    py::gil_scoped_acquire gil;
    try {
      if (!torque_) {  // once per run: the bound method and the arrays it is handed
        torque_ = law_.attr("torque");
        for (auto& a : inputs_) a = py::array_t<double>(n_);
        z_in_ = py::array_t<double>(z0_.size());
      }
      // Refilled at every call, not made: the law reads them during its call (and copies what it keeps).
      const ConstVecRef values[] = {in.q, in.qd, in.q_ref, in.qd_ref, in.qdd_ref, in.b};
      for (std::size_t k = 0; k < inputs_.size(); ++k) fill(inputs_[k], values[k]);
      const auto args = py::make_tuple(in.t, inputs_[0], inputs_[1], inputs_[2], inputs_[3], inputs_[4], inputs_[5]);
      if (z0_.size() == 0) {
        read_numbers(torque_(*args), "torque()", tau);
        return control::ControlStatus::ok;
      }
      fill(z_in_, z);
      const py::object result = torque_(*args, z_in_);
      if (!py::isinstance<py::tuple>(result) || py::len(result) != 2) {
        throw std::runtime_error("a law with z0 returns (torques, z_rate) from torque()");
      }
      const auto pair = py::reinterpret_borrow<py::tuple>(result);
      read_numbers(pair[0], "torque()'s torques", tau);
      read_numbers(pair[1], "torque()'s z_rate", z_rate);
    } catch (const py::error_already_set& e) {  // carried out of the worker thread as a C++ error
      throw std::runtime_error("controller '" + type_ + "': " + e.what());
    } catch (const std::runtime_error& e) {  // a result of the wrong shape
      throw std::runtime_error("controller '" + type_ + "': " + e.what());
    }
    return control::ControlStatus::ok;
  }

 private:
  static void fill(const py::object& to, ConstVecRef from) {
    auto a = py::reinterpret_borrow<py::array_t<double>>(to);
    std::copy(from.data(), from.data() + from.size(), a.mutable_data());
  }

  /// `value`'s to.size() numbers into `to`. The common answers (a float64
  /// array, a list of floats) are read directly; anything else goes through
  /// vector_of, which converts or says what is wrong.
  static void read_numbers(const py::handle& value, const std::string& what, VecRef to) {
    const auto n = static_cast<py::ssize_t>(to.size());
    if (py::isinstance<py::array_t<double>>(value)) {
      const auto a = py::reinterpret_borrow<py::array_t<double>>(value);
      if (a.ndim() == 1 && a.shape(0) == n && (a.flags() & py::array::c_style)) {
        std::copy(a.data(), a.data() + n, to.data());
        return;
      }
    } else if (PyList_Check(value.ptr()) && PyList_GET_SIZE(value.ptr()) == n) {
      bool floats = true;
      for (py::ssize_t i = 0; i < n && floats; ++i) {
        PyObject* item = PyList_GET_ITEM(value.ptr(), i);
        floats = PyFloat_CheckExact(item);
        if (floats) to[i] = PyFloat_AS_DOUBLE(item);
      }
      if (floats) return;
    }
    const auto converted = vector_of(value, n, what);
    for (py::ssize_t i = 0; i < n; ++i) to[i] = converted.at(i);
  }

  std::string type_;
  py::object law_;
  int n_;
  Vector z0_;
  // Made at the first call, under the GIL; one controller serves one run, on one thread.
  mutable py::object torque_;
  // (py::object: a null handle until then, as a controller may be built without the GIL.)
  mutable std::array<py::object, 6> inputs_;
  mutable py::object z_in_;
};

/// What a model-based Python law is handed: its own model of the plant and
/// what that model assumes of the payload (the scenario's `model_payload`).
struct LawModel {
  std::shared_ptr<const model::Plant> plant;
  control::PayloadKnowledge payload;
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
                         const py::list& tunable, bool uses_model, const std::string& model_payload) {
  using Knowledge = control::PayloadKnowledge;
  if (model_payload != Knowledge::name(Knowledge::Kind::none) && model_payload != Knowledge::name(Knowledge::Kind::exact)) {
    throw py::value_error("'" + name + "': model_payload must be 'none' or 'true' (a scenario entry may give a mass), got '" +
                          model_payload + "'");
  }
  const Knowledge::Kind default_payload =
      model_payload == Knowledge::name(Knowledge::Kind::exact) ? Knowledge::Kind::exact : Knowledge::Kind::none;
  if (!uses_model && default_payload != Knowledge::Kind::none) {
    throw py::value_error("'" + name + "': model_payload is what a model assumes; it needs uses_model=True");
  }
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
      {name, summary, uses_model, default_payload,
       [name, shared, uses_model](ParameterReader& gains, const control::ControllerContext& ctx)
           -> std::unique_ptr<const control::Controller> {
         py::gil_scoped_acquire gil;
         py::dict values;
         for (const auto& [key, value] : gains.take_all()) values[py::str(key)] = python_value(value);
         try {
           py::object law = uses_model ? (*shared)(values, ctx.dofs, LawModel{ctx.model, ctx.payload})
                                       : (*shared)(values, ctx.dofs);
           return std::make_unique<PythonController>(name, std::move(law), ctx.dofs);
         } catch (const py::error_already_set& e) {
           // Located like a built-in law's bad gain: at the entry's `type`.
           throw ParameterError("type", "the Python controller '" + name + "' refused its gains: " + e.what());
         } catch (const std::runtime_error& e) {  // a bad z0
           throw ParameterError("type", "the Python controller '" + name + "': " + e.what());
         }
       },
       declared});
}

bool is_python_controller(const std::string& name) { return python_types().count(name) > 0; }

void bind_law_model(py::module_& m) {
  py::class_<LawModel>(m, "LawModel", "a model-based Python law's model: its plant and its payload assumption")
      .def_property_readonly("plant", [](const LawModel& l) { return held(l.plant); }, "the Plant (elbench.Plant)")
      .def("payload", [](const LawModel& l, double t) { return l.payload.at(t); }, py::arg("t"),
           "the payload mass (kg) the model assumes at time t (s)")
      .def_property_readonly("payload_kind",
                             [](const LawModel& l) { return control::PayloadKnowledge::name(l.payload.kind()); },
                             "none, nominal or true: the scenario's model_payload");
}

}  // namespace elbench::python
