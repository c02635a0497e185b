// Exponential-CBF safety filter on computed torque: the CBF-QP of Ames et
// al., IEEE TAC 62(8), 2017, with the exponential CBF of Nguyen & Sreenath,
// ACC 2016, for the relative-degree-two barriers h± = b ∓ e of each joint.
// Its model is payload-free by default (as `pd_gravity`): under the payload
// it has no guarantee, which is the point of comparing it.
#pragma once

#include <cmath>
#include <Eigen/Cholesky>
#include <cstdio>

#include "elbench/control/controller_types.hpp"
#include "elbench/control/precondition.hpp"

namespace elbench::control {

/// Gains, validated once: k1 (1/s), k0 (1/s²) with real poles
/// (k1² ≥ 4 k0, which the exponential CBF needs); Kp, Kd per joint (> 0).
/// The defaults make the nominal a critically damped PD at 5 rad/s, half the
/// barrier's double pole at 10 rad/s (s² + 20 s + 100): with Kp = k0 and
/// Kd = k1 the nominal's error dynamics would be the barrier's own, the clip
/// would never bind, and the law would be computed torque.
/// cbf_issf's default ε ((N·m)⁻² s⁻²), chosen on pick_place (docs/baselines.md).
inline constexpr double kIssfEpsilon = 1.0;

struct CbfGains {
  /// `robust`: also ε of the input-to-state safe margin (cbf_issf), > 0.
  CbfGains(ParameterReader& g, int n, bool robust = false);
  double k1, k0;
  Vector kp, kd;
  /// ε ((N·m)⁻² s⁻²) of cbf_issf's margin ‖(M̂⁻¹)ᵢ‖²/ε; 0 for cbf (no margin).
  double epsilon = 0.0;
  /// The larger root p of s² + k1 s + k0: the guarantee needs
  /// ḣ(0) + p h(0) ≥ 0 for each barrier (the weaker of the two factorings).
  double pole() const { return 0.5 * (k1 + std::sqrt(k1 * k1 - 4.0 * k0)); }
};

/// h±(0) > 0 (inside the bound), ḣ±(0) + p h±(0) ≥ 0 for both barriers,
/// and l ≤ r, i.e. b̈ + k1 ḃ + k0 b ≥ 0 (else no u keeps both barriers and
/// the clip would keep only the upper one). For eq. 2's bound that sum is
/// affine in e^(−ωt) and tends to k0 ρss > 0, so t = 0 is its worst time.
inline std::optional<Infeasibility> cbf_initial_check(const CbfGains& g, const ControlInput& in0) {
  if (auto broken_bound = initial_inside_bound(in0)) return broken_bound;
  const double p = g.pole();
  for (int i = 0; i < static_cast<int>(in0.q.size()); ++i) {
    const double room = in0.bdd[i] + g.k1 * in0.bd[i] + g.k0 * in0.b[i];  // (r − l)/2
    if (!(room >= 0.0)) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "b̈(0) + k1 ḃ(0) + k0 b(0) = %.4g rad/s² < 0: no acceleration keeps both barriers "
                                     "(position bound)", room);
      return Infeasibility{i, buf};
    }
    const double e = in0.q[i] - in0.q_ref[i], ed = in0.qd[i] - in0.qd_ref[i];
    for (const double sign : {1.0, -1.0}) {  // h+ = b − e, h− = b + e
      const double rate = in0.bd[i] - sign * ed + p * (in0.b[i] - sign * e);
      if (!(rate >= 0.0)) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "ḣ(0) + p h(0) = %.4g rad/s < 0 for h = b %s e, p = %.4g 1/s (position bound)",
                      rate, sign > 0 ? "−" : "+", p);
        return Infeasibility{i, buf};
      }
    }
  }
  return std::nullopt;
}

/// The nominal u_nom = q̈_d − Kd ė − Kp e and the window [l, r] of
/// accelerations (rad/s²) that keep ḧ± + k1 ḣ± + k0 h± ≥ 0 for h± = b ∓ e.
template <int N>
void cbf_window(const CbfGains& g, const LocalVec<N>& kp, const LocalVec<N>& kd, const ControlInput& in,
                LocalVec<N>& nominal, LocalVec<N>& lower, LocalVec<N>& upper) {
  const LocalVec<N> error = sized<N>(in.q) - sized<N>(in.q_ref), error_rate = sized<N>(in.qd) - sized<N>(in.qd_ref);
  const auto e = error.array(), ed = error_rate.array();
  const auto qdd_ref = sized<N>(in.qdd_ref).array();
  const auto b = sized<N>(in.b).array(), bd = sized<N>(in.bd).array(), bdd = sized<N>(in.bdd).array();
  nominal = (qdd_ref - kd.array() * ed - kp.array() * e).matrix();
  upper = (qdd_ref + bdd + g.k1 * (bd - ed) + g.k0 * (b - e)).matrix();
  lower = (qdd_ref - bdd - g.k1 * (bd + ed) - g.k0 * (b + e)).matrix();
}

/// u_nom = q̈_d − Kd ė − Kp e; with cost ‖u − u_nom‖² and no torque limit
/// the QP is separable and solved exactly by clipping u to [l, r], the
/// accelerations that keep ḧ± + k1 ḣ± + k0 h± ≥ 0:
///   r = q̈_d + b̈ + k1 (ḃ − ė) + k0 (b − e),  l = q̈_d − b̈ − k1 (ḃ + ė) − k0 (b + e),
/// u = min(max(u_nom, l), r); τ = M̂ u + Ĉ q̇ + Ĝ + F̂ (its model's inverse
/// dynamics). Defined everywhere: it has no domain to leave.
///
/// cbf_issf (ε > 0): the input-to-state safe CBF of Kolathaya & Ames, IEEE
/// L-CSS 3(1), 2019: the barrier condition is asked with the margin
/// ‖L_g hᵢ‖²/ε, L_g hᵢ = −(M̂⁻¹)ᵢ the torque's gain on joint i's barrier
/// acceleration, so r shrinks and l grows by δᵢ = ‖(M̂⁻¹)ᵢ‖²/ε. An unmodelled
/// torque d then moves the kept set by at most γ(‖d‖∞), γ shrinking with ε
/// (their Theorem 1): robustness bought with a tighter, more active filter.
/// Where the margins leave no room (l > r), u is the middle of the two,
/// q̈_d − k1 ė − k0 e: the barrier's own PD. (cbf without margins keeps the
/// clip's order there, as it always has: its precondition makes l ≤ r at t = 0.)
template <int N>
class Cbf final : public Controller {
 public:
  Cbf(const CbfGains& g, const ControllerContext& ctx) : g_(g), kp_(g.kp), kd_(g.kd), model_(ctx.model), payload_(ctx.payload) {}

  std::string type() const override { return g_.epsilon > 0.0 ? "cbf_issf" : "cbf"; }
  int dofs() const override { return model_->dofs(); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }

  std::optional<Infeasibility> check_initial(const ControlInput& in0) const override {
    return cbf_initial_check(g_, in0);
  }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    LocalVec<N> nominal, lower, upper;
    cbf_window<N>(g_, kp_, kd_, in, nominal, lower, upper);
    const double payload = payload_.at(in.t);
    if (g_.epsilon > 0.0) {
      LocalMat<N> m(dofs(), dofs());
      model_->mass_matrix(in.q, payload, m);
      const LocalMat<N> inverse = m.llt().solve(LocalMat<N>::Identity(dofs(), dofs()));
      const LocalVec<N> margin = inverse.rowwise().squaredNorm() / g_.epsilon;
      upper -= margin;
      lower += margin;
    }
    LocalVec<N> u = nominal.cwiseMax(lower).cwiseMin(upper);
    for (int i = 0; i < dofs() && g_.epsilon > 0.0; ++i) {
      if (lower[i] > upper[i]) u[i] = 0.5 * (lower[i] + upper[i]);  // margins past the room
    }
    model_->inverse_dynamics(in.q, in.qd, u, payload, tau);
    return ControlStatus::ok;
  }

 private:
  CbfGains g_;
  LocalVec<N> kp_, kd_;
  std::shared_ptr<const model::Plant> model_;
  PayloadKnowledge payload_;
};

inline CbfGains::CbfGains(ParameterReader& g, int n, bool robust)
    : k1(g.scalar("k1", 20.0, Rule::positive)),
      k0(g.scalar("k0", 100.0, Rule::positive)),
      kp(g.per_joint("Kp", n, 25.0, Rule::positive)),
      kd(g.per_joint("Kd", n, 10.0, Rule::positive)),
      epsilon(robust ? g.scalar("epsilon", kIssfEpsilon, Rule::positive) : 0.0) {
  if (k1 * k1 < 4.0 * k0) {
    throw ParameterError("k0", "must be at most k1²/4 = " + describe(k1 * k1 / 4.0) + " (the exponential CBF needs real " +
                                   "poles, Nguyen & Sreenath 2016), got " + describe(k0));
  }
}

/// The registry entry "cbf_issf": cbf with the input-to-state safe margin.
inline ControllerType cbf_issf_type() {
  return {"cbf_issf", "input-to-state safe CBF filter (Kolathaya & Ames 2019) on computed torque", true,
          PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) {
            return make_sized<Cbf>(CbfGains(g, ctx.dofs, true), ctx);
          },
          {{"Kp", 25, 2.5, 2500, true, true}, {"Kd", 10, 1, 1000, true, true},
           {"epsilon", kIssfEpsilon, kIssfEpsilon / 100, kIssfEpsilon * 100, true, false}}};
}

/// The registry entry "cbf" (by default its model knows no payload).
inline ControllerType cbf_type() {
  return {"cbf", "exponential-CBF safety filter on computed torque after Ames et al. 2017", true,
          PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) { return make_sized<Cbf>(CbfGains(g, ctx.dofs), ctx); },
          {{"Kp", 25, 2.5, 2500, true, true}, {"Kd", 10, 1, 1000, true, true}}};
}

}  // namespace elbench::control
