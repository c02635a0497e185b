// The suite's ranking against values worked by hand, and what a cell's
// cache key depends on.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <limits>

#include "elbench/base/read_file.hpp"
#include "elbench/model/description_bytes.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/suite/ranking.hpp"
#include "elbench/suite/run_suite.hpp"
#include "elbench/suite/suite_plan.hpp"

using namespace elbench;

namespace {
constexpr double kFailed = std::numeric_limits<double>::infinity();
const std::string kSmall = std::string(ELBENCH_SOURCE_DIR) + "/test/data/tune_small.yaml";
}  // namespace

TEST_CASE("ranks share tied places and put every failed law last", "[suite]") {
  const suite::ScoreTable scores{{1, 2, kFailed}, {3, 3, 1}, {kFailed, 5, kFailed}};
  const auto r = suite::ranks(scores);
  CHECK(r[0] == std::vector<double>{1, 2, 3});
  CHECK(r[1] == std::vector<double>{2.5, 2.5, 1});
  CHECK(r[2] == std::vector<double>{2.5, 1, 2.5});  // two failures tie for places 2 and 3
  const suite::Ranking k = suite::rank_laws(scores, {}, 500, 3);
  CHECK(k.mean_rank[0] == Approx(6.0 / 3));
  CHECK(k.mean_rank[1] == Approx(5.5 / 3));
  CHECK(k.mean_rank[2] == Approx(6.5 / 3));
  for (std::size_t l = 0; l < 3; ++l) {
    // A resampled mean lies between the law's best and worst rank, and the interval holds the estimate.
    CHECK(k.lo[l] <= k.mean_rank[l]);
    CHECK(k.hi[l] >= k.mean_rank[l]);
    CHECK(k.lo[l] >= 1.0);
    CHECK(k.hi[l] <= 3.0);
  }
  // Strict wins: 1 < 2 and 1 < failed in scenario 0; 3 = 3 is no win; failed = failed is none.
  CHECK(k.wins[0][1] == 1);
  CHECK(k.wins[1][0] == 1);
  CHECK(k.wins[0][2] == 1);
  CHECK(k.wins[2][0] == 1);
  CHECK(k.wins[1][2] == 2);
  CHECK(k.wins[2][1] == 1);
  CHECK(k.wins[0][0] == 0);
}

TEST_CASE("the performance profile counts scenarios within tau of the best", "[suite]") {
  const suite::ScoreTable scores{{1, 2, kFailed}, {3, 3, 1}, {kFailed, kFailed, kFailed}};
  const auto rho = suite::performance_profile(scores, {1, 1.5, 3, 10});
  // Ratios: law 0: 1, 3; law 1: 2, 3; law 2: failed, 1; the third scenario counts against all.
  CHECK(rho[0] == std::vector<double>{1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3});
  CHECK(rho[1] == std::vector<double>{0, 0, 2.0 / 3, 2.0 / 3});
  CHECK(rho[2] == std::vector<double>{1.0 / 3, 1.0 / 3, 1.0 / 3, 1.0 / 3});
}

TEST_CASE("a cell's identity is its law's entry and the scenario without the others", "[suite]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  const auto id = [&](const std::string& t, const std::string& law) { return suite::cell_identity(t, kSmall, "", law); };
  const std::string asmc = id(text, "asmc"), pd = id(text, "pd_gravity");
  CHECK(asmc != pd);
  const auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    return t.replace(at, from.size(), to);
  };
  const std::string gain = edit("  - {type: asmc}", "  - {type: asmc, K: [5, 5]}");
  CHECK(id(gain, "asmc") != asmc);          // its own gain: its cells rerun
  CHECK(id(gain, "pd_gravity") == pd);      // another law's: not
  const std::string blocks = edit("train: {runs: 4, seed: 1}", "train: {runs: 5, seed: 1}");
  CHECK(id(blocks, "asmc") == asmc);        // a block runs ignore
  const std::string comment = edit("# A tune small enough", "# Another comment; a tune small enough");
  CHECK(id(comment, "asmc") == asmc);       // comments and layout
  const std::string plant = edit("simulation: {duration: 2,", "simulation: {duration: 1.5,");
  CHECK(id(plant, "asmc") != asmc);         // what every law runs on
  CHECK(id(plant, "pd_gravity") != pd);
}

TEST_CASE("a cell's identity follows an MJCF model's included files, a URDF's bytes as before", "[suite][mjcf]") {
  // MuJoCo reads what the model includes: an edit there must rerun the cell, not reuse it.
  const auto folder = std::filesystem::temp_directory_path() / "elbench_identity_mjcf";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const auto model = folder / "arm.xml";
  std::ofstream(model) << "<mujoco><include file=\"body.xml\"/></mujoco>";
  const auto write_body = [&](double mass) {
    std::ofstream(folder / "body.xml") << "<mujoco><worldbody><body name=\"a\"><joint name=\"j\"/><inertial "
                                          "pos=\"0.1 0 0\" mass=\"" << mass << "\" diaginertia=\"0.01 0.01 0.01\"/>"
                                          "</body></worldbody></mujoco>";
  };
  const std::string text = scenario::read_scenario_file(kSmall);
  write_body(1.0);
  const std::string before = suite::cell_identity(text, kSmall, model.string(), "asmc");
  CHECK(suite::cell_identity(text, kSmall, model.string(), "asmc") == before);
  write_body(2.0);  // the included file alone changes
  CHECK(suite::cell_identity(text, kSmall, model.string(), "asmc") != before);
  std::filesystem::remove_all(folder);
  // A URDF's part of the key is its bytes alone, as in earlier builds' caches.
  const std::string urdf = std::string(ELBENCH_SOURCE_DIR) + "/models/two_link.urdf";
  CHECK(model::description_bytes(urdf) == read_regular_file(urdf));
}

TEST_CASE("families weigh as one: a family's scenarios share its weight in ranks, profile and improvement", "[suite]") {
  // Law 0 wins the four scenarios of family 0, law 1 the one of family 1.
  const suite::ScoreTable scores{{1, 2}, {1, 2}, {1, 2}, {1, 2}, {2, 1}};
  const suite::Families families{0, 0, 0, 0, 1};
  const suite::Ranking by_family = suite::rank_laws(scores, families, 500, 3);
  CHECK(by_family.mean_rank[0] == Approx(1.5));  // (1 + 2) / 2 families
  CHECK(by_family.mean_rank[1] == Approx(1.5));
  CHECK(by_family.improvement[0][1] == Approx(0.5));
  CHECK(by_family.improvement[0][0] == Approx(0.5));
  for (std::size_t l = 0; l < 2; ++l) {
    CHECK(by_family.lo[l] <= by_family.mean_rank[l]);
    CHECK(by_family.hi[l] >= by_family.mean_rank[l]);
  }
  // Resampling two families: both from family 0 (law 0 first), both from 1, or one of each.
  CHECK(by_family.lo[0] == Approx(1.0));
  CHECK(by_family.hi[0] == Approx(2.0));
  CHECK(by_family.improvement_lo[0][1] == Approx(0.0));
  CHECK(by_family.improvement_hi[0][1] == Approx(1.0));
  // Each scenario its own family: the mean over scenarios, as before.
  const suite::Ranking by_scenario = suite::rank_laws(scores, {}, 500, 3);
  CHECK(by_scenario.mean_rank[0] == Approx(6.0 / 5));
  CHECK(by_scenario.improvement[0][1] == Approx(0.8));
  const auto rho = suite::performance_profile(scores, {1.0}, families);
  CHECK(rho[0][0] == Approx(0.5));
  CHECK(rho[1][0] == Approx(0.5));
}

TEST_CASE("a suite's scenarios fall into families by arm and task, or as their entries name them", "[suite]") {
  const auto dir = std::filesystem::temp_directory_path() / "elbench_suite_families";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string base = read_regular_file(kSmall);
  const auto write = [&](const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; };
  write("a.yaml", base);
  // Another variant of the same task (a longer run, another disturbance): the same family.
  std::string longer = base;
  longer.replace(longer.find("duration: 2"), 11, "duration: 3");
  longer.replace(longer.find("amplitude: [2, 2]"), 17, "amplitude: [1, 1]");
  write("b.yaml", longer);
  // Another move: another task of the same arm.
  std::string other = base;
  other.replace(other.find("to_deg: [20, -30]"), 17, "to_deg: [10, -10]");
  write("c.yaml", other);
  std::string named = base;  // the same task again, another scenario (its name), in a family its entry names
  named.replace(named.find("name: tune_small"), 16, "name: tune_small_d");
  write("d.yaml", named);
  write("suite.yaml", "name: families\nscenarios: [a.yaml, b.yaml, c.yaml, {file: d.yaml, family: mine}]\n"
                      "controllers: [asmc]\n");
  const auto plan = suite::SuitePlan::parse(read_regular_file(dir / "suite.yaml"), (dir / "suite.yaml").string());
  CHECK(plan.families() == std::vector<std::string>{"two_link", "two_link (task 2)", "mine"});
  CHECK(plan.family_index() == std::vector<std::size_t>{0, 0, 1, 2});
  std::filesystem::remove_all(dir);
}

TEST_CASE("a suite cell is feasible only within its scenario's torque budgets", "[suite]") {
  const auto dir = std::filesystem::temp_directory_path() / "elbench_suite_budgets";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string base = read_regular_file(kSmall);
  std::string loose = base, tight = base;
  loose.replace(loose.find("name: tune_small"), 16, "name: loose");
  tight.replace(tight.find("name: tune_small"), 16, "name: tight");
  loose.replace(loose.find("tune:\n"), 6, "tune:\n  torque_rms: 1.0e+6\n");
  tight.replace(tight.find("tune:\n"), 6, "tune:\n  torque_rms: 1.0e-3\n");
  // A bound of 0.01 deg throughout: the run stops at its violation, its figures partial.
  std::string narrow = loose;
  narrow.replace(narrow.find("name: loose"), 11, "name: narrow");
  const std::string wide = "bounds: {rho0_deg: [30, 40], rho_ss_deg: [5, 5]";
  narrow.replace(narrow.find(wide), wide.size(), "bounds: {rho0_deg: [0.01, 0.01], rho_ss_deg: [0.01, 0.01]");
  std::ofstream(dir / "loose.yaml") << loose;
  std::ofstream(dir / "tight.yaml") << tight;
  std::ofstream(dir / "narrow.yaml") << narrow;
  std::ofstream(dir / "plain.yaml") << base;
  std::ofstream(dir / "suite.yaml") << "name: budgets\nscenarios: [plain.yaml, loose.yaml, tight.yaml, narrow.yaml]\n"
                                       "controllers: [pd_gravity]\n";
  const auto plan = suite::SuitePlan::parse(read_regular_file(dir / "suite.yaml"), (dir / "suite.yaml").string());
  CHECK(plan.scenarios[0].budgets.source == "none");
  CHECK(plan.scenarios[1].budgets.source == "tune block");
  suite::SuiteOptions options;
  options.out_dir = (dir / "out").string();
  const auto result = suite::run_suite(plan, options);
  const auto scores = suite::score_table(plan, result, plan.metric);
  // pd_gravity keeps the bound and completes on every draw of the plain scenario (as tune_small's tests find).
  REQUIRE(result.cells.size() == 4);
  CHECK(result.cells[0].within_budget == std::optional<bool>(true));
  CHECK(result.cells[1].within_budget == std::optional<bool>(true));
  CHECK(result.cells[2].within_budget == std::optional<bool>(false));
  CHECK_FALSE(result.cells[2].feasible);
  // Stopped at its violation: infeasible, and whether it kept the budget is not known (not "within").
  CHECK(result.cells[3].end == "stopped_at_violation");
  CHECK_FALSE(result.cells[3].within_budget.has_value());
  CHECK_FALSE(result.cells[3].feasible);
  // Decided at the window's first sample over it (1 mN·m): ended there, with the time and the reason.
  CHECK(result.cells[2].end == "stopped_over_budget");
  CHECK(result.cells[2].end_t == Approx(plan.scenarios[2].scenario.window_start).margin(0.01));
  CHECK(result.cells[0].end == "completed");
  CHECK(result.cells[0].end_t == plan.scenarios[0].scenario.simulation.duration);
  CHECK(result.cells[1].feasible == result.cells[0].feasible);
  CHECK(scores[1][0] == scores[0][0]);  // a budget it stays within changes nothing
  CHECK(std::isinf(scores[2][0]));      // one it breaks fails the scenario
  std::filesystem::remove_all(dir);
}
