// `elbench suite`: every cell (scenario × law × replica) of a suite, each
// cached under a key of what its result depends on, so a rerun after an
// edit reruns only the cells the edit touched (benchopt's cache), and a
// killed suite resumes.
#pragma once

#include <array>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include "elbench/io/progress.hpp"
#include "elbench/suite/suite_plan.hpp"
#include "elbench/suite/ranking.hpp"

namespace elbench::suite {

struct CellResult {
  std::size_t scenario = 0, law = 0;
  int replica = 0;
  std::string key;      ///< SHA-256 of the cell's identity (suite::cell_identity, replica, elbench build)
  bool reused = false;  ///< read from DIR/cells/KEY.json, not run
  bool feasible = false;  ///< kept, completed, and within the scenario's torque budgets
  /// Every joint's p99 and RMS |τ| within the scenario's budgets (none: true);
  /// unknown for a run ended early for another reason (its figures are partial).
  std::optional<bool> within_budget = true;
  bool kept = false;      ///< the true arm kept its bound up to the run's end (a stopped run may have)
  std::string end;        ///< why the run ended: "completed", or what stopped it (a step floor is no violation)
  double end_t = 0.0;     ///< s: when (a run the stop rule ended is decided infeasible there)
  std::vector<double> worst;  ///< per metric of the schema (its order), the worst joint's value; NaN: none
  std::vector<double> p99_tau, rms_tau;  ///< per joint (N·m), for the budgets; NaN: none
};

struct SuiteOptions {
  std::string out_dir;  ///< DIR: cells/KEY.json, summary.json
  unsigned threads = 0;  ///< 0: one per core
  std::vector<std::string> registered;  ///< parts registered from outside (experiment::Inputs::registered)
  /// Run only the missing cells whose index (scenario-major, then law, then
  /// replica) is `shard` mod `shards`; the others count as neither run nor
  /// reused. Shards share DIR/cells, and a plain run after them ranks.
  long shard = 0, shards = 1;
  io::ProgressStyle progress = io::ProgressStyle::off;  ///< how progress over the cells to run shows on stderr
};

struct SuiteResult {
  std::vector<CellResult> cells;  ///< scenario-major, then law, then replica
  long ran = 0, reused = 0;
  long missing = 0;  ///< cells another shard has to run (only with shards > 1)
};

/// Runs (or reads back) every cell; each finished cell is written
/// atomically as it ends. The result does not depend on the thread count.
SuiteResult run_suite(const suite::SuitePlan& plan, const SuiteOptions& options);

/// scores[s][l] by `metric`: the median over replicas of the worst joint's
/// value; +inf when half the replicas or more failed (constraint first).
ScoreTable score_table(const suite::SuitePlan& plan, const SuiteResult& result, const experiment::Objective& metric);

/// The metrics a suite's summary scores and ranks by besides its own, to
/// show how the ranking moves with the metric: RMS and peak error, RMS
/// torque, then the plan's where it is none of them.
std::vector<experiment::Objective> compared_metrics(const suite::SuitePlan& plan);

/// The ratios a suite's performance profile is drawn at: 1 to 1000, log-spaced.
std::vector<double> profile_taus();

/// summary.json's text: the suite, every score, the ranking by its metric,
/// the profile, and the mean ranks by each metric (how the ranking moves with it).
std::string suite_summary_json(const suite::SuitePlan& plan, const SuiteResult& result);

/// The ranking as a table: mean rank [95 %], scenarios won outright,
/// ρ(1), ρ(2), ρ(10), and the mean rank by each metric.
void print_suite_table(std::ostream& out, const suite::SuitePlan& plan, const SuiteResult& result);

}  // namespace elbench::suite
