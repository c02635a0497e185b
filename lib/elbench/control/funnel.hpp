// Funnel control for relative degree two, one funnel per derivative: the
// structure of Berger, Lê & Reis, Automatica 87, 2018, and Berger, Ilchmann
// & Ryan, Math. Control Signals Syst. 33, 2021. Model-free.
// elbench's extension, not the published theorem: the funnels are applied
// joint by joint. The published MIMO results use a norm funnel ‖e‖ < ψ,
// which the paper's start cannot meet (Σ(e_i(0)/b_i(0))² = 1.51 > 1).
#pragma once

#include <cmath>

#include "elbench/control/controller_types.hpp"
#include "elbench/control/precondition.hpp"

namespace elbench::control {

/// Gains, validated once, per joint: gain g (N·m·s/rad), psi0 and psi_inf
/// (rad/s), lambda (1/s ≥ 0).
struct FunnelGains {
  FunnelGains(ParameterReader& g, int n);
  Vector gain, psi0, psi_inf, lambda;
};

/// r = e/b, w = ė + e/(1 − r²) (the first funnel, gain 1/(1 − r²));
/// ψ = (ψ0 − ψ∞) e^(−λ t) + ψ∞, s = w/ψ, τ = −g w/(1 − s²).
/// Domain |r| < 1 (position bound) and |s| < 1 (derivative funnel).
template <int N>
class Funnel final : public Controller {
 public:
  Funnel(const FunnelGains& g, const ControllerContext& ctx)
      : n_(ctx.dofs), gain_(g.gain), psi0_(g.psi0), psi_inf_(g.psi_inf), lambda_(g.lambda) {}

  std::string type() const override { return "funnel"; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }

  /// Both funnels at t = 0: |e(0)| < b(0) and |w(0)| < ψ0.
  std::optional<Infeasibility> check_initial(const ControlInput& in0) const override {
    if (auto broken_bound = initial_inside_bound(in0)) return broken_bound;
    const LocalVec<N> w = first_funnel(in0).cwiseAbs();
    for (int i = 0; i < n_; ++i) {
      if (!(w[i] < psi0_[i])) return Infeasibility{i, broken("|w(0)|", w[i], "psi0", psi0_[i], "rad/s", "derivative funnel")};
    }
    return std::nullopt;
  }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    if (!inside_bound(sized<N>(in.q) - sized<N>(in.q_ref), sized<N>(in.b))) return ControlStatus::outside_position_bound;
    const LocalVec<N> w = first_funnel(in);
    const LocalVec<N> psi = ((psi0_ - psi_inf_).array() * (-lambda_.array() * in.t).exp() + psi_inf_.array()).matrix();
    const LocalVec<N> s = (w.array() / psi.array()).matrix();
    if ((s.array().abs() >= 1.0).any()) return ControlStatus::outside_derivative_funnel;
    sized<N>(tau) = -(gain_.array() * w.array() / (1.0 - s.array().square())).matrix();
    return ControlStatus::ok;
  }

 private:
  /// w = ė + e/(1 − r²), r = e/b (inside the bound).
  static LocalVec<N> first_funnel(const ControlInput& in) {
    const LocalVec<N> e = sized<N>(in.q) - sized<N>(in.q_ref);
    const auto r = e.array() / sized<N>(in.b).array();
    return sized<N>(in.qd) - sized<N>(in.qd_ref) + (e.array() / (1.0 - r.square())).matrix();
  }

  int n_;
  LocalVec<N> gain_, psi0_, psi_inf_, lambda_;
};

inline FunnelGains::FunnelGains(ParameterReader& g, int n)
    : gain(g.per_joint("gain", n, 1.0, Rule::positive)),
      psi0(g.per_joint("psi0", n, 100.0, Rule::positive)),
      psi_inf(g.per_joint("psi_inf", n, 1.0, Rule::positive)),
      lambda(g.per_joint("lambda", n, 1.0, Rule::nonnegative)) {}

/// The registry entry "funnel".
inline ControllerType funnel_type() {
  return {"funnel", "funnel control, relative degree two, per joint (elbench's extension of Berger et al. 2018)", false,
          PayloadKnowledge::Kind::none, [](ParameterReader& g, const ControllerContext& ctx) {
            return make_sized<Funnel>(FunnelGains(g, ctx.dofs), ctx);
          },
          {{"gain", 1, 0.1, 100, true, true}, {"lambda", 1, 0.1, 100, true, true}}};
}

}  // namespace elbench::control
