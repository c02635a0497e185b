#include "elbench/stats/intervals.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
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
  std::vector<std::vector<double>> singletons;
  for (const double v : values) singletons.push_back({v});
  return cluster_bootstrap_median(singletons, resamples, seed, level);
}

namespace {

/// The largest k with 1 − 2 P(Bin(n, ½) ≤ k − 1) ≥ level, or 1 where none is.
long order_statistic_rank(long n, double level) {
  const boost::math::binomial_distribution<> half(static_cast<double>(n), 0.5);
  long k = 1;
  while (2 * (k + 1) <= n + 1 && 1.0 - 2.0 * boost::math::cdf(half, static_cast<double>(k)) >= level) ++k;
  return k;
}

}  // namespace

Interval median_interval(const std::vector<double>& values, double level) {
  std::vector<double> x;
  for (const double v : values) {
    if (!std::isnan(v)) x.push_back(v);
  }
  if (x.empty()) return {kNaN, kNaN, kNaN, 0};
  std::sort(x.begin(), x.end());
  const long n = static_cast<long>(x.size()), k = order_statistic_rank(n, level);
  return {median(x), x[static_cast<std::size_t>(k - 1)], x[static_cast<std::size_t>(n - k)], n};
}

double median_coverage(long n, double level) {
  if (n <= 0) return 0.0;
  const long k = order_statistic_rank(n, level);
  return 1.0 - 2.0 * boost::math::cdf(boost::math::binomial_distribution<>(static_cast<double>(n), 0.5),
                                      static_cast<double>(k - 1));
}

double expanded_percentile_tail(long units, double level) {
  if (units < 2) return kNaN;
  const double n = static_cast<double>(units), alpha = (1.0 - level) / 2.0;
  const double t = boost::math::quantile(boost::math::students_t(n - 1.0), 1.0 - alpha);
  return boost::math::cdf(boost::math::normal(), -std::sqrt(n / (n - 1.0)) * t);
}

namespace {

/// Index of the cluster the i-th draw of resample b takes, of `count`.
std::size_t draw(std::uint64_t seed, int b, std::size_t i, std::size_t count) {
  const auto pick = static_cast<std::size_t>(counter_uniform(seed, static_cast<std::uint64_t>(b), 0, i) *
                                             static_cast<double>(count));
  return std::min(pick, count - 1);
}

/// The percentile interval of sorted resample statistics.
std::pair<double, double> percentile(std::vector<double>& stats, double level) {
  std::sort(stats.begin(), stats.end());
  const double alpha = (1.0 - level) / 2.0;
  return {sample_quantile(stats, alpha), sample_quantile(stats, 1.0 - alpha)};
}

}  // namespace

Interval cluster_bootstrap_median(const std::vector<std::vector<double>>& clusters, int resamples,
                                  std::uint64_t seed, double level) {
  std::vector<std::vector<double>> x;  // NaNs left out, empty clusters with them
  std::vector<double> pooled;
  for (const auto& c : clusters) {
    std::vector<double> kept;
    for (const double v : c) {
      if (!std::isnan(v)) kept.push_back(v);
    }
    pooled.insert(pooled.end(), kept.begin(), kept.end());
    if (!kept.empty()) x.push_back(std::move(kept));
  }
  if (x.empty()) return {kNaN, kNaN, kNaN, 0};
  const double estimate = median(pooled);
  std::vector<double> medians(static_cast<std::size_t>(resamples)), resample;
  for (int b = 0; b < resamples; ++b) {
    resample.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& c = x[draw(seed, b, i, x.size())];
      resample.insert(resample.end(), c.begin(), c.end());
    }
    medians[static_cast<std::size_t>(b)] = median(resample);
  }
  const auto [lo, hi] = percentile(medians, level);
  return {estimate, lo, hi, static_cast<long>(pooled.size())};
}

Interval clustered_share(const std::vector<std::pair<long, long>>& clusters, double level) {
  long successes = 0, trials = 0, runs = 0;
  for (const auto& [k, n] : clusters) {
    successes += k, trials += n;
    runs += n > 0;
  }
  if (trials == 0) return {kNaN, kNaN, kNaN, 0};
  using boost::math::binomial_distribution;
  const double share = static_cast<double>(successes) / static_cast<double>(trials);
  const double n = static_cast<double>(runs), k = share * n, alpha = (1.0 - level) / 2.0;
  return {share, binomial_distribution<>::find_lower_bound_on_p(n, k, alpha),
          binomial_distribution<>::find_upper_bound_on_p(n, k, alpha), trials};
}

}  // namespace elbench::stats
