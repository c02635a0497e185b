// Continuous-time control: the controller is evaluated inside every stage.
// dopri5 (adaptive, dense output) and rk4 (fixed step).
#pragma once

#include <algorithm>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <cmath>
#include <functional>

#include "elbench/sim/closed_loop.hpp"
#include "elbench/sim/equal_steps.hpp"
#include "elbench/sim/log_grid.hpp"
#include "elbench/sim/run_result.hpp"
#include "elbench/sim/sample.hpp"
#include "elbench/sim/segments.hpp"
#include "elbench/sim/simulation_options.hpp"

namespace elbench::sim {
namespace detail {

/// A state this large is a runaway even if still finite (rad, rad/s, gains).
inline constexpr double kRunaway = 1e10;

template <class State>
bool sane(const State& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v) && std::abs(v) < kRunaway; });
}

/// Emits the log sample at (t, x), the torque re-evaluated there. A dense-
/// output point can, rarely, fall just outside a barrier law's domain while
/// both step ends are inside; it then keeps the last applied torque.
template <class Plant>
void emit_sample(const ClosedLoop<Plant>& loop, const LoopState<Plant::dofs>& x, double t,
                 Sample<Plant::dofs>& sample, SampleObserver<Plant::dofs>& observer) {
  const auto in = loop.input(x, t);
  sample.t = t;
  sample.x = in.x;
  sample.ref = in.ref;
  sample.bound = in.bound;
  sample.z = loop.adaptive(x);
  control::ControlOutput<Plant::dofs> out;
  if (loop.torque(in, sample.z, out) == StageFailure::none) sample.tau = out.tau;
  observer.on_sample(sample);
}

inline Outcome outcome_of(StageFailure f) {
  return f == StageFailure::outside_domain ? Outcome::violated : Outcome::diverged;
}

}  // namespace detail

/// Dormand–Prince 5(4) with the spec's step control. Boost.Odeint supplies
/// the stepper (its stages, error estimate and dense output); the step
/// controller is written here because Odeint's controlled_runge_kutta uses a
/// max-norm and its own step law, and cannot reject a step whose stages left
/// a controller's domain: the spec asks for an RMS norm over all components,
/// the factor 0.9 err^(−1/5) clamped to [0.2, 5], and a quarter step on a
/// domain rejection.
template <class Plant>
RunResult run_dopri5(Plant& plant, const Problem<Plant::dofs>& problem, const control::Controller<Plant::dofs>& c,
                     const SimulationOptions& opt, SampleObserver<Plant::dofs>& observer) {
  constexpr int N = Plant::dofs;
  using State = LoopState<N>;
  ClosedLoop<Plant> loop(plant, c, problem);
  boost::numeric::odeint::runge_kutta_dopri5<State> stepper;
  const int dim = loop.dimension();
  RunResult result;
  LogGrid grid(opt.log_rate, opt.duration);
  Sample<N> sample;

  double t = 0.0;
  plant.set_payload(payload_at(problem.payloads, t));
  State x = loop.initial_state(), dxdt{}, x_new{}, dxdt_new{}, x_err{}, x_log{};
  const auto fail = [&](Outcome o, double when) {
    result.outcome = o;
    result.t_fail = when;
    result.rhs_evaluations = loop.evaluations();
    return result;
  };
  loop(x, dxdt, t);
  if (loop.failure() != StageFailure::none) return fail(detail::outcome_of(loop.failure()), t);
  grid.emit_until(t, [&](double tl) { detail::emit_sample(loop, x, tl, sample, observer); return true; });

  double h = opt.first_step;
  for (const double t_end : segment_ends(problem.payloads, opt.duration)) {
    while (t < t_end) {
      // Land exactly on the segment end; a sliver below min_step joins this step.
      double h_try = std::min({h, opt.max_step, t_end - t});
      if (t_end - (t + h_try) < opt.min_step) h_try = t_end - t;
      loop.clear_failure();
      stepper.do_step(std::ref(loop), x, dxdt, t, x_new, dxdt_new, h_try, x_err);
      StageFailure failure = loop.failure();
      if (failure == StageFailure::none && !detail::sane(x_new)) failure = StageFailure::non_finite;
      if (failure != StageFailure::none) {
        ++result.rejected_steps;
        if (h_try < opt.min_step) return fail(detail::outcome_of(failure), t);
        h = h_try / 4.0;
        continue;
      }
      double sum = 0.0;
      for (int i = 0; i < dim; ++i) {
        const double scale = opt.atol + opt.rtol * std::max(std::abs(x[i]), std::abs(x_new[i]));
        const double r = x_err[i] / scale;
        sum += r * r;
      }
      const double err = std::sqrt(sum / dim);
      const double factor = err > 0.0 ? std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0) : 5.0;
      if (err > 1.0) {
        ++result.rejected_steps;
        if (h_try < opt.min_step) return fail(Outcome::diverged, t);
        h = h_try * factor;
        continue;
      }
      ++result.accepted_steps;
      const double t_new = t + h_try;
      grid.emit_until(t_new, [&](double tl) {
        stepper.calc_state(tl, x_log, x, dxdt, t, x_new, dxdt_new, t_new);
        detail::emit_sample(loop, x_log, tl, sample, observer);
        return true;
      });
      t = t_new;
      x = x_new;
      dxdt = dxdt_new;
      // A step cut short by the segment end does not shrink the next one.
      if (h_try == h || factor < 1.0) h = h_try * factor;
    }
    t = t_end;
    // New plant from here on: the FSAL derivative is stale.
    plant.set_payload(payload_at(problem.payloads, t));
    loop.clear_failure();
    loop(x, dxdt, t);
    if (loop.failure() != StageFailure::none && t < opt.duration) return fail(detail::outcome_of(loop.failure()), t);
  }
  result.rhs_evaluations = loop.evaluations();
  return result;
}

/// Classical RK4 at fixed step dt (each segment is split into equal steps no
/// longer than dt, so payload events are hit exactly). A failing stage means
/// `violated` (or `diverged`) at that step's start: there is no smaller step.
/// Log samples between steps are interpolated linearly (< 0.2% off, spec).
template <class Plant>
RunResult run_rk4(Plant& plant, const Problem<Plant::dofs>& problem, const control::Controller<Plant::dofs>& c,
                  const SimulationOptions& opt, SampleObserver<Plant::dofs>& observer) {
  constexpr int N = Plant::dofs;
  using State = LoopState<N>;
  ClosedLoop<Plant> loop(plant, c, problem);
  boost::numeric::odeint::runge_kutta4<State> stepper;
  RunResult result;
  LogGrid grid(opt.log_rate, opt.duration);
  Sample<N> sample;

  double t = 0.0;
  State x = loop.initial_state(), x_new{};
  plant.set_payload(payload_at(problem.payloads, t));
  grid.emit_until(t, [&](double tl) { detail::emit_sample(loop, x, tl, sample, observer); return true; });
  for (const double t_end : segment_ends(problem.payloads, opt.duration)) {
    const EqualSteps steps(t, t_end, opt.dt);
    for (long k = 0; k < steps.count(); ++k) {
      const double t_new = steps.end(k);
      loop.clear_failure();
      stepper.do_step(std::ref(loop), x, t, x_new, t_new - t);
      StageFailure failure = loop.failure();
      if (failure == StageFailure::none && !detail::sane(x_new)) failure = StageFailure::non_finite;
      if (failure != StageFailure::none) {
        result.outcome = detail::outcome_of(failure);
        result.t_fail = t;
        result.rhs_evaluations = loop.evaluations();
        return result;
      }
      ++result.accepted_steps;
      grid.emit_until(t_new, [&](double tl) {
        detail::emit_sample(loop, interpolate(x, t, x_new, t_new, tl), tl, sample, observer);
        return true;
      });
      t = t_new;
      x = x_new;
    }
    plant.set_payload(payload_at(problem.payloads, t));
  }
  result.rhs_evaluations = loop.evaluations();
  return result;
}

}  // namespace elbench::sim
