// The seed paper's adaptive barrier-Lyapunov-function controller, eqs. (3)–(12):
// keeps |e_i| < b_i(t) without a model or a bound on the uncertainty.
#pragma once

#include <array>
#include <cmath>

#include "elbench/control/controller_types.hpp"
#include "elbench/control/precondition.hpp"

namespace elbench::control {

/// Gains, validated once: Phi, Lambda (per joint, > 0), K0 (K̂_j(0) ≥ 0),
/// eta (one or five, > 0), boundary_layer ϖ (> 0). η and ϖ are not in the paper.
struct ProposedGains {
  static constexpr int kTerms = 5;  // χ_0..χ_4
  ProposedGains(ParameterReader& g, int n);
  Vector phi, lambda;
  double k0, boundary_layer;
  std::array<double, kTerms> eta{};
};

/// s = ė + Φ ζ e, ζ_i = 1/(b_i² − e_i²) (eqs. 3–5); χ from the bound on the
/// lumped uncertainty φ (eq. 10); τ = −Λ s − (Σ_j K̂_j χ_j) s/‖s‖ (eq. 11)
/// with the boundary layer ϖ; K̂̇_j = ‖s‖ χ_j − η_j K̂_j (eq. 12).
template <int N>
class Proposed final : public Controller {
  static constexpr int kTerms = ProposedGains::kTerms;

 public:
  Proposed(const ProposedGains& g, const ControllerContext& ctx)
      : n_(ctx.dofs), phi_(g.phi), lambda_(g.lambda), k0_(g.k0), layer_(g.boundary_layer), eta_(g.eta) {}

  std::string type() const override { return "proposed"; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return kTerms; }
  Vector z0() const override { return Vector::Constant(kTerms, k0_); }

  /// Its guarantee needs a start inside the bound.
  std::optional<Infeasibility> check_initial(const ControlInput& in0) const override {
    return initial_inside_bound(in0);
  }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef z, VecRef tau, VecRef z_rate) const override {
    const LocalVec<N> e = sized<N>(in.q) - sized<N>(in.q_ref);
    const LocalVec<N> ed = sized<N>(in.qd) - sized<N>(in.qd_ref);
    const auto b = sized<N>(in.b);
    if (!inside_bound(e, b)) return ControlStatus::outside_position_bound;
    const LocalVec<N> zeta = (b.array().square() - e.array().square()).inverse().matrix();
    const LocalVec<N> s = ed + (phi_.array() * zeta.array() * e.array()).matrix();
    const double xi = std::sqrt(e.squaredNorm() + ed.squaredNorm());  // ‖ξ‖, ξ = [e; ė]
    const double zn = zeta.maxCoeff();  // spectral norm of diag(ζ), ζ_i > 0
    const std::array<double, kTerms> chi{1.0, xi, zn * xi, zn * zn * xi, zn * zn * xi * xi * xi};
    const double s_norm = s.norm();
    double robust_gain = 0.0;
    for (int j = 0; j < kTerms; ++j) {
      robust_gain += z[j] * chi[j];
      z_rate[j] = s_norm * chi[j] - eta_[j] * z[j];
    }
    sized<N>(tau) = -(lambda_.array() * s.array()).matrix() - robust_gain * s / std::max(s_norm, layer_);
    return ControlStatus::ok;
  }

 private:
  int n_;
  LocalVec<N> phi_, lambda_;
  double k0_, layer_;
  std::array<double, kTerms> eta_;
};

inline ProposedGains::ProposedGains(ParameterReader& g, int n)
    : phi(g.per_joint("Phi", n, 1.2, Rule::positive)),
      lambda(g.per_joint("Lambda", n, 4.0, Rule::positive)),
      k0(g.scalar("K0", 0.1, Rule::nonnegative)),
      boundary_layer(g.scalar("boundary_layer", 0.05, Rule::positive)) {
  const auto e = g.scalar_or_list("eta", kTerms, 0.1, Rule::positive);
  std::copy(e.begin(), e.end(), eta.begin());
}

/// The registry entry "proposed".
inline ControllerType proposed_type() {
  return {"proposed", "the seed paper's adaptive BLF law, eqs. (3)-(12)", false, PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) {
            return make_sized<Proposed>(ProposedGains(g, ctx.dofs), ctx);
          },
          {{"Phi", 1.2, 0.1, 200, true, true}, {"Lambda", 4, 0.5, 500, true, true}, {"eta", 0.1, 0.001, 1, true, false}}};
}

}  // namespace elbench::control
