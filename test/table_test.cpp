// The terminal report as a reader sees it: a 7-joint arm's tables within
// 120 columns, a row per controller and joint named from the URDF, small
// errors in significant digits; and progress shown, throttled and cleared.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "elbench/io/progress.hpp"
#include "elbench/io/table.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/study/run_study.hpp"

using namespace elbench;

TEST_CASE("a figure keeps three significant digits where three decimals would hide them", "[io]") {
  CHECK(io::figure(0.119) == "0.119");
  CHECK(io::figure(17.9012) == "17.901");
  CHECK(io::figure(0.0) == "0.000");
  CHECK(io::figure(0.000123456) == "0.000123");  // "0.000" before
  CHECK(io::figure(1.98e-6) == "1.98e-06");
  CHECK(io::figure(0.0499, 2) == "0.0499");  // two decimals: below 0.1
  CHECK(io::figure(136.0, 0) == "136");
}

TEST_CASE("a column of figures has one format: decimals for its smallest, room for its widest", "[io]") {
  // Two significant digits of the smallest nonzero value, the widest within 7 columns.
  const io::ColumnFormat ratio({0.00798, 10.056, 0.6262, 0.0}, 3, 7);
  CHECK(ratio.decimals() == 4);
  CHECK(ratio(0.00798) == "0.0080");
  CHECK(ratio(10.056) == "10.0560");
  CHECK(ratio(0.0) == "0.0000");
  // At most three more decimals; a value still below the last digit is said to be, never shown as 0.
  const io::ColumnFormat tiny({1e-9, 1.0}, 3, 8);
  CHECK(tiny.decimals() == 6);
  CHECK(tiny(1e-9) == "<0.000001");
  CHECK(tiny(-1e-9) == ">-0.000001");
  // A count stays whole; a wide value takes decimals away (its sign counted).
  CHECK(io::ColumnFormat({136, 4, 0}, 0, 7)(4) == "4");
  CHECK(io::ColumnFormat({2602.39, 33.07}, 2, 7)(33.07) == "33.07");
  CHECK(io::ColumnFormat({28916.7}, 1, 7)(28916.7) == "28916.7");
  CHECK(io::ColumnFormat({-28916.7, 1.0}, 1, 7)(1.0) == "1");
  CHECK(io::ColumnFormat({std::nan(""), 0.5}, 3, 7)(0.5) == "0.500");  // a missing figure does not count
}

TEST_CASE("every column of the paper's study table has one number format", "[io]") {
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml";
  const scenario::Scenario s =
      scenario::parse_scenario(scenario::read_scenario_file(file), file, {"simulation.duration=25", "metrics.window=[20,25]"});
  study::StudyOptions options;
  options.threads = 1;
  const auto runs = study::run_study(s, options);
  std::ostringstream out;
  io::print_table(out, s, runs);
  // The metrics rows: a controller's name (or "  paper") then numbers; per table section and column,
  // every number has the same count of decimals.
  std::istringstream lines(out.str());
  std::string line;
  std::map<std::pair<int, std::size_t>, std::set<std::size_t>> decimals;  // (section, column) → decimals seen
  int section = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("controller", 0) == 0) ++section;
    if (line.rfind("% improvement", 0) == 0) {  // another quantity (a percentage), and the paper's under it
      std::getline(lines, line);
      continue;
    }
    std::istringstream words(line.size() > 17 ? line.substr(17) : "");
    std::vector<std::string> cells{std::istream_iterator<std::string>(words), {}};
    if (cells.empty() || !std::all_of(cells.begin(), cells.end(), [](const std::string& c) {
          return c.find_first_not_of("0123456789.-<>*") == std::string::npos && c.find_first_of("0123456789") != std::string::npos;
        })) {
      continue;
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto dot = cells[c].find('.');
      decimals[{section, c}].insert(dot == std::string::npos ? 0 : cells[c].size() - dot - 1 - (cells[c].back() == '*'));
    }
  }
  CHECK(decimals.size() > 20);
  for (const auto& [column, seen] : decimals) {
    INFO("section " << column.first << ", column " << column.second);
    CHECK(seen.size() == 1);
  }
}

TEST_CASE("a 7-joint arm's tables fit 120 columns, a row per controller and joint", "[io][urdf]") {
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/test/data/synthetic_7dof.yaml";
  const scenario::Scenario s = scenario::parse_scenario(scenario::read_scenario_file(file), file, {});
  study::StudyOptions options;
  options.only = {"computed_torque"};
  options.threads = 1;
  const auto runs = study::run_study(s, options);
  std::ostringstream out;
  io::print_table(out, s, runs);
  std::istringstream lines(out.str());
  std::string line;
  int rows = 0;
  std::getline(lines, line);  // the set-up: prose, as long as it needs
  while (std::getline(lines, line)) {
    INFO(line);
    CHECK(io::width(line) <= 120);
    if (line.find(s.plant->joint_names().back()) != std::string::npos) ++rows;
  }
  CHECK(rows == 2);  // the last joint has a row in each metrics block
  CHECK(out.str().find("controller       joint") != std::string::npos);
  CHECK(out.str().find("% improvement") == std::string::npos);  // no paper figures in this scenario
}

TEST_CASE("progress is drawn live, throttled in a log, and cleared when done", "[io]") {
  double t = 0.0;
  const auto clock = [&t] { return t; };
  std::ostringstream live_out;
  {
    io::Progress live("runs", 3, io::ProgressStyle::live, live_out, clock);
    t = 1.0;
    live.step();
    t = 1.05;  // within 0.1 s of the last line: not redrawn
    live.step();
    t = 1.06;
    live.step();  // the last unit is always drawn
  }
  CHECK(live_out.str() == "\r\033[K1/3 runs, 1 runs/s, 1 s elapsed, ETA 2 s"
                          "\r\033[K3/3 runs, 2.83 runs/s, 1 s elapsed, ETA 0 s\r\033[K");
  std::ostringstream log_out;
  t = 0.0;
  {
    io::Progress log("cells", 100, io::ProgressStyle::lines, log_out, clock);
    for (int k = 0; k < 100; ++k) {
      t = 0.1 * (k + 1);  // 10 s in all: a line at 5 s and at 10 s, none at the start
      log.step();
    }
  }
  CHECK(log_out.str() == "progress: 50/100 cells, 10 cells/s, 5 s elapsed, ETA 5 s\n"
                         "progress: 100/100 cells, 10 cells/s, 10 s elapsed, ETA 0 s\n");
  // A resumed journal's work counts as done at once, but not in the rate: the ETA
  // is the remaining work at the rate of the work done here.
  std::ostringstream resumed;
  t = 0.0;
  {
    io::Progress tune("simulations", 100, io::ProgressStyle::lines, resumed, clock);
    tune.step(50, true);  // read back at t = 0
    for (int k = 0; k < 5; ++k) {
      t = 1.0 * (k + 1);
      tune.step(2);  // 2 simulations a second
    }
  }
  CHECK(resumed.str() == "progress: 60/100 simulations, 2 simulations/s, 5 s elapsed, ETA 20 s\n");
  std::ostringstream none;
  io::Progress off("runs", 1, io::ProgressStyle::off, none, clock);
  off.step();
  off.finish();
  CHECK(none.str().empty());
}
