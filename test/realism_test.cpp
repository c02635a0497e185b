// The sensing and actuation layer against its stated semantics
// (docs/realism.md): the noise's statistics and its pairing across
// controllers and threads, encoder steps, delays that shift a known input
// by exactly k periods, the difference estimate and its low-pass, and the
// rate limit and actuator lag against their closed-form step responses.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "elbench/base/counter_noise.hpp"
#include "elbench/base/units.hpp"
#include "elbench/metrics/tracking_metrics.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/sim/actuation.hpp"
#include "elbench/sim/sensing.hpp"
#include "elbench/sim/simulate.hpp"
#include "elbench/study/run_study.hpp"
#include "sim_support.hpp"

using namespace elbench;
using elbench::test::ConstantTorque;
using elbench::test::Recorder;
using elbench::test::wide_problem;

namespace {

/// Sampled at 1 kHz and logged at the ticks.
sim::SimulationOptions sampled_1khz(double duration) {
  sim::SimulationOptions o;
  o.duration = duration;
  o.integrator = "rk4";
  o.control = sim::ControlMode::sampled;
  o.control_rate = 1000;
  o.log_rate = 1000;
  o.dt = 1e-4;
  return o;
}

std::string config(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name; }

}  // namespace

TEST_CASE("counter noise: standard normal, and a function of its address alone", "[realism]") {
  // 1e5 draws: the sample mean's standard error is 1/sqrt(1e5) = 0.0032 and
  // the variance's sqrt(2/1e5) = 0.0045; 5 standard errors each.
  constexpr int count = 100000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < count; ++k) {
    const double x = counter_gaussian(7, 0, static_cast<std::uint64_t>(k), 1);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / count, variance = sum2 / count - mean * mean;
  CHECK(std::abs(mean) < 0.016);
  CHECK(std::abs(variance - 1.0) < 0.023);
  CHECK(counter_gaussian(7, 3, 11, 2) == counter_gaussian(7, 3, 11, 2));
  CHECK(counter_gaussian(7, 3, 11, 2) != counter_gaussian(7, 4, 11, 2));  // another run of a sweep
  CHECK(counter_gaussian(7, 3, 11, 2) != counter_gaussian(8, 3, 11, 2));  // another seed
}

TEST_CASE("the encoder reports whole counts, within half a count of the truth", "[realism]") {
  sim::SensingOptions o;
  o.encoder_counts = 4096;
  sim::Sensors sensors(o, 2, 1e-3);
  const double step = 2 * M_PI / 4096;
  for (long k = 0; k < 200; ++k) {
    const double truth = -1.3 + 0.0137 * static_cast<double>(k);
    Vector q{{truth, -truth}}, qd{{0.5, 0.5}};
    sensors.measure(k, q, qd);
    for (int i = 0; i < 2; ++i) {
      const double counts = q[i] / step;
      CHECK(std::abs(counts - std::round(counts)) < 1e-9);
      CHECK(std::abs(q[i] - (i ? -truth : truth)) <= step / 2 * (1 + 1e-12));
    }
    CHECK(qd[0] == 0.5);  // measured velocity, no noise: the truth
  }
}

TEST_CASE("a measurement delay shifts a known input by exactly k periods", "[realism]") {
  sim::SensingOptions o;
  o.delay_periods = 3;
  sim::Sensors sensors(o, 1, 1e-3);
  for (long k = 0; k < 20; ++k) {
    Vector q{{0.25 * static_cast<double>(k)}}, qd{{-static_cast<double>(k)}};
    sensors.measure(k, q, qd);
    const double from = static_cast<double>(std::max(0L, k - 3));  // tick 0's before the first 3
    CHECK(q[0] == 0.25 * from);
    CHECK(qd[0] == -from);
  }
}

TEST_CASE("the difference estimate of a ramp is its slope, and its low-pass is 1 - (1 - a)^k", "[realism]") {
  constexpr double period = 1e-3, slope = 0.7, cutoff = 20;  // s, rad/s, Hz
  const double alpha = 1 - std::exp(-2 * M_PI * cutoff * period);
  for (const bool filtered : {false, true}) {
    sim::SensingOptions o;
    o.velocity = sim::VelocitySource::difference;
    if (filtered) o.velocity_cutoff = cutoff;
    sim::Sensors sensors(o, 1, period);
    for (long k = 0; k < 100; ++k) {
      Vector q{{slope * period * static_cast<double>(k)}}, qd{{123.0}};  // the true q̇ is never seen
      sensors.measure(k, q, qd);
      // Tick 0 has no earlier sample: 0. Then the slope, at once or through
      // v_k = v_{k-1} + a (slope - v_{k-1}) from v_0 = 0.
      const double expected = k == 0 ? 0.0 : filtered ? slope * (1 - std::pow(1 - alpha, static_cast<double>(k))) : slope;
      CHECK(qd[0] == Approx(expected).epsilon(1e-9));
    }
  }
}

TEST_CASE("actuation: a delay of k periods, and a rate limit's ramp to a step", "[realism]") {
  constexpr double period = 1e-3;
  sim::ActuationOptions o;
  o.delay_periods = 2;
  o.rate_limit = Vector{{500.0}};  // N·m/s: 0.5 N·m per tick
  sim::Actuators actuators(o, 1, period);
  for (long k = 0; k < 30; ++k) {
    Vector u{{10.0}};  // a step of 10 N·m at tick 0
    actuators.command(k, u);
    // Nothing arrives for 2 ticks, then it ramps 0.5 N·m per tick to 10.
    const double expected = k < 2 ? 0.0 : std::min(10.0, 0.5 * static_cast<double>(k - 1));
    CHECK(u[0] == Approx(expected).margin(1e-12));
  }
}

TEST_CASE("an actuator lag's response to a step is 1 - exp(-t / T_a)", "[realism]") {
  const model::TwoLinkArm arm{model::TwoLinkParameters{}};
  const Vector q0{{0.3, -0.4}}, step{{4.0, -2.0}};
  sim::Problem p = wide_problem(q0);
  p.actuation.time_constant = 0.02;  // s
  const ConstantTorque law(step);
  for (const auto mode : {sim::ControlMode::continuous, sim::ControlMode::sampled}) {
    sim::SimulationOptions o = sampled_1khz(0.1);
    o.control = mode;
    o.integrator = "dopri5";
    o.rtol = 1e-10;
    o.atol = 1e-12;
    Recorder rec;
    REQUIRE(sim::simulate(arm, law, p, o, rec).end.reason == sim::EndReason::completed);
    double worst = 0;
    for (const auto& s : rec.samples) {
      const Vector expected = step * (1 - std::exp(-s.t / 0.02));
      worst = std::max(worst, (s.tau - expected).cwiseAbs().maxCoeff());
    }
    // dopri5 at rtol 1e-10 on a linear lag: its error is ~1e-10 of 4 N·m.
    CHECK(worst < 1e-8);
  }
}

TEST_CASE("every controller of a run sees the same noise, whatever it does", "[realism]") {
  const model::TwoLinkArm arm{model::TwoLinkParameters{}};
  sim::Problem p = wide_problem(Vector{{0.3, -0.4}});
  p.sensing.noise_q = Vector{{0.01, 0.02}};  // rad
  p.sensing.seed = 5;
  const sim::SimulationOptions o = sampled_1khz(0.05);
  // Two laws that drive the arm differently: the noise ε_k = (q̂_k − q(t_k)) / σ
  // they were shown must be the same sequence.
  std::vector<std::vector<Vector>> noise;
  for (const Vector& tau : {Vector{{0.0, 0.0}}, Vector{{30.0, -10.0}}}) {
    const ConstantTorque law(tau);
    Recorder rec;
    REQUIRE(sim::simulate(arm, law, p, o, rec).end.reason == sim::EndReason::completed);
    REQUIRE(law.seen.size() >= 50);
    std::vector<Vector> eps;
    for (std::size_t k = 0; k < 50; ++k) {  // the log samples sit at the ticks
      REQUIRE(rec.samples[k].t == Approx(static_cast<double>(k) * 1e-3).margin(1e-15));
      eps.push_back((law.seen[k] - rec.samples[k].q).cwiseQuotient(p.sensing.noise_q));
    }
    noise.push_back(eps);
  }
  for (std::size_t k = 0; k < 50; ++k) CHECK((noise[0][k] - noise[1][k]).cwiseAbs().maxCoeff() < 1e-9);
  // And it is noise: the pushed arm moved, the noise did not follow it.
  CHECK(noise[0][10].cwiseAbs().maxCoeff() > 1e-3);
}

TEST_CASE("the realistic scenario's results, noise included, do not depend on the number of threads", "[realism][study]") {
  const auto s = scenario::load_scenario(config("pick_place_realistic.yaml"),
                                         {"simulation.duration=25", "metrics.window=[20,25]", "sensing.noise_q_deg=0.01"});
  study::StudyOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = study::run_study(s, one), b = study::run_study(s, two);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].result.end.reason == b[i].result.end.reason);
    CHECK(a[i].result.constraint.kept == b[i].result.constraint.kept);
    CHECK((a[i].result.end.t == b[i].result.end.t || (std::isnan(a[i].result.end.t) && std::isnan(b[i].result.end.t))));
    CHECK(a[i].metrics[metrics::rms_e] == b[i].metrics[metrics::rms_e]);  // bit for bit
    CHECK(a[i].metrics[metrics::tv_tau] == b[i].metrics[metrics::tv_tau]);
  }
}

TEST_CASE("bad sensing and actuation values are refused at their key", "[realism][scenario]") {
  const std::string file = config("pick_place_realistic.yaml");
  const auto refused = [&](const std::string& set, const std::string& message, const std::string& also = "") {
    INFO(set << " " << also);
    try {
      scenario::load_scenario(file, also.empty() ? std::vector<std::string>{set} : std::vector<std::string>{set, also});
      FAIL("accepted");
    } catch (const scenario::ScenarioError& e) {
      CHECK_THAT(e.what(), Catch::Matchers::Contains(message));
    }
  };
  refused("sensing.noise_q_deg=-0.1", "sensing.noise_q_deg: must be >= 0");
  refused("sensing.encoder_counts=0", "sensing.encoder_counts: must be > 0");
  refused("sensing.encoder_counts=100.5", "must be a whole number of counts");
  refused("sensing.delay=0.0015", "sensing.delay: must be a whole number of control periods");
  refused("actuation.delay=-0.001", "actuation.delay: must be >= 0");
  refused("actuation.rate_limit=0", "actuation.rate_limit: must be > 0");
  refused("sensing.velocity_cutoff_hz=600", "below the control rate's Nyquist frequency (500 Hz)");
  refused("simulation.control=continuous", "sensing.encoder_counts: acts at the control ticks");
  refused("sensing.noise_qd_deg_s=0.1", "sensing.noise_qd_deg_s: applies to measured velocity only");
  refused("sensing={velocity_cutoff_hz: 50}", "sensing.velocity_cutoff_hz: filters the difference estimate");
  refused("actuation.time_constant=1e-6", "actuation.time_constant: must be 0 (no lag) or at least 1e-5 s");
  refused("actuation.time_constant=5e-5", "is shorter than rk4's step simulation.dt = 0.0001 s");
  // A law's own rk4 counts as much as the scenario's (it slipped past when
  // the check read simulation.integrator alone).
  try {
    scenario::load_scenario(file, {"simulation.integrator=dopri5", "controllers.ablf.integrator=rk4",
                                   "actuation.time_constant=5e-5"});
    FAIL("a law's own rk4 with a lag shorter than its step was accepted");
  } catch (const scenario::ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("actuation.time_constant: is shorter than rk4's step"));
  }
  CHECK_NOTHROW(scenario::load_scenario(file, {"simulation.integrator=dopri5", "actuation.time_constant=5e-5"}));
  refused("plant.coulomb_width=1e-4", "plant.coulomb_friction.0: with coulomb_width 0.0001 rad/s acts near rest as a viscous",
          "plant.coulomb_friction=[5, 0.3]");
}

TEST_CASE("every effect works for n joints: the 7-joint URDF arm through sensors and actuators", "[realism][urdf]") {
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/test/data/synthetic_7dof.yaml";
  const std::vector<std::string> digital{
      "simulation={duration: 2, integrator: rk4, control: sampled, dt: 1.0e-4, control_rate: 1000}",
      "metrics.window=[0,2]", "controllers=[{type: computed_torque}]"};
  std::vector<std::string> real = digital;
  real.insert(real.end(), {"plant.coulomb_friction=0.2", "plant.torque_limit=200",
                           "sensing={noise_q_deg: 0.001, encoder_counts: 1048576, velocity: difference, "
                           "velocity_cutoff_hz: 200, delay: 0.001}",
                           "actuation={delay: 0.001, rate_limit: 20000, time_constant: 0.001}"});
  const auto ideal = study::run_study(scenario::load_scenario(file, digital), {});
  const auto through = study::run_study(scenario::load_scenario(file, real), {});
  REQUIRE(through.size() == 1);
  REQUIRE(through[0].result.end.reason == sim::EndReason::completed);
  const Vector a = ideal[0].metrics[metrics::peak_e], b = through[0].metrics[metrics::peak_e];
  REQUIRE(b.size() == 7);
  // A 20-bit encoder, 1 ms each way and a 1 ms lag are small next to the
  // arm's own dynamics: every joint's peak error stays within 1.5x of the
  // same digital law with ideal sensing (measured: 1.21x at most), and the
  // effects do act (the errors are not the ideal ones).
  CHECK((b.array() < 1.5 * a.array()).all());
  CHECK((b - a).cwiseAbs().maxCoeff() > 1e-6);
}
