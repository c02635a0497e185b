#include "elbench/suite/ranking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "elbench/stats/intervals.hpp"
#include "elbench/stats/sample_quantile.hpp"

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

namespace {

/// The families' scenarios: members[f] lists family f's scenario indices.
std::vector<std::vector<std::size_t>> members_of(const Families& families, std::size_t scenarios) {
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t s = 0; s < scenarios; ++s) {
    const std::size_t f = families.empty() ? s : families[s];
    if (f >= members.size()) members.resize(f + 1);
    members[f].push_back(s);
  }
  members.erase(std::remove_if(members.begin(), members.end(), [](const auto& m) { return m.empty(); }), members.end());
  return members;
}

/// Each scenario's weight: 1 / (families × its family's scenarios).
std::vector<double> weights_of(const std::vector<std::vector<std::size_t>>& members, std::size_t scenarios) {
  std::vector<double> w(scenarios, 0.0);
  for (const auto& m : members) {
    for (const std::size_t s : m) w[s] = 1.0 / static_cast<double>(members.size() * m.size());
  }
  return w;
}

/// Mean ranks and probabilities of improvement over the weighted scenarios.
void weighted_figures(const std::vector<std::vector<double>>& r, const std::vector<std::size_t>& pick,
                      const std::vector<double>& weight, std::vector<double>& mean,
                      std::vector<std::vector<double>>& better) {
  const std::size_t laws = r.front().size();
  mean.assign(laws, 0.0);
  better.assign(laws, std::vector<double>(laws, 0.0));
  for (std::size_t k = 0; k < pick.size(); ++k) {
    const auto& row = r[pick[k]];
    for (std::size_t a = 0; a < laws; ++a) {
      mean[a] += weight[k] * row[a];
      for (std::size_t b = 0; b < laws; ++b) better[a][b] += weight[k] * (row[a] < row[b] ? 1.0 : row[a] == row[b] ? 0.5 : 0.0);
    }
  }
}

double quantile_of(std::vector<double>& v, double q) {
  std::sort(v.begin(), v.end());
  return stats::sample_quantile(v, q);
}

}  // namespace

Ranking rank_laws(const ScoreTable& scores, const Families& families, int resamples, std::uint64_t seed) {
  Ranking out;
  if (scores.empty()) return out;
  const std::size_t laws = scores.front().size(), m = scores.size();
  const auto r = ranks(scores);
  const auto members = members_of(families, m);
  std::vector<std::size_t> all(m);
  std::iota(all.begin(), all.end(), 0);
  weighted_figures(r, all, weights_of(members, m), out.mean_rank, out.improvement);
  // The hierarchical percentile bootstrap: which tasks a suite holds is the
  // sample, and within a task which of its scenarios; a law's figures move with both.
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> means(laws);
  std::vector<std::vector<std::vector<double>>> pairs(laws, std::vector<std::vector<double>>(laws));
  std::vector<double> mean;
  std::vector<std::vector<double>> better;
  for (int b = 0; b < resamples; ++b) {
    std::vector<std::size_t> pick;
    std::vector<double> weight;
    std::uniform_int_distribution<std::size_t> family(0, members.size() - 1);
    for (std::size_t f = 0; f < members.size(); ++f) {
      const auto& chosen = members[family(rng)];
      std::uniform_int_distribution<std::size_t> within(0, chosen.size() - 1);
      for (std::size_t k = 0; k < chosen.size(); ++k) {
        pick.push_back(chosen[within(rng)]);
        weight.push_back(1.0 / static_cast<double>(members.size() * chosen.size()));
      }
    }
    weighted_figures(r, pick, weight, mean, better);
    for (std::size_t l = 0; l < laws; ++l) {
      means[l].push_back(mean[l]);
      for (std::size_t c = 0; c < laws; ++c) pairs[l][c].push_back(better[l][c]);
    }
  }
  // Read at the expanded percentile of the top level's units (a suite has a
  // handful of families; the nominal 2.5 % point is too narrow there). One
  // scenario alone says nothing of the spread: ranks [1, laws], shares [0, 1].
  const std::size_t units = members.size() > 1 ? members.size() : members.front().size();
  const double tail = stats::expanded_percentile_tail(static_cast<long>(units));
  out.improvement_lo = out.improvement_hi = out.improvement;
  for (std::size_t l = 0; l < laws; ++l) {
    const bool known = !std::isnan(tail) && !means[l].empty();
    out.lo.push_back(known ? quantile_of(means[l], tail) : 1.0);
    out.hi.push_back(known ? quantile_of(means[l], 1.0 - tail) : static_cast<double>(laws));
    for (std::size_t c = 0; c < laws; ++c) {
      if (l == c) continue;
      out.improvement_lo[l][c] = known ? quantile_of(pairs[l][c], tail) : 0.0;
      out.improvement_hi[l][c] = known ? quantile_of(pairs[l][c], 1.0 - tail) : 1.0;
    }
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

std::vector<std::vector<double>> performance_profile(const ScoreTable& scores, const std::vector<double>& taus,
                                                     const Families& families) {
  const std::size_t laws = scores.empty() ? 0 : scores.front().size();
  std::vector<std::vector<double>> rho(laws, std::vector<double>(taus.size(), 0.0));
  const std::vector<double> weight = weights_of(members_of(families, scores.size()), scores.size());
  for (std::size_t s = 0; s < scores.size(); ++s) {
    const auto& row = scores[s];
    double best = std::numeric_limits<double>::infinity();
    for (const double v : row) {
      if (std::isfinite(v)) best = std::min(best, v);
    }
    if (!std::isfinite(best)) continue;  // every law failed: within no τ for anyone
    for (std::size_t l = 0; l < laws; ++l) {
      if (!std::isfinite(row[l])) continue;
      const double ratio = best > 0.0 ? row[l] / best : (row[l] == 0.0 ? 1.0 : std::numeric_limits<double>::infinity());
      for (std::size_t t = 0; t < taus.size(); ++t) {
        if (ratio <= taus[t]) rho[l][t] += weight[s];
      }
    }
  }
  return rho;
}

}  // namespace elbench::suite
