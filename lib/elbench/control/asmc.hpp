// Adaptive sliding-mode control, "ASMC-type" after Shao et al. 2021: the
// standard leakage-type law its abstract describes (the original equations
// were not available; see docs/controllers.md). Knows nothing of b(t).
#pragma once

#include "elbench/control/controller.hpp"
#include "elbench/control/gains.hpp"

namespace elbench::control {

/// s = ė + λ e; τ = −K s − K̂ unit_ϖ(s); K̂̇ = γ ‖s‖ − σ K̂.
template <int N>
class Asmc final : public Controller<N> {
 public:
  explicit Asmc(GainReader& g)
      : lambda_(g.per_joint<N>("lambda", 1.2, Rule::positive)),
        k_(g.per_joint<N>("K", 4.0, Rule::positive)),
        gamma_(g.scalar("gamma", 5.0, Rule::positive)),
        sigma_(g.scalar("sigma", 0.1, Rule::positive)),
        k0_(g.scalar("K0", 0.1, Rule::nonnegative)),
        layer_(g.scalar("boundary_layer", 0.05, Rule::positive)) {}

  std::string type() const override { return "asmc"; }
  int adaptive_size() const override { return 1; }
  AdaptiveState z0() const override { return AdaptiveState::Constant(1, k0_); }

  ControlStatus evaluate(const ControlInput<N>& in, const AdaptiveState& z, ControlOutput<N>& out) const override {
    const TrackingError<N> err(in);
    const Vec<N> s = err.ed + (lambda_.array() * err.e.array()).matrix();
    out.tau = -(k_.array() * s.array()).matrix() - z[0] * unit_with_boundary_layer<N>(s, layer_);
    out.z_rate.resize(1);
    out.z_rate[0] = gamma_ * s.norm() - sigma_ * z[0];
    return ControlStatus::ok;
  }

 private:
  Vec<N> lambda_, k_;
  double gamma_, sigma_, k0_, layer_;
};

}  // namespace elbench::control
