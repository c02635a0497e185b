// Coulomb friction at the joints, F_c sign(q̇), smoothed to F_c tanh(q̇ / w)
// over a stated width w: the sign itself would make the right-hand side
// discontinuous at q̇ = 0, where the ODE has no classical solution and
// adaptive steps chatter. Its power q̇ F_c tanh(q̇ / w) is never negative:
// it only dissipates. Within |q̇| ≲ w it acts as a viscous term of slope
// F_c / w, which is what a small width costs in stiffness.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "elbench/model/parameters.hpp"
#include "elbench/model/physical_range.hpp"

namespace elbench::model {

struct CoulombFriction {
  std::vector<double> level;  ///< F_c,i (N·m, or N for a prismatic joint); empty: none
  double width = 0.01;        ///< w (rad/s, or m/s)

  /// Joint i's Coulomb torque at velocity qd.
  double at(std::size_t i, double qd) const { return level.empty() ? 0.0 : level[i] * std::tanh(qd / width); }
};

inline constexpr PhysicalRange kCoulombLevel{0, 1e4, "N·m", "a joint's dry friction"};
inline constexpr PhysicalRange kCoulombWidth{1e-4, 10, "rad/s", "the smoothing width: narrower is stiffer"};

/// Reads `coulomb_friction` (n numbers or one for all, none by default) and `coulomb_width`
/// (0.01 rad/s by default), each within its range.
inline CoulombFriction read_coulomb_friction(ParameterReader& r, int n) {
  CoulombFriction c;
  c.width = r.scalar("coulomb_width", c.width, Rule::finite);
  require_physical(c.width, "coulomb_width", kCoulombWidth);
  if (!r.has("coulomb_friction")) return c;
  c.level = r.scalar_or_list("coulomb_friction", n, 0.0, Rule::nonnegative);
  for (int i = 0; i < n; ++i) require_physical(c.level[i], "coulomb_friction." + std::to_string(i), kCoulombLevel);
  return c;
}

}  // namespace elbench::model
