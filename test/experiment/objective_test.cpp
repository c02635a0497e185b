// The one objective (experiment/objective.hpp): every cost of the metric
// schema can be named as a suite's metric and a tune's objective, with no
// list of them anywhere else; the suite's scores by each are recomputed
// here from its cell files, independently (the median over replicas of
// the worst joint, +inf once half the replicas failed); a tune draw's cost
// is the worst joint's value of that metric in the same run made directly.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "elbench/base/read_file.hpp"
#include "elbench/base/units.hpp"
#include "elbench/experiment/objective.hpp"
#include "elbench/experiment/run_cell.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/suite/run_suite.hpp"
#include "elbench/tune/tune_plan.hpp"
#include "elbench/tune/tune_study.hpp"

using namespace elbench;

namespace {

const std::string kData = std::string(ELBENCH_SOURCE_DIR) + "/test/data/";

}  // namespace

TEST_CASE("an objective names any cost of the schema, and refuses a margin or an unknown key", "[experiment]") {
  const auto keys = experiment::objective_keys();
  for (const auto& m : metrics::kMetrics) {
    if (m.higher_is_better) {
      CHECK(std::find(keys.begin(), keys.end(), m.json_key) == keys.end());
      CHECK_THROWS_WITH(experiment::objective_named(m.json_key), Catch::Matchers::Contains("better higher"));
    } else {
      CHECK(experiment::objective_named(m.json_key).key() == m.json_key);
    }
  }
  CHECK_THROWS_WITH(experiment::objective_named("rms_e"), Catch::Matchers::Contains("one of rms_e_deg, rms_ed_deg"));
}

TEST_CASE("a suite ranks by any cost of the schema, its scores the cells' own", "[experiment][suite]") {
  const std::string file = kData + "suite_small.yaml";
  auto plan = suite::SuitePlan::parse(read_regular_file(file), file);
  const auto dir = std::filesystem::temp_directory_path() / "elbench_objective_suite";
  std::filesystem::remove_all(dir);
  suite::SuiteOptions options;
  options.out_dir = dir.string();
  options.threads = 2;
  const suite::SuiteResult result = suite::run_suite(plan, options);
  for (const std::string& key : experiment::objective_keys()) {
    INFO(key);
    // Named in the suite file as a user would, not set in code.
    std::string text = read_regular_file(file);
    text += "metric: " + key + "\n";
    plan = suite::SuitePlan::parse(text, file);
    CHECK(plan.metric.key() == key);
    const suite::ScoreTable scores = suite::score_table(plan, result, plan.metric);
    for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
      for (std::size_t l = 0; l < plan.controllers.size(); ++l) {
        std::vector<double> values;
        for (const auto& c : result.cells) {
          if (c.scenario != s || c.law != l) continue;
          const auto j = nlohmann::json::parse(read_regular_file(dir / "cells" / (c.key + ".json")));
          const auto& law = j["controllers"][0];
          double worst = -std::numeric_limits<double>::infinity();
          for (const auto& v : law["metrics"][key]) {
            if (v.is_number()) worst = std::max(worst, v.get<double>());
          }
          const bool ok = law["constraint"]["kept"].get<bool>() && law["end"]["reason"] == "completed";
          values.push_back(ok && std::isfinite(worst) ? worst : std::numeric_limits<double>::infinity());
        }
        std::sort(values.begin(), values.end());
        REQUIRE(values.size() == 2);  // two replicas
        const double median = 0.5 * (values[0] + values[1]);
        if (std::isinf(median)) {
          CHECK(std::isinf(scores[s][l]));
        } else {
          CHECK(scores[s][l] == Approx(median).epsilon(1e-12));
        }
      }
    }
  }
  std::string bad = read_regular_file(file) + "metric: bound_margin\n";
  CHECK_THROWS_AS(suite::SuitePlan::parse(bad, file), scenario::ScenarioError);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a tune draw's cost is the worst joint's value of its objective in the same run", "[experiment][tune]") {
  const std::string file = kData + "tune_small.yaml";
  const std::string text = read_regular_file(file);
  for (const std::string key : {"rms_e_deg", "peak_e_deg", "rms_tau"}) {
    INFO(key);
    const auto plan = tune::TunePlan::parse(text, file, {"tune.objective=" + key});
    CHECK(plan.objective().key() == key);
    const tune::DrawScores scores = tune::score(plan, plan.train(), "pd_gravity", {}, 2);
    int feasible = 0;
    for (long i = 0; i < plan.train().runs(); ++i) {
      if (!std::isfinite(scores.costs[static_cast<std::size_t>(i)])) continue;
      ++feasible;
      const scenario::Scenario s = plan.train().scenario(i, 0, {});
      const auto spec = experiment::select_controllers(s, {"pd_gravity"}).front();
      const auto run = experiment::run_controller(s, spec);
      const auto m = experiment::objective_named(key).metric;
      const double scale = metrics::file_scale(metrics::kMetrics[m].unit);
      CHECK(scores.costs[static_cast<std::size_t>(i)] == Approx(run.metrics[m].maxCoeff() * scale).epsilon(1e-12));
    }
    CHECK(feasible > 0);
  }
  CHECK_THROWS_AS(tune::TunePlan::parse(text, file, {"tune.objective=bound_margin"}), scenario::ScenarioError);
}
