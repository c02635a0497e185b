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

/// Throws ParameterError unless `c` gives no level or one per joint.
inline void check_joints(const CoulombFriction& c, int n) {
  if (!c.level.empty() && c.level.size() != static_cast<std::size_t>(n)) {
    throw ParameterError("coulomb_friction", "needs " + std::to_string(n) + " values, one per joint");
  }
}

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
  for (int i = 0; i < n; ++i) {
    const std::string key = "coulomb_friction." + std::to_string(i);
    require_physical(c.level[i], key, kCoulombLevel);
    // Near rest it is a viscous term of slope F_c / w: bounded as one is.
    if (c.level[i] / c.width > kViscousFriction.high) {
      throw ParameterError(key, "with coulomb_width " + describe(c.width) + " rad/s acts near rest as a viscous friction of " +
                                    describe(c.level[i] / c.width) + " N·m·s/rad, more than " +
                                    describe(kViscousFriction.high) + ": widen coulomb_width");
    }
  }
  return c;
}

}  // namespace elbench::model
