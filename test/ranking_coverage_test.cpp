// The tuned ranking's intervals (stats/tuned_ranking.hpp) on synthetic
// studies with a known answer, as issue 34 asks: 5 laws whose tuned scores
// differ by 0 to 2 noise standard deviations, 5 search seeds each, 32 test
// draws, 2000 simulated studies. Each law's rank interval must cover its
// true (mid-)rank in at least 94 % of them, and where no law differs a pair
// may be declared different (its probability-of-improvement interval leaves
// out 0.5) in at most 5 % of pairs: the nominal percentile gave 7.3 %, the
// expanded one 1.8 %. The suite's hierarchical intervals the same, on a null
// suite of 5 families × 3 scenarios.
// Slow (2000 bootstraps of 500 resamples each, three times): the slow binary.
#include <catch2/catch.hpp>
#include <random>

#include "elbench/stats/tuned_ranking.hpp"
#include "elbench/suite/ranking.hpp"

using namespace elbench;

namespace {

struct Coverage {
  std::vector<double> rank;  ///< per law, the share of studies whose rank interval holds its true rank
  double different = 0.0;    ///< the share of pairs whose improvement interval leaves out 0.5
};

/// `studies` studies whose law l has true effect l · step (noise SD 1): per
/// search a seed effect N(0, 1), per draw a shared draw effect N(0, 0.5²)
/// and a law × search × draw term N(0, 0.5²); lower is better.
Coverage simulate(int studies, double step) {
  constexpr int kLaws = 5, kSeeds = 5, kDraws = 32;
  std::mt19937_64 rng(20261225);
  std::normal_distribution<double> normal(0.0, 1.0);
  Coverage out;
  out.rank.assign(kLaws, 0.0);
  long pairs = 0, different = 0;
  for (int k = 0; k < studies; ++k) {
    std::vector<stats::SearchTerms> laws(kLaws, stats::SearchTerms(kSeeds, std::vector<double>(kDraws)));
    std::vector<double> draw(kDraws);
    for (double& v : draw) v = 0.5 * normal(rng);
    for (int l = 0; l < kLaws; ++l) {
      for (int s = 0; s < kSeeds; ++s) {
        const double seed_effect = normal(rng);
        for (int d = 0; d < kDraws; ++d) laws[l][s][d] = step * l + seed_effect + draw[d] + 0.5 * normal(rng);
      }
    }
    const auto r = stats::rank_tuned_laws(laws, 0.9, 500, static_cast<std::uint64_t>(k));
    for (int l = 0; l < kLaws; ++l) {
      const double truth = step > 0.0 ? l + 1.0 : 0.5 * (1.0 + kLaws);  // equal laws share the middle place
      out.rank[static_cast<std::size_t>(l)] += r.rank[l].lo <= truth && truth <= r.rank[l].hi ? 1.0 : 0.0;
    }
    for (int a = 0; a < kLaws; ++a) {
      for (int b = a + 1; b < kLaws; ++b) {
        ++pairs;
        different += r.improvement[a][b].lo > 0.5 || r.improvement[a][b].hi < 0.5 ? 1 : 0;
      }
    }
  }
  for (double& c : out.rank) c /= studies;
  out.different = static_cast<double>(different) / static_cast<double>(pairs);
  return out;
}

}  // namespace

TEST_CASE("rank intervals cover each law's true rank in at least 94 % of 2000 simulated studies",
          "[stats][ranking][coverage]") {
  for (const double step : {0.5, 0.0}) {  // effects 0, 0.5, ..., 2 SD; then no law differs
    const Coverage c = simulate(2000, step);
    for (std::size_t l = 0; l < c.rank.size(); ++l) {
      INFO("effect step " << step << ", law " << l);
      CHECK(c.rank[l] >= 0.94);
    }
    WARN("effect step " << step << ": rank coverage " << c.rank[0] << " " << c.rank[1] << " " << c.rank[2] << " "
                        << c.rank[3] << " " << c.rank[4] << "; pairs declared different " << c.different);
    // Equal laws: a pair declared different is a false alarm, at most the 5 % a 95 % interval allows.
    if (step == 0.0) CHECK(c.different <= 0.05);
  }
}

TEST_CASE("a null suite's intervals: a pair declared different in at most 5 % of pairs, ranks covering 3",
          "[stats][ranking][coverage][suite]") {
  // 5 exchangeable laws on 5 families of 3 scenarios: per law and family an
  // effect N(0, 1) its scenarios share (one task), per scenario N(0, 0.5²).
  // Every law's true mean rank is 3; no pair differs.
  constexpr int kLaws = 5, kFamilies = 5, kPerFamily = 3, kStudies = 2000;
  std::mt19937_64 rng(20261226);
  std::normal_distribution<double> normal(0.0, 1.0);
  suite::Families families;
  for (int f = 0; f < kFamilies; ++f) families.insert(families.end(), kPerFamily, static_cast<std::size_t>(f));
  long pairs = 0, different = 0, covered = 0;
  for (int k = 0; k < kStudies; ++k) {
    suite::ScoreTable scores(kFamilies * kPerFamily, std::vector<double>(kLaws));
    for (int f = 0; f < kFamilies; ++f) {
      for (int l = 0; l < kLaws; ++l) {
        const double task = normal(rng);
        for (int s = 0; s < kPerFamily; ++s) {
          scores[static_cast<std::size_t>(f * kPerFamily + s)][static_cast<std::size_t>(l)] = task + 0.5 * normal(rng);
        }
      }
    }
    const suite::Ranking r = suite::rank_laws(scores, families, 500, static_cast<std::uint64_t>(k));
    for (int a = 0; a < kLaws; ++a) {
      covered += r.lo[static_cast<std::size_t>(a)] <= 3.0 && 3.0 <= r.hi[static_cast<std::size_t>(a)];
      for (int b = a + 1; b < kLaws; ++b) {
        ++pairs;
        different += r.improvement_lo[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] > 0.5 ||
                     r.improvement_hi[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] < 0.5;
      }
    }
  }
  const double share = static_cast<double>(different) / static_cast<double>(pairs);
  const double coverage = static_cast<double>(covered) / static_cast<double>(kStudies * kLaws);
  WARN("null suite: pairs declared different " << share << ", rank coverage " << coverage);
  CHECK(share <= 0.05);
  CHECK(coverage >= 0.94);
}
