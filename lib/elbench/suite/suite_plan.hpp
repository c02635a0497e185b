// A benchmark suite (`elbench suite FILE`): scenarios, the laws to run on
// each, replicas, and the metric the ranking across scenarios uses.
#pragma once

#include <string>
#include <vector>

#include "elbench/experiment/objective.hpp"
#include "elbench/scenario/scenario.hpp"
#include "elbench/tune/tune_plan.hpp"

namespace elbench::suite {

struct SuiteScenario {
  std::string file;   ///< as the suite names it, resolved against the suite file's folder
  /// The task family it belongs to: scenarios of one arm doing one task
  /// (a variant, realism or solver of it) are not independent draws of the
  /// suite's tasks, and the ranking resamples families, then scenarios in
  /// them. The entry's `family:`, else the arm (plant model and file, not
  /// its variant) and the reference's moves, named after the arm.
  std::string family;
  std::string text;   ///< the file's text, read once
  scenario::Scenario scenario;  ///< loaded once, when the suite is checked; its cells run on it
  /// The torque budgets a cell must stay within to be feasible, as tune
  /// judges a draw: the scenario's tune: block's, else its torque limit.
  tune::TorqueBudgets budgets;
};

struct SuitePlan {
  std::string name;
  std::vector<SuiteScenario> scenarios;
  std::vector<std::string> controllers;  ///< by name; each must be in every scenario
  int replicas = 1;                      ///< runs per cell, q(0) moved as `run --repeat` moves it
  double perturbation_deg = 1e-6;        ///< the replicas' half-width (deg)
  /// What the ranking is by (`metric:`, any cost of the metric schema): the
  /// worst joint's value over the window, its median over replicas.
  experiment::Objective metric{};

  /// Each scenario's family's index in `families()`, in scenario order.
  std::vector<std::size_t> family_index() const;
  /// The families' names, in order of first appearance.
  std::vector<std::string> families() const;

  /// Reads the suite file `text` (at `file`); every scenario must load and
  /// hold every controller. Throws ScenarioError (FILE:LINE:COL, the key).
  static SuitePlan parse(const std::string& text, const std::string& file);
};

/// What a cell's result depends on in scenario `text` (at `file`) for
/// controller `name`: the scenario without its controllers and its
/// sweep/tune/published blocks (which runs ignore), that controller's entry,
/// and the bytes of its plant's file `plant_file` (Scenario::plant_file; ""
/// for none). Editing another law's gains leaves it as it is. Throws
/// ScenarioError, or std::runtime_error when the plant file cannot be read.
std::string cell_identity(const std::string& text, const std::string& file, const std::string& plant_file,
                          const std::string& name);

}  // namespace elbench::suite
