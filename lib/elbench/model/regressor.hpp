// A plant's dynamics as linear in a parameter vector θ, with the two
// velocities the passivity-based adaptive laws need (Slotine & Li 1987):
//   Y(q, q̇, v, a) θ = M(q) a + C(q, q̇) v + G(q) + F_v v,
// C evaluated at the arm's velocity q̇ and multiplying v; F_v the viscous
// friction (Coulomb friction stays out: it is not linear in a parameter).
#pragma once

#include <string>
#include <vector>

#include "elbench/model/joint_types.hpp"

namespace elbench::model {

class Regressor {
 public:
  virtual ~Regressor() = default;
  /// The parameter count p.
  virtual int parameters() const = 0;
  /// A name per parameter, e.g. "theta1" (for traces and docs).
  virtual std::vector<std::string> parameter_names() const = 0;
  /// θ (dim p) of the plant carrying `payload` kg at its tip.
  virtual Vector parameters_at(double payload) const = 0;
  /// Y (n × p) at (q, q̇, v, a). Does not allocate.
  virtual void regressor(ConstVecRef q, ConstVecRef qd, ConstVecRef v, ConstVecRef a, MatRef y) const = 0;
};

}  // namespace elbench::model
