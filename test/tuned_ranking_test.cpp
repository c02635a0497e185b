// The ranking of tuned laws (stats/tuned_ranking.hpp) on toy laws whose
// answer is known: two laws drawn from one distribution get overlapping
// rank intervals and a probability of improvement whose interval holds
// 0.5; a law that dominates ranks first with a degenerate interval and
// beats the others with probability 1. Ties share mid-ranks.
#include <catch2/catch.hpp>
#include <random>

#include "elbench/stats/tuned_ranking.hpp"

using namespace elbench;

namespace {

/// `searches` searches of a law on 32 test draws: each draw's cost is the
/// draw's difficulty (shared by every law), the law's level, and noise of
/// one standard deviation per search and per draw.
stats::SearchTerms toy_law(double level, int searches, std::mt19937_64& rng, const std::vector<double>& difficulty) {
  std::normal_distribution<double> noise(0.0, 1.0);
  stats::SearchTerms out;
  for (int s = 0; s < searches; ++s) {
    const double search = noise(rng);
    std::vector<double> terms;
    for (const double d : difficulty) terms.push_back(10.0 + level + d + 0.5 * search + 0.5 * noise(rng));
    out.push_back(terms);
  }
  return out;
}

}  // namespace

TEST_CASE("tuned laws: equal ones overlap near 0.5, a dominating one ranks first with probability 1", "[stats][tune]") {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> spread(0.0, 1.0);
  std::vector<double> difficulty(32);
  for (double& d : difficulty) d = spread(rng);
  const std::vector<stats::SearchTerms> laws{toy_law(0.0, 5, rng, difficulty), toy_law(0.0, 5, rng, difficulty),
                                             toy_law(-8.0, 5, rng, difficulty)};
  const stats::TunedRanking r = stats::rank_tuned_laws(laws, 0.0);  // CVaR_0: the mean over draws
  REQUIRE(r.rank.size() == 3);
  CHECK(r.rank[2].estimate == 1.0);
  CHECK(r.rank[2].lo == 1.0);
  CHECK(r.rank[2].hi == 1.0);
  // The two equal laws: ranks 2 and 3 between them, each interval spanning both.
  CHECK(r.rank[0].estimate + r.rank[1].estimate == 5.0);
  CHECK(r.rank[0].lo == 2.0);
  CHECK(r.rank[0].hi == 3.0);
  CHECK(r.rank[1].lo == 2.0);
  CHECK(r.rank[1].hi == 3.0);
  CHECK(r.improvement[0][1].lo < 0.5);
  CHECK(r.improvement[0][1].hi > 0.5);
  CHECK(r.improvement[0][1].estimate + r.improvement[1][0].estimate == Approx(1.0));
  for (const std::size_t other : {0, 1}) {
    CHECK(r.improvement[2][other].estimate == 1.0);
    CHECK(r.improvement[2][other].lo == 1.0);
    CHECK(r.improvement[other][2].hi == 0.0);
  }
  CHECK(r.improvement[1][1].estimate == 0.5);
  // The same numbers on a rerun (counter-addressed resamples).
  const stats::TunedRanking again = stats::rank_tuned_laws(laws, 0.0);
  CHECK(again.rank[0].lo == r.rank[0].lo);
  CHECK(again.improvement[0][1].lo == r.improvement[0][1].lo);
}

TEST_CASE("tuned laws with equal scores share their mid-rank", "[stats][tune]") {
  const stats::SearchTerms same{{1.0, 2.0}, {1.0, 2.0}};
  const stats::TunedRanking r = stats::rank_tuned_laws({same, same, {{0.5, 0.5}}}, 0.0, 200);
  CHECK(r.rank[0].estimate == 2.5);
  CHECK(r.rank[1].estimate == 2.5);
  CHECK(r.rank[2].estimate == 1.0);
  CHECK(r.improvement[0][1].estimate == 0.5);
  CHECK_THROWS(stats::rank_tuned_laws({same, {{1.0}}}, 0.0));  // other draws
}
