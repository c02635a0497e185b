// The closed loop as one ODE: plant state, the controller's adaptive state,
// the actuators' lagged torque, and the run's inputs (reference, bound,
// payload, disturbance, saturation, sensing and actuation effects).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <optional>

#include "elbench/control/controller.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/sim/actuation.hpp"
#include "elbench/sim/ode_system.hpp"
#include "elbench/sim/problem.hpp"
#include "elbench/sim/sensing.hpp"
#include "elbench/sim/sample.hpp"

namespace elbench::sim {

/// x = [q (n), q̇ (n), z (dim z), τ_a (n, with an actuator lag only)]. The
/// controller sees the true state in continuous control; sampled, it sees
/// what the problem's sensors measure at each tick, and its commands pass
/// the actuators' delay and rate limit. N fixes n at compile time for the joint
/// counts the simulator unrolls (Eigen::Dynamic: any n); every buffer is
/// sized at construction, so evaluation does not allocate.
template <int N>
class ClosedLoop final : public OdeSystem {
 public:
  ClosedLoop(const model::Plant& plant, const control::Controller& controller, const Problem& problem)
      : plant_(plant), controller_(controller), problem_(problem), n_(plant.dofs()), nz_(controller.adaptive_size()),
        q_(n_), qd_(n_), q_ref_(n_), qd_ref_(n_), qdd_ref_(n_), b_(n_), bd_(n_), bdd_(n_), tau_(n_), applied_(n_), d_(n_),
        qdd_(n_), z_rate_(nz_), held_z_rate_(Vector::Zero(nz_)), lag_(problem.actuation.time_constant) {}

  int dimension() const override { return 2 * n_ + nz_ + (lag_ > 0 ? n_ : 0); }

  /// Sampled control at this period (s): the sensors and tick-side
  /// actuators the problem asks for start here.
  void use_control_period(double period) {
    if (problem_.sensing.active()) sensors_.emplace(problem_.sensing, n_, period);
    if (problem_.actuation.at_ticks()) actuators_.emplace(problem_.actuation, n_, period);
  }

  /// The tip payload (kg) the plant carries from now on (the run's schedule).
  void set_payload(double kg) { payload_ = kg; }

  /// At most this many evaluations; later ones fail with over_budget.
  void set_budget(double evaluations) { budget_ = evaluations; }

  void derivative(const State& x, State& dxdt, double t) override {
    if (static_cast<double>(++evaluations_) > budget_) {
      std::fill(dxdt.begin(), dxdt.end(), 0.0);
      record(StageFailure::over_budget);
      return;
    }
    load_state(x);
    if (!held_) {
      const StageFailure f = control(x, t);
      if (f != StageFailure::none) {
        std::fill(dxdt.begin(), dxdt.end(), 0.0);
        // The reason travels with the first failure of the step, the one
        // record() keeps and the scheme stops on.
        if (failure() == StageFailure::none) left_ = status_;
        record(f);
        return;
      }
    }
    problem_.disturbance.at(t, d_, phase_);
    const int lagged = 2 * n_ + nz_;  // τ_a's offset in x
    for (int i = 0; i < n_; ++i) {
      // The plant feels the actuators' torque minus the disturbance.
      applied_[i] = (lag_ > 0 ? x[lagged + i] : tau_[i]) - d_[i];
      if (lag_ > 0) dxdt[lagged + i] = (tau_[i] - x[lagged + i]) / lag_;
    }
    plant_.forward_dynamics(q_, qd_, applied_, payload_, qdd_);
    for (int i = 0; i < n_; ++i) {
      dxdt[i] = x[n_ + i];
      dxdt[n_ + i] = qdd_[i];
    }
    for (int j = 0; j < nz_; ++j) dxdt[2 * n_ + j] = held_ ? 0.0 : z_rate_[j];
  }

  /// Sampled control at tick k (t = k T): evaluates the law on what the
  /// sensors measure and holds the command the actuators pass (and ż, for
  /// the Euler step of z at the period's end) until the next hold.
  StageFailure hold(const State& x, double t, long tick) {
    load_state(x);
    if (sensors_) sensors_->measure(tick, q_, qd_);
    const StageFailure f = control(x, t, &held_slack_);
    if (f == StageFailure::none && actuators_) actuators_->command(tick, tau_);
    if (f != StageFailure::none) left_ = status_;
    held_ = true;
    held_z_rate_ = z_rate_;
    return f;
  }

  /// Explicit Euler on z over a held period of `dt` seconds.
  void advance_adaptive(State& x, double dt) const {
    for (int j = 0; j < nz_; ++j) x[2 * n_ + j] += held_z_rate_[j] * dt;
  }

  /// The log sample at (t, x). Continuous control re-evaluates the torque
  /// there; a dense-output point can, rarely, fall just outside a barrier
  /// law's domain while both step ends are inside: the sample then keeps
  /// the previous sample's torque. Sampled control logs the held torque;
  /// with an actuator lag, the lagged torque the joint gets is logged.
  void sample(const State& x, double t, Sample& s) {
    load_state(x);
    if (held_) load_reference(t);
    if (held_) {
      s.tau = tau_;
      s.relaxation = held_slack_;
    } else if (control(x, t, &slack_) == StageFailure::none) {
      s.tau = tau_;
      s.relaxation = slack_;
    }
    if (lag_ > 0) s.tau = Eigen::Map<const Vector>(x.data() + 2 * n_ + nz_, n_);
    s.t = t;
    s.q = q_;
    s.qd = qd_;
    s.q_ref = q_ref_;
    s.qd_ref = qd_ref_;
    s.b = b_;
    s.z = Eigen::Map<const Vector>(x.data() + 2 * n_, nz_);
  }

  /// The precondition of the law's guarantee the initial state breaks, if any.
  std::optional<control::Infeasibility> check_initial(const State& x0) {
    load_state(x0);
    load_reference(0.0);
    return controller_.check_initial({0.0, q_, qd_, q_ref_, qd_ref_, qdd_ref_, b_, bd_, bdd_});
  }

  /// The constraint whose leaving made the last failing step or hold fail.
  control::ControlStatus last_left_constraint() const { return left_; }

  /// The law's status at (t, x) seen as continuous control sees it (the
  /// true state): a run whose stages left the domain while this is ok
  /// stopped at the solver's step floor, not at the law's domain.
  control::ControlStatus status_at(const State& x, double t) {
    load_state(x);
    control(x, t);
    return status_;
  }

  /// Initial loop state: the problem's q, q̇ and the controller's z0.
  State initial_state() const {
    State x(static_cast<std::size_t>(dimension()));
    const Vector z0 = controller_.z0();
    for (int i = 0; i < n_; ++i) {
      x[i] = problem_.initial.q[i];
      x[n_ + i] = problem_.initial.qd[i];
    }
    for (int j = 0; j < nz_; ++j) x[2 * n_ + j] = z0[j];
    // An actuator lag starts from rest (τ_a = 0): the dimension's tail.
    std::fill(x.begin() + 2 * n_ + nz_, x.end(), 0.0);
    return x;
  }

 private:
  void load_state(const State& x) {
    q_ = Eigen::Map<const Vec<N>>(x.data(), n_);
    qd_ = Eigen::Map<const Vec<N>>(x.data() + n_, n_);
  }

  void load_reference(double t) {
    problem_.reference.at(t, q_ref_, qd_ref_, qdd_ref_);
    problem_.bound.at(t, b_, bd_, bdd_);
  }

  /// τ = κ(t, x) saturated, and ż, into tau_ and z_rate_ (state loaded);
  /// with `slack`, also the largest slack the law used (samples and ticks only).
  StageFailure control(const State& x, double t, double* slack = nullptr) {
    load_reference(t);
    const control::ControlInput in{t, q_, qd_, q_ref_, qd_ref_, qdd_ref_, b_, bd_, bdd_};
    const Eigen::Map<const Vector> z(x.data() + 2 * n_, nz_);
    status_ = slack ? controller_.evaluate_relaxed(in, z, tau_, z_rate_, *slack)
                    : controller_.evaluate(in, z, tau_, z_rate_);
    if (status_ != control::ControlStatus::ok) return StageFailure::outside_domain;
    if (const auto& limit = problem_.torque_limit) tau_ = tau_.cwiseMax(-*limit).cwiseMin(*limit);
    if (!tau_.allFinite() || !z_rate_.allFinite()) return StageFailure::non_finite;
    return StageFailure::none;
  }

  const model::Plant& plant_;
  const control::Controller& controller_;
  const Problem& problem_;
  int n_, nz_;
  double payload_ = 0.0;
  double budget_ = std::numeric_limits<double>::infinity();
  bool held_ = false;
  double slack_ = 0.0, held_slack_ = 0.0;  // the law's slack at the last sample, at the last tick
  control::ControlStatus status_ = control::ControlStatus::ok;  // of the last evaluation
  control::ControlStatus left_ = control::ControlStatus::ok;    // of the failure a run stops on
  AnchoredSinCos phase_;  // the disturbance's w t, per run
  Vec<N> q_, qd_, q_ref_, qd_ref_, qdd_ref_, b_, bd_, bdd_, tau_, applied_, d_, qdd_;
  Vector z_rate_, held_z_rate_;
  double lag_;  // the actuators' time constant (s); 0: none
  std::optional<Sensors> sensors_;
  std::optional<Actuators> actuators_;
};

}  // namespace elbench::sim
