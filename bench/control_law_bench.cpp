// One control-law update (torque and adaptive rates) per controller: the
// tool's headline "timing of the control-law update".
#include <benchmark/benchmark.h>

#include "elbench/control/controller_types.hpp"
#include "elbench/control/error_bound.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "elbench/scenario/load_scenario.hpp"

using namespace elbench;
using namespace elbench::control;
using V2 = elbench::Vec<2>;

namespace {

void control_law(benchmark::State& state, const char* type) {
  ControllerContext ctx;
  ctx.dofs = 2;
  ctx.model = std::make_shared<model::TwoLinkArm>();
  ctx.payload = PayloadKnowledge::nominal(1.0);
  ctx.torque_limit = V2(40.0, 30.0);  // the realistic actuators' (cbf_qp, mpc)
  const auto controller = make_controller(type, {}, ctx);
  const ErrorBound bound{V2(2.09, 3.23), V2(0.052, 0.052), V2(0.1, 0.1)};
  const double t = 12.0;
  V2 b, bd, bdd;
  bound.at(t, b, bd, bdd);
  const V2 q_ref(0.8, -2.4), qd_ref(0.1, 0.2), qdd_ref(0.05, -0.02);
  V2 q = q_ref + V2(0.01, -0.02);
  const V2 qd = qd_ref + V2(0.03, 0.01);
  const Vector z = controller->z0();
  V2 tau;
  Vector z_rate(controller->adaptive_size());
  const ControlInput in{t, q, qd, q_ref, qd_ref, qdd_ref, b, bd, bdd};  // views: q may change under them
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(controller->evaluate(in, z, tau, z_rate));
    benchmark::DoNotOptimize(tau);
    benchmark::DoNotOptimize(z_rate);
  }
}

/// One tick of a law on the FR3 (7 joints, from configs/fr3_pick_place.yaml,
/// its effort limits the box) on the reference at t = 3 s, the error a tenth
/// of the bound and a velocity error that makes the bound rows matter.
void control_law_fr3(benchmark::State& state, const char* type) {
  const auto s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/fr3_pick_place.yaml",
                                         {std::string("controllers=[{type: ") + type + "}]"});
  const Controller& law = *s.controllers.front().law;
  const int n = s.dofs();
  Vector q_ref(n), qd_ref(n), qdd_ref(n), b(n), bd(n), bdd(n);
  s.problem.reference.at(3.0, q_ref, qd_ref, qdd_ref);
  s.problem.bound.at(3.0, b, bd, bdd);
  const Vector q = q_ref + 0.1 * b, qd = qd_ref + Vector::Constant(n, 0.2);
  const ControlInput in{3.0, q, qd, q_ref, qd_ref, qdd_ref, b, bd, bdd};
  const Vector z = law.z0();
  Vector tau(n), z_rate(law.adaptive_size());
  (void)law.evaluate(in, z, tau, z_rate);  // the thread's scratch, built once
  for (auto _ : state) {
    benchmark::DoNotOptimize(law.evaluate(in, z, tau, z_rate));
    benchmark::DoNotOptimize(tau.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(control_law_fr3, cbf, "cbf");
BENCHMARK_CAPTURE(control_law_fr3, cbf_qp, "cbf_qp");
BENCHMARK_CAPTURE(control_law_fr3, slotine_li, "slotine_li");
BENCHMARK_CAPTURE(control_law_fr3, mpc, "mpc");
BENCHMARK_CAPTURE(control_law, cbf_qp, "cbf_qp");
BENCHMARK_CAPTURE(control_law, slotine_li, "slotine_li");
BENCHMARK_CAPTURE(control_law, mpc, "mpc");
BENCHMARK_CAPTURE(control_law, proposed, "proposed");
BENCHMARK_CAPTURE(control_law, ablf, "ablf");
BENCHMARK_CAPTURE(control_law, asmc, "asmc");
BENCHMARK_CAPTURE(control_law, pd_gravity, "pd_gravity");
BENCHMARK_CAPTURE(control_law, computed_torque, "computed_torque");
BENCHMARK_CAPTURE(control_law, ppc, "ppc");
BENCHMARK_CAPTURE(control_law, funnel, "funnel");
BENCHMARK_CAPTURE(control_law, blf_model, "blf_model");
BENCHMARK_CAPTURE(control_law, cbf, "cbf");
