// One closed-loop integration step with the proposed law, from a state
// inside the boundary layer late in the pick-and-place run.
#include <benchmark/benchmark.h>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <functional>

#include "elbench/control/factory.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/closed_loop.hpp"

using namespace elbench;

namespace {

struct Fixture {
  scenario::Scenario s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml");
  model::TwoLinkArm arm{s.plant, 1.0};
  control::ControllerPtr<model::TwoLinkArm> law = control::make_controller("proposed", s.controllers[0].gains, arm);
  sim::ClosedLoop<model::TwoLinkArm> loop{arm, *law, s.problem};
  sim::LoopState<2> x{};
  double t = 75.0;  // payload 1.0 kg attached, arm moving (A -> B starts at 72 s)

  Fixture() {
    // A state just off the reference, inside the bound: e = (0.004°, −0.003°).
    const auto ref = s.problem.reference.at(t);
    const double deg = M_PI / 180;
    x = {ref.q[0] + 0.004 * deg, ref.q[1] - 0.003 * deg, ref.qd[0], ref.qd[1], 0.9, 0.3, 0.5, 2.3, 0.1};
  }
};

void dopri5_step(benchmark::State& state) {
  Fixture f;
  boost::numeric::odeint::runge_kutta_dopri5<sim::LoopState<2>> stepper;
  sim::LoopState<2> dxdt{}, x_new{}, dxdt_new{}, err{};
  f.loop(f.x, dxdt, f.t);
  const double h = 8e-5;  // the run's typical accepted step
  for (auto _ : state) {
    stepper.do_step(std::ref(f.loop), f.x, dxdt, f.t, x_new, dxdt_new, h, err);
    benchmark::DoNotOptimize(x_new);
    benchmark::DoNotOptimize(err);
  }
}

void rk4_step(benchmark::State& state) {
  Fixture f;
  boost::numeric::odeint::runge_kutta4<sim::LoopState<2>> stepper;
  sim::LoopState<2> x_new{};
  for (auto _ : state) {
    stepper.do_step(std::ref(f.loop), f.x, f.t, x_new, 1e-4);
    benchmark::DoNotOptimize(x_new);
  }
}

void closed_loop_rhs(benchmark::State& state) {
  Fixture f;
  sim::LoopState<2> dxdt{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.x);
    f.loop(f.x, dxdt, f.t);
    benchmark::DoNotOptimize(dxdt);
  }
}

}  // namespace

BENCHMARK(dopri5_step);
BENCHMARK(rk4_step);
BENCHMARK(closed_loop_rhs);
