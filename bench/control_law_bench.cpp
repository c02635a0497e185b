// One control-law update (torque and adaptive rates) per controller: the
// tool's headline "timing of the control-law update".
#include <benchmark/benchmark.h>

#include "elbench/control/factory.hpp"
#include "elbench/model/two_link_arm.hpp"

using namespace elbench::control;
using elbench::model::TwoLinkArm;
using V2 = elbench::Vec<2>;

namespace {

void control_law(benchmark::State& state, const char* type) {
  const TwoLinkArm arm({}, 1.0);
  const auto controller = make_controller(type, {}, arm);
  const ErrorBound<2> bound{V2(2.09, 3.23), V2(0.052, 0.052), V2(0.1, 0.1)};
  ControlInput<2> in;
  in.t = 12.0;
  in.bound = bound.at(in.t);
  in.ref.q = V2(0.8, -2.4);
  in.ref.qd = V2(0.1, 0.2);
  in.ref.qdd = V2(0.05, -0.02);
  in.x.q = in.ref.q + V2(0.01, -0.02);
  in.x.qd = in.ref.qd + V2(0.03, 0.01);
  const AdaptiveState z = controller->z0();
  ControlOutput<2> out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.x.q);
    benchmark::DoNotOptimize(controller->evaluate(in, z, out));
    benchmark::DoNotOptimize(out);
  }
}

}  // namespace

BENCHMARK_CAPTURE(control_law, proposed, "proposed");
BENCHMARK_CAPTURE(control_law, ablf, "ablf");
BENCHMARK_CAPTURE(control_law, asmc, "asmc");
BENCHMARK_CAPTURE(control_law, pd_gravity, "pd_gravity");
BENCHMARK_CAPTURE(control_law, computed_torque, "computed_torque");
