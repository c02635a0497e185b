// Prescribed performance control, low-complexity form: after Bechlioulis &
// Rovithakis, Automatica 50(4), 2014 (approximation-free PPC), in the
// joint-space robot form of Karayiannidis & Doulgeri, Robotics and
// Autonomous Systems 60(2), 2012. Model-free. elbench's definition
// (docs/baselines.md): the position funnel is the paper's b(t);
// the velocity funnel ρv(t) and all gains are elbench's choices.
#pragma once

#include <cmath>

#include "elbench/control/controller_types.hpp"
#include "elbench/control/precondition.hpp"

namespace elbench::control {

/// Gains, validated once, per joint: k1 (1/s), k2 (N·m), rho_v0 and
/// rho_vinf (rad/s), l_v (1/s ≥ 0).
struct PpcGains {
  PpcGains(ParameterReader& g, int n);
  Vector k1, k2, rho_v0, rho_vinf, l_v;
};

/// ξ1 = e/b, ε1 = ln((1 + ξ1)/(1 − ξ1)), α = q̇_d − k1 ε1;
/// ρv = (ρv0 − ρv∞) e^(−lv t) + ρv∞, ξ2 = (q̇ − α)/ρv, τ = −k2 ln((1 + ξ2)/(1 − ξ2)).
/// Domain |ξ1| < 1 (position bound) and |ξ2| < 1 (velocity funnel).
template <int N>
class Ppc final : public Controller {
 public:
  Ppc(const PpcGains& g, const ControllerContext& ctx)
      : n_(ctx.dofs), k1_(g.k1), k2_(g.k2), rho_v0_(g.rho_v0), rho_vinf_(g.rho_vinf), l_v_(g.l_v) {}

  std::string type() const override { return "ppc"; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }

  /// Both funnels at t = 0: |e(0)| < b(0) and |q̇(0) − α(0)| < ρv0.
  std::optional<Infeasibility> check_initial(const ControlInput& in0) const override {
    if (auto broken_bound = initial_inside_bound(in0)) return broken_bound;
    const LocalVec<N> gap = (sized<N>(in0.qd) - virtual_velocity(in0)).cwiseAbs();
    for (int i = 0; i < n_; ++i) {
      if (!(gap[i] < rho_v0_[i])) {
        return Infeasibility{i, broken("|q̇(0) − α(0)|", gap[i], "rho_v0", rho_v0_[i], "rad/s", "velocity funnel")};
      }
    }
    return std::nullopt;
  }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    if (!inside_bound(sized<N>(in.q) - sized<N>(in.q_ref), sized<N>(in.b))) return ControlStatus::outside_position_bound;
    const LocalVec<N> rho_v = ((rho_v0_ - rho_vinf_).array() * (-l_v_.array() * in.t).exp() + rho_vinf_.array()).matrix();
    const LocalVec<N> xi2 = ((sized<N>(in.qd) - virtual_velocity(in)).array() / rho_v.array()).matrix();
    if ((xi2.array().abs() >= 1.0).any()) return ControlStatus::outside_velocity_funnel;
    sized<N>(tau) = -(k2_.array() * log_ratio(xi2).array()).matrix();
    return ControlStatus::ok;
  }

 private:
  /// ln((1 + x)/(1 − x)) = 2 atanh(x), the PPC transformation, for |x| < 1.
  static LocalVec<N> log_ratio(const LocalVec<N>& x) { return (2.0 * x.array().atanh()).matrix(); }

  /// α = q̇_d − k1 ε1 (ξ1 = e/b inside the bound).
  LocalVec<N> virtual_velocity(const ControlInput& in) const {
    const LocalVec<N> xi1 = ((sized<N>(in.q) - sized<N>(in.q_ref)).array() / sized<N>(in.b).array()).matrix();
    return sized<N>(in.qd_ref) - (k1_.array() * log_ratio(xi1).array()).matrix();
  }

  int n_;
  LocalVec<N> k1_, k2_, rho_v0_, rho_vinf_, l_v_;
};

inline PpcGains::PpcGains(ParameterReader& g, int n)
    : k1(g.per_joint("k1", n, 1.0, Rule::positive)),
      k2(g.per_joint("k2", n, 100.0, Rule::positive)),
      rho_v0(g.per_joint("rho_v0", n, 20.0, Rule::positive)),
      rho_vinf(g.per_joint("rho_vinf", n, 1.0, Rule::positive)),
      l_v(g.per_joint("l_v", n, 0.5, Rule::nonnegative)) {}

/// The registry entry "ppc".
inline ControllerType ppc_type() {
  return {"ppc", "prescribed performance, low-complexity form after Bechlioulis & Rovithakis 2014", false,
          PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) { return make_sized<Ppc>(PpcGains(g, ctx.dofs), ctx); },
          {{"k1", 1, 0.1, 100, true, true}, {"k2", 100, 10, 10000, true, true}}};
}

}  // namespace elbench::control
