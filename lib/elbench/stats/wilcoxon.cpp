#include "elbench/stats/wilcoxon.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>

namespace elbench::stats {
namespace {

constexpr long kExactUpTo = 50;

/// P(W+ ≤ w) and P(W+ ≥ w) under the null for n distinct ranks 1..n: the
/// number of sign patterns with each rank sum, by the usual recursion over
/// ranks (adding rank r shifts the counts by r).
double exact_two_sided(long n, double w_plus) {
  const long top = n * (n + 1) / 2;
  std::vector<double> count(static_cast<std::size_t>(top + 1), 0.0);
  count[0] = 1.0;
  for (long r = 1; r <= n; ++r) {
    for (long s = top; s >= r; --s) count[static_cast<std::size_t>(s)] += count[static_cast<std::size_t>(s - r)];
  }
  const double total = std::ldexp(1.0, static_cast<int>(n));
  const auto w = static_cast<long>(std::llround(w_plus));
  double below = 0.0, above = 0.0;
  for (long s = 0; s <= top; ++s) {
    if (s <= w) below += count[static_cast<std::size_t>(s)];
    if (s >= w) above += count[static_cast<std::size_t>(s)];
  }
  return std::min(1.0, 2.0 * std::min(below, above) / total);
}

}  // namespace

SignedRankTest wilcoxon_signed_rank(const std::vector<double>& differences) {
  std::vector<double> d;
  bool zeros = false;
  for (const double v : differences) {
    zeros = zeros || v == 0.0;
    if (v != 0.0 && !std::isnan(v)) d.push_back(v);
  }
  const long n = static_cast<long>(d.size());
  if (n == 0) return {0, 0.0, std::numeric_limits<double>::quiet_NaN(), false};
  std::vector<std::size_t> order(d.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  // Mean ranks over runs of equal |d|, and the tie term Σ (t³ − t).
  double w_plus = 0.0, ties = 0.0;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0, t = static_cast<double>(j - i + 1);
    ties += t * t * t - t;
    for (std::size_t k = i; k <= j; ++k) w_plus += d[order[k]] > 0.0 ? rank : 0.0;
    i = j + 1;
  }
  if (n <= kExactUpTo && ties == 0.0 && !zeros) return {n, w_plus, exact_two_sided(n, w_plus), true};
  const double nn = static_cast<double>(n);
  const double mean = nn * (nn + 1.0) / 4.0;
  const double sd = std::sqrt(nn * (nn + 1.0) * (2.0 * nn + 1.0) / 24.0 - ties / 48.0);
  if (sd == 0.0) return {n, w_plus, 1.0, false};
  const double z = (w_plus - mean) / sd;
  const boost::math::normal_distribution<> standard;
  return {n, w_plus, std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(standard, std::abs(z)))), false};
}

}  // namespace elbench::stats
