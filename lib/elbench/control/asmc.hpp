// Adaptive sliding-mode control, "ASMC-type" after Shao et al. 2021: the
// standard leakage-type law its abstract describes (the original equations
// were not available; see docs/controllers.md). Knows nothing of b(t).
#pragma once

#include "elbench/control/controller_types.hpp"

namespace elbench::control {

/// Gains, validated once: lambda, K per joint (> 0); gamma, sigma (> 0);
/// K0 (K̂(0) ≥ 0); boundary_layer ϖ (> 0).
struct AsmcGains {
  AsmcGains(ParameterReader& g, int n);
  Vector lambda, k;
  double gamma, sigma, k0, boundary_layer;
};

/// s = ė + λ e; τ = −K s − K̂ unit_ϖ(s); K̂̇ = γ ‖s‖ − σ K̂.
template <int N>
class Asmc final : public Controller {
 public:
  Asmc(const AsmcGains& g, const ControllerContext& ctx) : n_(ctx.dofs), lambda_(g.lambda), k_(g.k), g_(g) {}

  std::string type() const override { return "asmc"; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return 1; }
  Vector z0() const override { return Vector::Constant(1, g_.k0); }

  /// None: its uniform ultimate boundedness holds from any initial state
  /// (and it makes no claim about b(t)).
  std::optional<Infeasibility> check_initial(const ControlInput&) const override { return std::nullopt; }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef z, VecRef tau, VecRef z_rate) const override {
    const LocalVec<N> e = sized<N>(in.q) - sized<N>(in.q_ref);
    const LocalVec<N> s = sized<N>(in.qd) - sized<N>(in.qd_ref) + (lambda_.array() * e.array()).matrix();
    sized<N>(tau) = -(k_.array() * s.array()).matrix() - z[0] * unit_with_boundary_layer(s, g_.boundary_layer);
    z_rate[0] = g_.gamma * s.norm() - g_.sigma * z[0];
    return ControlStatus::ok;
  }

 private:
  int n_;
  LocalVec<N> lambda_, k_;
  AsmcGains g_;
};

inline AsmcGains::AsmcGains(ParameterReader& g, int n)
    : lambda(g.per_joint("lambda", n, 1.2, Rule::positive)),
      k(g.per_joint("K", n, 4.0, Rule::positive)),
      gamma(g.scalar("gamma", 5.0, Rule::positive)),
      sigma(g.scalar("sigma", 0.1, Rule::positive)),
      k0(g.scalar("K0", 0.1, Rule::nonnegative)),
      boundary_layer(g.scalar("boundary_layer", 0.05, Rule::positive)) {}

/// The registry entry "asmc".
inline ControllerType asmc_type() {
  return {"asmc", "adaptive sliding mode, ASMC-type after Shao et al. 2021", false, PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) { return make_sized<Asmc>(AsmcGains(g, ctx.dofs), ctx); },
          {{"lambda", 1.2, 0.1, 200, true, true}, {"K", 4, 0.4, 400, true, true}, {"gamma", 5, 0.5, 500, true, false}}};
}

}  // namespace elbench::control
