// Reference baseline (not in the paper): computed torque with the true model.
#pragma once

#include "elbench/control/controller.hpp"
#include "elbench/control/gains.hpp"

namespace elbench::control {

/// τ = M(q)(q̈_d − Kd ė − Kp e) + C(q, q̇) q̇ + G(q) + F(q̇), with the live
/// plant, current payload included: it knows everything but d(t), the
/// oracle a model-free controller is measured against.
template <class Plant>
class ComputedTorque final : public Controller<Plant::dofs> {
  static constexpr int N = Plant::dofs;

 public:
  /// `plant` must outlive the controller; its payload is read at every call.
  ComputedTorque(GainReader& g, const Plant& plant)
      : kp_(g.per_joint<N>("Kp", 100.0, Rule::positive)),
        kd_(g.per_joint<N>("Kd", 20.0, Rule::positive)),
        plant_(plant) {}

  std::string type() const override { return "computed_torque"; }
  int adaptive_size() const override { return 0; }
  AdaptiveState z0() const override { return AdaptiveState(0); }

  ControlStatus evaluate(const ControlInput<N>& in, const AdaptiveState&, ControlOutput<N>& out) const override {
    const TrackingError<N> err(in);
    const Vec<N>& q = in.x.q;
    const Vec<N>& qd = in.x.qd;
    const Vec<N> v = in.ref.qdd - (kd_.array() * err.ed.array()).matrix() - (kp_.array() * err.e.array()).matrix();
    out.tau = plant_.mass_matrix(q) * v + plant_.coriolis(q, qd) * qd + plant_.gravity(q) + plant_.friction(qd);
    out.z_rate.resize(0);
    return ControlStatus::ok;
  }

 private:
  Vec<N> kp_, kd_;
  const Plant& plant_;
};

}  // namespace elbench::control
