// A design's stop rule (experiment::StopRule) on real runs: each run ends
// at the first sample from which its verdict is certain, found here
// independently on the whole run's samples, and is that run up to there.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "../sim_support.hpp"
#include "elbench/base/units.hpp"
#include "elbench/experiment/run_cell.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/metrics_window.hpp"
#include "elbench/sim/simulate.hpp"

using namespace elbench;

namespace {

const std::string kSmall = std::string(ELBENCH_SOURCE_DIR) + "/test/data/tune_small.yaml";

struct Whole {
  scenario::Scenario s;
  scenario::ControllerSpec spec;
  std::vector<sim::Sample> window;  ///< the whole run's window samples, in order
};

Whole whole_run(const std::string& law) {
  Whole w{scenario::load_scenario(kSmall, {}), {}, {}};
  w.spec = experiment::select_controllers(w.s, {law}).front();
  test::Recorder all;
  sim::SimulationOptions options = w.s.simulation;
  options.window_start = w.s.window_start;
  options.window_end = w.s.window_end;
  REQUIRE(sim::simulate(*w.s.plant, *w.spec.law, w.s.problem, options, all).completed());
  for (const sim::Sample& x : all.samples) {
    if (sim::in_metrics_window(x.t, w.s.window_start, w.s.window_end)) w.window.push_back(x);
  }
  return w;
}

}  // namespace

TEST_CASE("a p99 budget ends a run where enough window samples are over it to decide the percentile",
          "[experiment][stop_rule]") {
  const Whole w = whole_run("asmc");
  const auto n = static_cast<long>(w.window.size());
  // A budget half the whole run's largest |τ_1|: broken, and not at once.
  double largest = 0.0;
  for (const auto& x : w.window) largest = std::max(largest, std::abs(x.tau[0]));
  const double budget = 0.5 * largest;
  // The type-7 percentile of n values is at least the order statistic
  // ⌊0.99 (n − 1)⌋: decided when n minus that many samples are over.
  const long needed = n - static_cast<long>(std::floor(0.99 * static_cast<double>(n - 1)));
  double decided_at = -1.0;
  long over = 0;
  for (const auto& x : w.window) {
    if (std::abs(x.tau[0]) > budget && ++over == needed) {
      decided_at = x.t;
      break;
    }
  }
  REQUIRE(decided_at > w.s.window_start);  // else the case says nothing

  experiment::StopRule rule;
  rule.torque_p99 = Vector::Constant(2, budget);
  rule.torque_p99->coeffRef(1) = 1e9;  // joint 2 never binds
  const auto stopped = experiment::run_controller(w.s, w.spec, "", nullptr, {}, rule);
  CHECK(stopped.result.end.reason == sim::EndReason::stopped_over_budget);
  CHECK(stopped.result.end.t == decided_at);
  CHECK_THAT(stopped.result.end.detail, Catch::Contains("joint 1"));
  const auto whole = experiment::run_controller(w.s, w.spec);
  CHECK(whole.metrics[metrics::p99_tau][0] > budget);  // the completed run is over it, as decided
  // Up to its end the stopped run is the whole one: its window's peak error so far is the whole run's there.
  double peak = 0.0;
  for (const auto& x : w.window) {
    if (x.t > decided_at) break;
    peak = std::max(peak, std::abs(x.q[0] - x.q_ref[0]));
  }
  CHECK(stopped.metrics[metrics::peak_e][0] == peak);
}

TEST_CASE("an RMS budget and a race end a run where the window's sums decide them", "[experiment][stop_rule]") {
  const Whole w = whole_run("pd_gravity");
  const auto n = static_cast<double>(w.window.size());
  const auto whole = experiment::run_controller(w.s, w.spec);
  // Each at 0.8 of the whole run's value: broken near the end, not at once.
  const double rms_tau = 0.8 * whole.metrics[metrics::rms_tau].maxCoeff();
  const double rms_e_deg = 0.8 * whole.metrics[metrics::rms_e].maxCoeff() * kDegPerRad;
  const auto first_over = [&](auto value_of, double limit) {
    Vector sum = Vector::Zero(2);
    for (const auto& x : w.window) {
      sum += value_of(x).cwiseAbs2();
      if ((sum / n).cwiseSqrt().maxCoeff() >= limit) return x.t;
    }
    return -1.0;
  };
  const double tau_at = first_over([](const sim::Sample& x) -> Vector { return x.tau; }, std::nextafter(rms_tau, 1e9));
  const double e_at = first_over([](const sim::Sample& x) -> Vector { return (x.q - x.q_ref) * kDegPerRad; }, rms_e_deg);
  REQUIRE(tau_at > w.s.window_start);
  REQUIRE(e_at > w.s.window_start);

  experiment::StopRule budget;
  budget.torque_rms = Vector::Constant(2, rms_tau);
  const auto over = experiment::run_controller(w.s, w.spec, "", nullptr, {}, budget);
  CHECK(over.result.end.reason == sim::EndReason::stopped_over_budget);
  CHECK(over.result.end.t == tau_at);

  experiment::StopRule race;
  race.race = experiment::objective_named("rms_e_deg");
  race.race_above = rms_e_deg;
  const auto raced = experiment::run_controller(w.s, w.spec, "", nullptr, {}, race);
  CHECK(raced.result.end.reason == sim::EndReason::stopped_by_race);
  CHECK(raced.result.end.t == Approx(e_at).margin(1e-12));

  // A race it wins and budgets it keeps: the whole run, figure for figure.
  race.race_above = 1.01 * whole.metrics[metrics::rms_e].maxCoeff() * kDegPerRad;
  race.torque_rms = Vector::Constant(2, 1.01 * whole.metrics[metrics::rms_tau].maxCoeff());
  race.torque_p99 = Vector::Constant(2, 1.01 * whole.metrics[metrics::p99_tau].maxCoeff());
  race.at_violation = true;
  const auto kept = experiment::run_controller(w.s, w.spec, "", nullptr, {}, race);
  CHECK(kept.result.completed());
  for (int m = 0; m < metrics::kMetricCount; ++m) CHECK(kept.metrics.values[m] == whole.metrics.values[m]);
}

TEST_CASE("a stop rule's identity names every part that can truncate a run", "[experiment][stop_rule]") {
  experiment::StopRule none;
  CHECK(none.identity().empty());
  CHECK_FALSE(none.any());
  experiment::StopRule a;
  a.at_violation = true;
  experiment::StopRule b = a;
  b.torque_p99 = Vector::Constant(2, 40.0);
  experiment::StopRule c = b;
  c.race_above = 0.5;
  std::atomic<bool> flag{false};
  experiment::StopRule d = c;
  d.decided = &flag;  // a run-time flag, not a rule
  CHECK(a.identity() != b.identity());
  CHECK(b.identity() != c.identity());
  CHECK(c.identity() == d.identity());
  CHECK_FALSE(a.identity().empty());
}
