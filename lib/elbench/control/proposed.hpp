// The seed paper's adaptive barrier-Lyapunov-function controller, eqs. (3)–(12):
// keeps |e_i| < b_i(t) without a model or a bound on the uncertainty.
#pragma once

#include <algorithm>
#include <array>

#include "elbench/control/controller.hpp"
#include "elbench/control/gains.hpp"

namespace elbench::control {

/// s = ė + Φ ζ e, ζ_i = 1/(b_i² − e_i²) (eqs. 3–5); χ from the bound on the
/// lumped uncertainty φ (eq. 10); τ = −Λ s − (Σ_j K̂_j χ_j) s/‖s‖ (eq. 11)
/// with the boundary layer ϖ; K̂̇_j = ‖s‖ χ_j − η_j K̂_j (eq. 12).
template <int N>
class Proposed final : public Controller<N> {
 public:
  static constexpr int kTerms = 5;  // χ_0..χ_4

  /// Gains: Phi, Lambda (per joint, > 0), K0 (K̂_j(0) ≥ 0), eta (one or five,
  /// > 0), boundary_layer ϖ (> 0). η and ϖ are not in the paper.
  explicit Proposed(GainReader& g)
      : phi_(g.per_joint<N>("Phi", 1.2, Rule::positive)),
        lambda_(g.per_joint<N>("Lambda", 4.0, Rule::positive)),
        k0_(g.scalar("K0", 0.1, Rule::nonnegative)),
        layer_(g.scalar("boundary_layer", 0.05, Rule::positive)) {
    const auto eta = g.scalar_or_list("eta", kTerms, 0.1, Rule::positive);
    std::copy(eta.begin(), eta.end(), eta_.begin());
  }

  std::string type() const override { return "proposed"; }
  int adaptive_size() const override { return kTerms; }
  AdaptiveState z0() const override { return AdaptiveState::Constant(kTerms, k0_); }
  bool has_domain() const override { return true; }

  ControlStatus evaluate(const ControlInput<N>& in, const AdaptiveState& z, ControlOutput<N>& out) const override {
    const TrackingError<N> err(in);
    if (!inside_bound<N>(err.e, in.bound.b)) return ControlStatus::outside_domain;
    const Vec<N> zeta = (in.bound.b.array().square() - err.e.array().square()).inverse().matrix();
    const Vec<N> s = err.ed + (phi_.array() * zeta.array() * err.e.array()).matrix();
    const double xi = std::sqrt(err.e.squaredNorm() + err.ed.squaredNorm());  // ‖ξ‖, ξ = [e; ė]
    const double zn = zeta.maxCoeff();  // spectral norm of diag(ζ), ζ_i > 0
    const std::array<double, kTerms> chi{1.0, xi, zn * xi, zn * zn * xi, zn * zn * xi * xi * xi};
    const double s_norm = s.norm();
    double robust_gain = 0.0;
    out.z_rate.resize(kTerms);
    for (int j = 0; j < kTerms; ++j) {
      robust_gain += z[j] * chi[j];
      out.z_rate[j] = s_norm * chi[j] - eta_[j] * z[j];
    }
    out.tau = -(lambda_.array() * s.array()).matrix() - robust_gain * s / std::max(s_norm, layer_);
    return ControlStatus::ok;
  }

 private:
  Vec<N> phi_, lambda_;
  double k0_, layer_;
  std::array<double, kTerms> eta_{};
};

}  // namespace elbench::control
