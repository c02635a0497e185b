// The closed loop as integration schemes see it: an ODE on a flat state.
#pragma once

#include <vector>

namespace elbench::sim {

/// Why a closed-loop evaluation failed. over_budget: the run's work budget
/// is spent; every later evaluation fails too, so any scheme stops.
enum class StageFailure { none, outside_domain, non_finite, over_budget };

/// dx/dt = f(t, x) of dimension() entries. Failures are recorded, not
/// thrown, so a scheme can finish its stages and then reject the step.
class OdeSystem {
 public:
  using State = std::vector<double>;
  virtual ~OdeSystem() = default;

  virtual int dimension() const = 0;
  /// dx/dt at (t, x); on failure the derivative is zero and failure()
  /// remembers the first cause.
  virtual void derivative(const State& x, State& dxdt, double t) = 0;
  /// The signature Boost.Odeint steppers call.
  void operator()(const State& x, State& dxdt, double t) { derivative(x, dxdt, t); }

  StageFailure failure() const { return failure_; }
  void clear_failure() { failure_ = StageFailure::none; }
  long evaluations() const { return evaluations_; }

 protected:
  void record(StageFailure f) {
    if (failure_ == StageFailure::none) failure_ = f;
  }
  long evaluations_ = 0;

 private:
  StageFailure failure_ = StageFailure::none;
};

}  // namespace elbench::sim
