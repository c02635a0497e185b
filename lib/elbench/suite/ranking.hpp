// Ranking laws across a suite's scenarios from one score per (scenario,
// law), lower better, +inf for a law that failed the scenario (left its
// bound or stopped): ranks per scenario, the mean rank with a bootstrap
// interval over scenarios, a win matrix, and the Dolan–Moré performance
// profile (Math. Program. 91, 2002).
#pragma once

#include <cstdint>
#include <vector>

namespace elbench::suite {

/// scores[s][l]: scenario s, law l.
using ScoreTable = std::vector<std::vector<double>>;

/// Per scenario, each law's rank from 1 (best); ties share the mean of
/// their places, and every failed law ties for the places after the others.
std::vector<std::vector<double>> ranks(const ScoreTable& scores);

struct Ranking {
  std::vector<double> mean_rank;       ///< per law, over scenarios
  std::vector<double> lo, hi;          ///< its 95 % percentile interval, resampling scenarios
  std::vector<std::vector<int>> wins;  ///< wins[a][b]: scenarios where a scored strictly below b
};

/// The mean ranks, their intervals (`resamples` bootstrap resamples of the
/// scenarios, seeded) and the win matrix.
Ranking rank_laws(const ScoreTable& scores, int resamples = 2000, std::uint64_t seed = 1);

/// ρ_l(τ) at each τ: the share of scenarios where law l's score is within
/// τ times the best law's (r = score / best ≤ τ); failed scores never are.
/// A scenario every law failed counts against all. A best score of 0
/// makes only other zeros within any τ.
std::vector<std::vector<double>> performance_profile(const ScoreTable& scores, const std::vector<double>& taus);

}  // namespace elbench::suite
