// The exponential-CBF filter of `cbf` as the QP it stands for, with the
// actuators' torque box: the CBF-QP of Ames et al., IEEE TAC 62(8), 2017
// and ECC 2019 ("Control barrier functions: theory and applications"),
// with one slack per joint that relaxes its two barriers when the box and
// the barriers cannot all hold. Its model is payload-free by default.
#pragma once

#include "elbench/base/thread_scratch.hpp"
#include "elbench/control/relaxing_controller.hpp"
#include "elbench/control/cbf.hpp"
#include "elbench/qp/dense_qp.hpp"

namespace elbench::control {

/// cbf's gains plus τmax (N·m per joint, default the plant's torque limit
/// or its description's effort) and the slack's weight ρ.
struct CbfQpGains {
  CbfQpGains(ParameterReader& g, const ControllerContext& ctx);
  CbfGains barrier;
  Vector tau_max;
  double slack_weight;
};

/// The QPs of a thread, sized for n joints: the law object serves every run
/// at once, its solvers' scratch cannot. Built once per thread and size.
struct CbfQpWorkspace {
  explicit CbfQpWorkspace(int n);
  qp::DenseQp hard;         // x = u: the barriers and the box, no slack
  Eigen::MatrixXd c_hard;   // its rows of C x ≥ d
  Eigen::VectorXd g_hard, d_hard;
  qp::DenseQp soft;         // x = (u, √ρ δ): the barriers relaxed
  Eigen::MatrixXd c_soft;
  Eigen::VectorXd g_soft, d_soft;
  static CbfQpWorkspace& of_this_thread(int n);
};

/// With cbf's window [l, r] and nominal u_nom (cbf.hpp), u (rad/s²) solves
///   minimise    Σ (uᵢ − u_nom,ᵢ)²
///   subject to  lᵢ ≤ uᵢ ≤ rᵢ,  −τmax ≤ M̂ u + ĥ ≤ τmax
/// (ĥ = Ĉ q̇ + Ĝ + F̂, the model's inverse dynamics at q̈ = 0), and
/// τ = M̂ u + ĥ. Where the barriers and the box cannot all hold, that QP
/// is infeasible and x = (u, δ) solves instead the relaxed one
///   minimise    Σ (uᵢ − u_nom,ᵢ)² + ρ Σ δᵢ²
///   subject to  lᵢ − δᵢ ≤ uᵢ ≤ rᵢ + δᵢ,  δᵢ ≥ 0,  −τmax ≤ M̂ u + ĥ ≤ τmax,
/// strictly convex and always feasible (any τ in the box gives a u, and δ
/// large enough keeps the barriers). Why two: a quadratic penalty is not
/// exact: one QP with ρδ² would relax a binding barrier by (l − u_nom)/(1 + ρ)
/// even where the box leaves room, so δ would be nonzero whenever the
/// filter acts; the slack is meant for "both cannot hold" only. With a box
/// never met, u is cbf's clip. The barrier guarantee holds while δ = 0.
/// The relaxed QP works on δ' = √ρ δ, so both Hessians are 2 I whatever ρ
/// is (factored once per thread). A solve past its step limit is the law's
/// end (unsolved_qp). Cold starts: a warm start would carry a thread's
/// history from one run into the next, and results must not depend on the
/// thread count.
template <int N>
class CbfQp final : public RelaxingController {
 public:
  CbfQp(const CbfQpGains& g, const ControllerContext& ctx)
      : g_(g), kp_(g.barrier.kp), kd_(g.barrier.kd), tau_max_(g.tau_max), model_(ctx.model), payload_(ctx.payload) {}

  std::string type() const override { return "cbf_qp"; }
  int dofs() const override { return model_->dofs(); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }

  /// cbf's preconditions of the barrier guarantee (the slack may relax the
  /// barriers later, when the torque box leaves no other way).
  std::optional<Infeasibility> check_initial(const ControlInput& in0) const override {
    return cbf_initial_check(g_.barrier, in0);
  }

  /// δ's unit: the barriers' accelerations.
  std::string relaxation_unit() const override { return "rad/s²"; }

  ControlStatus evaluate_relaxed(const ControlInput& in, ConstVecRef, VecRef tau, VecRef, double& slack) const override {
    slack = 0.0;
    const int n = dofs();
    LocalVec<N> nominal, lower, upper;
    cbf_window<N>(g_.barrier, kp_, kd_, in, nominal, lower, upper);
    const double payload = payload_.at(in.t);
    LocalMat<N> m(n, n);
    model_->mass_matrix(in.q, payload, m);
    const LocalVec<N> rest = LocalVec<N>::Zero(n);
    LocalVec<N> bias(n);
    model_->inverse_dynamics(in.q, in.qd, rest, payload, bias);

    CbfQpWorkspace& w = CbfQpWorkspace::of_this_thread(n);
    w.g_hard = -2.0 * nominal;
    w.d_hard.head(n) = lower;  // uᵢ ≥ lᵢ
    w.d_hard.segment(n, n) = -upper;  // −uᵢ ≥ −rᵢ
    set_torque_box_rows(m, bias, tau_max_, w.c_hard, w.d_hard, 2 * n);
    const qp::QpStatus hard = w.hard.solve(w.g_hard, w.c_hard, w.d_hard);
    if (hard == qp::QpStatus::iteration_limit) return ControlStatus::unsolved_qp;
    const bool relaxed = hard == qp::QpStatus::infeasible;
    if (relaxed) {
      const double slack_gain = 1.0 / std::sqrt(g_.slack_weight);  // δ = δ'/√ρ
      w.g_soft.head(n) = w.g_hard;
      for (int i = 0; i < n; ++i) {
        w.c_soft(i, n + i) = slack_gain;  // uᵢ + δᵢ ≥ lᵢ
        w.c_soft(n + i, n + i) = slack_gain;  // −uᵢ + δᵢ ≥ −rᵢ
      }
      w.d_soft.head(2 * n) = w.d_hard.head(2 * n);
      w.c_soft.block(3 * n, 0, 2 * n, n) = w.c_hard.bottomRows(2 * n);
      w.d_soft.tail(2 * n) = w.d_hard.tail(2 * n);
      if (w.soft.solve(w.g_soft, w.c_soft, w.d_soft) != qp::QpStatus::optimal) return ControlStatus::unsolved_qp;
    }
    LocalVec<N> u(n);
    if (relaxed) {
      u = w.soft.x().head(n);
      slack = w.soft.x().tail(n).maxCoeff() / std::sqrt(g_.slack_weight);  // δ = δ'/√ρ
    } else {
      u = w.hard.x();
    }
    LocalVec<N> torque = m * u + bias;
    // The QP keeps the box to its rounding (~1e-12 of the terms): removed
    // here, so the command never leaves it. Nothing larger reaches this.
    torque = torque.cwiseMax(-tau_max_).cwiseMin(tau_max_);
    tau = torque;
    return ControlStatus::ok;
  }

 private:
  CbfQpGains g_;
  LocalVec<N> kp_, kd_, tau_max_;
  std::shared_ptr<const model::Plant> model_;
  PayloadKnowledge payload_;
};

inline CbfQpGains::CbfQpGains(ParameterReader& g, const ControllerContext& ctx)
    : barrier(g, ctx.dofs),
      tau_max(g.per_joint_or("tau_max", ctx.dofs, ctx.torque_limit,
                             "the plant's torque_limit, else its description's effort limits", Rule::positive)),
      slack_weight(g.scalar("slack_weight", 1e4, Rule::positive)) {}

inline CbfQpWorkspace::CbfQpWorkspace(int n)
    : hard(n, 4 * n), c_hard(Eigen::MatrixXd::Zero(4 * n, n)), g_hard(n), d_hard(4 * n),
      soft(2 * n, 5 * n), c_soft(Eigen::MatrixXd::Zero(5 * n, 2 * n)), g_soft(Eigen::VectorXd::Zero(2 * n)),
      d_soft(Eigen::VectorXd::Zero(5 * n)) {
  hard.set_hessian(2.0 * Eigen::MatrixXd::Identity(n, n));
  soft.set_hessian(2.0 * Eigen::MatrixXd::Identity(2 * n, 2 * n));
  for (int i = 0; i < n; ++i) {
    c_hard(i, i) = c_soft(i, i) = 1.0;
    c_hard(n + i, i) = c_soft(n + i, i) = -1.0;
    c_soft(2 * n + i, n + i) = 1.0;  // δᵢ ≥ 0 (its d stays 0)
  }
}

inline CbfQpWorkspace& CbfQpWorkspace::of_this_thread(int n) {
  return thread_scratch<CbfQpWorkspace>(static_cast<std::size_t>(n), [n] { return CbfQpWorkspace(n); });
}

/// The registry entry "cbf_qp" (by default its model knows no payload).
inline ControllerType cbf_qp_type() {
  return {"cbf_qp", "exponential-CBF safety filter as a QP with the torque box and a slack (Ames et al. 2017, 2019)",
          true, PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) { return make_sized<CbfQp>(CbfQpGains(g, ctx), ctx); },
          {{"Kp", 25, 2.5, 2500, true, true}, {"Kd", 10, 1, 1000, true, true}}};
}

}  // namespace elbench::control
