// task_cbf against facts outside its QP: the tip's acceleration that the
// plant's own forward dynamics gives its torque meets every barrier's
// exponential-CBF condition; its torque never leaves the box; with an exact
// model it keeps a box its nominal leaves; a joint-space scenario refuses it.
#include <catch2/catch.hpp>

#include "../sim_support.hpp"
#include "arm_cases.hpp"
#include "elbench/model/tip_kinematics.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/sim/simulate.hpp"

using namespace elbench;

using test::config;
using test::states_around_reference;

namespace {

/// The two-link arm with its tip 34.9 mm off the reference's at t = 0, a
/// box shrinking from 50 to 5 mm at 2/s, no payload and no disturbance (the
/// model is exact), and a soft nominal (Kp 4, Kd 4) that leaves the box.
const char* const kSoftNominal = R"(
name: soft_nominal
plant: {model: two_link}
initial: {q_deg: [1, 0]}
reference: {start_deg: [0, 0], moves: [{at: 1, duration: 2, to_deg: [60, 30]}]}
bounds: {rho0_deg: 10, rho_ss_deg: 5, omega: 0.5}
constraint: {space: task, rho0_mm: 50, rho_ss_mm: 5, omega: 2}
simulation: {duration: 5, max_step: 0.01}
metrics: {window: [0, 5]}
controllers:
  - {type: computed_torque, Kp: [4, 4], Kd: [4, 4], model_payload: none}
  - {type: task_cbf, Kp: [4, 4], Kd: [4, 4], tau_max: [1000, 1000]}
)";

}  // namespace

TEST_CASE("task_cbf's torque gives the tip an acceleration that meets every barrier's condition", "[control][task]") {
  // The FR3 with a box it never meets (so no slack), at states around the
  // reference: q̈ from the plant's forward dynamics at the law's torque
  // (payload-free, the law's model), and p̈ − p̈_d = J q̈ + J̇q̇ − p̈_d.
  const auto s = scenario::load_scenario(config("fr3_task_space.yaml"),
                                         {"controllers=[{type: task_cbf, tau_max: 1e6}]"});
  const auto& law = *s.controllers[0].law;
  const model::TipKinematics& tip = *s.plant->tip();
  const int n = s.dofs();
  const double k1 = 20, k0 = 100;  // the law's defaults (cbf's)
  int acting = 0;
  for (const auto& in : states_around_reference(s, 300, 3)) {
    const auto r = test::evaluate(law, in, law.z0());
    REQUIRE(r.status == control::ControlStatus::ok);
    Vector qdd(n);
    s.plant->forward_dynamics(in.q, in.qd, r.tau, 0.0, qdd);
    Matrix j(3, n), jd(3, n);
    tip.jacobian(in.q, j);
    tip.jacobian(in.q_ref, jd);
    const Eigen::Vector3d e = tip.position(in.q) - tip.position(in.q_ref);
    const Eigen::Vector3d ed = j * in.qd - jd * in.qd_ref;
    const Eigen::Vector3d edd = j * qdd + tip.bias_acceleration(in.q, in.qd) - jd * in.qdd_ref -
                                tip.bias_acceleration(in.q_ref, in.qd_ref);
    Vector b(3), bd(3), bdd(3);
    s.problem.task_bound->at(in.t, b, bd, bdd);
    // Computed torque's tip (u = q̈_d − Kd ė − Kp e), to see the filter act.
    for (int k = 0; k < 3; ++k) {
      for (const double sign : {1.0, -1.0}) {  // h = b ∓ e
        const double condition = (bdd[k] - sign * edd[k]) + k1 * (bd[k] - sign * ed[k]) + k0 * (b[k] - sign * e[k]);
        // The terms reach ~1e3 m/s² at these states: rounding of M's solve is ~1e-10 of them.
        CHECK(condition >= -1e-8 * (1.0 + std::abs(k0 * b[k]) + std::abs(bdd[k]) + edd.cwiseAbs().maxCoeff()));
        if (std::abs(condition) < 1e-6) ++acting;
      }
    }
  }
  CHECK(acting > 30);  // the filter bound at some of these states: the check is not vacuous
}

TEST_CASE("task_cbf never commands a torque outside its box", "[control][task]") {
  const std::string box = "[20, 20, 20, 20, 3, 3, 3]";
  const auto s = scenario::load_scenario(config("fr3_task_space.yaml"), {"controllers=[{type: task_cbf, tau_max: " + box + "}]"});
  const auto& law = *s.controllers[0].law;
  const auto limit = scenario::load_scenario(config("fr3_pick_place.yaml"), {"plant.torque_limit=" + box}).problem.torque_limit;
  REQUIRE(limit);
  int at_box = 0;
  for (const auto& in : states_around_reference(s, 300, 4)) {
    const auto r = test::evaluate(law, in, law.z0());
    REQUIRE(r.status == control::ControlStatus::ok);
    CHECK((r.tau.cwiseAbs() - *limit).maxCoeff() <= 1e-9);
    if ((r.tau.cwiseAbs() - *limit).maxCoeff() > -1e-9) ++at_box;
  }
  CHECK(at_box > 30);  // the box bound
}

TEST_CASE("task_cbf keeps the tip's box where its nominal leaves it, with an exact model", "[control][task][sim]") {
  const auto s = scenario::parse_scenario(kSoftNominal, "soft_nominal.yaml");
  test::Recorder none;
  const auto nominal = sim::simulate(*s.plant, *s.controllers[0].law, s.problem, s.simulation, none);
  const auto filtered = sim::simulate(*s.plant, *s.controllers[1].law, s.problem, s.simulation, none);
  CHECK_FALSE(nominal.constraint.kept);
  CHECK(filtered.end.reason == sim::EndReason::completed);
  CHECK(filtered.constraint.kept);
  CHECK(filtered.constraint.max_ratio_run.maxCoeff() < 1.0);
}

TEST_CASE("task_cbf in a joint-space scenario is refused naming what it needs", "[control][task]") {
  CHECK_THROWS_WITH(scenario::load_scenario(config("pick_place.yaml"), {"controllers.+={type: task_cbf}"}),
                    Catch::Matchers::Contains("controllers.task_cbf.type: task_cbf keeps the tip in a task-space box"));
}
