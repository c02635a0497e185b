// Ranking laws across a suite's scenarios from one score per (scenario,
// law), lower better, +inf for a law that failed the scenario (left its
// bound or stopped): ranks per scenario, the mean rank with a hierarchical
// bootstrap interval (task families, then scenarios in them), the
// probability that one law ranks above another, a win matrix, and the
// Dolan–Moré performance profile (Math. Program. 91, 2002). Scenarios of
// one family (one arm, one task) are not independent: each family weighs
// as one, its scenarios sharing its weight.
#pragma once

#include <cstdint>
#include <vector>

namespace elbench::suite {

/// scores[s][l]: scenario s, law l.
using ScoreTable = std::vector<std::vector<double>>;

/// Per scenario, each law's rank from 1 (best); ties share the mean of
/// their places, and every failed law ties for the places after the others.
std::vector<std::vector<double>> ranks(const ScoreTable& scores);

/// Per scenario, the index of its family (0, 1, ...); empty: each scenario
/// its own family.
using Families = std::vector<std::size_t>;

struct Ranking {
  std::vector<double> mean_rank;       ///< per law: the mean over families of its mean rank in each
  std::vector<double> lo, hi;          ///< its 95 % interval, resampling families, then scenarios (expanded percentile)
  std::vector<std::vector<int>> wins;  ///< wins[a][b]: scenarios where a scored strictly below b
  /// improvement[a][b]: the family-weighted share of scenarios where a
  /// ranks above b (ties half), with its 95 % interval from the same
  /// resamples; 0.5 on the diagonal.
  std::vector<std::vector<double>> improvement, improvement_lo, improvement_hi;
};

/// The mean ranks, their intervals (`resamples` hierarchical bootstrap
/// resamples, seeded), the probabilities of improvement and the win matrix.
Ranking rank_laws(const ScoreTable& scores, const Families& families = {}, int resamples = 2000,
                  std::uint64_t seed = 1);

/// ρ_l(τ) at each τ: the family-weighted share of scenarios where law l's
/// score is within τ times the best law's (r = score / best ≤ τ); failed
/// scores never are. A scenario every law failed counts against all. A
/// best score of 0 makes only other zeros within any τ.
std::vector<std::vector<double>> performance_profile(const ScoreTable& scores, const std::vector<double>& taus,
                                                     const Families& families = {});

}  // namespace elbench::suite
