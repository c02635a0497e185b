// The ensemble statistics against values computed independently: SciPy
// 1.10.1 (scipy.stats.binomtest(...).proportion_ci(method="exact") and
// scipy.stats.wilcoxon, run once, their output pasted below), facts that
// follow by hand, and the bootstrap's coverage on samples of known median.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "elbench/base/counter_noise.hpp"
#include "elbench/stats/intervals.hpp"
#include "elbench/stats/paired.hpp"
#include "elbench/stats/sample_quantile.hpp"
#include "elbench/stats/upper_quantile.hpp"
#include "elbench/stats/wilcoxon.hpp"

using namespace elbench;

TEST_CASE("Clopper-Pearson intervals equal SciPy's exact binomial intervals", "[stats]") {
  struct Case {
    long k, n;
    double lo, hi;
  };
  // Boost's and SciPy's beta quantiles agree to ~1e-15; 1e-10 leaves room
  // for either library's root finder.
  for (const Case c : {Case{10, 10, 0.6915028921812371, 1.0}, Case{0, 10, 0.0, 0.30849710781876294},
                       Case{7, 10, 0.3475471499399921, 0.9332604888222655}, Case{1, 3, 0.008403758659612647, 0.9057006759492866},
                       Case{15, 20, 0.5089541282920425, 0.9134285308985655}, Case{30, 30, 0.8842966917779725, 1.0}}) {
    INFO(c.k << " of " << c.n);
    const stats::Interval i = stats::clopper_pearson(c.k, c.n);
    CHECK(i.estimate == Approx(static_cast<double>(c.k) / static_cast<double>(c.n)));
    CHECK(i.lo == Approx(c.lo).epsilon(1e-10).margin(1e-15));
    CHECK(i.hi == Approx(c.hi).epsilon(1e-10));
    CHECK(i.n == c.n);
  }
  const stats::Interval none = stats::clopper_pearson(0, 0);
  CHECK(none.n == 0);
  CHECK(std::isnan(none.estimate));
}

TEST_CASE("sample quantiles interpolate between order statistics (type 7)", "[stats]") {
  const std::vector<double> sorted{1.0, 2.0, 4.0, 8.0};
  CHECK(stats::sample_quantile(sorted, 0.0) == 1.0);
  CHECK(stats::sample_quantile(sorted, 1.0) == 8.0);
  CHECK(stats::sample_quantile(sorted, 0.5) == 3.0);          // between 2 and 4
  CHECK(stats::sample_quantile(sorted, 0.25) == Approx(1.75));  // pos 0.75: 1 + 0.75 (2 − 1)
  CHECK(stats::median({5.0, 1.0, 3.0}) == 3.0);
}

TEST_CASE("the bootstrap interval of a median", "[stats]") {
  // {1, 2, 3}: a resample's median is 1 when at least two draws are 1,
  // which has probability 7/27 > 2.5 %, likewise 3; so the 95 % percentile
  // interval is [1, 3] (B = 2000 resamples put about 519 at each end).
  const stats::Interval three = stats::bootstrap_median({3.0, 1.0, 2.0});
  CHECK(three.estimate == 2.0);
  CHECK(three.lo == 1.0);
  CHECK(three.hi == 3.0);
  CHECK(three.n == 3);

  const stats::Interval one = stats::bootstrap_median({0.7});
  CHECK((one.estimate == 0.7 && one.lo == 0.7 && one.hi == 0.7));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const stats::Interval with_nan = stats::bootstrap_median({nan, 0.7, nan});
  CHECK(with_nan.n == 1);
  CHECK(stats::bootstrap_median({nan}).n == 0);

  // Fixed seed: the same interval on every call.
  const std::vector<double> x{0.3, 1.7, 0.2, 0.9, 1.1, 2.5, 0.4};
  const stats::Interval a = stats::bootstrap_median(x), b = stats::bootstrap_median(x);
  CHECK((a.lo == b.lo && a.hi == b.hi));
  CHECK(a.lo <= a.estimate);
  CHECK(a.estimate <= a.hi);
}

TEST_CASE("the bootstrap interval covers a known median about 95 % of the time", "[stats]") {
  // 200 samples of 25 uniforms on [0, 1), true median 0.5. The percentile
  // bootstrap of a median undercovers a little at small n (its discreteness);
  // with 200 trials the binomial standard error of 95 % is 1.5 points, so
  // [88 %, 99 %] fails only for a broken interval, not for bad luck (> 4 SE
  // below, 2.7 SE above).
  int covered = 0;
  constexpr int kTrials = 200, kSize = 25;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<double> sample(kSize);
    for (int i = 0; i < kSize; ++i) sample[static_cast<std::size_t>(i)] = counter_uniform(7, 1, static_cast<std::uint64_t>(trial), static_cast<std::uint64_t>(i));
    const stats::Interval ci = stats::bootstrap_median(sample, 1000, static_cast<std::uint64_t>(trial));
    covered += ci.lo <= 0.5 && 0.5 <= ci.hi;
  }
  CHECK(covered >= 176);
  CHECK(covered <= 198);
}

TEST_CASE("the order-statistic interval of a median is the sign test's, with its exact coverage", "[stats]") {
  // n = 20: P(Bin(20, 1/2) <= 5) = 21700 / 2^20, so [x(6), x(15)] covers
  // 1 - 2 * 21700 / 2^20 = 95.86 % (SciPy: 1 - 2 * binom.cdf(5, 20, 0.5)); k = 7
  // would cover 1 - 2 * binom.cdf(6, 20, 0.5) = 88.5 %, under 95 %.
  std::vector<double> x(20);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>((7 * i) % 20);  // 0..19 shuffled
  const stats::Interval m = stats::median_interval(x);
  CHECK(m.estimate == 9.5);
  CHECK(m.lo == 5.0);  // x(6) of 0..19
  CHECK(m.hi == 14.0);  // x(15)
  CHECK(m.n == 20);
  CHECK(stats::median_coverage(20) == Approx(1.0 - 2.0 * 21700.0 / 1048576.0).epsilon(1e-12));
  // Below 6 values the range is the widest there is: 1 - 2^(1-n).
  const stats::Interval five = stats::median_interval({4.0, 1.0, 3.0, 5.0, 2.0});
  CHECK((five.lo == 1.0 && five.hi == 5.0 && five.estimate == 3.0));
  CHECK(stats::median_coverage(5) == Approx(0.9375).epsilon(1e-12));
  CHECK(stats::median_coverage(6) == Approx(0.96875).epsilon(1e-12));  // n = 6: the range covers 1 - 2/64
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(stats::median_interval({nan, 0.7}).n == 1);
  CHECK(stats::median_interval({nan}).n == 0);
}

TEST_CASE("the order-statistic interval covers a known median at least 95 % of the time", "[stats]") {
  // 2000 samples of 20 uniforms, true median 0.5: the exact coverage is 95.86 %,
  // whose binomial SE over 2000 trials is 0.45 points; 95 % is 1.9 SE below it.
  // The percentile bootstrap covered 93.6-94.4 % here (issue 34).
  int covered = 0;
  constexpr int kTrials = 2000, kSize = 20;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<double> sample(kSize);
    for (int i = 0; i < kSize; ++i) {
      sample[static_cast<std::size_t>(i)] = counter_uniform(11, 1, static_cast<std::uint64_t>(trial), static_cast<std::uint64_t>(i));
    }
    const stats::Interval ci = stats::median_interval(sample);
    covered += ci.lo <= 0.5 && 0.5 <= ci.hi;
  }
  CHECK(covered >= 1880);  // 94 %: 4 SE below the exact 95.86 %
  CHECK(covered <= 1950);  // 97.5 %: 3.6 SE above
}

TEST_CASE("the expanded percentile's tail equals Hesterberg's formula computed by SciPy", "[stats]") {
  // scipy.stats.norm.cdf(-sqrt(n / (n - 1)) * scipy.stats.t.ppf(0.975, n - 1)).
  CHECK(stats::expanded_percentile_tail(5) == Approx(0.0009541005518824723).epsilon(1e-9));
  CHECK(stats::expanded_percentile_tail(4) == Approx(0.00011903073915292735).epsilon(1e-9));
  CHECK(stats::expanded_percentile_tail(20) == Approx(0.01588082992034985).epsilon(1e-9));
  CHECK(stats::expanded_percentile_tail(100000) == Approx(0.025).epsilon(1e-4));  // the nominal tail, in the limit
  CHECK(std::isnan(stats::expanded_percentile_tail(1)));
}

TEST_CASE("the Wilcoxon signed-rank test equals SciPy 1.10's scipy.stats.wilcoxon", "[stats]") {
  struct Case {
    const char* name;
    std::vector<double> d;
    double p, w_plus;
    long n;
    bool exact;
  };
  // SciPy: exact with no zeros and n ≤ 50; with ties elbench takes the
  // normal approximation with the tie-corrected variance, which is SciPy's
  // mode="approx" (its default would apply the untied exact distribution to
  // a tied statistic: 0.16015625 for "ties").
  const std::vector<Case> cases{
      {"ten, no ties (exact)", {1.83, -0.5, 2.1, 0.9, -1.2, 3.3, 0.45, 1.1, -0.2, 2.7}, 0.083984375, 45.0, 10, true},
      {"three, all positive (exact: 2/8)", {1.0, 2.0, 3.0}, 0.25, 6.0, 3, true},
      {"ties (approximation, mode='approx')", {1, 1, -1, 2, 2, 3, -3, 4, 0.5, 0.5}, 0.12455332833624266, 42.5, 10, false},
      {"zeros dropped (approximation)", {0, 0, 1.5, -0.25, 2, 3, -1, 4}, 0.11585149752593009, 18.0, 6, false},
      {"all equal (ties only)", std::vector<double>(10, -1.0), 0.001565402258002548, 0.0, 10, false},
      {"sixty (approximation: n > 50)",
       {0.604717,  -0.739984, 1.050451,  1.240565,  -1.651035, -1.00218,  0.42784,   -0.016243, 0.283199,  -0.553044,
        1.179398,  1.077792,  0.366031,  1.427241,  0.767509,  -0.559292, 0.668751,  -0.658883, 1.17845,   0.250074,
        0.115138,  -0.38093,  1.522541,  0.145471,  -0.128328, -0.052134, 0.832309,  0.665444,  0.712733,  0.730821,
        2.441648,  -0.106415, -0.212243, -0.513773, 0.915979,  1.428972,  0.186053,  -0.540156, -0.524481, 0.950593,
        1.043254,  0.843154,  -0.36551,  0.532161,  0.416686,  0.518689,  1.171429,  0.523596,  0.978914,  0.367579,
        0.589119,  0.931288,  -1.157156, -0.019671, -0.170373, -0.338878, 0.024858,  1.794941,  -0.565831, 1.268278},
       0.000853588783144218, 1368.0, 60, false},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const stats::SignedRankTest t = stats::wilcoxon_signed_rank(c.d);
    CHECK(t.n == c.n);
    CHECK(t.w_plus == c.w_plus);
    CHECK(t.exact == c.exact);
    // Exact p-values are ratios of counts (exact in binary up to 2^-53);
    // the approximation is one erfc, to ~1e-15 in either library.
    CHECK(t.p == Approx(c.p).epsilon(1e-12));
  }
  CHECK(std::isnan(stats::wilcoxon_signed_rank({0.0, 0.0}).p));
}

TEST_CASE("a paired comparison: the difference, the wins and the test", "[stats]") {
  // The law is better by exactly 1 on every replica but the last, where it is 2 worse.
  const std::vector<double> reference{3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  std::vector<double> law;
  for (const double r : reference) law.push_back(r - 1.0);
  law.back() = reference.back() + 2.0;
  const stats::PairedComparison c = stats::compare_paired(law, reference);
  CHECK(c.pairs == 10);
  CHECK(c.wins == 9);
  CHECK(c.difference.estimate == -1.0);
  // 9 of 10 differences are −1: a resample's median leaves −1 only with at
  // least five draws of the +2, probability 0.0016 (below the 2.5 % tail).
  CHECK(c.difference.lo == -1.0);
  CHECK(c.difference.hi == -1.0);
  CHECK(c.test.w_plus == 10.0);  // the +2 has the largest |d|: rank 10; the nine −1 share ranks 1..9
  CHECK(c.test.p == Approx(0.05220363534131467).epsilon(1e-12));  // SciPy, mode='approx' (ties)
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const stats::PairedComparison missing = stats::compare_paired({1.0, nan, 3.0}, {2.0, 2.0, nan});
  CHECK(missing.pairs == 1);  // only replica 0 has both
  CHECK(missing.wins == 1);
}

TEST_CASE("clustered figures: a run's replicas count as one draw", "[stats]") {
  // Four runs, all three replicas of each kept: the interval is four runs'
  // Clopper-Pearson interval, [0.398, 1], not twelve trials' [0.735, 1].
  const stats::Interval all = stats::clustered_share({{3, 3}, {3, 3}, {3, 3}, {3, 3}});
  CHECK(all.estimate == 1.0);
  CHECK(all.lo == Approx(stats::clopper_pearson(4, 4).lo).epsilon(1e-12));
  CHECK(all.hi == 1.0);
  CHECK(all.n == 12);
  // Pooled share 3/4 over two runs: 1.5 successes of 2, whose beta quantiles
  // are SciPy's beta.ppf(0.025, 1.5, 1.5) and beta.ppf(0.975, 2.5, 0.5).
  const stats::Interval half = stats::clustered_share({{1, 2}, {2, 2}});
  CHECK(half.estimate == 0.75);
  CHECK(half.lo == Approx(0.06083027592009732).epsilon(1e-9));
  CHECK(half.hi == Approx(0.999783091529969).epsilon(1e-9));

  // Singleton clusters are the plain bootstrap, number for number.
  const std::vector<double> x{0.3, 1.7, 0.2, 0.9, 1.1, 2.5, 0.4};
  std::vector<std::vector<double>> singletons;
  for (const double v : x) singletons.push_back({v});
  const stats::Interval plain = stats::bootstrap_median(x), clustered = stats::cluster_bootstrap_median(singletons);
  CHECK((plain.lo == clustered.lo && plain.hi == clustered.hi && plain.estimate == clustered.estimate));
  // Two runs of three equal replicas each, at 1 and 5: a resample holds
  // both runs (median 3) or one twice (1 or 5), each one-run case with
  // probability 1/4, so the 95 % interval is [1, 5] around the pooled 3.
  const stats::Interval runs = stats::cluster_bootstrap_median({{1, 1, 1}, {5, 5, 5}});
  CHECK(runs.estimate == 3.0);
  CHECK(runs.lo == 1.0);
  CHECK(runs.hi == 5.0);
  CHECK(runs.n == 6);
}

TEST_CASE("the 99th percentile from the largest values only equals the full sample's", "[stats]") {
  // Against sample_quantile of the whole sorted sample: the same order
  // statistics, so equal to the last bit. Sizes around the steps of
  // ⌈0.01 (n − 1)⌉, streams that end early (fewer values than max_count),
  // and ties.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (const long max_count : {1L, 2L, 3L, 99L, 100L, 101L, 102L, 201L, 1000L, 12345L}) {
    for (const long n : {max_count, (max_count + 1) / 2, 1L}) {
      for (const bool ties : {false, true}) {
        INFO(n << " of at most " << max_count << (ties ? ", ties" : ""));
        stats::UpperQuantile p99(0.99, max_count);
        std::vector<double> all;
        for (long k = 0; k < n; ++k) {
          const double v = ties ? std::floor(u(rng) / 10.0) : u(rng);
          p99.add(v);
          all.push_back(v);
        }
        std::sort(all.begin(), all.end());
        CHECK(p99.value() == stats::sample_quantile(all, 0.99));
      }
    }
  }
  // Past max_count the kept values no longer suffice: NaN, not a wrong figure.
  stats::UpperQuantile small(0.99, 10);
  for (int k = 0; k < 11; ++k) small.add(k);
  CHECK(std::isnan(small.value()));
  // max_count unknown: every value kept.
  stats::UpperQuantile open(0.5, 0);
  for (int k = 1; k <= 5; ++k) open.add(k);
  CHECK(open.value() == 3.0);
}
