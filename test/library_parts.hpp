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
  // their tau_max defaults to the plant's
  const bool boxed = type == "cbf_qp" || type == "mpc" || type == "task_cbf";
  const bool needs_box = boxed && !s.problem.torque_limit && !s.plant->effort_limits();
  return needs_box ? std::string(", tau_max: ") + kUnlimitedTorque : "";
}

/// A task-space box no arm reaches (1 km): for a law that needs one
/// (task_cbf) in a joint-space scenario, where it is then its nominal.
inline constexpr const char* kUnreachedTaskBox = "constraint={space: task, rho0_mm: 1e6, rho_ss_mm: 1e6, omega: 0}";

/// What scenario `s` needs beyond its own file for law `type` to run in it:
/// a task-space box for a law that keeps one, where `s` has none.
inline std::vector<std::string> scenario_needs(const scenario::Scenario& s, const std::string& type) {
  if (type == "task_cbf" && !s.problem.task_bound) return {kUnreachedTaskBox};
  return {};
}

/// The --sets that add law `type` with its defaults to a scenario that does
/// not run it (`s`), at the end of its list, with what the scenario then
/// needs; none when `s` runs it by that name.
inline std::vector<std::string> sets_for(const scenario::Scenario& s, const std::string& type) {
  for (const auto& c : s.controllers) {
    if (c.name == type) return {};
  }
  std::vector<std::string> sets = scenario_needs(s, type);
  sets.push_back("controllers.+={type: " + type + gains_needed(s, type) + "}");
  return sets;
}

}  // namespace elbench::test
