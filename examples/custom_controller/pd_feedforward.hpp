// A controller of your own beside elbench's: PD on the tracking error plus
// the torque the model says the reference needs (feed-forward), registered
// under the type name "pd_feedforward". The law is this one file; two tiny
// entry points use it: my_elbench.cpp (a program: register, then elbench's
// command line) and plugin.cpp (a plugin for `elbench run --plugin`). A
// scenario names it like any built-in law, its gains validated and located
// the same way.
#pragma once

#include <memory>
#include <string>

#include <elbench/control/controller_types.hpp>

namespace pd_feedforward {

using namespace elbench;

/// τ = M̂(q_d) q̈_d + Ĉ(q_d, q̇_d) q̇_d + Ĝ(q_d) + F̂(q̇_d) − Kp e − Kd ė,
/// e = q − q_d: its model's inverse dynamics along the reference, which
/// would hold e = 0 on an exact model, and a PD for everything else.
class PdFeedforward final : public control::Controller {
 public:
  PdFeedforward(Vector kp, Vector kd, const control::ControllerContext& ctx)
      : kp_(std::move(kp)), kd_(std::move(kd)), model_(ctx.model), payload_(ctx.payload) {}

  std::string type() const override { return "pd_feedforward"; }
  int dofs() const override { return static_cast<int>(kp_.size()); }
  int adaptive_size() const override { return 0; }  // no adaptive state z
  Vector z0() const override { return Vector(0); }

  /// Its stability needs no condition on the start: nothing to refuse.
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    return std::nullopt;
  }

  /// Called at every stage of the integrator: writes τ into its view and
  /// allocates nothing (inverse_dynamics writes in place).
  control::ControlStatus evaluate(const control::ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    model_->inverse_dynamics(in.q_ref, in.qd_ref, in.qdd_ref, payload_.at(in.t), tau);
    for (int i = 0; i < dofs(); ++i) tau[i] -= kp_[i] * (in.q[i] - in.q_ref[i]) + kd_[i] * (in.qd[i] - in.qd_ref[i]);
    return control::ControlStatus::ok;
  }

 private:
  Vector kp_, kd_;                             // N·m/rad, N·m·s/rad per joint
  std::shared_ptr<const model::Plant> model_;  // its own model of the arm
  control::PayloadKnowledge payload_;          // the payload that model assumes
};

/// The registry entry: a model-based law (it gets a model and the scenario's
/// `model_payload` key; by default its model knows no payload) whose gains
/// Kp, Kd are read and checked like a built-in law's.
inline control::ControllerType type() {
  return {"pd_feedforward", "example: PD plus the model's feed-forward along the reference", true,
          control::PayloadKnowledge::Kind::none,
          [](ParameterReader& gains, const control::ControllerContext& ctx) -> std::unique_ptr<const control::Controller> {
            return std::make_unique<PdFeedforward>(gains.per_joint("Kp", ctx.dofs, 100.0, Rule::positive),
                                                   gains.per_joint("Kd", ctx.dofs, 20.0, Rule::positive), ctx);
          }};
}

/// Adds the law to elbench's controllers.
inline void register_law() { control::controller_types().add(type()); }

}  // namespace pd_feedforward
