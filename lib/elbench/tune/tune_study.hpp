// `elbench tune`: every law of a scenario tuned with the same budget of
// closed-loop simulations on training draws, then scored with its default
// and its tuned gains on test draws it never saw.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "elbench/tune/tune_plan.hpp"
#include "elbench/tune/search.hpp"

namespace elbench::tune {

/// One gain vector's runs over a set of draws. Each run ends where its use
/// is decided: where the true arm leaves its bound, where a torque budget
/// is broken for good (experiment::StopRule), or, in a race, where the
/// candidate cannot beat the race's threshold.
struct DrawScores {
  /// Per draw: its objective (the plan's, in file units: the worst joint's
  /// RMS tracking error in deg by default); +inf where the run is infeasible: the true arm left its bound,
  /// the run ended before its end (any reason), a joint's 99th-percentile
  /// or RMS |τ| passed its torque budget, or the drawn scenario was refused.
  std::vector<double> costs;
  /// Per draw, what the objective takes: the cost where feasible, else
  /// 1e6 (1 + s), s ∈ [0, 1] how far from feasible: the share of the run
  /// after the bound was left, a budget was broken or the run stopped, or,
  /// for a budget that only the completed run's figures break, their
  /// larger relative excess (capped at 1); 2e6 for a refused draw. Every
  /// infeasible draw outweighs every feasible one (penalised_floor),
  /// and among infeasible gains the search still sees which are nearer.
  std::vector<double> objective_terms;
  long infeasible = 0;
  /// Per draw, how and when its run ended ("completed", or the stop that
  /// decided it: stopped_at_violation, stopped_over_budget, ...); "refused"
  /// at 0 for a drawn scenario refused, "not run" for a draw a race skipped.
  std::vector<std::string> ends;
  std::vector<double> end_t;  ///< s
  /// Runs whose loop turned stiff: `integrator: auto` handed them to BDF,
  /// or dopri5's mean step was under 1/2000 s. A tuned loop that does
  /// needs dynamics faster than a 1 kHz digital controller could act on.
  long stiff = 0;
  /// The race decided it: its objective is at least the threshold, and
  /// costs and objective_terms are partial (the runs it took to know).
  bool pruned = false;
  double simulated_s = 0.0;  ///< the simulated time its runs took, every draw (s)
};

/// Constraint first: CVaR_α of the draws' objective terms.
double objective(const DrawScores& scores, double alpha);

/// The least objective of `draws` draws with an infeasible one among them:
/// its penalty (1e6 and up) at the worst draw's CVaR_α weight. Below it, an
/// objective is every draw's feasible cost; a feasible cost at or above it
/// could not be told from infeasibility, and scoring refuses it.
double penalised_floor(double alpha, long draws);

/// "controllers.LAW.KEY=VALUE" for each gain (a per-joint gain as n equal values).
std::vector<std::string> gain_sets(const std::string& law, const std::vector<control::TunableGain>& space,
                                   const std::vector<double>& gains, int dofs);

/// Runs `law` with `sets` on every draw of `draws`, on `threads` threads
/// (the result does not depend on their number); throws Cancelled once
/// `cancel` is set. With a finite `race_above`, the race: a draw whose
/// value alone puts the objective at or above it (its CVaR weight times
/// the value, penalised_floor's weight) decides the candidate, pruned, and
/// ends the runs still going. Which draws ran then depends on the threads;
/// whether it is pruned does not.
DrawScores score(const tune::TunePlan& plan, const sweep::SweepPlan& draws, const std::string& law,
                 const std::vector<std::string>& sets, unsigned threads, const std::atomic<bool>* cancel = nullptr,
                 double race_above = std::numeric_limits<double>::infinity());

/// One search of a law's gains, from one search seed.
struct SeedSearch {
  std::uint64_t seed = 0;
  std::vector<Evaluation> evaluations;  ///< in the order they were made (the best-cost curve)
  std::vector<double> tuned_gains;
  double train_tuned = 0.0;  ///< the best training objective
  DrawScores test_tuned;     ///< the tuned gains on the test draws
  double test_objective = 0.0;  ///< the objective on the test draws (CVaR_α): the searches' order
  long replayed = 0;            ///< evaluations read back from a journal instead of run
  double simulated_s = 0.0;     ///< its runs' simulated time, those replayed excluded (s)
};

/// A law's tune: tune.seeds independent searches, and the gains it keeps,
/// those of the median search by test objective (the lower median of an
/// even count): one search is one draw of a search's outcome.
struct LawTuning {
  std::string law, type;
  std::vector<control::TunableGain> space;
  std::vector<double> default_gains;
  std::vector<SeedSearch> searches;  ///< in seed order: --seed, --seed + 1, ...
  std::size_t median_search = 0;     ///< the search whose gains the law keeps
  // The kept search's, for the table, the outputs and tuned_sets.txt:
  std::vector<double> tuned_gains;
  std::vector<Evaluation> evaluations;
  double train_default = 0.0, train_tuned = 0.0;  ///< the objective on the training draws
  DrawScores test_default, test_tuned;
  long simulations = 0;  ///< training runs spent, every search: evaluations × training draws
  long pruned = 0;       ///< evaluations the race ended, every search
  /// Simulated time of the runs made, every search and the test scores (s):
  /// this execution's work, not the result's (a journal's replayed
  /// evaluations make none, and a pruned evaluation's sibling runs stop
  /// where the threads had them).
  double simulated_s = 0.0;
  long replayed = 0;     ///< evaluations read back from a journal instead of run, every search
  /// With tune.conditions: the kept gains on the test draws as the scenario
  /// is written (without the conditions), and their objective: how the gains
  /// transfer to the setting they were not tuned in.
  std::optional<DrawScores> transfer;
  double transfer_objective = 0.0;
};

struct TuneOptions {
  long budget = 0;                 ///< closed-loop simulations per law (each evaluation costs one per training draw)
  unsigned threads = 0;            ///< 0: one per core
  std::uint64_t seed = 1;          ///< the global stage's seed
  std::vector<std::string> only;   ///< laws to tune; empty: every law with tunable gains
  /// Where each law's evaluations are journalled as they finish
  /// (DIR/evaluations-LAW.csv, each write atomic), and replayed from on a
  /// rerun; "" journals nothing.
  std::string journal_dir;
  std::string fingerprint;  ///< identifies the tune (scenario, overrides, budget, seed): a journal of another is refused
  /// Told the whole tune's simulations once, before the first: every law's
  /// search on the training draws and its two scores on the test draws.
  std::function<void(long total)> on_start;
  /// Told after each evaluation and each test score, with its simulations;
  /// `replayed`: an evaluation read back from the journal, not run.
  std::function<void(long simulations, bool replayed)> on_done;
  /// Set from another thread: the runs stop at their next logged sample and
  /// tune throws Cancelled (the journal keeps what finished). Null: never.
  const std::atomic<bool>* cancel = nullptr;
};

/// Evaluations a budget buys: ⌊budget / training draws⌋ (at least 1).
long evaluations_for(long budget, long training_draws);

/// A budget too small for the global stage a tune names (tune.global).
struct BudgetError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Refuses, before any work, a budget whose searches could not have the
/// global stage tune.global names (a population and as many trials, search.hpp:
/// least_global_stage): throws BudgetError naming the law and the least
/// budget. Without tune.global such a budget is searched by the local stage
/// alone, as the table's header says.
void check_budget(const tune::TunePlan& plan, const TuneOptions& options);

/// Tunes every chosen law in scenario order. Throws std::invalid_argument
/// for an unknown or untunable law, BudgetError as check_budget does,
/// std::runtime_error for a journal that belongs to another tune.
std::vector<LawTuning> tune(const tune::TunePlan& plan, const TuneOptions& options);

}  // namespace elbench::tune
