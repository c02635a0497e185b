// The closed loop as one ODE: plant state and the controller's adaptive state.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "elbench/control/controller.hpp"
#include "elbench/sim/payload_schedule.hpp"
#include "elbench/sim/reference_trajectory.hpp"

namespace elbench::sim {

/// What a run simulates, besides the plant and the controller.
template <int N>
struct Problem {
  JointState<N> initial;
  ReferenceTrajectory<N> reference;
  control::ErrorBound<N> bound;
  std::vector<PayloadEvent> payloads;
  std::optional<Vec<N>> torque_limit;  ///< |τ_i| ≤ limit_i (N·m), actuator saturation
};

/// The integrated state x = [q (N), q̇ (N), z (adaptive, up to the maximum)].
/// A fixed-size array so steppers never allocate; unused tail entries stay 0.
template <int N>
using LoopState = std::array<double, 2 * N + control::kMaxAdaptiveStates>;

/// Why a closed-loop evaluation failed.
enum class StageFailure { none, outside_domain, non_finite };

/// Evaluates the closed loop at (t, x): the torque the controller applies
/// (after saturation) and the state derivative. Failures are recorded, not
/// thrown, so a stepper can finish its stages and the caller reject the step.
template <class Plant>
class ClosedLoop {
 public:
  static constexpr int N = Plant::dofs;
  using State = LoopState<N>;

  ClosedLoop(const Plant& plant, const control::Controller<N>& controller, const Problem<N>& problem)
      : plant_(plant), controller_(controller), problem_(problem), nz_(controller.adaptive_size()) {}

  /// Number of meaningful state entries, 2N + dim z.
  int dimension() const { return 2 * N + nz_; }

  /// The controller's input at (t, x): what it sees.
  control::ControlInput<N> input(const State& x, double t) const {
    control::ControlInput<N> in;
    in.t = t;
    in.x.q = Eigen::Map<const Vec<N>>(x.data());
    in.x.qd = Eigen::Map<const Vec<N>>(x.data() + N);
    in.ref = problem_.reference.at(t);
    in.bound = problem_.bound.at(t);
    return in;
  }

  /// Adaptive state z stored in x.
  control::AdaptiveState adaptive(const State& x) const {
    return Eigen::Map<const control::AdaptiveState>(x.data() + 2 * N, nz_);
  }

  /// Torque applied at (t, x) by the controller, saturated; sets `failure`.
  StageFailure torque(const control::ControlInput<N>& in, const control::AdaptiveState& z,
                      control::ControlOutput<N>& out) const {
    if (controller_.evaluate(in, z, out) != control::ControlStatus::ok) return StageFailure::outside_domain;
    if (problem_.torque_limit) out.tau = out.tau.cwiseMax(-*problem_.torque_limit).cwiseMin(*problem_.torque_limit);
    if (!out.tau.allFinite() || !out.z_rate.allFinite()) return StageFailure::non_finite;
    return StageFailure::none;
  }

  /// dx/dt at (t, x), the signature Boost.Odeint steppers call. On failure
  /// the derivative is zero and failure() remembers the first cause.
  void operator()(const State& x, State& dxdt, double t) {
    ++evaluations_;
    dxdt.fill(0.0);
    const control::ControlInput<N> in = input(x, t);
    control::ControlOutput<N> out;
    const StageFailure f = torque(in, adaptive(x), out);
    if (f != StageFailure::none) {
      if (failure_ == StageFailure::none) failure_ = f;
      return;
    }
    const Vec<N> qdd = plant_.forward_dynamics(t, in.x.q, in.x.qd, out.tau);
    for (int i = 0; i < N; ++i) {
      dxdt[i] = x[N + i];
      dxdt[N + i] = qdd[i];
    }
    for (int j = 0; j < nz_; ++j) dxdt[2 * N + j] = out.z_rate[j];
  }

  StageFailure failure() const { return failure_; }
  void clear_failure() { failure_ = StageFailure::none; }
  long evaluations() const { return evaluations_; }

  /// Initial loop state: the problem's q, q̇ and the controller's z0.
  State initial_state() const {
    State x{};
    for (int i = 0; i < N; ++i) {
      x[i] = problem_.initial.q[i];
      x[N + i] = problem_.initial.qd[i];
    }
    const control::AdaptiveState z0 = controller_.z0();
    for (int j = 0; j < nz_; ++j) x[2 * N + j] = z0[j];
    return x;
  }

  const Problem<N>& problem() const { return problem_; }
  const control::Controller<N>& controller() const { return controller_; }

 private:
  const Plant& plant_;
  const control::Controller<N>& controller_;
  const Problem<N>& problem_;
  int nz_;
  StageFailure failure_ = StageFailure::none;
  long evaluations_ = 0;
};

}  // namespace elbench::sim
