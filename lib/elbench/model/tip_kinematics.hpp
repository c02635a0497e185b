// Where the arm's tip is and how it moves: the point a task-space constraint
// bounds and a task-space law steers (the frame the scenario's `tip` names,
// the end of a planar arm's last link). p̈ = J(q) q̈ + J̇(q, q̇) q̇.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "elbench/model/joint_types.hpp"

namespace elbench::model {

class TipKinematics {
 public:
  virtual ~TipKinematics() = default;
  /// p(q): the tip's position in the base frame (m).
  virtual Eigen::Vector3d position(ConstVecRef q) const = 0;
  /// J(q) = ∂p/∂q (3 × n) into `j`. Does not allocate.
  virtual void jacobian(ConstVecRef q, MatRef j) const = 0;
  /// J̇(q, q̇) q̇: the tip's acceleration at q̈ = 0 (m/s²).
  virtual Eigen::Vector3d bias_acceleration(ConstVecRef q, ConstVecRef qd) const = 0;
  /// The arm as a stick figure in the base frame (m): the base's origin,
  /// each joint's origin in order, then the tip. Allocates: for drawings.
  virtual std::vector<Eigen::Vector3d> skeleton(ConstVecRef q) const = 0;
};

/// The tip's error from the reference's tip, e = p(q) − p(q_d), and its
/// rate ė = J(q) q̇ − J(q_d) q̇_d (m, m/s), with J(q) and J(q_d) left in `j`
/// and `jd` (3 × n each): what a task-space constraint is judged on and a
/// task-space law acts on. Does not allocate.
inline void tip_error(const TipKinematics& tip, ConstVecRef q, ConstVecRef qd, ConstVecRef q_ref, ConstVecRef qd_ref,
                      VecRef e, VecRef ed, MatRef j, MatRef jd) {
  tip.jacobian(q, j);
  tip.jacobian(q_ref, jd);
  e = tip.position(q) - tip.position(q_ref);
  ed.noalias() = j * qd;  // noalias: into ed, no temporary
  ed.noalias() -= jd * qd_ref;
}

/// A planar serial arm of revolute joints about the base's z axis, angles
/// from the x axis, y up (the closed-form two- and three-link arms): with
/// φ_i = q_1 + … + q_i, p = Σ l_i (cos φ_i, sin φ_i, 0).
class PlanarTip final : public TipKinematics {
 public:
  explicit PlanarTip(std::vector<double> lengths) : lengths_(std::move(lengths)) {}

  Eigen::Vector3d position(ConstVecRef q) const override {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double phi = 0.0;
    for (std::size_t i = 0; i < lengths_.size(); ++i) {
      phi += q[static_cast<Eigen::Index>(i)];
      p.x() += lengths_[i] * std::cos(phi);
      p.y() += lengths_[i] * std::sin(phi);
    }
    return p;
  }
  /// Column j: Σ_{i ≥ j} l_i (−sin φ_i, cos φ_i, 0), summed from the tip down.
  void jacobian(ConstVecRef q, MatRef j) const override {
    const auto n = static_cast<Eigen::Index>(lengths_.size());
    LocalVec<Eigen::Dynamic> phi(n);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) phi[i] = sum += q[i];
    double x = 0.0, y = 0.0;
    for (Eigen::Index i = n - 1; i >= 0; --i) {
      x -= lengths_[static_cast<std::size_t>(i)] * std::sin(phi[i]);
      y += lengths_[static_cast<std::size_t>(i)] * std::cos(phi[i]);
      j(0, i) = x, j(1, i) = y, j(2, i) = 0.0;
    }
  }
  /// The base, each joint (each link's start: the first at the base) and the tip.
  std::vector<Eigen::Vector3d> skeleton(ConstVecRef q) const override {
    std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    double phi = 0.0;
    for (std::size_t i = 0; i < lengths_.size(); ++i) {
      phi += q[static_cast<Eigen::Index>(i)];
      points.push_back(points.back() + lengths_[i] * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0));
    }
    return points;
  }
  /// Σ l_i φ̇_i² (−cos φ_i, −sin φ_i, 0): each link's centripetal term.
  Eigen::Vector3d bias_acceleration(ConstVecRef q, ConstVecRef qd) const override {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    double phi = 0.0, rate = 0.0;
    for (std::size_t i = 0; i < lengths_.size(); ++i) {
      phi += q[static_cast<Eigen::Index>(i)];
      rate += qd[static_cast<Eigen::Index>(i)];
      a.x() -= lengths_[i] * rate * rate * std::cos(phi);
      a.y() -= lengths_[i] * rate * rate * std::sin(phi);
    }
    return a;
  }

 private:
  std::vector<double> lengths_;
};

}  // namespace elbench::model
