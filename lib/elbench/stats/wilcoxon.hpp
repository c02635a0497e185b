// The Wilcoxon signed-rank test of paired differences (two-sided).
#pragma once

#include <vector>

namespace elbench::stats {

struct SignedRankTest {
  long n;         ///< non-zero differences (zeros are dropped, Wilcoxon's own convention)
  double w_plus;  ///< the sum of the ranks of the positive differences (ties: mean ranks)
  double p;       ///< two-sided p-value; NaN when n = 0
  bool exact;     ///< the exact null distribution (n ≤ 50, no ties), else the normal approximation
};

/// Tests whether paired differences are symmetric about 0. Without ties or
/// zeros and for n ≤ 50 the p-value is exact: the null distribution of W+
/// counted over all 2^n sign patterns. Otherwise the normal approximation
/// with the tie correction of the variance, without continuity correction
/// (SciPy 1.10's scipy.stats.wilcoxon with mode="approx", against which the
/// tests check it; SciPy's default would also call a tied sample "exact",
/// applying the untied distribution to a tied statistic).
SignedRankTest wilcoxon_signed_rank(const std::vector<double>& differences);

}  // namespace elbench::stats
