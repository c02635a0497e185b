#include "elbench/stats/sample_quantile.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace elbench::stats {

double sample_quantile(const std::vector<double>& sorted, double q) {
  assert(!sorted.empty() && q >= 0.0 && q <= 1.0);
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return sample_quantile(values, 0.5);
}

}  // namespace elbench::stats
