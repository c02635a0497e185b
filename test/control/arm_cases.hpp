// What the tests of the planning laws (cbf_qp, mpc) share: the shipped
// arms with torque boxes that bind, and seeded states around a scenario's
// reference, inside its bound.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../test_support.hpp"
#include "elbench/scenario/scenario.hpp"

namespace elbench::test {

inline std::string config(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name; }

/// Each shipped arm's scenario with a box (N·m per joint) well under what
/// cbf or computed torque command near its reference, so the box binds.
inline const std::vector<std::pair<std::string, std::string>> kBindingBoxes{
    {"pick_place.yaml", "[6, 3]"},
    {"three_link_pick_place.yaml", "[10, 5, 2]"},
    {"puma560_pick_place.yaml", "[20, 40, 10, 2, 2, 1]"},
    {"fr3_pick_place.yaml", "[20, 20, 20, 20, 3, 3, 3]"}};

/// `count` states around the scenario's reference, at time `at` or at
/// seeded times over the run: errors inside the bound (|eᵢ| ≤ 0.9 bᵢ),
/// velocity errors up to 0.5 rad/s.
inline std::vector<ControlData> states_around_reference(const scenario::Scenario& s, int count, unsigned seed,
                                                        std::optional<double> at = std::nullopt) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), when(0.0, s.simulation.duration);
  const int n = s.dofs();
  std::vector<ControlData> out;
  for (int k = 0; k < count; ++k) {
    ControlData in;
    in.t = at ? *at : when(rng);
    in.q_ref.resize(n), in.qd_ref.resize(n), in.qdd_ref.resize(n), in.b.resize(n), in.bd.resize(n), in.bdd.resize(n);
    s.problem.reference.at(in.t, in.q_ref, in.qd_ref, in.qdd_ref);
    s.problem.bound.at(in.t, in.b, in.bd, in.bdd);
    in.q = in.q_ref, in.qd = in.qd_ref;
    for (int i = 0; i < n; ++i) {
      in.q[i] += 0.9 * in.b[i] * unit(rng);
      in.qd[i] += 0.5 * unit(rng);
    }
    out.push_back(in);
  }
  return out;
}

}  // namespace elbench::test
