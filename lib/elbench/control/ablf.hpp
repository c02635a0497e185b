// Adaptive time-varying barrier-Lyapunov-function control, "ABLF-type" after
// Liu et al. 2020: log-BLF backstepping with the time-varying bound (gain k̄
// after Tee, Ren & Ge 2011) and an adaptive robust term for an uncertainty
// bounded by an unknown constant. The original equations were not available.
#pragma once

#include <cmath>

#include "elbench/control/controller_types.hpp"
#include "elbench/control/precondition.hpp"

namespace elbench::control {

/// Gains, validated once: k1, k2 per joint (> 0); beta, gamma, sigma (> 0);
/// K0 (K̂(0) ≥ 0); boundary_layer ϖ (> 0).
struct AblfGains {
  AblfGains(ParameterReader& g, int n);
  Vector k1, k2;
  double beta, gamma, sigma, k0, boundary_layer;
};

/// k̄_i = sqrt((ḃ_i/b_i)² + β); z = ė + (k1 + k̄) e;
/// τ_i = −k2_i z_i − e_i/(b_i² − e_i²) − K̂ unit_ϖ(z)_i; K̂̇ = γ ‖z‖ − σ K̂.
template <int N>
class Ablf final : public Controller {
 public:
  Ablf(const AblfGains& g, const ControllerContext& ctx) : n_(ctx.dofs), k1_(g.k1), k2_(g.k2), g_(g) {}

  std::string type() const override { return "ablf"; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return 1; }
  Vector z0() const override { return Vector::Constant(1, g_.k0); }

  /// Its guarantee needs a start inside the bound.
  std::optional<Infeasibility> check_initial(const ControlInput& in0) const override {
    return initial_inside_bound(in0);
  }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef zh, VecRef tau, VecRef z_rate) const override {
    const LocalVec<N> e = sized<N>(in.q) - sized<N>(in.q_ref);
    const LocalVec<N> ed = sized<N>(in.qd) - sized<N>(in.qd_ref);
    const auto b = sized<N>(in.b);
    if (!inside_bound(e, b)) return ControlStatus::outside_position_bound;
    const LocalVec<N> kbar = ((sized<N>(in.bd).array() / b.array()).square() + g_.beta).sqrt().matrix();
    const LocalVec<N> z = ed + ((k1_ + kbar).array() * e.array()).matrix();
    const LocalVec<N> barrier = (e.array() / (b.array().square() - e.array().square())).matrix();
    sized<N>(tau) = -(k2_.array() * z.array()).matrix() - barrier - zh[0] * unit_with_boundary_layer(z, g_.boundary_layer);
    z_rate[0] = g_.gamma * z.norm() - g_.sigma * zh[0];
    return ControlStatus::ok;
  }

 private:
  int n_;
  LocalVec<N> k1_, k2_;
  AblfGains g_;
};

inline AblfGains::AblfGains(ParameterReader& g, int n)
    : k1(g.per_joint("k1", n, 1.2, Rule::positive)),
      k2(g.per_joint("k2", n, 4.0, Rule::positive)),
      beta(g.scalar("beta", 1e-3, Rule::positive)),
      gamma(g.scalar("gamma", 5.0, Rule::positive)),
      sigma(g.scalar("sigma", 0.1, Rule::positive)),
      k0(g.scalar("K0", 0.1, Rule::nonnegative)),
      boundary_layer(g.scalar("boundary_layer", 0.05, Rule::positive)) {}

/// The registry entry "ablf".
inline ControllerType ablf_type() {
  return {"ablf", "adaptive time-varying BLF, ABLF-type after Liu et al. 2020", false, PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) { return make_sized<Ablf>(AblfGains(g, ctx.dofs), ctx); },
          {{"k1", 1.2, 0.1, 200, true, true}, {"k2", 4, 0.4, 400, true, true}, {"gamma", 5, 0.5, 500, true, false}}};
}

}  // namespace elbench::control
