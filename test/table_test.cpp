// The terminal report as a reader sees it: a 7-joint arm's tables within
// 120 columns, a row per controller and joint named from the URDF, small
// errors in significant digits; and progress shown, throttled and cleared.
#include <catch2/catch.hpp>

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
