// What the simulator's tests share: a constant law, a recorder of every log
// sample, and a problem at rest whose bound never binds.
#pragma once

#include <vector>

#include "elbench/control/controller.hpp"
#include "elbench/sim/problem.hpp"
#include "elbench/sim/sample.hpp"

namespace elbench::test {

/// A test-only law: a constant torque (possibly NaN), no adaptive state,
/// which records the q it is shown at each evaluation (sampled control:
/// once per tick, so what the sensors reported).
class ConstantTorque final : public control::Controller {
 public:
  explicit ConstantTorque(Vector tau) : tau_(std::move(tau)) {}
  std::string type() const override { return "constant"; }
  int dofs() const override { return static_cast<int>(tau_.size()); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    return std::nullopt;
  }
  control::ControlStatus evaluate(const control::ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    seen.push_back(in.q);
    tau = tau_;
    return control::ControlStatus::ok;
  }
  mutable std::vector<Vector> seen;  ///< q at every evaluation, in order

 private:
  Vector tau_;
};

/// Keeps every sample (tests only: runs here are short).
struct Recorder final : sim::SampleObserver {
  std::vector<sim::Sample> samples;
  void on_sample(const sim::Sample& s) override { samples.push_back(s); }
};

/// At rest at q0, tracking q0, with a bound that never binds.
inline sim::Problem wide_problem(const Vector& q0) {
  const auto n = q0.size();
  sim::Problem p;
  p.initial = {q0, Vector::Zero(n)};
  p.reference = sim::ReferenceTrajectory(q0, {});
  p.bound = {Vector::Constant(n, 10), Vector::Constant(n, 10), Vector::Zero(n)};
  return p;
}

}  // namespace elbench::test
