// The external torque d(t) a run applies at the joints: an input of the
// run, not part of the plant (it enters as τ − d).
#pragma once

#include <cmath>

#include "elbench/base/anchored_sincos.hpp"
#include "elbench/model/joint_types.hpp"

namespace elbench::sim {

/// d_i(t) = A_i sin(w t + φ_i), stored as A_i (cos φ_i sin w t + sin φ_i cos w t).
/// The paper's d = [A1 sin(w t), A2 cos(w t)] is φ = (0°, 90°); quarter-turn
/// phases are kept exact (cos 90° is 0, not 6e-17).
class Disturbance {
 public:
  Disturbance() = default;
  /// Amplitudes A (N·m), angular frequency w (rad/s), phases φ (rad), dim n each.
  Disturbance(Vector amplitude, double angular_frequency, const Vector& phase)
      : w_(angular_frequency), a_sin_(amplitude.size()), a_cos_(amplitude.size()) {
    for (Eigen::Index i = 0; i < amplitude.size(); ++i) {
      const double quarter_turns = phase[i] / (M_PI / 2);
      const bool exact = std::abs(quarter_turns - std::round(quarter_turns)) < 1e-12;
      const int k = static_cast<int>(((static_cast<long>(std::round(quarter_turns)) % 4) + 4) % 4);
      const double c = exact ? (k == 0 ? 1.0 : k == 2 ? -1.0 : 0.0) : std::cos(phase[i]);
      const double s = exact ? (k == 1 ? 1.0 : k == 3 ? -1.0 : 0.0) : std::sin(phase[i]);
      a_sin_[i] = amplitude[i] * c;
      a_cos_[i] = amplitude[i] * s;
    }
  }

  /// Writes d(t) (N·m); zero when built without amplitudes.
  void at(double t, VecRef d) const {
    AnchoredSinCos phase;
    at(t, d, phase);
  }

  /// The same through a run's own phase evaluator: called at every stage,
  /// where libm's sincos would be an eighth of the right-hand side.
  void at(double t, VecRef d, AnchoredSinCos& phase) const {
    if (a_sin_.size() == 0) {
      d.setZero();
      return;
    }
    double s, c;
    phase.at(w_ * t, s, c);
    for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = a_sin_[i] * s + a_cos_[i] * c;
  }

  /// Each joint's amplitude |A_i| (N·m) for an n-joint run: zeros when built without.
  Vector amplitude(Eigen::Index n) const {
    if (a_sin_.size() == 0) return Vector::Zero(n);
    return (a_sin_.array().square() + a_cos_.array().square()).sqrt();
  }

  /// Joint count it was built for (0: none given, d = 0 for any n).
  Eigen::Index dofs() const { return a_sin_.size(); }

 private:
  double w_ = 0.0;
  Vector a_sin_, a_cos_;
};

}  // namespace elbench::sim
