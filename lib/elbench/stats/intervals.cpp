#include "elbench/stats/intervals.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <limits>

#include "elbench/base/counter_noise.hpp"
#include "elbench/stats/sample_quantile.hpp"

namespace elbench::stats {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

Interval clopper_pearson(long successes, long trials, double level) {
  if (trials <= 0) return {kNaN, kNaN, kNaN, 0};
  using boost::math::binomial_distribution;
  const double alpha = (1.0 - level) / 2.0, n = static_cast<double>(trials), k = static_cast<double>(successes);
  // Boost's bounds are the Clopper–Pearson interval: the beta quantiles of
  // (k, n − k + 1) and (k + 1, n − k); at k = 0 or k = n the open side is 0 or 1.
  return {k / n, binomial_distribution<>::find_lower_bound_on_p(n, k, alpha),
          binomial_distribution<>::find_upper_bound_on_p(n, k, alpha), trials};
}

Interval bootstrap_median(const std::vector<double>& values, int resamples, std::uint64_t seed, double level) {
  std::vector<double> x;
  for (const double v : values) {
    if (!std::isnan(v)) x.push_back(v);
  }
  if (x.empty()) return {kNaN, kNaN, kNaN, 0};
  const double estimate = median(x);
  const std::size_t n = x.size();
  std::vector<double> medians(static_cast<std::size_t>(resamples)), draw(n);
  for (int b = 0; b < resamples; ++b) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto pick = static_cast<std::size_t>(counter_uniform(seed, static_cast<std::uint64_t>(b), 0, i) *
                                                 static_cast<double>(n));
      draw[i] = x[std::min(pick, n - 1)];
    }
    medians[static_cast<std::size_t>(b)] = median(draw);
  }
  std::sort(medians.begin(), medians.end());
  const double alpha = (1.0 - level) / 2.0;
  return {estimate, sample_quantile(medians, alpha), sample_quantile(medians, 1.0 - alpha), static_cast<long>(n)};
}

}  // namespace elbench::stats
