// How sure a ranking of tuned laws is: each law's rank with its interval and,
// per pair, the probability that one law's tune beats the other's (rliable's
// probability of improvement, Agarwal et al. 2021), both from a bootstrap
// over the search seeds (each law's own) and the test draws (shared: every
// law is scored on the same draws). A law's score is the median over its
// searches of the test objective, CVaR_α of the draws' costs.
#pragma once

#include <vector>

#include "elbench/stats/intervals.hpp"

namespace elbench::stats {

/// One law's tuned outcomes: per search, the objective terms of its tuned
/// gains on each test draw (the same draws, in the same order, for every law).
using SearchTerms = std::vector<std::vector<double>>;

struct TunedRanking {
  /// Per law: its rank among the laws by score (1 best; ties share the mean
  /// of their places) with the 95 % percentile interval of its bootstrap ranks.
  std::vector<Interval> rank;
  /// improvement[a][b]: P(a search of law a scores below one of law b, ties
  /// counting half) on the test draws, with its 95 % bootstrap interval read
  /// at the expanded percentile of the fewer searches (stats::
  /// expanded_percentile_tail), or [0, 1] where so few searches that no
  /// exact rank test could tell the laws apart (fewer than 4 a side);
  /// improvement[a][a] is 0.5.
  std::vector<std::vector<Interval>> improvement;
};

/// The ranking of `laws` (each with at least one search, every search with
/// the same draws) at CVaR level `alpha`, from `resamples` resamples of the
/// seeds and draws (counter-addressed from `seed`: the same numbers on a rerun).
TunedRanking rank_tuned_laws(const std::vector<SearchTerms>& laws, double alpha,
                             int resamples = kBootstrapResamples, std::uint64_t seed = kBootstrapSeed);

}  // namespace elbench::stats
