// Maps a controller type name to its constructor. Adding a controller is one
// header and one line in kControllerTypes.
#pragma once

#include <memory>
#include <string>

#include "elbench/control/ablf.hpp"
#include "elbench/control/asmc.hpp"
#include "elbench/control/computed_torque.hpp"
#include "elbench/control/pd_gravity.hpp"
#include "elbench/control/proposed.hpp"

namespace elbench::control {

template <class Plant>
using ControllerPtr = std::unique_ptr<Controller<Plant::dofs>>;

template <class Plant>
struct ControllerType {
  const char* name;
  ControllerPtr<Plant> (*make)(GainReader&, const Plant&);
};

/// Every known controller, in the order the paper's study runs them.
/// Model-free laws ignore the plant: they never see it.
template <class Plant>
inline const ControllerType<Plant> kControllerTypes[] = {
    {"proposed", [](GainReader& g, const Plant&) -> ControllerPtr<Plant> { return std::make_unique<Proposed<Plant::dofs>>(g); }},
    {"ablf", [](GainReader& g, const Plant&) -> ControllerPtr<Plant> { return std::make_unique<Ablf<Plant::dofs>>(g); }},
    {"asmc", [](GainReader& g, const Plant&) -> ControllerPtr<Plant> { return std::make_unique<Asmc<Plant::dofs>>(g); }},
    {"pd_gravity", [](GainReader& g, const Plant& p) -> ControllerPtr<Plant> { return std::make_unique<PdGravity<Plant>>(g, p); }},
    {"computed_torque", [](GainReader& g, const Plant& p) -> ControllerPtr<Plant> { return std::make_unique<ComputedTorque<Plant>>(g, p); }},
};

/// Names of every known type, comma-separated, for messages and --help.
template <class Plant>
std::string controller_type_list() {
  std::string out;
  for (const auto& t : kControllerTypes<Plant>) out += (out.empty() ? "" : ", ") + std::string(t.name);
  return out;
}

/// Builds controller `type` from `gains` (defaults fill the rest). Throws
/// ParameterError: key "type" for an unknown type (listing the valid ones),
/// the gain's key for a bad or unknown gain. `plant` must outlive the result.
template <class Plant>
ControllerPtr<Plant> make_controller(const std::string& type, const GainValues& gains, const Plant& plant) {
  for (const auto& t : kControllerTypes<Plant>) {
    if (type != t.name) continue;
    GainReader reader(gains);
    ControllerPtr<Plant> c = t.make(reader, plant);
    reader.reject_unused();
    return c;
  }
  throw ParameterError("type", "unknown controller type '" + type + "'; valid types: " + controller_type_list<Plant>());
}

}  // namespace elbench::control
