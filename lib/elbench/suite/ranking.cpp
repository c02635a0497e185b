#include "elbench/suite/ranking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace elbench::suite {

std::vector<std::vector<double>> ranks(const ScoreTable& scores) {
  std::vector<std::vector<double>> out;
  for (const auto& row : scores) {
    const std::size_t n = row.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    // Failed (+inf or NaN) last, as one tie.
    const auto key = [&](std::size_t i) {
      return std::isfinite(row[i]) ? row[i] : std::numeric_limits<double>::infinity();
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i;
      while (j + 1 < n && key(order[j + 1]) == key(order[i])) ++j;
      const double shared = 0.5 * static_cast<double>(i + j) + 1.0;  // the mean of places i+1..j+1
      for (std::size_t k = i; k <= j; ++k) r[order[k]] = shared;
      i = j + 1;
    }
    out.push_back(std::move(r));
  }
  return out;
}

Ranking rank_laws(const ScoreTable& scores, int resamples, std::uint64_t seed) {
  Ranking out;
  if (scores.empty()) return out;
  const std::size_t laws = scores.front().size(), m = scores.size();
  const auto r = ranks(scores);
  out.mean_rank.assign(laws, 0.0);
  for (const auto& row : r) {
    for (std::size_t l = 0; l < laws; ++l) out.mean_rank[l] += row[l] / static_cast<double>(m);
  }
  // The percentile bootstrap over scenarios: which scenarios a suite holds
  // is the sample; a law's mean rank moves with it.
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, m - 1);
  std::vector<std::vector<double>> means(laws);
  for (int b = 0; b < resamples; ++b) {
    std::vector<double> sum(laws, 0.0);
    for (std::size_t k = 0; k < m; ++k) {
      const auto& row = r[pick(rng)];
      for (std::size_t l = 0; l < laws; ++l) sum[l] += row[l];
    }
    for (std::size_t l = 0; l < laws; ++l) means[l].push_back(sum[l] / static_cast<double>(m));
  }
  for (std::size_t l = 0; l < laws; ++l) {
    auto& v = means[l];
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) { return v[static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)))]; };
    out.lo.push_back(v.empty() ? out.mean_rank[l] : at(0.025));
    out.hi.push_back(v.empty() ? out.mean_rank[l] : at(0.975));
  }
  out.wins.assign(laws, std::vector<int>(laws, 0));
  for (const auto& row : scores) {
    for (std::size_t a = 0; a < laws; ++a) {
      for (std::size_t b = 0; b < laws; ++b) {
        const double x = std::isfinite(row[a]) ? row[a] : std::numeric_limits<double>::infinity();
        const double y = std::isfinite(row[b]) ? row[b] : std::numeric_limits<double>::infinity();
        if (x < y) ++out.wins[a][b];
      }
    }
  }
  return out;
}

std::vector<std::vector<double>> performance_profile(const ScoreTable& scores, const std::vector<double>& taus) {
  const std::size_t laws = scores.empty() ? 0 : scores.front().size();
  std::vector<std::vector<double>> rho(laws, std::vector<double>(taus.size(), 0.0));
  for (const auto& row : scores) {
    double best = std::numeric_limits<double>::infinity();
    for (const double v : row) {
      if (std::isfinite(v)) best = std::min(best, v);
    }
    if (!std::isfinite(best)) continue;  // every law failed: within no τ for anyone
    for (std::size_t l = 0; l < laws; ++l) {
      if (!std::isfinite(row[l])) continue;
      const double ratio = best > 0.0 ? row[l] / best : (row[l] == 0.0 ? 1.0 : std::numeric_limits<double>::infinity());
      for (std::size_t t = 0; t < taus.size(); ++t) {
        if (ratio <= taus[t]) rho[l][t] += 1.0 / static_cast<double>(scores.size());
      }
    }
  }
  return rho;
}

}  // namespace elbench::suite
