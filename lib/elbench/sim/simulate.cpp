#include "elbench/sim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "elbench/sim/closed_loop.hpp"
#include "elbench/sim/scheme.hpp"

namespace elbench::sim {
namespace {

/// The run's event times in order: payload attach/detach inside the run,
/// every control period when sampled, and the end.
class EventClock {
 public:
  EventClock(const std::vector<model::PayloadEvent>& payloads, const SimulationOptions& o)
      : payload_times_(model::event_times(payloads, o.duration)), duration_(o.duration),
        rate_(o.control == ControlMode::sampled ? o.control_rate : 0.0) {}

  /// The first event time after t (at most the end).
  double next(double t) {
    double next = duration_;
    while (p_ < payload_times_.size() && payload_times_[p_] <= t) ++p_;
    if (p_ < payload_times_.size()) next = std::min(next, payload_times_[p_]);
    if (rate_ > 0) {
      while (tick_time(tick_) <= t) ++tick_;
      next = std::min(next, tick_time(tick_));
    }
    return next;
  }

  /// Whether t is a control period's start (sampled control only).
  bool is_tick(double t) const { return rate_ > 0 && t == tick_time(tick_); }

 private:
  double tick_time(long k) const { return static_cast<double>(k) / rate_; }

  std::vector<double> payload_times_;
  std::size_t p_ = 0;
  double duration_, rate_;
  long tick_ = 0;
};

template <int N>
RunResult run(const model::Plant& plant, const control::Controller& controller, const Problem& problem,
              const SimulationOptions& opt, SampleObserver& observer, const SchemeType& scheme_type) {
  ClosedLoop<N> loop(plant, controller, problem);
  loop.set_budget(opt.work_budget * opt.duration);
  const std::unique_ptr<Scheme> scheme = scheme_type.make(opt);
  const bool sampled = opt.control == ControlMode::sampled;
  RunResult result;
  LogGrid grid(opt.log_rate, opt.duration);
  Sample sample(plant.dofs(), controller.adaptive_size());
  const LogEmit emit = [&](double tl, const OdeSystem::State& xl) {
    loop.sample(xl, tl, sample);
    observer.on_sample(sample);
  };
  const auto stop = [&](Stop s) {
    result.outcome = s.outcome;
    result.t_fail = s.t;
    if (s.outcome == Outcome::violated) result.reason = control::constraint_name(loop.last_left_constraint());
    result.rhs_evaluations = loop.evaluations();
    return result;
  };

  double t = 0.0, last_tick = 0.0;
  long tick = 0;  // control ticks held so far, from 0 at t = 0
  if (sampled) loop.use_control_period(1.0 / opt.control_rate);
  OdeSystem::State x = loop.initial_state();
  if (const auto broken = loop.check_initial(x)) {
    result.reason = "joint " + std::to_string(broken->joint + 1) + ": " + broken->condition;
    return stop({Outcome::infeasible, 0.0});
  }
  double payload = model::payload_at(problem.payloads, t);
  loop.set_payload(payload);
  if (sampled) {
    if (const StageFailure f = loop.hold(x, t, tick); f != StageFailure::none) return stop({outcome_of(f), t});
  }
  grid.emit_until(t, [&](double tl) { emit(tl, x); return true; });

  EventClock events(problem.payloads, opt);
  while (t < opt.duration) {
    const double t_end = events.next(t);
    if (const auto s = scheme->advance(loop, t, x, t_end, grid, emit, result)) return stop(*s);
    bool changed = false;
    if (const double now = model::payload_at(problem.payloads, t); now != payload) {
      payload = now;
      loop.set_payload(payload);
      changed = true;
    }
    if (events.is_tick(t)) {
      loop.advance_adaptive(x, t - last_tick);
      last_tick = t;
      if (t < opt.duration) {
        if (const StageFailure f = loop.hold(x, t, ++tick); f != StageFailure::none) return stop({outcome_of(f), t});
      }
      changed = true;
    }
    if (changed) scheme->restart();
  }
  result.rhs_evaluations = loop.evaluations();
  return result;
}

}  // namespace

RunResult simulate(const model::Plant& plant, const control::Controller& controller, const Problem& problem,
                   const SimulationOptions& options, SampleObserver& observer) {
  const int n = plant.dofs();
  const auto sized = [n](Eigen::Index size) { return size == n; };
  const bool fits = controller.dofs() == n && sized(problem.initial.q.size()) && sized(problem.initial.qd.size()) &&
                    sized(problem.reference.start().size()) && sized(problem.bound.rho0.size()) &&
                    sized(problem.bound.rho_ss.size()) && sized(problem.bound.omega.size()) &&
                    (problem.disturbance.dofs() == 0 || sized(problem.disturbance.dofs())) &&
                    (!problem.torque_limit || sized(problem.torque_limit->size())) &&
                    (problem.sensing.noise_q.size() == 0 || sized(problem.sensing.noise_q.size())) &&
                    (problem.sensing.noise_qd.size() == 0 || sized(problem.sensing.noise_qd.size())) &&
                    (problem.actuation.rate_limit.size() == 0 || sized(problem.actuation.rate_limit.size()));
  if (!fits) {
    throw std::invalid_argument("simulate: the plant has " + std::to_string(n) + " joints; the controller (" +
                                std::to_string(controller.dofs()) +
                                ") and every vector of the problem must have as many");
  }
  // The scenario layer refuses these with their keys; a library caller gets
  // the same rules here instead of an effect silently ignored.
  if (problem.sensing.delay_periods < 0 || problem.actuation.delay_periods < 0 || problem.actuation.time_constant < 0 ||
      problem.sensing.encoder_counts < 0 || problem.sensing.velocity_cutoff < 0) {
    throw std::invalid_argument("simulate: a delay, time constant, encoder count or cut-off is negative");
  }
  if (options.control == ControlMode::continuous && (problem.sensing.active() || problem.actuation.at_ticks())) {
    throw std::invalid_argument("simulate: sensing effects, actuation delays and rate limits act at control ticks: "
                                "they need sampled control");
  }
  const SchemeType* scheme = scheme_types().find(options.integrator);
  if (!scheme) {
    throw std::invalid_argument("unknown integrator '" + options.integrator + "'; valid: " + scheme_types().names());
  }
  // The joint counts unrolled at compile time; any other runs sized at run time.
  switch (n) {
    case 2: return run<2>(plant, controller, problem, options, observer, *scheme);
    case 3: return run<3>(plant, controller, problem, options, observer, *scheme);
    default: return run<Eigen::Dynamic>(plant, controller, problem, options, observer, *scheme);
  }
}

}  // namespace elbench::sim
