// Adaptive time-varying barrier-Lyapunov-function control, "ABLF-type" after
// Liu et al. 2020: log-BLF backstepping with the time-varying bound (gain k̄
// after Tee, Ren & Ge 2011) and an adaptive robust term for an uncertainty
// bounded by an unknown constant. The original equations were not available.
#pragma once

#include <cmath>

#include "elbench/control/controller.hpp"
#include "elbench/control/gains.hpp"

namespace elbench::control {

/// k̄_i = sqrt((ḃ_i/b_i)² + β); z = ė + (k1 + k̄) e;
/// τ_i = −k2_i z_i − e_i/(b_i² − e_i²) − K̂ unit_ϖ(z)_i; K̂̇ = γ ‖z‖ − σ K̂.
template <int N>
class Ablf final : public Controller<N> {
 public:
  explicit Ablf(GainReader& g)
      : k1_(g.per_joint<N>("k1", 1.2, Rule::positive)),
        k2_(g.per_joint<N>("k2", 4.0, Rule::positive)),
        beta_(g.scalar("beta", 1e-3, Rule::positive)),
        gamma_(g.scalar("gamma", 5.0, Rule::positive)),
        sigma_(g.scalar("sigma", 0.1, Rule::positive)),
        k0_(g.scalar("K0", 0.1, Rule::nonnegative)),
        layer_(g.scalar("boundary_layer", 0.05, Rule::positive)) {}

  std::string type() const override { return "ablf"; }
  int adaptive_size() const override { return 1; }
  AdaptiveState z0() const override { return AdaptiveState::Constant(1, k0_); }
  bool has_domain() const override { return true; }

  ControlStatus evaluate(const ControlInput<N>& in, const AdaptiveState& zh, ControlOutput<N>& out) const override {
    const TrackingError<N> err(in);
    const Vec<N>& b = in.bound.b;
    if (!inside_bound<N>(err.e, b)) return ControlStatus::outside_domain;
    const Vec<N> kbar = ((in.bound.bd.array() / b.array()).square() + beta_).sqrt().matrix();
    const Vec<N> z = err.ed + ((k1_ + kbar).array() * err.e.array()).matrix();
    const Vec<N> barrier = (err.e.array() / (b.array().square() - err.e.array().square())).matrix();
    out.tau = -(k2_.array() * z.array()).matrix() - barrier - zh[0] * unit_with_boundary_layer<N>(z, layer_);
    out.z_rate.resize(1);
    out.z_rate[0] = gamma_ * z.norm() - sigma_ * zh[0];
    return ControlStatus::ok;
  }

 private:
  Vec<N> k1_, k2_;
  double beta_, gamma_, sigma_, k0_, layer_;
};

}  // namespace elbench::control
