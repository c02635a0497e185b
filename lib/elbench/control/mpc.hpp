// Tracking MPC on the feedback-linearised error dynamics (elbench's
// formulation, docs/controllers.md): the payload-free model turns the arm
// into one double integrator per joint, ë = w, and each tick a QP plans w
// over a horizon of N steps of Δ with the time-varying bound as state
// constraints and the actuators' box on the torque it applies; it holds
// that torque over its own period. Solved by qp/dense_qp.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "elbench/base/thread_scratch.hpp"
#include "elbench/control/relaxing_controller.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/control/precondition.hpp"
#include "elbench/qp/dense_qp.hpp"

namespace elbench::control {

/// The longest horizon N (steps) a scenario may ask for.
inline constexpr int kMaxHorizon = 50;

/// N (whole, 1 to kMaxHorizon), Δ (s) and the period (s) > 0; Q (1/rad²), Qd
/// (s²/rad²), R (s⁴/rad²) per joint > 0; τmax as cbf_qp; ρ > 0.
struct MpcGains {
  MpcGains(ParameterReader& g, const ControllerContext& ctx);
  int horizon;
  double step, period;
  Vector q, qd, r, tau_max;
  double slack_weight;
};

/// The plan's matrices, built once per law: per joint the predicted errors
/// are e = f_e + S_e w and ė = f_v + S_v w over k = 1…N, with
/// S_e(k, j) = (k − j − ½)Δ², S_v(k, j) = Δ (j < k) for w held over each step,
/// so the cost Σ Q e_k² + Qd ė_k² + R w_k² has the constant Hessian
/// H_i = 2 (Q S_eᵀS_e + Qd S_vᵀS_v + R I).
struct MpcPlan {
  MpcPlan(const MpcGains& g, int n);
  int n, horizon;
  Matrix s_e, s_v;  // N × N, the same for every joint
  Matrix hessian;   // nN × nN, block diagonal, joint-major variables w_(i,k)
  std::uint64_t id;  // unique per plan: which Hessian a thread's solver holds
};

/// A thread's QPs for one plan at a time: the law object serves every run at
/// once; a thread refactors only when it moves to another plan.
struct MpcWorkspace {
  MpcWorkspace(int n, int horizon);
  qp::DenseQp hard, soft;  // without and with one slack per joint on the bound rows
  Matrix c_hard, c_soft;
  Vector g_hard, g_soft, d_hard, d_soft;
  std::uint64_t plan = 0;
  static MpcWorkspace& of_this_thread(int n, int horizon);
};

/// Each tick, with e = q − q_d, ė = q̇ − q̇_d and b̂_k = b + kΔ ḃ + ½(kΔ)² b̈
/// (the bound's Taylor prediction, above eq. 2's bound for a decaying one):
///   minimise    Σ_i Σ_k Q_i e_ik² + Qd_i ė_ik² + R_i w_ik²
///   subject to  −b̂_ik ≤ e_ik ≤ b̂_ik  (k = 1…N),
///               −τmax ≤ M̂(q)(q̈_d + w_0) + ĥ(q, q̇) ≤ τmax  (the torque it applies),
/// and τ = M̂(q)(q̈_d + w_0) + ĥ. Where that is infeasible (the bound cannot
/// be kept within the box), the bound rows get one slack σ_i ≥ 0 per joint
/// with + ρ Σ σ_i² (as cbf_qp: only then). The joints couple only through
/// the torque box; later steps' torques are not predicted (the frozen
/// model would not know them), so only the applied one is boxed. A QP past
/// its step limit ends the run (unsolved_qp).
template <int N>
class Mpc final : public RelaxingController {
 public:
  Mpc(const MpcGains& g, const ControllerContext& ctx)
      : g_(g), plan_(std::make_shared<const MpcPlan>(g, ctx.dofs)), tau_max_(g.tau_max), model_(ctx.model),
        payload_(ctx.payload) {}

  std::string type() const override { return "mpc"; }
  int dofs() const override { return model_->dofs(); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }
  double hold_period() const override { return g_.period; }

  /// Inside the bound at t = 0 (else the plan's first constraints fail).
  std::optional<Infeasibility> check_initial(const ControlInput& in0) const override {
    return initial_inside_bound(in0);
  }

  /// σ's unit: the predicted errors' (the bound rows').
  std::string relaxation_unit() const override { return "rad"; }

  ControlStatus evaluate_relaxed(const ControlInput& in, ConstVecRef, VecRef tau, VecRef, double& slack) const override {
    slack = 0.0;
    const int n = dofs(), h = plan_->horizon, v = n * h;
    MpcWorkspace& w = MpcWorkspace::of_this_thread(n, h);
    if (w.plan != plan_->id) {  // this thread's first tick of this law (allocates, once)
      w.hard.set_hessian(plan_->hessian);
      w.soft.set_hessian(soft_hessian());
      // The bound rows' S_e blocks: constant for the plan.
      w.c_hard.topRows(2 * v).setZero();
      for (int i = 0; i < n; ++i) {
        w.c_hard.block(i * h, i * h, h, h) = plan_->s_e;
        w.c_hard.block(v + i * h, i * h, h, h) = -plan_->s_e;
      }
      w.plan = plan_->id;
    }
    const double payload = payload_.at(in.t);
    LocalMat<N> m(n, n);
    model_->mass_matrix(in.q, payload, m);
    const LocalVec<N> rest = LocalVec<N>::Zero(n);
    LocalVec<N> bias(n);
    model_->inverse_dynamics(in.q, in.qd, rest, payload, bias);
    const LocalVec<N> qdd_ref = sized<N>(in.qdd_ref);
    const LocalVec<N> feedforward = m * qdd_ref + bias;  // τ at w_0 = 0

    // Rows: [e_k ≥ −b̂ − …] (v), [−e_k ≥ −b̂ + …] (v), torque box (2n).
    for (int i = 0; i < n; ++i) {
      const double e0 = in.q[i] - in.q_ref[i], ed0 = in.qd[i] - in.qd_ref[i];
      for (int k = 1; k <= h; ++k) {
        const double tk = k * g_.step;
        const double free_e = e0 + tk * ed0;
        const double bound = in.b[i] + tk * in.bd[i] + 0.5 * tk * tk * in.bdd[i];
        const int row = i * h + (k - 1);
        w.d_hard[row] = -bound - free_e;       //  S_e w ≥ −b̂ − f_e
        w.d_hard[v + row] = -bound + free_e;   // −S_e w ≥ −b̂ + f_e
      }
      // g_i = 2 (Q S_eᵀ f_e + Qd S_vᵀ f_v), f_e(k) = e0 + kΔ ė0, f_v(k) = ė0.
      for (int j = 0; j < h; ++j) {
        double ge = 0.0, gv = 0.0;
        for (int k = j + 1; k <= h; ++k) {
          ge += plan_->s_e(k - 1, j) * (e0 + k * g_.step * ed0);
          gv += plan_->s_v(k - 1, j) * ed0;
        }
        w.g_hard[i * h + j] = 2.0 * (g_.q[i] * ge + g_.qd[i] * gv);
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        w.c_hard(2 * v + i, j * h) = m(i, j);       //  M̂ w_0 ≥ −τmax − τ_ff
        w.c_hard(2 * v + n + i, j * h) = -m(i, j);  // −M̂ w_0 ≥ −τmax + τ_ff
      }
      w.d_hard[2 * v + i] = -tau_max_[i] - feedforward[i];
      w.d_hard[2 * v + n + i] = -tau_max_[i] + feedforward[i];
    }
    const qp::QpStatus hard = w.hard.solve(w.g_hard, w.c_hard, w.d_hard);
    if (hard == qp::QpStatus::iteration_limit) return ControlStatus::unsolved_qp;
    const bool relaxed = hard == qp::QpStatus::infeasible;
    if (relaxed) {
      w.g_soft.head(v) = w.g_hard;
      w.c_soft.topLeftCorner(2 * v + 2 * n, v) = w.c_hard;
      w.d_soft.head(2 * v + 2 * n) = w.d_hard;
      const double slack_gain = 1.0 / std::sqrt(g_.slack_weight);  // σ = σ'/√ρ
      for (int i = 0; i < n; ++i) {
        for (int k = 0; k < h; ++k) {
          w.c_soft(i * h + k, v + i) = slack_gain;
          w.c_soft(v + i * h + k, v + i) = slack_gain;
        }
      }
      if (w.soft.solve(w.g_soft, w.c_soft, w.d_soft) != qp::QpStatus::optimal) return ControlStatus::unsolved_qp;
      slack = w.soft.x().tail(n).maxCoeff() * slack_gain;
    }
    const Vector& x = relaxed ? w.soft.x() : w.hard.x();
    LocalVec<N> first(n);
    for (int i = 0; i < n; ++i) first[i] = x[i * h];
    LocalVec<N> torque = feedforward + m * first;
    // The QP keeps the box to its rounding; removed here (as cbf_qp).
    torque = torque.cwiseMax(-tau_max_).cwiseMin(tau_max_);
    tau = torque;
    return ControlStatus::ok;
  }

 private:
  /// The relaxed QP's Hessian: the plan's, and 2 I for the scaled slacks σ'.
  Matrix soft_hessian() const {
    const int v = plan_->n * plan_->horizon;
    Matrix hs = Matrix::Zero(v + plan_->n, v + plan_->n);
    hs.topLeftCorner(v, v) = plan_->hessian;
    hs.bottomRightCorner(plan_->n, plan_->n) = 2.0 * Matrix::Identity(plan_->n, plan_->n);
    return hs;
  }

  MpcGains g_;
  std::shared_ptr<const MpcPlan> plan_;
  LocalVec<N> tau_max_;
  std::shared_ptr<const model::Plant> model_;
  PayloadKnowledge payload_;
};

/// N from the gains: a whole number of steps, 1 to kMaxHorizon.
inline int horizon_steps(ParameterReader& g) {
  const double n = g.scalar("N", 10.0, Rule::positive);
  if (n != std::floor(n) || n > kMaxHorizon) {
    throw ParameterError("N", "must be a whole number of steps from 1 to " + std::to_string(kMaxHorizon) + ", got " +
                                  describe(n));
  }
  return static_cast<int>(n);
}

inline MpcGains::MpcGains(ParameterReader& g, const ControllerContext& ctx)
    : horizon(horizon_steps(g)),
      step(g.scalar("step", 0.02, Rule::positive)),
      period(g.scalar("period", 0.001, Rule::positive)),
      q(g.per_joint("Q", ctx.dofs, 1e4, Rule::positive)),
      qd(g.per_joint("Qd", ctx.dofs, 200.0, Rule::positive)),
      r(g.per_joint("R", ctx.dofs, 1.0, Rule::positive)),
      tau_max(g.per_joint_or("tau_max", ctx.dofs, ctx.torque_limit,
                             "the plant's torque_limit, else its description's effort limits", Rule::positive)),
      slack_weight(g.scalar("slack_weight", 1e4, Rule::positive)) {}

inline MpcPlan::MpcPlan(const MpcGains& g, int joints)
    : n(joints), horizon(g.horizon), s_e(Matrix::Zero(g.horizon, g.horizon)), s_v(Matrix::Zero(g.horizon, g.horizon)),
      hessian(Matrix::Zero(joints * g.horizon, joints * g.horizon)) {
  static std::atomic<std::uint64_t> next{1};
  id = next++;
  for (int k = 1; k <= horizon; ++k) {
    for (int j = 0; j < k; ++j) {
      s_e(k - 1, j) = (k - j - 0.5) * g.step * g.step;
      s_v(k - 1, j) = g.step;
    }
  }
  const Matrix ete = s_e.transpose() * s_e, vtv = s_v.transpose() * s_v;
  for (int i = 0; i < n; ++i) {
    hessian.block(i * horizon, i * horizon, horizon, horizon) =
        2.0 * (g.q[i] * ete + g.qd[i] * vtv + g.r[i] * Matrix::Identity(horizon, horizon));
  }
}

inline MpcWorkspace::MpcWorkspace(int n, int horizon)
    : hard(n * horizon, 2 * n * horizon + 2 * n),
      soft(n * horizon + n, 2 * n * horizon + 3 * n),
      c_hard(Matrix::Zero(2 * n * horizon + 2 * n, n * horizon)),
      c_soft(Matrix::Zero(2 * n * horizon + 3 * n, n * horizon + n)),
      g_hard(Vector::Zero(n * horizon)),
      g_soft(Vector::Zero(n * horizon + n)),
      d_hard(Vector::Zero(2 * n * horizon + 2 * n)),
      d_soft(Vector::Zero(2 * n * horizon + 3 * n)) {
  const int v = n * horizon;
  for (int i = 0; i < n; ++i) c_soft(2 * v + 2 * n + i, v + i) = 1.0;  // σ'_i ≥ 0 (its d stays 0)
}

inline MpcWorkspace& MpcWorkspace::of_this_thread(int n, int horizon) {
  const auto key = static_cast<std::size_t>(n * (kMaxHorizon + 1) + horizon);
  return thread_scratch<MpcWorkspace>(key, [n, horizon] { return MpcWorkspace(n, horizon); });
}

/// The registry entry "mpc" (by default its model knows no payload).
inline ControllerType mpc_type() {
  return {"mpc", "tracking MPC on the feedback-linearised error dynamics: the bound as state constraints, the torque box",
          true, PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) { return make_sized<Mpc>(MpcGains(g, ctx), ctx); },
          {{"Q", 1e4, 1e2, 1e6, true, true}, {"Qd", 200, 2, 2e4, true, true}}};
}

}  // namespace elbench::control
