// A law against a reference law on the same replicas: the paired
// difference with its interval, how often the law wins, and the signed-rank
// test (rliable's and Agarwal et al. 2021's advice: differences, not two
// means side by side).
#pragma once

#include <vector>

#include "elbench/stats/intervals.hpp"
#include "elbench/stats/wilcoxon.hpp"

namespace elbench::stats {

struct PairedComparison {
  /// median of law − reference over the replicas, with its order-statistic interval (stats::median_interval)
  Interval difference;
  long wins = 0;        ///< replicas where the law's value is better (lower, unless higher is better)
  long pairs = 0;       ///< replicas where both values exist
  SignedRankTest test;
};

/// law[k] against reference[k] for every replica k where both are numbers.
PairedComparison compare_paired(const std::vector<double>& law, const std::vector<double>& reference,
                                bool higher_is_better = false);

}  // namespace elbench::stats
