// Reference baseline (not in the paper): PD plus gravity compensation.
#pragma once

#include "elbench/control/controller.hpp"
#include "elbench/control/gains.hpp"

namespace elbench::control {

/// τ = −Kp e − Kd ė + G₀(q), G₀ the gravity of the payload-free arm: a
/// classical model-based baseline that knows the arm but not the payload.
template <class Plant>
class PdGravity final : public Controller<Plant::dofs> {
  static constexpr int N = Plant::dofs;

 public:
  PdGravity(GainReader& g, const Plant& plant)
      : kp_(g.per_joint<N>("Kp", 100.0, Rule::positive)),
        kd_(g.per_joint<N>("Kd", 20.0, Rule::positive)),
        unloaded_(plant) {
    unloaded_.set_payload(0.0);
  }

  std::string type() const override { return "pd_gravity"; }
  int adaptive_size() const override { return 0; }
  AdaptiveState z0() const override { return AdaptiveState(0); }

  ControlStatus evaluate(const ControlInput<N>& in, const AdaptiveState&, ControlOutput<N>& out) const override {
    const TrackingError<N> err(in);
    out.tau = -(kp_.array() * err.e.array()).matrix() - (kd_.array() * err.ed.array()).matrix() +
              unloaded_.gravity(in.x.q);
    out.z_rate.resize(0);
    return ControlStatus::ok;
  }

 private:
  Vec<N> kp_, kd_;
  Plant unloaded_;  // its own copy, payload fixed at zero
};

}  // namespace elbench::control
