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
  double cost = 0.0;
  std::string stage;  ///< "start", "global" or "local"
};

/// What a search asks its cost for: a point of the cube, and which stage asks.
using SearchCost = std::function<double(const std::vector<double>& unit, const std::string& stage)>;

/// Share of the budget after the start point that the global stage gets;
/// the local stage refines with the rest.
inline constexpr double kGlobalShare = 0.6;

/// Minimises `cost` over the unit cube of dimension start.size() with at
/// most `budget` (≥ 1) evaluations: `start` first, then the global stage,
/// then the local one from the best point so far. Returns every evaluation
/// in order. An exception from `cost` stops the search and is rethrown.
std::vector<Evaluation> search(const std::vector<double>& start, long budget, std::uint64_t seed, GlobalSearch global,
                               const SearchCost& cost);

/// The index of the lowest cost (the first, among equals).
std::size_t best_of(const std::vector<Evaluation>& evaluations);

}  // namespace elbench::tune
