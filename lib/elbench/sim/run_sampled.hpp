// A digital controller: sampled at control_rate, torque held (zero-order
// hold), adaptive state advanced by explicit Euler once per period; the plant
// integrated by RK4 at dt between samples.
#pragma once

#include <algorithm>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <cmath>

#include "elbench/sim/run_continuous.hpp"

namespace elbench::sim {

template <class Plant>
RunResult run_sampled(Plant& plant, const Problem<Plant::dofs>& problem, const control::Controller<Plant::dofs>& c,
                      const SimulationOptions& opt, SampleObserver<Plant::dofs>& observer) {
  constexpr int N = Plant::dofs;
  using PlantState = std::array<double, 2 * N>;
  ClosedLoop<Plant> loop(plant, c, problem);  // for the controller's input and z0
  boost::numeric::odeint::runge_kutta4<PlantState> stepper;
  RunResult result;
  LogGrid grid(opt.log_rate, opt.duration);
  Sample<N> sample;

  const LoopState<N> x0 = loop.initial_state();
  PlantState x{}, x_new{};
  std::copy(x0.begin(), x0.begin() + 2 * N, x.begin());
  control::AdaptiveState z = loop.adaptive(x0);
  control::ControlOutput<N> held;
  long plant_evaluations = 0;
  const auto plant_rhs = [&](const PlantState& s, PlantState& ds, double tt) {
    ++plant_evaluations;
    const Vec<N> q = Eigen::Map<const Vec<N>>(s.data()), qd = Eigen::Map<const Vec<N>>(s.data() + N);
    const Vec<N> qdd = plant.forward_dynamics(tt, q, qd, held.tau);
    for (int i = 0; i < N; ++i) {
      ds[i] = qd[i];
      ds[N + i] = qdd[i];
    }
  };
  const auto emit = [&](const PlantState& s, double tl) {
    sample.t = tl;
    sample.x.q = Eigen::Map<const Vec<N>>(s.data());
    sample.x.qd = Eigen::Map<const Vec<N>>(s.data() + N);
    sample.ref = problem.reference.at(tl);
    sample.bound = problem.bound.at(tl);
    sample.tau = held.tau;
    sample.z = z;
    observer.on_sample(sample);
  };
  const auto finish = [&](Outcome o, double when) {
    result.outcome = o;
    result.t_fail = when;
    result.rhs_evaluations = plant_evaluations + loop.evaluations();
    return result;
  };

  const std::vector<double> events = event_times(problem.payloads, opt.duration);
  const long periods = static_cast<long>(std::ceil(opt.duration * opt.control_rate - 1e-9));
  for (long k = 0; k < periods; ++k) {
    const double t_k = static_cast<double>(k) / opt.control_rate;
    const double t_next = std::min(static_cast<double>(k + 1) / opt.control_rate, opt.duration);
    // Sample: the controller sees the plant at t_k and its own z_k.
    LoopState<N> xz{};
    std::copy(x.begin(), x.end(), xz.begin());
    const StageFailure f = loop.torque(loop.input(xz, t_k), z, held);
    if (f != StageFailure::none) return finish(detail::outcome_of(f), t_k);
    if (k == 0) grid.emit_until(0.0, [&](double tl) { emit(x, tl); return true; });

    // Hold: the plant over [t_k, t_next], split at payload events and into RK4 steps ≤ dt.
    double t = t_k;
    while (t < t_next) {
      const auto ev = std::upper_bound(events.begin(), events.end(), t);
      const double piece_end = (ev != events.end() && *ev < t_next) ? *ev : t_next;
      plant.set_payload(payload_at(problem.payloads, t));
      const EqualSteps steps(t, piece_end, opt.dt);
      for (long s = 0; s < steps.count(); ++s) {
        const double t_new = steps.end(s);
        stepper.do_step(std::ref(plant_rhs), x, t, x_new, t_new - t);
        if (!detail::sane(x_new)) return finish(Outcome::diverged, t_k);
        ++result.accepted_steps;
        grid.emit_until(t_new, [&](double tl) {
          emit(interpolate(x, t, x_new, t_new, tl), tl);
          return true;
        });
        t = t_new;
        x = x_new;
      }
    }
    // Explicit Euler on z with the control period as the step.
    z += held.z_rate * (t_next - t_k);
  }
  result.rhs_evaluations = plant_evaluations + loop.evaluations();
  return result;
}

}  // namespace elbench::sim
