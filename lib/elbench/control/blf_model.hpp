// Model-based time-varying log-BLF backstepping: Tee, Ren & Ge, Automatica
// 47(11), 2011 (the time-varying log barrier, κ̄ as in `ablf`), with the
// robot's model in the second step. Its model is payload-free by default
// (as `pd_gravity`), friction included; it never knows d(t).
#pragma once

#include <cmath>

#include "elbench/control/controller_types.hpp"
#include "elbench/control/precondition.hpp"

namespace elbench::control {

/// Gains, validated once: kappa (1/s) and K2 (N·m·s/rad) per joint, beta
/// (1/s², > 0).
struct BlfModelGains {
  BlfModelGains(ParameterReader& g, int n);
  Vector kappa, k2;
  double beta;
};

/// κ̄ = sqrt((ḃ/b)² + β), α = q̇_d − (κ + κ̄) e, z2 = q̇ − α, Γ = diag(1/(b² − e²));
/// τ = M̂ α̇ + Ĉ(q, q̇) α + Ĝ + F̂(q̇) − K2 z2 − Γ e, computed as the model's
/// inverse dynamics at q̈ = α̇ minus Ĉ z2 (since Ĉ α = Ĉ q̇ − Ĉ z2).
/// Domain |e| < b (position bound).
template <int N>
class BlfModel final : public Controller {
 public:
  BlfModel(const BlfModelGains& g, const ControllerContext& ctx)
      : kappa_(g.kappa), k2_(g.k2), beta_(g.beta), model_(ctx.model), payload_(ctx.payload) {}

  std::string type() const override { return "blf_model"; }
  int dofs() const override { return model_->dofs(); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }

  /// Its guarantee needs a start inside the bound.
  std::optional<Infeasibility> check_initial(const ControlInput& in0) const override {
    return initial_inside_bound(in0);
  }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    const LocalVec<N> e = sized<N>(in.q) - sized<N>(in.q_ref);
    const LocalVec<N> ed = sized<N>(in.qd) - sized<N>(in.qd_ref);
    const auto b = sized<N>(in.b).array();
    if (!inside_bound(e, sized<N>(in.b))) return ControlStatus::outside_position_bound;
    const auto rate = sized<N>(in.bd).array() / b;  // ḃ/b
    const LocalVec<N> kbar = (rate.square() + beta_).sqrt().matrix();
    // d/dt (ḃ/b) = (b̈ b − ḃ²)/b², so κ̄̇ = (ḃ/b) d/dt(ḃ/b) / κ̄.
    const LocalVec<N> kbar_rate = (rate * (sized<N>(in.bdd).array() * b - sized<N>(in.bd).array().square()) /
                              b.square() / kbar.array()).matrix();
    const LocalVec<N> gain = kappa_ + kbar;
    const LocalVec<N> alpha = sized<N>(in.qd_ref) - (gain.array() * e.array()).matrix();
    const LocalVec<N> alpha_rate = sized<N>(in.qdd_ref) - (gain.array() * ed.array()).matrix() -
                              (kbar_rate.array() * e.array()).matrix();
    const LocalVec<N> z2 = sized<N>(in.qd) - alpha;
    const double payload = payload_.at(in.t);
    LocalMat<N> c(dofs(), dofs());
    model_->coriolis_matrix(in.q, in.qd, payload, c);
    model_->inverse_dynamics(in.q, in.qd, alpha_rate, payload, tau);
    sized<N>(tau) -= c * z2 + (k2_.array() * z2.array()).matrix() + (e.array() / (b.square() - e.array().square())).matrix();
    return ControlStatus::ok;
  }

 private:
  LocalVec<N> kappa_, k2_;
  double beta_;
  std::shared_ptr<const model::Plant> model_;
  PayloadKnowledge payload_;
};

inline BlfModelGains::BlfModelGains(ParameterReader& g, int n)
    : kappa(g.per_joint("kappa", n, 1.2, Rule::positive)),
      k2(g.per_joint("K2", n, 20.0, Rule::positive)),
      beta(g.scalar("beta", 1e-3, Rule::positive)) {}

/// The registry entry "blf_model" (by default its model knows no payload).
inline ControllerType blf_model_type() {
  return {"blf_model", "model-based time-varying log-BLF backstepping after Tee, Ren & Ge 2011", true,
          PayloadKnowledge::Kind::none, [](ParameterReader& g, const ControllerContext& ctx) {
            return make_sized<BlfModel>(BlfModelGains(g, ctx.dofs), ctx);
          },
          {{"kappa", 1.2, 0.1, 200, true, true}, {"K2", 20, 2, 2000, true, true}}};
}

}  // namespace elbench::control
