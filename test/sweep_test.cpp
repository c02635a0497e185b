// Sweep draws: reproducible from (seed, run) alone, inside their ranges,
// with the distributions they name; and the summary's order statistics.
#include <catch2/catch.hpp>
#include <cmath>

#include "elbench/base/exact_text.hpp"
#include "elbench/metrics/metric_schema.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sweep/sweep_plan.hpp"
#include "elbench/sweep/sweep_summary.hpp"

#include <nlohmann/json.hpp>

using namespace elbench;

namespace {

sweep::SweepPlan small_plan(const std::vector<std::string>& sets = {}) {
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/test/data/sweep_small.yaml";
  return sweep::SweepPlan::parse(scenario::read_scenario_file(file), file, sets);
}

}  // namespace

TEST_CASE("a run's draws depend on (seed, run) only", "[sweep]") {
  const auto a = small_plan(), b = small_plan();
  REQUIRE(a.draws().size() == 4);  // payloads.0.mass, amplitude.0, amplitude.1, initial.q_deg.1
  CHECK(a.draws()[1].path == "disturbance.amplitude.0");
  for (long i : {0L, 1L, 6L, 1000000L}) CHECK(a.drawn_values(i) == b.drawn_values(i));  // separately parsed plans
  // No hidden generator state: run 3's draw is the same after other runs'
  // draws as from a plan that drew nothing before.
  const auto run3 = small_plan().drawn_values(3);
  (void)a.drawn_values(7);
  CHECK(a.drawn_values(3) == run3);
  CHECK(a.drawn_values(0) != a.drawn_values(1));
  CHECK(small_plan({"sweep.seed=6"}).drawn_values(0) != a.drawn_values(0));
  CHECK(a.grid_points() == 2);
  CHECK(a.grid_values(1) == std::vector<std::string>{"rk4"});
  // The drawn value reaches the scenario, at every grid point alike.
  const std::string mass = a.drawn_values(0)[0];
  for (std::size_t g = 0; g < 2; ++g) CHECK(exact_text(a.scenario(0, g).problem.payloads[0].mass) == mass);
}

TEST_CASE("run i of a sweep has its own sensor noise, the same at every grid point", "[sweep][realism]") {
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/configs/sweep_noise.yaml";
  const auto plan = sweep::SweepPlan::parse(scenario::read_scenario_file(file), file, {});
  REQUIRE(plan.grid_points() == 5);
  for (long run : {0L, 3L, 9L}) {
    for (std::size_t g = 0; g < 5; ++g) {
      const auto& sensing = plan.scenario(run, g).problem.sensing;
      CHECK(sensing.stream == static_cast<std::uint64_t>(run));  // the noise's address: (seed, run, tick, joint)
      CHECK(sensing.seed == 0);
    }
  }
  // The grid sets sigma: point 3 is 0.03 deg on both joints.
  CHECK(plan.scenario(0, 3).problem.sensing.noise_q[1] == Approx(0.03 * M_PI / 180));
}

TEST_CASE("draws follow their distributions", "[sweep]") {
  const auto plan = small_plan();
  constexpr int kRuns = 4000;
  double sum_normal = 0, sum_sq = 0;
  int choice_45 = 0;
  for (long i = 0; i < kRuns; ++i) {
    const auto v = plan.drawn_values(i);
    const double mass = std::stod(v[0]);
    CHECK(mass >= 0.25);
    CHECK(mass < 3.0);
    const double amp = std::stod(v[1]);
    sum_normal += amp;
    sum_sq += amp * amp;
    CHECK((v[3] == "0" || v[3] == "10" || v[3] == "45"));
    choice_45 += v[3] == "45";
  }
  // normal(2, 1): the sample mean of 4000 draws is within 4 standard errors (4/sqrt(4000) = 0.063).
  const double mean = sum_normal / kRuns, var = sum_sq / kRuns - mean * mean;
  CHECK(std::abs(mean - 2.0) < 0.063);
  CHECK(std::abs(var - 1.0) < 0.1);  // standard error of the variance ≈ sqrt(2/4000) = 0.022
  // choice of three: 1/3 of the runs, ± 4 binomial standard errors (4 · 0.0075).
  CHECK(std::abs(choice_45 / double(kRuns) - 1.0 / 3) < 0.03);
}

TEST_CASE("summary order statistics", "[sweep]") {
  // 1..20: median 10.5, p95 at position 0.95 · 19 = 18.05 → 19.05, worst 20,
  // CVaR(0.9) the mean of the worst ceil(2) = 2 values: 19.5.
  std::vector<double> v;
  for (int k = 20; k >= 1; --k) v.push_back(k);
  v.push_back(std::nan(""));  // failed runs carry NaN and are left out
  const auto d = sweep::distribution_of(v);
  CHECK(d.n == 20);
  CHECK(d.median == Approx(10.5));
  CHECK(d.p95 == Approx(19.05));
  CHECK(d.worst == 20.0);
  CHECK(d.cvar90 == Approx(19.5));
  // The median's bootstrap interval (stats::bootstrap_median): around it,
  // inside the sample's range; for {1, 2, 3} exactly [1, 3] (stats_test.cpp).
  CHECK(d.median_lo < d.median);
  CHECK(d.median < d.median_hi);
  CHECK(d.median_lo >= 1.0);
  CHECK(d.median_hi <= 20.0);
  const auto three = sweep::distribution_of(std::vector<double>{3.0, 1.0, 2.0});
  CHECK((three.median_lo == 1.0 && three.median_hi == 3.0));
  CHECK(sweep::distribution_of(std::vector<double>{}).n == 0);
}

TEST_CASE("a sweep's summary pairs each law with the first by run, replicas averaged", "[sweep]") {
  // Two laws, three runs, two replicas each, one joint. Law b's RMS e1 is
  // a's + 1 deg in every replica of runs 0 and 1, and a's − 2 deg in run 2
  // (averaged over its replicas: b's replica 1 there did not complete, so
  // run 2 pairs replica 0 only). Paired by run: differences +1, +1, −2.
  sweep::SweepInfo info;
  info.scenario = "constructed";
  info.dofs = 1;
  info.runs = 3;
  info.replicas = 2;
  info.controllers = {"a", "b"};
  std::vector<experiment::Row> rows;
  const auto row = [&](long run, long replica, const std::string& law, double rms, bool completed) {
    experiment::Row r;
    r.run = run;
    r.replica = replica;
    r.controller = law;
    r.end = completed ? "completed" : "law_domain_exit";
    r.end_t = 1.0;
    r.constraint = "kept";
    r.metrics.assign(metrics::kMetricCount, 0.0);
    r.metrics[experiment::metric_column(metrics::rms_e, 0, 1)] = rms;
    rows.push_back(r);
  };
  for (long run = 0; run < 3; ++run) {
    for (long k = 0; k < 2; ++k) {
      const double base = 10.0 + static_cast<double>(run) + 0.1 * static_cast<double>(k);
      row(run, k, "a", base, true);
      row(run, k, "b", run < 2 ? base + 1.0 : base - 2.0, !(run == 2 && k == 1));
    }
  }
  const auto doc = nlohmann::json::parse(sweep::summary_json(info, sweep::summarize(info, rows)));
  CHECK(doc["groups"][0]["against_reference"].is_null());  // a is the reference
  const auto& p = doc["groups"][1]["against_reference"];
  CHECK(p["reference"] == "a");
  const auto& j1 = p["rms_e_deg"][0];
  CHECK(j1["pairs"] == 3);
  CHECK(j1["wins"] == 1);  // run 2
  CHECK(j1["median_difference"].get<double>() == Approx(1.0));
  // Differences {+1, +1, −2}: |d| ranks 1.5, 1.5, 3, W+ = 3; a tie, so the
  // normal approximation (stats_test.cpp checks it against SciPy).
  CHECK(j1["w_plus"].get<double>() == 3.0);
  CHECK(j1["exact"] == false);

  // Against b instead (--against b): a is paired with b, the differences
  // change sign (−1, −1, +2), and b has none of its own.
  info.reference = "b";
  const auto turned = nlohmann::json::parse(sweep::summary_json(info, sweep::summarize(info, rows)));
  CHECK(turned["reference"] == "b");
  CHECK(turned["groups"][1]["against_reference"].is_null());
  const auto& a1 = turned["groups"][0]["against_reference"]["rms_e_deg"][0];
  CHECK(turned["groups"][0]["against_reference"]["reference"] == "b");
  CHECK(a1["median_difference"].get<double>() == Approx(-1.0));
  CHECK(a1["wins"] == 2);  // runs 0 and 1, where a is lower
}
