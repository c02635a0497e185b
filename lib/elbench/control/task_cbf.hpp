// An exponential-CBF safety filter on the tip's task-space box: cbf_qp's
// QP (Ames et al., IEEE TAC 62(8), 2017; Nguyen & Sreenath, ACC 2016) with
// the barriers of the tip's position, h±_k = b_k ∓ e_k, e = p(q) − p(q_d),
// on each base axis k (the scenario's `constraint: {space: task}`), and the
// actuators' torque box. Its model is payload-free by default.
#pragma once

#include <cstdio>

#include "elbench/base/thread_scratch.hpp"
#include "elbench/control/relaxing_controller.hpp"
#include "elbench/control/cbf.hpp"
#include "elbench/control/cbf_qp.hpp"
#include "elbench/model/tip_kinematics.hpp"
#include "elbench/qp/dense_qp.hpp"

namespace elbench::control {

/// cbf_qp's gains (k1, k0, the nominal's Kp, Kd, τmax, ρ) and the scenario's task box.
struct TaskCbfGains {
  TaskCbfGains(ParameterReader& g, const ControllerContext& ctx);
  CbfQpGains qp;
  ErrorBound box;  ///< b_k(t) per base axis (m)
};

/// The QPs of a thread for n joints: x = u (n), then (u, √ρ δ) with one
/// slack per axis.
struct TaskCbfWorkspace {
  explicit TaskCbfWorkspace(int n);
  qp::DenseQp hard;  // rows: 6 barriers, 2n torque box
  Eigen::MatrixXd c_hard;
  Eigen::VectorXd g_hard, d_hard;
  qp::DenseQp soft;  // rows: 6 barriers relaxed, 3 slacks ≥ 0, 2n torque box
  Eigen::MatrixXd c_soft;
  Eigen::VectorXd g_soft, d_soft;
  static TaskCbfWorkspace& of_this_thread(int n);
};

/// The tip's error e = p(q) − p(q_d), its rate ė = J q̇ − J_d q̇_d, and what
/// its second derivative is made of: p̈ − p̈_d = J u + (J̇ q̇ − p̈_d),
/// p̈_d = J_d q̈_d + J̇_d q̇_d (m, m/s, m/s²).
struct TipError {
  Eigen::Vector3d e, ed, drift;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints> j;
};

inline TipError tip_error(const model::TipKinematics& tip, const ControlInput& in) {
  const int n = static_cast<int>(in.q.size());
  TipError out;
  out.j.resize(3, n);
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints> jd(3, n);
  model::tip_error(tip, in.q, in.qd, in.q_ref, in.qd_ref, out.e, out.ed, out.j, jd);
  out.drift = tip.bias_acceleration(in.q, in.qd) - jd * in.qdd_ref - tip.bias_acceleration(in.q_ref, in.qd_ref);
  return out;
}

/// With cbf's nominal u_nom = q̈_d − Kd ė − Kp e (joint space), u (rad/s²) solves
///   minimise    Σ (uᵢ − u_nom,ᵢ)²
///   subject to  ḧ±_k + k1 ḣ±_k + k0 h±_k ≥ 0 for h±_k = b_k ∓ e_k, k = x, y, z,
///               −τmax ≤ M̂ u + ĥ ≤ τmax,
/// each barrier row linear in u through the tip's Jacobian row J_k:
///   ∓J_k u ≥ −b̈_k ± drift_k − k1 (ḃ_k ∓ ė_k) − k0 (b_k ∓ e_k);
/// and τ = M̂ u + ĥ. Where barriers and box cannot all hold, the relaxed QP
/// with one slack per axis (weight ρ), as cbf_qp's. The barriers are the
/// model's (its tip is the plant's; its dynamics payload-free): no
/// guarantee under the payload or d(t), which the comparison shows. Where
/// an axis cannot move the tip (a planar arm's z: J_z = 0), its rows read
/// 0 ≥ −(b̈ + k1 ḃ + k0 b), always met. A solve past its step limit is the
/// law's end (unsolved_qp); cold starts, as cbf_qp's.
template <int N>
class TaskCbf final : public RelaxingController {
 public:
  TaskCbf(const TaskCbfGains& g, const ControllerContext& ctx)
      : g_(g), kp_(g.qp.barrier.kp), kd_(g.qp.barrier.kd), tau_max_(g.qp.tau_max), model_(ctx.model),
        tip_(*ctx.model->tip()), payload_(ctx.payload) {}

  std::string type() const override { return "task_cbf"; }
  int dofs() const override { return model_->dofs(); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }

  /// h±(0) > 0 and ḣ±(0) + p h±(0) ≥ 0 on every axis (p the larger root of
  /// s² + k1 s + k0), and b̈ + k1 ḃ + k0 b ≥ 0 at t = 0 (its worst time).
  std::optional<Infeasibility> check_initial(const ControlInput& in0) const override {
    const TipError t = tip_error(tip_, in0);
    Vector b(3), bd(3), bdd(3);
    g_.box.at(in0.t, b, bd, bdd);
    const double p = g_.qp.barrier.pole(), k1 = g_.qp.barrier.k1, k0 = g_.qp.barrier.k0;
    for (int k = 0; k < 3; ++k) {
      char buf[200];
      if (!(bdd[k] + k1 * bd[k] + k0 * b[k] >= 0.0)) {
        std::snprintf(buf, sizeof buf, "the tip's axis %c: b̈(0) + k1 ḃ(0) + k0 b(0) < 0: no acceleration keeps both "
                      "barriers (task box)", "xyz"[k]);
        return Infeasibility{-1, buf};
      }
      for (const double sign : {1.0, -1.0}) {
        const double h = b[k] - sign * t.e[k], rate = bd[k] - sign * t.ed[k] + p * h;
        if (!(h > 0.0) || !(rate >= 0.0)) {
          std::snprintf(buf, sizeof buf, "the tip's axis %c: h(0) = %.4g m, ḣ(0) + p h(0) = %.4g m/s for h = b %s e: "
                        "outside the barrier's safe set (task box)", "xyz"[k], h, rate, sign > 0 ? "−" : "+");
          return Infeasibility{-1, buf};
        }
      }
    }
    return std::nullopt;
  }

  /// δ's unit: the tip's barrier accelerations.
  std::string relaxation_unit() const override { return "m/s²"; }

  ControlStatus evaluate_relaxed(const ControlInput& in, ConstVecRef, VecRef tau, VecRef, double& slack) const override {
    slack = 0.0;
    const int n = dofs();
    const LocalVec<N> e = sized<N>(in.q) - sized<N>(in.q_ref), ed = sized<N>(in.qd) - sized<N>(in.qd_ref);
    const LocalVec<N> nominal =
        (sized<N>(in.qdd_ref).array() - kd_.array() * ed.array() - kp_.array() * e.array()).matrix();
    const TipError t = tip_error(tip_, in);
    Eigen::Vector3d b, bd, bdd;
    g_.box.at(in.t, b, bd, bdd);
    const double payload = payload_.at(in.t);
    LocalMat<N> m(n, n);
    model_->mass_matrix(in.q, payload, m);
    const LocalVec<N> rest = LocalVec<N>::Zero(n);
    LocalVec<N> bias(n);
    model_->inverse_dynamics(in.q, in.qd, rest, payload, bias);

    const double k1 = g_.qp.barrier.k1, k0 = g_.qp.barrier.k0;
    TaskCbfWorkspace& w = TaskCbfWorkspace::of_this_thread(n);
    w.g_hard = -2.0 * nominal;
    for (int k = 0; k < 3; ++k) {
      w.c_hard.row(k) = -t.j.row(k);  // h+ = b − e
      w.d_hard[k] = -bdd[k] + t.drift[k] - k1 * (bd[k] - t.ed[k]) - k0 * (b[k] - t.e[k]);
      w.c_hard.row(3 + k) = t.j.row(k);  // h− = b + e
      w.d_hard[3 + k] = -bdd[k] - t.drift[k] - k1 * (bd[k] + t.ed[k]) - k0 * (b[k] + t.e[k]);
    }
    set_torque_box_rows(m, bias, tau_max_, w.c_hard, w.d_hard, 6);
    const qp::QpStatus hard = w.hard.solve(w.g_hard, w.c_hard, w.d_hard);
    if (hard == qp::QpStatus::iteration_limit) return ControlStatus::unsolved_qp;
    LocalVec<N> u(n);
    if (hard == qp::QpStatus::infeasible) {
      const double slack_gain = 1.0 / std::sqrt(g_.qp.slack_weight);  // δ = δ'/√ρ
      w.g_soft.head(n) = w.g_hard;
      w.c_soft.block(0, 0, 6, n) = w.c_hard.topRows(6);
      for (int k = 0; k < 3; ++k) w.c_soft(k, n + k) = w.c_soft(3 + k, n + k) = slack_gain;
      w.d_soft.head(6) = w.d_hard.head(6);
      w.c_soft.block(9, 0, 2 * n, n) = w.c_hard.bottomRows(2 * n);
      w.d_soft.tail(2 * n) = w.d_hard.tail(2 * n);
      if (w.soft.solve(w.g_soft, w.c_soft, w.d_soft) != qp::QpStatus::optimal) return ControlStatus::unsolved_qp;
      u = w.soft.x().head(n);
      slack = w.soft.x().tail(3).maxCoeff() * slack_gain;
    } else {
      u = w.hard.x();
    }
    // The QP keeps the box to its rounding: removed here, as cbf_qp does.
    tau = (m * u + bias).cwiseMax(-tau_max_).cwiseMin(tau_max_);
    return ControlStatus::ok;
  }

 private:
  TaskCbfGains g_;
  LocalVec<N> kp_, kd_, tau_max_;
  std::shared_ptr<const model::Plant> model_;
  const model::TipKinematics& tip_;  // the model's, which it keeps alive
  PayloadKnowledge payload_;
};

/// `ctx`, once it has what task_cbf needs: a task box and the model's tip
/// (said before any gain is read: without a box no gain would help).
inline const ControllerContext& with_task_box(const ControllerContext& ctx) {
  if (!ctx.task_bound) {
    throw ParameterError("type", "task_cbf keeps the tip in a task-space box: the scenario needs one "
                                 "(constraint: {space: task, ...}, docs/scenario.md)");
  }
  if (!ctx.model->tip()) throw ParameterError("type", "task_cbf needs the plant's tip; this plant has none");
  return ctx;
}

inline TaskCbfGains::TaskCbfGains(ParameterReader& g, const ControllerContext& ctx)
    : qp(g, with_task_box(ctx)), box(*ctx.task_bound) {}

inline TaskCbfWorkspace::TaskCbfWorkspace(int n)
    : hard(n, 6 + 2 * n), c_hard(Eigen::MatrixXd::Zero(6 + 2 * n, n)), g_hard(n), d_hard(6 + 2 * n),
      soft(n + 3, 9 + 2 * n), c_soft(Eigen::MatrixXd::Zero(9 + 2 * n, n + 3)), g_soft(Eigen::VectorXd::Zero(n + 3)),
      d_soft(Eigen::VectorXd::Zero(9 + 2 * n)) {
  hard.set_hessian(2.0 * Eigen::MatrixXd::Identity(n, n));
  soft.set_hessian(2.0 * Eigen::MatrixXd::Identity(n + 3, n + 3));
  for (int k = 0; k < 3; ++k) c_soft(6 + k, n + k) = 1.0;  // δ_k ≥ 0 (its d stays 0)
}

inline TaskCbfWorkspace& TaskCbfWorkspace::of_this_thread(int n) {
  return thread_scratch<TaskCbfWorkspace>(static_cast<std::size_t>(n), [n] { return TaskCbfWorkspace(n); });
}

/// The registry entry "task_cbf" (by default its model knows no payload).
inline ControllerType task_cbf_type() {
  return {"task_cbf", "exponential-CBF safety filter on the tip's task-space box, a QP with the torque box",
          true, PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) { return make_sized<TaskCbf>(TaskCbfGains(g, ctx), ctx); },
          {{"Kp", 25, 2.5, 2500, true, true}, {"Kd", 10, 1, 1000, true, true}}};
}

}  // namespace elbench::control
