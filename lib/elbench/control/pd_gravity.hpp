// Reference baseline (not in the paper): PD plus gravity compensation.
#pragma once

#include "elbench/control/controller_types.hpp"

namespace elbench::control {

/// Gains, validated once: Kp, Kd per joint (> 0). Shared by the two
/// model-based references.
struct PdGains {
  PdGains(ParameterReader& g, int n);
  Vector kp, kd;
};

/// τ = −Kp e − Kd ė + Ĝ(q), Ĝ the gravity of its own model with the payload
/// it is told of (by default none): a classical baseline that knows the arm.
template <int N>
class PdGravity final : public Controller {
 public:
  PdGravity(const PdGains& g, const ControllerContext& ctx)
      : kp_(g.kp), kd_(g.kd), model_(ctx.model), payload_(ctx.payload) {}

  std::string type() const override { return "pd_gravity"; }
  int dofs() const override { return model_->dofs(); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }

  /// None: PD plus exact gravity is globally asymptotically stable for a
  /// set point (Takegaki & Arimoto 1981); there is no tracking guarantee.
  std::optional<Infeasibility> check_initial(const ControlInput&) const override { return std::nullopt; }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    const LocalVec<N> pd = (kp_.array() * (sized<N>(in.q) - sized<N>(in.q_ref)).array() +
                       kd_.array() * (sized<N>(in.qd) - sized<N>(in.qd_ref)).array()).matrix();
    model_->gravity(in.q, payload_.at(in.t), tau);
    sized<N>(tau) -= pd;
    return ControlStatus::ok;
  }

 private:
  LocalVec<N> kp_, kd_;
  std::shared_ptr<const model::Plant> model_;
  PayloadKnowledge payload_;
};

inline PdGains::PdGains(ParameterReader& g, int n)
    : kp(g.per_joint("Kp", n, 100.0, Rule::positive)), kd(g.per_joint("Kd", n, 20.0, Rule::positive)) {}

/// The registry entry "pd_gravity" (by default its model knows no payload).
inline ControllerType pd_gravity_type() {
  return {"pd_gravity", "reference: PD plus its model's gravity", true, PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) { return make_sized<PdGravity>(PdGains(g, ctx.dofs), ctx); },
          {{"Kp", 100, 10, 10000, true, true}, {"Kd", 20, 2, 2000, true, true}}};
}

}  // namespace elbench::control
