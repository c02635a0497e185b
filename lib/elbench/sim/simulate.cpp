#include "elbench/sim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "elbench/sim/closed_loop.hpp"
#include "elbench/sim/constraint_monitor.hpp"
#include "elbench/sim/log_grid.hpp"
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

/// Every accepted step: the true constraint (and, beside a task-space one,
/// the joints' bound) checked on it, then the log samples inside it from
/// the same interpolant.
template <int N>
class RunSink final : public StepSink {
 public:
  RunSink(ClosedLoop<N>& loop, ConstraintMonitor& truth, ConstraintMonitor* joints, LogGrid& grid, Sample& sample,
          SampleObserver& observer, bool stop_at_violation)
      : loop_(loop), truth_(truth), joints_(joints), grid_(grid), sample_(sample), observer_(observer),
        x_(static_cast<std::size_t>(loop.dimension())), stop_at_violation_(stop_at_violation) {}

  /// Thrown from accepted() under the stop rule; the schemes call their sink
  /// from their own loop, never from CVODE's callbacks, so it unwinds only
  /// C++ frames (as a cancel does).
  struct Decided {
    double t;
  };

  void accepted(double t0, double t1, const StepInterpolant& x) override {
    truth_.check(t0, t1, x);
    if (joints_) joints_->check(t0, t1, x);
    if (stop_at_violation_ && !truth_.verdict().kept) {
      // The samples up to the violation, then the end: nothing after it is simulated.
      const double at = std::clamp(truth_.verdict().violated_at, t0, t1);
      grid_.emit_until(at, [&](double tl) {
        x.at(tl, x_);
        log(tl, x_);
        return true;
      });
      throw Decided{at};
    }
    grid_.emit_until(t1, [&](double tl) {
      x.at(tl, x_);
      log(tl, x_);
      return true;
    });
  }

  /// The log sample at (t, x).
  void log(double t, const OdeSystem::State& x) {
    loop_.sample(x, t, sample_);
    observer_.on_sample(sample_);
  }

 private:
  ClosedLoop<N>& loop_;
  ConstraintMonitor& truth_;
  ConstraintMonitor* joints_;  // null without a task-space box: the truth is the joints'
  LogGrid& grid_;
  Sample& sample_;
  SampleObserver& observer_;
  OdeSystem::State x_;  // a log time's state
  bool stop_at_violation_;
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
  JointCoordinates joint_coordinates(problem, plant.dofs());
  ConstraintMonitor joint_monitor(joint_coordinates, opt.window_start, opt.window_end);
  std::optional<TipCoordinates> tip_coordinates;
  std::optional<ConstraintMonitor> task_monitor;
  if (problem.task_bound) {
    tip_coordinates.emplace(problem, *plant.tip(), plant.dofs());
    task_monitor.emplace(*tip_coordinates, opt.window_start, opt.window_end);
  }
  ConstraintMonitor& monitor = task_monitor ? *task_monitor : joint_monitor;  // the true constraint
  RunSink<N> sink(loop, monitor, task_monitor ? &joint_monitor : nullptr, grid, sample, observer,
                  opt.stop_at_violation);

  double t = 0.0, last_tick = 0.0;
  long tick = 0;  // control ticks held so far, from 0 at t = 0
  OdeSystem::State x = loop.initial_state();
  const auto finish = [&](RunEnd end) {
    end.t = t;
    result.end = std::move(end);
    result.constraint = monitor.verdict();
    result.joint_constraint = joint_monitor.verdict();
    result.rhs_evaluations = loop.evaluations();
    return result;
  };
  // A law that left its domain at a tick, as its sensors measured it: the
  // true state may still be inside (the joints' bound, the laws' domain).
  const auto domain_exit = [&](const char* how) {
    int joint = 0;
    const double ratio = joint_monitor.ratio_at(t, x, joint);
    char where[160];
    std::snprintf(where, sizeof where, "; true state %s (max |e|/b %.4g, joint %d)",
                  ratio < 1.0 ? "inside" : "outside", ratio, joint + 1);
    return RunEnd{EndReason::law_domain_exit, t,
                  std::string(control::constraint_name(loop.last_left_constraint())) + how + where, ratio < 1.0};
  };
  const auto held = [&](StageFailure f) {
    return f == StageFailure::outside_domain ? domain_exit(" left as measured") : RunEnd{EndReason::diverged, t, "", {}};
  };
  const auto stopped = [&](const Stop& s) {
    t = s.t;
    switch (s.failure) {
      case StageFailure::over_budget: return RunEnd{EndReason::budget_exhausted, t, "", {}};
      case StageFailure::non_finite: return RunEnd{EndReason::diverged, t, "", {}};
      case StageFailure::none:
        return RunEnd{EndReason::step_floor, t, "the error test fails below the step floor (min_step)", {}, true};
      case StageFailure::outside_domain: break;
    }
    // The stages of every step left the law's domain; whether the accepted
    // state itself is outside tells the law's exit from the solver's floor.
    const control::ControlStatus at_state = loop.status_at(x, t);
    if (at_state != control::ControlStatus::ok) return domain_exit(" left");
    return RunEnd{EndReason::step_floor, t,
                  std::string("every step's stages left the law's ") +
                      control::constraint_name(loop.last_left_constraint()) +
                      " at the solver's smallest step; the accepted state is inside it",
                  {}};
  };

  if (sampled) loop.use_control_period(1.0 / opt.control_rate);
  monitor.start(x);
  if (task_monitor) joint_monitor.start(x);
  if (const auto broken = loop.check_initial(x)) {
    // A joint's condition, or (joint −1) one of the task space's, which names its axis.
    const std::string where = broken->joint >= 0 ? "joint " + std::to_string(broken->joint + 1) + ": " : "";
    return finish({EndReason::infeasible, 0.0, where + broken->condition, {}});
  }
  double payload = model::payload_at(problem.payloads, t);
  loop.set_payload(payload);
  if (sampled) {
    if (const StageFailure f = loop.hold(x, t, tick); f != StageFailure::none) return finish(held(f));
  }
  EventClock events(problem.payloads, opt);
  try {
    grid.emit_until(t, [&](double tl) { sink.log(tl, x); return true; });
    while (t < opt.duration) {
      const double t_end = events.next(t);
      if (const auto s = scheme->advance(loop, t, x, t_end, sink, result)) return finish(stopped(*s));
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
          if (const StageFailure f = loop.hold(x, t, ++tick); f != StageFailure::none) return finish(held(f));
        }
        changed = true;
      }
      if (changed) scheme->restart();
    }
  } catch (const typename RunSink<N>::Decided& decided) {
    t = decided.t;
    const ConstraintVerdict& v = monitor.verdict();
    return finish({EndReason::stopped_at_violation, t,
                   (v.space == ConstraintSpace::task ? std::string("the tip left its box (axis ") + "xyz"[v.joint]
                                                     : "the true state left its bound (joint " +
                                                           std::to_string(v.joint + 1)) +
                       "): the stop rule ends the run there",
                   {}});
  } catch (const StopRun& decided) {  // an observer's stop rule, at a log sample
    t = decided.t;
    return finish({decided.reason, t, decided.detail, {}});
  }
  return finish({});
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
                    (problem.actuation.rate_limit.size() == 0 || sized(problem.actuation.rate_limit.size())) &&
                    (!problem.task_bound || (problem.task_bound->rho0.size() == 3 &&
                                             problem.task_bound->rho_ss.size() == 3 &&
                                             problem.task_bound->omega.size() == 3));
  if (!fits) {
    throw std::invalid_argument("simulate: the plant has " + std::to_string(n) + " joints; the controller (" +
                                std::to_string(controller.dofs()) +
                                ") and every vector of the problem must have as many (a task-space box 3, one per axis)");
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
  if (problem.task_bound && !plant.tip()) {
    throw std::invalid_argument("simulate: a task-space box needs the plant's tip kinematics; this plant has none");
  }
  const SchemeType* scheme = scheme_types().find(options.integrator);
  if (!scheme) {
    throw std::invalid_argument("unknown integrator '" + options.integrator + "'; valid: " + scheme_types().names());
  }
  // A law digital by design is sampled at its own period in a continuous scenario.
  SimulationOptions held = options;
  if (held.control == ControlMode::continuous && controller.hold_period() > 0.0) {
    held.control = ControlMode::sampled;
    held.control_rate = 1.0 / controller.hold_period();
  }
  // The joint counts unrolled at compile time; any other runs sized at run time.
  switch (n) {
    case 2: return run<2>(plant, controller, problem, held, observer, *scheme);
    case 3: return run<3>(plant, controller, problem, held, observer, *scheme);
    default: return run<Eigen::Dynamic>(plant, controller, problem, held, observer, *scheme);
  }
}

}  // namespace elbench::sim
