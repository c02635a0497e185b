// The one row schema (experiment/result_table.hpp): a sweep's runs.csv is
// its result table's CSV byte for byte, the CSV reads back to the same
// table, and a run becomes a row with its verdicts and every metric of the
// schema at every joint, in file units.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "elbench/base/read_file.hpp"
#include "elbench/experiment/result_table.hpp"
#include "elbench/metrics/metric_schema.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sweep/run_sweep.hpp"
#include "elbench/sweep/sweep_plan.hpp"

using namespace elbench;

TEST_CASE("a sweep's runs.csv is its result table's CSV, and reads back to the same table", "[experiment][sweep]") {
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/test/data/sweep_small.yaml";
  const auto plan = sweep::SweepPlan::parse(scenario::read_scenario_file(file), file, {});
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "elbench_result_table_test";
  std::filesystem::remove_all(dir);
  sweep::SweepOptions options;
  options.out_dir = dir.string();
  options.threads = 2;
  const sweep::SweepResult result = sweep::run_sweep(plan, options);
  const std::string runs = read_regular_file(dir / "runs.csv");
  CHECK(runs == result.table.csv());
  const std::vector<experiment::Row> back = result.table.parse(runs, "runs.csv");
  REQUIRE(back.size() == result.table.rows.size());
  experiment::ResultTable again = result.table;
  again.rows = back;
  CHECK(again.csv() == runs);
  // The header names every metric of the schema at every joint once.
  for (const auto& m : metrics::kMetrics) {
    for (int j = 0; j < result.table.dofs; ++j) {
      CHECK(result.table.csv_header().find("," + metrics::column_name(m, j) + ",") != std::string::npos);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a run becomes a row with its verdicts and every metric in file units", "[experiment]") {
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml";
  const auto s = scenario::load_scenario(file, {"simulation.duration=21", "metrics.window=[20,21]"});
  const auto spec = experiment::select_controllers(s, {"pd_gravity"}).front();
  const experiment::ControllerRun run = experiment::run_controller(s, spec);
  experiment::Row where;
  where.run = 3;
  where.replica = 1;
  const experiment::Row row = experiment::row_of(where, run, s.dofs());
  CHECK(row.run == 3);
  CHECK(row.replica == 1);
  CHECK(row.controller == "pd_gravity");
  CHECK(row.end == "completed");
  CHECK(row.constraint == (run.result.constraint.kept ? experiment::kKept : experiment::kViolated));
  REQUIRE(row.metrics.size() == static_cast<std::size_t>(metrics::kMetricCount * s.dofs()));
  for (int id = 0; id < metrics::kMetricCount; ++id) {
    const double scale = metrics::file_scale(metrics::kMetrics[id].unit);
    for (int j = 0; j < s.dofs(); ++j) {
      const double v = row.metrics[experiment::metric_column(id, j, s.dofs())];
      if (run.metrics.available(static_cast<metrics::Metric>(id))) {
        CHECK(v == run.metrics[static_cast<metrics::Metric>(id)][j] * scale);
      } else {
        CHECK(std::isnan(v));
      }
    }
  }
  const experiment::Row invalid = experiment::invalid_row(where, "ablf", "refused", s.dofs());
  CHECK(invalid.end == experiment::kInvalid);
  CHECK(invalid.message == "refused");
}
