// What `elbench tune` reads from a scenario: its `tune:` block (how many
// training and test draws, from which seeds; the objective; the CVaR level; the torque
// budgets; the search's global stage) and the draws of its `sweep:` block, which both sets come from.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "elbench/experiment/objective.hpp"
#include "elbench/sweep/sweep_plan.hpp"
#include "elbench/tune/global_search.hpp"

namespace elbench::tune {

/// The torque budgets a scenario states for judging a run (its tune:
/// block's torque_p99 and torque_rms, else its torque_limit as the p99
/// budget), and where they come from.
struct TorqueBudgets {
  std::optional<Vector> p99, rms;  ///< N·m per joint, where stated
  std::string source;              ///< "tune block", "torque limit", or "none"
};

/// The budgets of scenario `text` (at `file`, loaded as `scenario`),
/// without its draws: a scenario with no sweep: block has them too.
/// Throws ScenarioError (FILE:LINE:COL) for a bad budget.
TorqueBudgets torque_budgets(const std::string& text, const std::string& file, const scenario::Scenario& scenario);

class TunePlan {
 public:
  /// Reads `text` (the file) with `overrides` applied first. Throws
  /// ScenarioError (FILE:LINE:COL) for a bad `tune:` or `sweep:` block.
  static TunePlan parse(const std::string& text, const std::string& file, const std::vector<std::string>& overrides);

  /// The draws gains are chosen on, and the draws they are scored on: the
  /// sweep's draws from two different seeds.
  const sweep::SweepPlan& train() const { return train_; }
  const sweep::SweepPlan& test() const { return test_; }
  /// What a draw costs (tune.objective, a cost of the metric schema;
  /// default rms_e_deg): the worst joint's value.
  const experiment::Objective& objective() const { return objective_; }
  /// α of the objective CVaR_α over the training draws (tune.cvar, default 0.9).
  double cvar_level() const { return cvar_level_; }
  /// The 99th percentile of |τ_i| each joint must stay under (N·m), or none
  /// (tune.torque_p99: a number, a list, `effort`, `none`; default the
  /// scenario's torque_limit when it has one).
  const std::optional<Vector>& torque_p99() const { return torque_p99_; }
  /// The RMS |τ_i| each joint must stay under (N·m), or none (tune.torque_rms,
  /// the same forms; default none). A p99 budget lets rare bursts through;
  /// this one counts them by their energy.
  const std::optional<Vector>& torque_rms() const { return torque_rms_; }
  /// Independent searches per law (tune.seeds, 1 to 100, default 1), from
  /// search seeds --seed, --seed + 1, ...
  long seeds() const { return seeds_; }
  /// The search's global stage (tune.global: crs2, the default, or esch).
  GlobalSearch global_search() const { return global_search_; }
  /// Whether tune.global was given: a budget too small for its population
  /// is then refused (check_budget), not searched by the local stage alone.
  bool global_search_named() const { return global_search_named_; }
  /// tune.conditions as the overrides every training and test run takes over
  /// the scenario's own ("simulation.control=sampled"); empty: none.
  const std::vector<std::string>& conditions() const { return conditions_; }
  /// With conditions: the test draws as the scenario is written, where the
  /// tuned gains are scored too (their transfer); none otherwise.
  const std::optional<sweep::SweepPlan>& test_as_written() const { return test_as_written_; }
  /// Whether candidates race (tune.prune: race, the default, or none):
  /// a candidate's runs end once it cannot beat the search's threshold.
  Prune prune() const { return prune_; }

 private:
  TunePlan(sweep::SweepPlan train, sweep::SweepPlan test) : train_(std::move(train)), test_(std::move(test)) {}
  sweep::SweepPlan train_, test_;
  experiment::Objective objective_{};
  double cvar_level_ = 0.9;
  long seeds_ = 1;
  std::optional<Vector> torque_p99_, torque_rms_;
  GlobalSearch global_search_ = GlobalSearch::crs2;
  bool global_search_named_ = false;
  Prune prune_ = Prune::race;
  std::vector<std::string> conditions_;
  std::optional<sweep::SweepPlan> test_as_written_;
};

}  // namespace elbench::tune
