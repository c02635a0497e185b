// A derivative-free, bounded search of a law's gains with a fixed budget of
// evaluations: a global stage (NLopt's CRS2 with local mutation, Kaelo & Ali
// 2006, or its ESCH evolution strategy, da Silva Santos et al. 2010), then
// BOBYQA (Powell 2009) from the best point found. Deterministic
// for a seed: the same points are asked for in the same order, which is
// what lets a killed tune resume by replaying its journal.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "elbench/control/controller_types.hpp"
#include "elbench/tune/global_search.hpp"

namespace elbench::tune {

/// A gain vector in the unit cube [0, 1]^d, one coordinate per tunable gain:
/// log-scaled gains map log(low)..log(high), others low..high.
std::vector<double> to_gains(const std::vector<control::TunableGain>& space, const std::vector<double>& unit);
std::vector<double> to_unit(const std::vector<control::TunableGain>& space, const std::vector<double>& gains);

/// One evaluation of the objective: where, what it cost, and which stage asked.
struct Evaluation {
  std::vector<double> unit;
  double cost = 0.0;  ///< pruned: the race's threshold, which its cost is at least
  std::string stage;  ///< "start", "global" or "local"
  bool pruned = false;  ///< the race ended it once it could not beat the threshold
};

/// What a search asks its cost for: a point of the cube, which stage asks,
/// and the race's threshold (+inf: none). A cost sure to be at least
/// `race_above` may be answered by `race_above` itself, as the stage treats
/// every such cost alike (see search()); the answer says whether it was.
struct Answer {
  double cost = 0.0;
  bool pruned = false;
};
using SearchCost =
    std::function<Answer(const std::vector<double>& unit, const std::string& stage, double race_above)>;

/// Share of the budget after the start point that the global stage gets;
/// the local stage refines with the rest.
inline constexpr double kGlobalShare = 0.6;

/// The global stage's population for d gains and a stage of `evaluations`:
/// 4 (d + 1) where the stage holds two such, else half the stage, so that at
/// least half of it is the method's own trials; never under d + 2 (CRS2's
/// simplex and a trial point).
unsigned global_population(unsigned d, long evaluations);

/// The least global stage that is a population method (a population of
/// d + 2 and as many trials): 2 (d + 2) evaluations. Below it the search
/// has no global stage.
long least_global_stage(unsigned d);

/// The global stage of a search of `budget` evaluations: kGlobalShare of
/// those after the start, where that is at least least_global_stage(d); else 0.
long global_stage(long budget, unsigned d);

/// The fewest evaluations whose search has a global stage for d gains.
long least_budget_with_global_stage(unsigned d);

/// Minimises `cost` over the unit cube of dimension start.size() with at
/// most `budget` (≥ 1) evaluations: `start` first, then the global stage,
/// then the local one from the best point so far. Returns every evaluation
/// in order. An exception from `cost` stops the search and is rethrown.
///
/// Under Prune::race a candidate is asked with a threshold:
/// - CRS2's trials, once its population is whole: the population's worst.
///   CRS2 keeps a trial only if it is below that, and its population is the
///   best of all it has seen, so a trial at or above it is discarded
///   whatever its value: the search is the unpruned one, point for point.
/// - The local stage's candidates: the incumbent (the best so far). A
///   candidate that cannot beat it is answered with its value; BOBYQA's
///   model then holds a lower bound there, not the value (the measured
///   effect is in docs/tuning.md).
/// - The start, CRS2's first population and ESCH's candidates: none (each
///   value is used).
std::vector<Evaluation> search(const std::vector<double>& start, long budget, std::uint64_t seed, GlobalSearch global,
                               const SearchCost& cost, Prune prune = Prune::none);

/// The index of the lowest cost (the first, among equals).
std::size_t best_of(const std::vector<Evaluation>& evaluations);

}  // namespace elbench::tune
