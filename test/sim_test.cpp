// The simulator against independent facts: the reference's derivatives,
// energy of a free swing across an exact payload event, dopri5 against rk4,
// failure outcomes, and thread-independent results.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "elbench/control/factory.hpp"
#include "elbench/metrics/tracking_metrics.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/simulate.hpp"
#include "elbench/study/run_study.hpp"
#include "test_support.hpp"

using namespace elbench;
using elbench::test::V2;
using model::TwoLinkArm;

namespace {

/// A test-only law: a constant torque (possibly NaN), no adaptive state.
class ConstantTorque final : public control::Controller<2> {
 public:
  explicit ConstantTorque(V2 tau) : tau_(tau) {}
  std::string type() const override { return "constant"; }
  int adaptive_size() const override { return 0; }
  control::AdaptiveState z0() const override { return control::AdaptiveState(0); }
  control::ControlStatus evaluate(const control::ControlInput<2>&, const control::AdaptiveState&,
                                  control::ControlOutput<2>& out) const override {
    out.tau = tau_;
    out.z_rate.resize(0);
    return control::ControlStatus::ok;
  }

 private:
  V2 tau_;
};

/// Keeps every sample (tests only: runs here are short).
struct Recorder final : sim::SampleObserver<2> {
  std::vector<sim::Sample<2>> samples;
  void on_sample(const sim::Sample<2>& s) override { samples.push_back(s); }
};

sim::Problem<2> wide_problem(V2 q0) {
  sim::Problem<2> p;
  p.initial.q = q0;
  p.reference = sim::ReferenceTrajectory<2>(q0, {});
  p.bound = {V2(10, 10), V2(10, 10), V2(0, 0)};  // never binding
  return p;
}

std::string scenario_path(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name; }

}  // namespace

TEST_CASE("quintic reference: derivatives, rest to rest, holds between moves", "[sim]") {
  const sim::ReferenceTrajectory<2> ref(V2(1.0, -2.0), {{10, 10, V2(0.5, -1.5)}, {25, 5, V2(1.0, -1.0)}});
  // Rest at both ends of each move, exact positions.
  for (double t : {0.0, 10.0, 20.0, 22.0, 25.0, 30.0, 40.0}) CHECK(ref.at(t).qd.norm() < 1e-15);
  CHECK((ref.at(5.0).q - V2(1.0, -2.0)).norm() == 0.0);
  CHECK((ref.at(22.0).q - V2(0.5, -1.5)).norm() < 1e-15);
  CHECK((ref.at(40.0).q - V2(1.0, -1.0)).norm() == 0.0);
  CHECK((ref.at(15.0).q - V2(0.75, -1.75)).norm() < 1e-15);  // p(1/2) = 1/2 by symmetry
  // q̇_d, q̈_d are derivatives of q_d: central differences, truncation ≈ h² |q⁽³⁾| ≈ 1e-10.
  const double h = 1e-5;
  for (double t : {10.3, 13.0, 17.7, 25.4, 28.9}) {
    const auto r = ref.at(t);
    CHECK(((ref.at(t + h).q - ref.at(t - h).q) / (2 * h) - r.qd).norm() < 1e-8);
    CHECK(((ref.at(t + h).qd - ref.at(t - h).qd) / (2 * h) - r.qdd).norm() < 1e-8);
  }
}

TEST_CASE("payloads add while present and their times split the run", "[sim]") {
  const std::vector<sim::PayloadEvent> p{{30, 52, 0.5}, {40, 60, 1.0}, {0, 5, 2.0}};
  CHECK(sim::payload_at(p, 29.999) == 0.0);
  CHECK(sim::payload_at(p, 30.0) == 0.5);  // present on [attach, detach)
  CHECK(sim::payload_at(p, 45.0) == 1.5);
  CHECK(sim::payload_at(p, 52.0) == 1.0);
  CHECK(sim::payload_at(p, 0.0) == 2.0);
  CHECK(sim::event_times(p, 55.0) == std::vector<double>{5, 30, 40, 52});  // 0 and 60 are outside (0, 55)
}

TEST_CASE("dopri5 conserves a free swing's energy, exactly across a payload event", "[sim]") {
  TwoLinkArm arm(test::conservative());
  sim::Problem<2> problem = wide_problem(V2(0.3, 1.0));
  problem.payloads = {{1.2345, 10.0, 0.8}};  // attached mid-swing, at no log time
  sim::SimulationOptions opt;
  opt.duration = 3.0;
  const ConstantTorque zero(V2::Zero());
  Recorder rec;
  const auto result = sim::simulate(arm, problem, zero, opt, rec);
  REQUIRE(result.outcome == sim::Outcome::ok);
  REQUIRE(rec.samples.size() == 3001);
  // Energy is conserved on each side of the event, but its value jumps there
  // (the tip gains mass at unchanged velocity). A step straddling the event
  // would mix the two plants and drift. rtol 1e-7 over ~1e4 steps: ≈ 1e-6 J.
  const TwoLinkArm before(test::conservative(), 0.0), after(test::conservative(), 0.8);
  const auto energy = [](const TwoLinkArm& a, const sim::Sample<2>& s) {
    return a.kinetic_energy(s.x.q, s.x.qd) + a.potential_energy(s.x.q);
  };
  const double e_before = energy(before, rec.samples.front()), e_after = energy(after, rec.samples[1300]);
  for (const auto& s : rec.samples) {
    if (s.t < 1.2345) CHECK(energy(before, s) == Approx(e_before).margin(1e-5));
    if (s.t > 1.2345) CHECK(energy(after, s) == Approx(e_after).margin(1e-5));
  }
  CHECK(std::abs(e_after - e_before) > 0.1);  // the event really changed the plant
  CHECK(arm.payload() == 0.8);
}

TEST_CASE("dopri5 and rk4 agree on a smooth closed loop", "[sim]") {
  auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                   {"simulation.duration=40", "metrics.window=[20,40]"});
  for (const char* name : {"computed_torque", "pd_gravity", "ablf"}) {
    const auto spec = study::select_controllers(s, {name}).front();
    s.simulation.integrator = sim::Integrator::dopri5;
    const auto a = study::run_controller(s, spec);
    s.simulation.integrator = sim::Integrator::rk4;
    const auto b = study::run_controller(s, spec);
    REQUIRE(a.result.outcome == sim::Outcome::ok);
    REQUIRE(b.result.outcome == sim::Outcome::ok);
    // Two integrators of different order and step: agreement to 1e-4
    // relative is far tighter than any modelling slip, looser than either's
    // own error (dopri5 rtol 1e-7; rk4 at 1e-4 s, error ≈ 1e-10).
    for (int j = 0; j < 2; ++j) {
      CHECK(a.metrics.rms_e[j] == Approx(b.metrics.rms_e[j]).epsilon(1e-4));
      CHECK(a.metrics.peak_ed[j] == Approx(b.metrics.peak_ed[j]).epsilon(1e-4));
    }
  }
}

TEST_CASE("a barrier law pushed out of its domain is 'violated' with partial metrics", "[sim]") {
  for (const auto integrator : {sim::Integrator::dopri5, sim::Integrator::rk4, sim::Integrator::sampled}) {
    auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                     {"plant.disturbance.amplitude=[400,400]", "simulation.duration=30", "metrics.window=[20,30]"});
    s.simulation.integrator = integrator;
    const auto run = study::run_controller(s, study::select_controllers(s, {"ablf"}).front());
    CHECK(run.result.outcome == sim::Outcome::violated);
    CHECK(run.result.t_fail > 0.0);
    CHECK(run.result.t_fail < 30.0);
    CHECK(run.metrics.run_samples > 0);
    CHECK(run.metrics.max_bound_ratio.allFinite());
  }
}

TEST_CASE("proposed as a 1 kHz digital controller leaves its domain within 5 ms", "[sim]") {
  // The spec's expected result, not a bug: e2(0) = 180° against b2(0) = 185°.
  const auto s = scenario::load_scenario(scenario_path("pick_place_sampled_1khz.yaml"));
  const auto run = study::run_controller(s, study::select_controllers(s, {"proposed"}).front());
  CHECK(run.result.outcome == sim::Outcome::violated);
  CHECK(run.result.t_fail <= 0.005);
  CHECK(run.metrics.window_samples == 0);  // failed before the window: no window metrics
}

TEST_CASE("non-finite torque is 'diverged', never a crash", "[sim]") {
  const ConstantTorque nan_law(V2(std::nan(""), 0.0));
  for (const auto integrator : {sim::Integrator::dopri5, sim::Integrator::rk4, sim::Integrator::sampled}) {
    TwoLinkArm arm;
    sim::SimulationOptions opt;
    opt.duration = 1.0;
    opt.integrator = integrator;
    Recorder rec;
    const auto r = sim::simulate(arm, wide_problem(V2(0.1, 0.2)), nan_law, opt, rec);
    CHECK(r.outcome == sim::Outcome::diverged);
    CHECK(r.t_fail == 0.0);
  }
}

TEST_CASE("every controller keeps its adaptive state bounded on the nominal plant", "[sim][contract]") {
  auto s = scenario::load_scenario(scenario_path("pick_place.yaml"), {"simulation.duration=35", "metrics.window=[20,35]"});
  for (const auto& spec : s.controllers) {
    DYNAMIC_SECTION(spec.name) {
      TwoLinkArm arm(s.plant);
      const auto c = control::make_controller(spec.type, spec.gains, arm);
      Recorder rec;
      const auto r = sim::simulate(arm, s.problem, *c, s.simulation, rec);
      CHECK(r.outcome == sim::Outcome::ok);
      double largest = 0.0;
      for (const auto& smp : rec.samples) largest = std::max(largest, smp.z.size() ? smp.z.cwiseAbs().maxCoeff() : 0.0);
      // Leakage (η, σ > 0) keeps estimates of order ‖s‖χ/η; 1e4 flags a runaway.
      CHECK(largest < 1e4);
      CHECK(rec.samples.back().tau.allFinite());
    }
  }
}

TEST_CASE("results do not depend on the number of threads", "[sim][study]") {
  const auto s = scenario::load_scenario(scenario_path("pick_place.yaml"), {"simulation.duration=25", "metrics.window=[20,25]"});
  study::StudyOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = study::run_study(s, one), b = study::run_study(s, two);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].name == b[i].name);
    CHECK(a[i].result.accepted_steps == b[i].result.accepted_steps);
    CHECK(a[i].metrics.rms_e == b[i].metrics.rms_e);  // bit for bit
    CHECK(a[i].metrics.tv_tau == b[i].metrics.tv_tau);
  }
}

TEST_CASE("metrics on a synthetic signal", "[metrics]") {
  metrics::MetricsAccumulator<2> acc(1.0, 3.0);
  for (int k = 0; k <= 400; ++k) {
    sim::Sample<2> s;
    s.t = k * 0.01;  // 0..4 s; the window [1, 3] holds k = 100..300: 201 samples
    s.x.q = V2(0.02, (k % 2 ? 0.03 : -0.03));
    s.bound.b = V2(0.04, 0.03);
    s.tau = V2(k % 2 ? 1.0 : -1.0, 2.0);
    acc.on_sample(s);
  }
  const auto m = acc.result();
  CHECK(m.window_samples == 201);
  CHECK(m.rms_e[0] == Approx(0.02));
  CHECK(m.rms_e[1] == Approx(0.03));
  CHECK(m.peak_e[1] == Approx(0.03));
  CHECK(m.tv_tau[0] == Approx(2.0 * 200));  // ±1 alternating: 200 jumps of 2 inside the window
  CHECK(m.tv_tau[1] == 0.0);
  CHECK(m.rms_tau[1] == Approx(2.0));
  CHECK(m.max_bound_ratio[0] == Approx(0.5));
  CHECK(m.max_bound_ratio[1] == Approx(1.0));
  CHECK(m.outside_share[1] == Approx(1.0));  // |e2| = b2 counts as outside
  CHECK(m.outside_share[0] == 0.0);
}
