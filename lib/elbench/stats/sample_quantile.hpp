// Quantiles of a sample (not of a distribution: those come from Boost.Math).
#pragma once

#include <vector>

namespace elbench::stats {

/// The q-quantile (0 ≤ q ≤ 1) of sorted, non-empty values by linear
/// interpolation between order statistics (Hyndman & Fan's type 7, NumPy's
/// and R's default): q = 0.5 is the median, the mean of the middle two for
/// an even count.
double sample_quantile(const std::vector<double>& sorted, double q);

/// The median of values in any order (non-empty).
double median(std::vector<double> values);

}  // namespace elbench::stats
