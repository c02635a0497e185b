// Every law and integration scheme the library registers, for the tests
// that claim "every": they iterate these, not hand lists (one missed cbf_issf).
#pragma once

#include <string>
#include <vector>

#include "elbench/control/controller_types.hpp"
#include "elbench/scenario/scenario.hpp"
#include "elbench/sim/scheme.hpp"

namespace elbench::test {

/// The registry's names before main, so before any test case adds a law of
/// its own (registry_test, tune_test).
inline const std::vector<std::string> kLibraryLaws = [] {
  std::vector<std::string> names;
  for (const auto& entry : control::controller_types().entries()) names.push_back(entry.name);
  return names;
}();

/// The schemes' names, likewise before any test adds one (registry_test).
inline const std::vector<std::string> kLibrarySchemes = [] {
  std::vector<std::string> names;
  for (const auto& entry : sim::scheme_types().entries()) names.push_back(entry.name);
  return names;
}();

/// The torque box (N·m, every joint) a law that plans within one gets where
/// the scenario's plant has no limit (the two-link scenarios): 200 N·m,
/// ~8× the peaks the model-based references need there, so it never binds
/// and the law is its filter.
inline constexpr const char* kUnlimitedTorque = "200";

/// The gains (", tau_max: 200" or "") law `type` needs beyond its
/// defaults in scenario `s`: a torque box where its default, the plant's,
/// does not exist.
inline std::string gains_needed(const scenario::Scenario& s, const std::string& type) {
  const bool boxed = type == "cbf_qp" || type == "mpc";  // their tau_max defaults to the plant's
  const bool needs_box = boxed && !s.problem.torque_limit && !s.plant->effort_limits();
  return needs_box ? std::string(", tau_max: ") + kUnlimitedTorque : "";
}

/// The --set that adds law `type` with its defaults to a scenario that does
/// not run it (`s`), at the end of its list; "" when `s` runs it by that name.
inline std::string entry_for(const scenario::Scenario& s, const std::string& type) {
  for (const auto& c : s.controllers) {
    if (c.name == type) return "";
  }
  return "controllers." + std::to_string(s.controllers.size()) + "={type: " + type + gains_needed(s, type) + "}";
}

}  // namespace elbench::test
