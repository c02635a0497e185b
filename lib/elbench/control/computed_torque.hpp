// Reference baseline (not in the paper): computed torque with its own model.
#pragma once

#include "elbench/control/pd_gravity.hpp"

namespace elbench::control {

/// τ = M̂(q)(q̈_d − Kd ė − Kp e) + Ĉ(q, q̇) q̇ + Ĝ(q) + F̂(q̇) by its model's
/// inverse dynamics. Told the true payload (the default), it knows
/// everything but d(t): the oracle a model-free controller is measured against.
template <int N>
class ComputedTorque final : public Controller {
 public:
  ComputedTorque(const PdGains& g, const ControllerContext& ctx)
      : kp_(g.kp), kd_(g.kd), model_(ctx.model), payload_(ctx.payload) {}

  std::string type() const override { return "computed_torque"; }
  int dofs() const override { return model_->dofs(); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }

  /// None: with the exact model the error dynamics are linear and stable
  /// from any initial state.
  std::optional<Infeasibility> check_initial(const ControlInput&) const override { return std::nullopt; }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    const LocalVec<N> v = sized<N>(in.qdd_ref) -
                     (kd_.array() * (sized<N>(in.qd) - sized<N>(in.qd_ref)).array()).matrix() -
                     (kp_.array() * (sized<N>(in.q) - sized<N>(in.q_ref)).array()).matrix();
    model_->inverse_dynamics(in.q, in.qd, v, payload_.at(in.t), tau);
    return ControlStatus::ok;
  }

 private:
  LocalVec<N> kp_, kd_;
  std::shared_ptr<const model::Plant> model_;
  PayloadKnowledge payload_;
};

/// The registry entry "computed_torque" (by default told the true payload).
inline ControllerType computed_torque_type() {
  return {"computed_torque", "reference: computed torque by its model's inverse dynamics", true, PayloadKnowledge::Kind::exact,
          [](ParameterReader& g, const ControllerContext& ctx) {
            return make_sized<ComputedTorque>(PdGains(g, ctx.dofs), ctx);
          },
          {{"Kp", 100, 10, 10000, true, true}, {"Kd", 20, 2, 2000, true, true}}};
}

}  // namespace elbench::control
