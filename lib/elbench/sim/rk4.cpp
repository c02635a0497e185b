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

/// The straight line between a step's ends: rk4 has no dense output.
class Linear final : public StepInterpolant {
 public:
  Linear(const OdeSystem::State& x0, double t0, const OdeSystem::State& x1, double t1)
      : x0_(x0), x1_(x1), t0_(t0), t1_(t1) {}
  void at(double t, OdeSystem::State& x) const override { interpolate(x0_, t0_, x1_, t1_, t, x); }
  int interior_points() const override { return 0; }
  const OdeSystem::State& end() const override { return x1_; }

 private:
  const OdeSystem::State &x0_, &x1_;
  double t0_, t1_;
};

class Rk4 final : public Scheme {
 public:
  explicit Rk4(const SimulationOptions& o) : dt_(o.dt) {}

  std::optional<Stop> advance(OdeSystem& sys, double& t, OdeSystem::State& x, double t_end, StepSink& sink,
                              RunResult& counters) override {
    x_new_.resize(x.size());
    const EqualSteps steps(t, t_end, dt_);
    for (long k = 0; k < steps.count(); ++k) {
      const double t_new = steps.end(k);
      sys.clear_failure();
      stepper_.do_step(std::ref(sys), x, t, x_new_, t_new - t);
      StageFailure failure = sys.failure();
      if (failure == StageFailure::none && !sane(x_new_)) failure = StageFailure::non_finite;
      if (failure != StageFailure::none) return Stop{failure, t};
      ++counters.accepted_steps;
      sink.accepted(t, t_new, Linear{x, t, x_new_, t_new});
      t = t_new;
      x.swap(x_new_);
    }
    t = t_end;
    return std::nullopt;
  }

 private:
  double dt_;
  boost::numeric::odeint::runge_kutta4<OdeSystem::State> stepper_;
  OdeSystem::State x_new_;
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
