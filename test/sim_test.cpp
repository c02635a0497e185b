// The simulator against independent facts: the reference's derivatives,
// energy of a free swing across an exact payload event, dopri5 against rk4,
// failure outcomes, and thread-independent results.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "elbench/base/anchored_sincos.hpp"
#include "elbench/metrics/tracking_metrics.hpp"
#include "elbench/model/three_link_arm.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/simulate.hpp"
#include "elbench/study/run_study.hpp"
#include "library_parts.hpp"
#include "planar_chain_plant.hpp"
#include "sim_support.hpp"
#include "test_support.hpp"

using namespace elbench;
using elbench::test::ConstantTorque;
using elbench::test::Recorder;
using elbench::test::V2;
using elbench::test::wide_problem;
using model::TwoLinkArm;

namespace {

/// Friction off: a conservative plant.
model::TwoLinkParameters frictionless() {
  model::TwoLinkParameters p;
  p.viscous_friction = {0.0, 0.0};
  return p;
}

std::string scenario_path(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name; }

/// Every (scheme, control mode) pair the library ships.
std::vector<std::pair<std::string, sim::ControlMode>> modes() {
  return {{"dopri5", sim::ControlMode::continuous},
          {"rk4", sim::ControlMode::continuous},
          {"cvode_bdf", sim::ControlMode::continuous},
          {"rk4", sim::ControlMode::sampled},
          {"dopri5", sim::ControlMode::sampled}};
}

}  // namespace

TEST_CASE("quintic reference: derivatives, rest to rest, holds between moves", "[sim]") {
  const sim::ReferenceTrajectory ref(V2(1.0, -2.0), {{10, 10, V2(0.5, -1.5)}, {25, 5, V2(1.0, -1.0)}});
  struct Point {
    Vector q = Vector(2), qd = Vector(2), qdd = Vector(2);
  };
  const auto at = [&](double t) {
    Point p;
    ref.at(t, p.q, p.qd, p.qdd);
    return p;
  };
  // Rest at both ends of each move, exact positions.
  for (double t : {0.0, 10.0, 20.0, 22.0, 25.0, 30.0, 40.0}) CHECK(at(t).qd.norm() < 1e-15);
  CHECK((at(5.0).q - V2(1.0, -2.0)).norm() == 0.0);
  CHECK((at(22.0).q - V2(0.5, -1.5)).norm() < 1e-15);
  CHECK((at(40.0).q - V2(1.0, -1.0)).norm() == 0.0);
  CHECK((at(15.0).q - V2(0.75, -1.75)).norm() < 1e-15);  // p(1/2) = 1/2 by symmetry
  // q̇_d, q̈_d are derivatives of q_d: central differences, truncation ≈ h² |q⁽³⁾| ≈ 1e-10.
  const double h = 1e-5;
  for (double t : {10.3, 13.0, 17.7, 25.4, 28.9}) {
    const auto r = at(t);
    CHECK(((at(t + h).q - at(t - h).q) / (2 * h) - r.qd).norm() < 1e-8);
    CHECK(((at(t + h).qd - at(t - h).qd) / (2 * h) - r.qdd).norm() < 1e-8);
  }
}

TEST_CASE("the disturbance: the paper's sin/cos pair exactly, any phase", "[sim]") {
  const sim::Disturbance paper(V2(2.0, 3.0), 0.1, V2(0.0, M_PI / 2));
  Vector d(2);
  for (double t : {0.0, 1.7, 42.0, 149.9}) {
    paper.at(t, d);
    double s, c;
    AnchoredSinCos().at(0.1 * t, s, c);
    // Quarter-turn phases are exact: d2 = 3 cos(w t) carries no cos 90° ≈
    // 6e-17 share of sin(w t), bit for bit.
    CHECK(d[0] == 2.0 * s);
    CHECK(d[1] == 3.0 * c);
    CHECK(d[0] == Approx(2.0 * std::sin(0.1 * t)).margin(2e-15));  // a few ulp from libm (test/math_test.cpp)
    CHECK(d[1] == Approx(3.0 * std::cos(0.1 * t)).margin(2e-15));
  }
  const sim::Disturbance shifted(V2(1.5, 0.5), 2.0, V2(0.3, -2.0));
  shifted.at(0.8, d);
  // The addition theorem's few roundings: within 1e-14 relative.
  CHECK(d[0] == Approx(1.5 * std::sin(2.0 * 0.8 + 0.3)).epsilon(1e-14));
  CHECK(d[1] == Approx(0.5 * std::sin(2.0 * 0.8 - 2.0)).epsilon(1e-14));
  const sim::Disturbance none;
  none.at(3.0, d);
  CHECK(d == V2::Zero());  // built without amplitudes: d = 0 for any n
}

TEST_CASE("payloads add while present and their times split the run", "[sim]") {
  const std::vector<model::PayloadEvent> p{{30, 52, 0.5}, {40, 60, 1.0}, {0, 5, 2.0}};
  CHECK(model::payload_at(p, 29.999) == 0.0);
  CHECK(model::payload_at(p, 30.0) == 0.5);  // present on [attach, detach)
  CHECK(model::payload_at(p, 45.0) == 1.5);
  CHECK(model::payload_at(p, 52.0) == 1.0);
  CHECK(model::payload_at(p, 0.0) == 2.0);
  CHECK(model::event_times(p, 55.0) == std::vector<double>{5, 30, 40, 52});  // 0 and 60 are outside (0, 55)
}

TEST_CASE("dopri5 conserves a free swing's energy, exactly across a payload event", "[sim]") {
  // Every path of the simulator: n = 2 and 3 fixed-size, n = 4 sized at run time.
  const std::vector<std::pair<std::string, std::shared_ptr<const model::Plant>>> plants{
      {"two_link", std::make_shared<TwoLinkArm>(frictionless())},
      {"three_link", std::make_shared<model::ThreeLinkArm>(model::ThreeLinkParameters{
                         {1.0, 1.0, 0.5}, {1.0, 0.8, 0.4}, {0.5, 0.4, 0.2}, 0.05, 9.81, {0.0, 0.0, 0.0}, {}})},
      {"planar_chain n=4", std::make_shared<test::PlanarChain>(std::vector<double>{1.0, 0.8, 0.6, 0.4},
                                                                 std::vector<double>{0.6, 0.5, 0.4, 0.3},
                                                                 std::vector<double>{0.3, 0.25, 0.2, 0.15}, 0.03, 9.81,
                                                                 std::vector<double>{0.0, 0.0, 0.0, 0.0})},
  };
  for (const auto& [name, plant] : plants) {
    DYNAMIC_SECTION(name) {
      const int n = plant->dofs();
      Vector q0 = Vector::LinSpaced(n, 0.3, 1.0);
      sim::Problem problem = wide_problem(q0);
      problem.payloads = {{1.2345, 10.0, 0.8}};  // attached mid-swing, at no log time
      sim::SimulationOptions opt;
      opt.duration = 3.0;
      const ConstantTorque zero(Vector::Zero(n));
      Recorder rec;
      const auto result = sim::simulate(*plant, zero, problem, opt, rec);
      REQUIRE(result.end.reason == sim::EndReason::completed);
      REQUIRE(rec.samples.size() == 3001);
      // Energy is conserved on each side of the event, but its value jumps
      // there (the tip gains mass at unchanged velocity). A step straddling
      // the event would mix the two plants and drift. rtol 1e-7 over ~1e4
      // steps: ≈ 1e-6 J.
      // An init-capture: C++17 lambdas cannot capture a structured binding (clang refuses it).
      const auto energy = [&arm = *plant](double payload, const sim::Sample& s) {
        return arm.kinetic_energy(s.q, s.qd, payload) + arm.potential_energy(s.q, payload);
      };
      const double e_before = energy(0.0, rec.samples.front()), e_after = energy(0.8, rec.samples[1300]);
      for (const auto& s : rec.samples) {
        if (s.t < 1.2345) CHECK(energy(0.0, s) == Approx(e_before).margin(1e-5));
        if (s.t > 1.2345) CHECK(energy(0.8, s) == Approx(e_after).margin(1e-5));
      }
      CHECK(std::abs(e_after - e_before) > 0.1);  // the event really changed the plant
    }
  }
}

TEST_CASE("dopri5 and rk4 agree on a smooth closed loop", "[sim]") {
  auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                   {"simulation.duration=40", "metrics.window=[20,40]"});
  for (const char* name : {"computed_torque", "pd_gravity", "ablf"}) {
    const auto spec = study::select_controllers(s, {name}).front();
    s.simulation.integrator = "dopri5";
    const auto a = study::run_controller(s, spec);
    s.simulation.integrator = "rk4";
    const auto b = study::run_controller(s, spec);
    REQUIRE(a.result.end.reason == sim::EndReason::completed);
    REQUIRE(b.result.end.reason == sim::EndReason::completed);
    // Two integrators of different order and step: agreement to 1e-4
    // relative is far tighter than any modelling slip, looser than either's
    // own error (dopri5 rtol 1e-7; rk4 at 1e-4 s, error ≈ 1e-10).
    for (int j = 0; j < 2; ++j) {
      CHECK(a.metrics[metrics::rms_e][j] == Approx(b.metrics[metrics::rms_e][j]).epsilon(1e-4));
      CHECK(a.metrics[metrics::peak_ed][j] == Approx(b.metrics[metrics::peak_ed][j]).epsilon(1e-4));
    }
  }
}

TEST_CASE("a barrier law pushed against its bound stops with partial metrics, and the verdicts tell why", "[sim]") {
  // With cvode_bdf this is the dopri5 fallback's case: CVODE's error test
  // fails down to the minimum step at the boundary (CV_ERR_FAILURE) with
  // every stage inside the domain; before the fallback it read 'diverged'.
  // In continuous control the accepted state never leaves the bound (a
  // step whose stages do is rejected): the solver's step floor ends the
  // run and the true arm kept its bound. Sampled, the law measures its
  // error outside the bound at a tick after the true arm crossed.
  for (const auto& [integrator, control] : modes()) {
    auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                     {"disturbance.amplitude=[400,400]", "simulation.duration=30", "metrics.window=[20,30]"});
    s.simulation.integrator = integrator;
    s.simulation.control = control;
    const auto run = study::run_controller(s, study::select_controllers(s, {"ablf"}).front());
    INFO(integrator << (control == sim::ControlMode::sampled ? " sampled" : " continuous"));
    if (control == sim::ControlMode::continuous) {
      CHECK(run.result.end.reason == sim::EndReason::step_floor);
      CHECK(run.result.constraint.kept);
    } else {
      CHECK(run.result.end.reason == sim::EndReason::law_domain_exit);
      CHECK(run.result.end.true_state_inside == false);
      CHECK_FALSE(run.result.constraint.kept);
      CHECK(run.result.constraint.violated_at <= run.result.end.t);
    }
    CHECK(run.result.end.t > 0.0);
    CHECK(run.result.end.t < 30.0);
    CHECK(run.metrics.run_samples > 0);
    CHECK(run.metrics[metrics::max_bound_ratio].allFinite());
  }
}

TEST_CASE("proposed as a 1 kHz digital controller leaves its domain within 5 ms", "[sim]") {
  // The spec's expected result, not a bug: e2(0) = 180° against b2(0) = 185°.
  const auto s = scenario::load_scenario(scenario_path("pick_place_sampled_1khz.yaml"));
  const auto run = study::run_controller(s, study::select_controllers(s, {"proposed"}).front());
  CHECK(run.result.end.reason == sim::EndReason::law_domain_exit);
  CHECK(run.result.end.t <= 0.005);
  CHECK(run.metrics.window_samples == 0);  // failed before the window: no window metrics
}

TEST_CASE("non-finite torque is 'diverged', never a crash", "[sim]") {
  const ConstantTorque nan_law(V2(std::nan(""), 0.0));
  for (const auto& [integrator, control] : modes()) {
    const TwoLinkArm arm;
    sim::SimulationOptions opt;
    opt.duration = 1.0;
    opt.integrator = integrator;
    opt.control = control;
    Recorder rec;
    const auto r = sim::simulate(arm, nan_law, wide_problem(V2(0.1, 0.2)), opt, rec);
    CHECK(r.end.reason == sim::EndReason::diverged);
    CHECK(r.end.t == 0.0);
  }
}

TEST_CASE("a run past its work budget ends 'budget_exhausted', in every scheme", "[sim]") {
  // 100 evaluations per simulated second over 1 s: a few steps, then the end.
  for (const auto& [integrator, control] : modes()) {
    INFO(integrator << (control == sim::ControlMode::sampled ? " sampled" : " continuous"));
    auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                     {"simulation.duration=1", "metrics.window=[0,1]", "simulation.work_budget=100"});
    s.simulation.integrator = integrator;
    s.simulation.control = control;
    auto spec = study::select_controllers(s, {"pd_gravity"}).front();
    const auto run = study::run_controller(s, spec);
    CHECK(run.result.end.reason == sim::EndReason::budget_exhausted);
    CHECK(run.result.end.t < 1.0);
    // The budget bounds the work: the last failing stages are all that is
    // spent past it (dopri5 quarters its step down to 1e-12 s, CVODE retries).
    CHECK(run.result.rhs_evaluations < 100 + 400);
  }
}

TEST_CASE("a loop too stiff for its scheme ends within its budget, not in minutes", "[sim]") {
  // The case: ASMC with lambda = 1e7 took minutes for 0.5 s by dopri5.
  const auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                         {"simulation.duration=0.5", "metrics.window=[0,0.5]",
                                          "controllers.asmc.lambda=[1e7,1e7]"});
  const auto run = study::run_controller(s, study::select_controllers(s, {"asmc"}).front());
  CHECK(run.result.end.reason != sim::EndReason::completed);
  CHECK(run.result.rhs_evaluations <= 500000 + 400);  // 1e6 per simulated second
}

TEST_CASE("every controller keeps its adaptive state bounded on the nominal plant", "[sim][contract]") {
  const auto shipped = scenario::load_scenario(scenario_path("pick_place.yaml"));
  for (const std::string& type : test::kLibraryLaws) {  // every law of the library, not pick_place's nine
    std::vector<std::string> sets{"simulation.duration=35", "metrics.window=[20,35]"};
    for (const std::string& set : test::sets_for(shipped, type)) sets.push_back(set);
    const auto s = scenario::load_scenario(scenario_path("pick_place.yaml"), sets);
    const scenario::ControllerSpec spec = study::select_controllers(s, {type}).front();
    DYNAMIC_SECTION(spec.name) {
      Recorder rec;
      const auto r = sim::simulate(*s.plant, *spec.law, s.problem, s.simulation, rec);
      CHECK(r.end.reason == sim::EndReason::completed);
      double largest = 0.0;
      for (const auto& smp : rec.samples) largest = std::max(largest, smp.z.size() ? smp.z.cwiseAbs().maxCoeff() : 0.0);
      // Leakage (η, σ > 0) keeps estimates of order ‖s‖χ/η; 1e4 flags a runaway.
      CHECK(largest < 1e4);
      CHECK(rec.samples.back().tau.allFinite());
    }
  }
}

TEST_CASE("results do not depend on the number of threads", "[sim][study]") {
  // The closed-form arm, and the same arm from a URDF: KDL's solvers keep
  // references to their chain, whose joints cache poses, so runs in parallel
  // threads raced until each evaluation got its own.
  const std::string plant = GENERATE(as<std::string>{}, "plant.model=two_link",
                                     "plant={model: urdf, file: ../models/two_link.urdf, tip: tool}");
  INFO(plant);
  const auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                         {plant, "simulation.duration=25", "metrics.window=[20,25]"});
  study::StudyOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = study::run_study(s, one), b = study::run_study(s, two);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].name == b[i].name);
    CHECK(a[i].result.accepted_steps == b[i].result.accepted_steps);
    CHECK(a[i].metrics[metrics::rms_e] == b[i].metrics[metrics::rms_e]);  // bit for bit
    CHECK(a[i].metrics[metrics::tv_tau] == b[i].metrics[metrics::tv_tau]);
  }
}

TEST_CASE("the 99th percentile of |τ| and the time at the torque limit, over the window", "[metrics]") {
  // τ1 = −k at the k-th of 201 window samples: |τ1| runs over 0..200, whose
  // type-7 quantile at 0.99 is 0.99 · 200 = 198; a spike outside the window
  // does not count. τ2 = 3 throughout. With limits of 150 and 10 N·m, τ1 is
  // at its limit in 51 of the 201 window samples (150..200), τ2 never.
  metrics::MetricsPlan plan;
  plan.t0 = 1.0;
  plan.t1 = 3.0;
  plan.log_rate = 100.0;
  plan.torque_limit = Vector(V2(150.0, 10.0));
  metrics::MetricsAccumulator acc(2, plan);
  sim::Sample s(2, 0);
  s.q.setZero();
  s.q_ref.setZero();
  s.qd.setZero();
  s.qd_ref.setZero();
  s.b = V2(1.0, 1.0);
  for (int k = 0; k <= 400; ++k) {
    s.t = k * 0.01;
    const int w = k - 100;  // 0..200 inside the window [1, 3]
    s.tau = V2(w >= 0 && w <= 200 ? -w : 1e6, 3.0);
    acc.on_sample(s);
  }
  const auto m = acc.result(sim::ConstraintVerdict{true, 0.0, -1, V2(0, 0), V2(0, 0), 0});
  CHECK(m[metrics::p99_tau][0] == Approx(198.0));
  CHECK(m[metrics::p99_tau][1] == 3.0);
  CHECK(m[metrics::peak_tau][0] == 200.0);
  CHECK(m[metrics::saturated_share][0] == Approx(51.0 / 201.0));
  CHECK(m[metrics::saturated_share][1] == 0.0);
}

TEST_CASE("a law's relaxation: the share of window samples with a slack, and the largest there", "[metrics]") {
  metrics::MetricsAccumulator acc(2, 1.0, 3.0);
  sim::Sample s(2, 0);
  s.q.setZero(), s.q_ref.setZero(), s.qd.setZero(), s.qd_ref.setZero();
  s.b = V2(1.0, 1.0);
  for (int k = 0; k <= 400; ++k) {  // window [1, 3]: samples 100..300
    s.t = k * 0.01;
    // Outside the window a large slack (not counted); inside, 50 samples at
    // k / 100, 151 at a zero the QP returns as 1e-12 (below kRelaxed).
    s.relaxation = k < 100 || k > 300 ? 1e3 : (k < 150 ? k / 100.0 : 1e-12);
    acc.on_sample(s);
  }
  const auto m = acc.result(sim::ConstraintVerdict{});
  CHECK(m.window_samples == 201);
  CHECK(m.relaxed_samples == 50);
  CHECK(m.peak_relaxation == 1.49);
}

TEST_CASE("metrics on a synthetic signal", "[metrics]") {
  metrics::MetricsAccumulator acc(2, 1.0, 3.0);
  sim::Sample s(2, 0);
  s.q_ref.setZero();
  s.qd.setZero();
  s.qd_ref.setZero();
  for (int k = 0; k <= 400; ++k) {
    s.t = k * 0.01;  // 0..4 s; the window [1, 3] holds k = 100..300: 201 samples
    s.q = V2(0.02, (k % 2 ? 0.03 : -0.03));
    s.b = V2(0.04, 0.03);
    s.tau = V2(k % 2 ? 1.0 : -1.0, 2.0);
    acc.on_sample(s);
  }
  sim::ConstraintVerdict verdict;  // the bound figures are the continuous check's: passed through
  verdict.max_ratio_window = V2(0.5, 1.0);
  verdict.max_ratio_run = V2(0.6, 1.1);
  const auto m = acc.result(verdict);
  CHECK(m.window_samples == 201);
  CHECK(m[metrics::rms_e][0] == Approx(0.02));
  CHECK(m[metrics::rms_e][1] == Approx(0.03));
  CHECK(m[metrics::peak_e][1] == Approx(0.03));
  CHECK(m[metrics::tv_tau][0] == Approx(2.0 * 200));  // ±1 alternating: 200 jumps of 2 inside the window
  CHECK(m[metrics::tv_tau][1] == 0.0);
  CHECK(m[metrics::rms_tau][1] == Approx(2.0));
  CHECK(m[metrics::max_bound_ratio][0] == 0.5);
  CHECK(m[metrics::max_bound_ratio_run][1] == 1.1);
  CHECK(m[metrics::bound_margin][0] == Approx(0.5));
  CHECK(m[metrics::bound_margin][1] == Approx(0.0).margin(1e-15));
  CHECK(m[metrics::outside_share][1] == Approx(1.0));  // |e2| = b2 counts as outside
  CHECK(m[metrics::outside_share][0] == 0.0);
}
