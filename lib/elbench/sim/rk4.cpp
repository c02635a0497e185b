// Classical RK4 at fixed step dt: each segment is split into equal steps no
// longer than dt, so events are hit exactly. A failing stage means
// `violated` (or `diverged`) at that step's start: there is no smaller step.
// Log samples between steps are interpolated linearly (< 0.2% off, spec).
#include "elbench/sim/rk4.hpp"

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <cstdio>
#include <functional>
#include <string>

#include "elbench/sim/equal_steps.hpp"

namespace elbench::sim {
namespace {

class Rk4 final : public Scheme {
 public:
  explicit Rk4(const SimulationOptions& o) : dt_(o.dt) {}

  std::optional<Stop> advance(OdeSystem& sys, double& t, OdeSystem::State& x, double t_end, LogGrid& grid,
                              const LogEmit& emit, RunResult& counters) override {
    x_new_.resize(x.size());
    const EqualSteps steps(t, t_end, dt_);
    for (long k = 0; k < steps.count(); ++k) {
      const double t_new = steps.end(k);
      sys.clear_failure();
      stepper_.do_step(std::ref(sys), x, t, x_new_, t_new - t);
      StageFailure failure = sys.failure();
      if (failure == StageFailure::none && !sane(x_new_)) failure = StageFailure::non_finite;
      if (failure != StageFailure::none) return Stop{outcome_of(failure), t};
      ++counters.accepted_steps;
      grid.emit_until(t_new, [&](double tl) {
        interpolate(x, t, x_new_, t_new, tl, x_log_);
        emit(tl, x_log_);
        return true;
      });
      t = t_new;
      x.swap(x_new_);
    }
    t = t_end;
    return std::nullopt;
  }

 private:
  double dt_;
  boost::numeric::odeint::runge_kutta4<OdeSystem::State> stepper_;
  OdeSystem::State x_new_, x_log_;
};

}  // namespace

SchemeType rk4_type() {
  return {"rk4", "classical Runge-Kutta 4, fixed step (dt)",
          [](const SimulationOptions& o) -> std::unique_ptr<Scheme> { return std::make_unique<Rk4>(o); },
          [](const SimulationOptions& o) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "dt %g s", o.dt);
            return std::string(buf);
          }};
}

}  // namespace elbench::sim
