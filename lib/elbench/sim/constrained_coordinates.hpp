// What a true constraint bounds: coordinates of the plant's state, each with
// its error from the reference and a bound, |e_k(t)| < b_k(t). The joints
// against the scenario's `bounds` (the paper's eq. 2), or the tip's position
// on the base axes against a task-space box around the reference's tip.
#pragma once

#include "elbench/model/plant.hpp"
#include "elbench/model/tip_kinematics.hpp"
#include "elbench/sim/ode_system.hpp"
#include "elbench/sim/problem.hpp"
#include "elbench/sim/run_result.hpp"

namespace elbench::sim {

class ConstrainedCoordinates {
 public:
  virtual ~ConstrainedCoordinates() = default;
  /// The coordinate count m.
  virtual int size() const = 0;
  virtual ConstraintSpace space() const = 0;
  /// Whether e between two step ends is the solver's cubic in q (the joints:
  /// e = q − q_d), so the monitor's Hermite screen may skip a step's
  /// interior; the tip's e = p(q) − p(q_d) is not (p is nonlinear in q), and
  /// its interior points are always checked.
  virtual bool error_follows_state_cubic() const = 0;
  /// e, ė at (t, x), x = [q; q̇] the plant's state; b, ḃ at t (each dim m).
  /// Keeps scratch: one object per run.
  virtual void at(double t, const OdeSystem::State& x, VecRef e, VecRef ed, VecRef b, VecRef bd) = 0;
};

/// e = q − q_ref(t), b the joint bound.
class JointCoordinates final : public ConstrainedCoordinates {
 public:
  JointCoordinates(const Problem& problem, int dofs)
      : problem_(problem), n_(dofs), q_ref_(dofs), qd_ref_(dofs), qdd_ref_(dofs), bdd_(dofs) {}
  int size() const override { return n_; }
  ConstraintSpace space() const override { return ConstraintSpace::joint; }
  bool error_follows_state_cubic() const override { return true; }
  void at(double t, const OdeSystem::State& x, VecRef e, VecRef ed, VecRef b, VecRef bd) override {
    problem_.reference.at(t, q_ref_, qd_ref_, qdd_ref_);
    problem_.bound.at(t, b, bd, bdd_);
    for (int i = 0; i < n_; ++i) {
      e[i] = x[static_cast<std::size_t>(i)] - q_ref_[i];
      ed[i] = x[static_cast<std::size_t>(n_ + i)] - qd_ref_[i];
    }
  }

 private:
  const Problem& problem_;
  int n_;
  Vector q_ref_, qd_ref_, qdd_ref_, bdd_;
};

/// e = p(q) − p(q_ref(t)) on the base axes x, y, z (m), ė = J(q) q̇ −
/// J(q_ref) q̇_ref, b the task box (Problem::task_bound).
class TipCoordinates final : public ConstrainedCoordinates {
 public:
  /// `tip`: the plant's (non-null); `problem.task_bound` set.
  TipCoordinates(const Problem& problem, const model::TipKinematics& tip, int dofs)
      : problem_(problem), tip_(tip), n_(dofs), q_ref_(dofs), qd_ref_(dofs), qdd_ref_(dofs), bdd_(3), j_(3, dofs),
        j_ref_(3, dofs) {}
  int size() const override { return 3; }
  ConstraintSpace space() const override { return ConstraintSpace::task; }
  bool error_follows_state_cubic() const override { return false; }
  void at(double t, const OdeSystem::State& x, VecRef e, VecRef ed, VecRef b, VecRef bd) override {
    problem_.reference.at(t, q_ref_, qd_ref_, qdd_ref_);
    problem_.task_bound->at(t, b, bd, bdd_);
    const Eigen::Map<const Vector> q(x.data(), n_), qd(x.data() + n_, n_);
    model::tip_error(tip_, q, qd, q_ref_, qd_ref_, e, ed, j_, j_ref_);
  }

 private:
  const Problem& problem_;
  const model::TipKinematics& tip_;
  int n_;
  Vector q_ref_, qd_ref_, qdd_ref_, bdd_;
  Matrix j_, j_ref_;
};

}  // namespace elbench::sim
