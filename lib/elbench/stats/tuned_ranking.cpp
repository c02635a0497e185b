#include "elbench/stats/tuned_ranking.hpp"

#include <algorithm>
#include <boost/math/special_functions/binomial.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "elbench/base/counter_noise.hpp"
#include "elbench/stats/cvar.hpp"
#include "elbench/stats/sample_quantile.hpp"

namespace elbench::stats {
namespace {

/// Mid-ranks of `scores` (1 best, lower better; ties share the mean place).
std::vector<double> mid_ranks(const std::vector<double>& scores) {
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return scores[a] < scores[b]; });
  std::vector<double> rank(scores.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && scores[order[j + 1]] == scores[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return rank;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// P(x < y) + P(x = y) / 2 over every pair of a's and b's values.
double improvement(const std::vector<double>& a, const std::vector<double>& b) {
  double wins = 0.0;
  for (const double x : a) {
    for (const double y : b) wins += x < y ? 1.0 : x == y ? 0.5 : 0.0;
  }
  return wins / static_cast<double>(a.size() * b.size());
}

/// One resample's (or the data's) per-search objectives of every law: each
/// search's CVaR over the draws `draws` (indices, with repeats).
std::vector<std::vector<double>> objectives(const std::vector<SearchTerms>& laws,
                                            const std::vector<std::vector<std::size_t>>& searches,
                                            const std::vector<std::size_t>& draws, double alpha) {
  std::vector<std::vector<double>> out(laws.size());
  std::vector<double> terms(draws.size());
  for (std::size_t l = 0; l < laws.size(); ++l) {
    for (const std::size_t s : searches[l]) {
      for (std::size_t d = 0; d < draws.size(); ++d) terms[d] = laws[l][s][draws[d]];
      out[l].push_back(cvar(terms, alpha));
    }
  }
  return out;
}

/// The interval between the `tail` and 1 − `tail` points of the resamples.
Interval with_interval(double estimate, std::vector<double>& resampled, double tail = (1.0 - kLevel) / 2.0) {
  std::sort(resampled.begin(), resampled.end());
  return {estimate, sample_quantile(resampled, tail), sample_quantile(resampled, 1.0 - tail),
          static_cast<long>(resampled.size())};
}

}  // namespace

TunedRanking rank_tuned_laws(const std::vector<SearchTerms>& laws, double alpha, int resamples, std::uint64_t seed) {
  const std::size_t n = laws.size();
  if (n == 0) return {};
  const std::size_t draws = laws.front().empty() ? 0 : laws.front().front().size();
  for (const auto& law : laws) {
    if (law.empty()) throw std::invalid_argument("rank_tuned_laws: a law without a search");
    for (const auto& search : law) {
      if (search.size() != draws || draws == 0) throw std::invalid_argument("rank_tuned_laws: searches on other draws");
    }
  }
  // The data itself: every search, every draw once.
  std::vector<std::vector<std::size_t>> all(n);
  for (std::size_t l = 0; l < n; ++l) {
    all[l].resize(laws[l].size());
    std::iota(all[l].begin(), all[l].end(), 0);
  }
  std::vector<std::size_t> every(draws);
  std::iota(every.begin(), every.end(), 0);
  const auto scores_of = [&](const std::vector<std::vector<double>>& per_search) {
    std::vector<double> s;
    for (const auto& v : per_search) s.push_back(median_of(v));
    return s;
  };
  const auto point = objectives(laws, all, every, alpha);
  const std::vector<double> point_rank = mid_ranks(scores_of(point));

  std::vector<std::vector<double>> ranks(n);
  std::vector<std::vector<std::vector<double>>> pairs(n, std::vector<std::vector<double>>(n));
  std::vector<std::vector<std::size_t>> searches(n);
  std::vector<std::size_t> picked(draws);
  for (int b = 0; b < resamples; ++b) {
    // Stream 0 draws the test draws (shared), stream 1 + l law l's searches.
    for (std::size_t d = 0; d < draws; ++d) {
      picked[d] = std::min(draws - 1, static_cast<std::size_t>(counter_uniform(seed, 0, static_cast<std::uint64_t>(b), d) *
                                                               static_cast<double>(draws)));
    }
    for (std::size_t l = 0; l < n; ++l) {
      const std::size_t k = laws[l].size();
      searches[l].resize(k);
      for (std::size_t i = 0; i < k; ++i) {
        searches[l][i] = std::min(k - 1, static_cast<std::size_t>(counter_uniform(seed, 1 + l, static_cast<std::uint64_t>(b), i) *
                                                                  static_cast<double>(k)));
      }
    }
    const auto resampled = objectives(laws, searches, picked, alpha);
    const std::vector<double> r = mid_ranks(scores_of(resampled));
    for (std::size_t l = 0; l < n; ++l) ranks[l].push_back(r[l]);
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t c = 0; c < n; ++c) {
        if (a != c) pairs[a][c].push_back(improvement(resampled[a], resampled[c]));
      }
    }
  }
  TunedRanking out;
  for (std::size_t l = 0; l < n; ++l) out.rank.push_back(with_interval(point_rank[l], ranks[l]));
  out.improvement.assign(n, std::vector<Interval>(n, Interval{0.5, 0.5, 0.5, 0}));
  // A probability of improvement compares a handful of searches a side:
  // read at the expanded percentile of the fewer (the nominal one starred
  // 7.3 % of pairs of equal laws at 5 searches a side, not 5 %). Where even
  // a complete separation of the two laws' searches would not be significant
  // by the exact rank test (2 / C(m + n, m) > 5 %: fewer than 4 a side), the
  // bootstrap cannot know either, and the interval is [0, 1].
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t c = 0; c < n; ++c) {
      if (a == c) continue;
      const double p = improvement(point[a], point[c]);
      const std::size_t m = laws[a].size(), k = laws[c].size();
      const bool decidable = 2.0 / boost::math::binomial_coefficient<double>(static_cast<unsigned>(m + k),
                                                                           static_cast<unsigned>(m)) <= 1.0 - kLevel;
      const double tail = expanded_percentile_tail(static_cast<long>(std::min(m, k)));
      out.improvement[a][c] =
          decidable ? with_interval(p, pairs[a][c], tail) : Interval{p, 0.0, 1.0, static_cast<long>(resamples)};
    }
  }
  return out;
}

}  // namespace elbench::stats
