// Confidence intervals of an ensemble's figures: a share (exact binomial),
// a median (exact order statistics; a cluster's by percentile bootstrap) and
// the tail a bootstrap over few units reads. 95 % throughout, as the tables
// say, except where fewer than 6 values cannot give it (median_coverage).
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

/// The sample median with its exact distribution-free interval, the sign
/// test's: the order statistics [x(k), x(n+1−k)] with the largest k whose
/// coverage 1 − 2 P(Bin(n, ½) < k) is at least `level` (at n = 20, [x(6),
/// x(15)] at 95.9 %; the percentile bootstrap covered 93.6–94.4 % there).
/// Below 6 values no k reaches 95 %: the interval is then the range, whose
/// coverage median_coverage gives (93.75 % at 5). Ties only raise the
/// coverage. NaN values are left out.
Interval median_interval(const std::vector<double>& values, double level = kLevel);

/// The coverage of median_interval's interval from n continuous values.
double median_coverage(long n, double level = kLevel);

/// The tail probability at which a percentile bootstrap over `units`
/// independent units reads a `level` interval: Hesterberg's expanded
/// percentile (The American Statistician 69, 2015), which widens the nominal
/// (1 − level) / 2 by the factor √(n/(n−1)) t_{n−1} / z that a percentile
/// interval of a mean of n units lacks (its "narrowness bias"). At n = 5 the
/// 95 % interval reads the 0.1 % and 99.9 % points. NaN below 2 units: one
/// unit says nothing of its spread.
double expanded_percentile_tail(long units, double level = kLevel);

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
