// Confidence intervals of an ensemble's figures: a share (exact binomial)
// and a median (percentile bootstrap). 95 % throughout, as the tables say.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace elbench::stats {

/// A figure with its interval and the sample count behind it.
struct Interval {
  double estimate;
  double lo, hi;
  long n;  ///< values (or trials) it rests on; 0: none, and the numbers are NaN
};

/// The coverage of every interval elbench prints.
inline constexpr double kLevel = 0.95;

/// Resamples of the bootstrap, and its seed: fixed, so a rerun prints the
/// same interval (the Monte Carlo error of a 2.5 % percentile with B = 2000
/// is about 0.35 percentage points of coverage).
inline constexpr int kBootstrapResamples = 2000;
inline constexpr std::uint64_t kBootstrapSeed = 0;

/// successes / trials with its Clopper–Pearson interval (exact, from the
/// beta quantiles Boost.Math's binomial distribution gives: 10 of 10 is
/// [0.692, 1]).
Interval clopper_pearson(long successes, long trials, double level = kLevel);

/// The sample median with its percentile-bootstrap interval: B resamples
/// with replacement, indices from counter-addressed uniforms (seed, b, i),
/// so the interval does not depend on the standard library. NaN values
/// are left out (a figure a run did not reach).
Interval bootstrap_median(const std::vector<double>& values, int resamples = kBootstrapResamples,
                          std::uint64_t seed = kBootstrapSeed, double level = kLevel);

/// The median of values that come in clusters (the replicas of one sweep
/// run, which differ only below sensor resolution and are not independent
/// draws) with the cluster bootstrap's percentile interval: each resample
/// draws whole clusters with replacement and pools them. Clusters of one
/// value give bootstrap_median's numbers exactly.
Interval cluster_bootstrap_median(const std::vector<std::vector<double>>& clusters,
                                  int resamples = kBootstrapResamples, std::uint64_t seed = kBootstrapSeed,
                                  double level = kLevel);

/// The share of successes pooled over clusters (successes, trials), with
/// the Clopper–Pearson interval of as many trials as there are clusters at
/// that share: the replicas of a run may agree entirely, so they are
/// counted as one draw (conservative; a bootstrap over clusters would call
/// 10 of 10 certain). Real-valued successes are what the beta quantiles take.
Interval clustered_share(const std::vector<std::pair<long, long>>& clusters, double level = kLevel);

}  // namespace elbench::stats
