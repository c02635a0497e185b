// What `elbench tune` leaves behind: the table of default against tuned
// gains on the test draws, summary.json, and the tuned gains as --set lines.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "elbench/stats/tuned_ranking.hpp"
#include "elbench/tune/tune_study.hpp"

namespace elbench::tune {

/// What a reader needs to know of the tune beside its results.
struct TuneInfo {
  std::string scenario;  ///< its name
  std::string command;   ///< the command line that made it
  long budget = 0;       ///< simulations per law
  long train_draws = 0, test_draws = 0;
  std::uint64_t train_seed = 0, test_seed = 0, seed = 0;
  double cvar_level = 0.9;
  std::string objective = "rms_e_deg";  ///< the objective's metric (experiment::Objective::key)
  std::optional<Vector> torque_p99, torque_rms;  ///< the torque budgets (N·m per joint), where set
  GlobalSearch global_search = GlobalSearch::crs2;
  Prune prune = Prune::race;
  long seeds = 1;  ///< independent searches per law (tune.seeds)
  std::vector<std::string> conditions;  ///< tune.conditions as overrides; empty: none
};

/// The info of a tune of `plan` made by `command`.
TuneInfo tune_info(const tune::TunePlan& plan, const std::string& command, long budget, std::uint64_t seed);

/// What identifies a tune for its journals: its inputs' identity
/// (experiment::identity), the budget and the seed; each law's journal
/// adds the law (tune_study.cpp).
std::string tune_fingerprint(const std::string& inputs_identity, long budget, std::uint64_t seed);

/// A score's figures for summary.json, named after the objective
/// (median_rms_e_deg, median_interval_95, worst_joint_rms_e_deg for the
/// default one), with the feasible count, each draw's end and the stiff count.
nlohmann::json scores_json(const DrawScores& s, const std::string& objective);

/// The laws' ranking over their searches and the test draws, where a tune
/// has several searches per law and two laws or more; none otherwise.
std::optional<stats::TunedRanking> ranking_of(const TuneInfo& info, const std::vector<LawTuning>& tunings);

/// Writes DIR/tuned_sets.txt and DIR/summary.json, each atomically.
void write_tune_outputs(const std::string& dir, const TuneInfo& info, const std::vector<LawTuning>& tunings, int dofs);

/// One row per law: gains default → tuned, the training objective, and on
/// the test draws the feasible share and the median worst-joint RMS e with
/// its 95 % order-statistic interval, for the default and the tuned gains.
void print_tune_table(std::ostream& out, const TuneInfo& info, const std::vector<LawTuning>& tunings);

/// summary.json's text: the info, and per law its gains, objective and test scores.
std::string tune_summary_json(const TuneInfo& info, const std::vector<LawTuning>& tunings);

/// The tuned gains as "controllers.LAW.KEY=VALUE" lines, one per gain, after
/// a comment naming the command: `elbench run X.yaml $(grep -v '^#' FILE | sed 's/^/--set /')`
/// runs the scenario with them (comment lines start with '#').
std::string tuned_sets_text(const TuneInfo& info, const std::vector<LawTuning>& tunings, int dofs);

/// This execution's work in a line: the simulated seconds run, against
/// what every run of the tune would take to its end, and the evaluations
/// the race pruned. Not in summary.json: it depends on the threads and on
/// what a journal replayed.
std::string work_text(const std::vector<LawTuning>& tunings, const TunePlan& plan);

}  // namespace elbench::tune
