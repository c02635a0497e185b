// A budget curve (issue 34): one tune at several budgets, each with its own
// searches, and per law its tuned test score and rank against the budget,
// with the smallest budget from which the ranking holds. A ranking that
// still moves at the largest budget is a ranking of search effort, not of
// laws, and the curve says so.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "elbench/stats/intervals.hpp"
#include "elbench/tune/tune_output.hpp"

namespace elbench::tune {

/// One budget's tune, as the curve reads it.
struct BudgetPoint {
  long budget = 0;                   ///< simulations per law
  std::vector<double> median_test;   ///< per law: the median over its searches of the test objective
  std::vector<stats::Interval> rank;  ///< per law: its rank with its interval (n = 0 without one: a single search)
};

struct BudgetCurve {
  std::vector<std::string> laws;
  std::vector<BudgetPoint> points;  ///< by increasing budget
  double test_floor = 0.0;          ///< an objective at or above it holds an infeasible test draw
  /// The index of the smallest budget below the largest from which no law's
  /// rank at any larger budget leaves the interval it had there; none where
  /// no budget below the largest is (or there are no intervals).
  std::optional<std::size_t> stable_from;
};

/// The smallest k < ranks.size() − 1 such that for every later j and every
/// law l, ranks[j][l].estimate lies in [ranks[k][l].lo, ranks[k][l].hi];
/// none if no such k, or if an interval is missing (n = 0) where one is needed.
std::optional<std::size_t> stable_budget(const std::vector<std::vector<stats::Interval>>& ranks);

/// The point of one budget's finished tune.
BudgetPoint budget_point(const TuneInfo& info, const std::vector<LawTuning>& tunings);

/// The curve of `points` (increasing budgets, the same laws in each).
BudgetCurve budget_curve(std::vector<std::string> laws, std::vector<BudgetPoint> points, double test_floor);

/// Per law a row: at each budget the median test objective and rank [interval];
/// then the stability statement.
void print_budget_curve(std::ostream& out, const BudgetCurve& curve, const std::string& objective);

/// budget_curve.json's text: budgets, per law the medians and ranks, stable_from.
std::string budget_curve_json(const BudgetCurve& curve, const std::string& objective);

}  // namespace elbench::tune
