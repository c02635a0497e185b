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
  // The middle order statistic(s) by selection, O(n): the bootstrap calls
  // this thousands of times per figure.
  const std::size_t n = values.size(), mid = n / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (n % 2) return upper;
  return 0.5 * (*std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid)) + upper);
}

}  // namespace elbench::stats
