// The budget curve's stability rule (tune/budget_curve.hpp) on rank tables
// built by hand: the smallest budget below the largest from which every
// law's later ranks stay inside the interval it had there.
#include <catch2/catch.hpp>

#include "elbench/tune/budget_curve.hpp"

using namespace elbench;

namespace {

stats::Interval rank(double estimate, double lo, double hi) { return {estimate, lo, hi, 2000}; }

}  // namespace

TEST_CASE("a budget curve holds from the first budget whose intervals every later rank stays in", "[tune][budget]") {
  // Two laws swap between the first budget and the second, then hold.
  const std::vector<std::vector<stats::Interval>> swapped{
      {rank(1, 1, 1.5), rank(2, 1.5, 2)},  // 160: law 0 first, sure of it
      {rank(2, 1, 2), rank(1, 1, 2)},      // 320: swapped, wide intervals
      {rank(2, 1.5, 2), rank(1, 1, 1.5)},  // 640
      {rank(2, 2, 2), rank(1, 1, 1)}};     // 1280
  CHECK(tune::stable_budget(swapped) == std::optional<std::size_t>(1));

  // From the start: every later rank within the first intervals.
  const std::vector<std::vector<stats::Interval>> steady{{rank(1, 1, 2), rank(2, 1, 2)},
                                                         {rank(1, 1, 1), rank(2, 2, 2)}};
  CHECK(tune::stable_budget(steady) == std::optional<std::size_t>(0));

  // The last budget moves a rank out of every earlier interval: none below the largest.
  const std::vector<std::vector<stats::Interval>> moving{
      {rank(1, 1, 1), rank(2, 2, 2)}, {rank(1, 1, 1.5), rank(2, 1.5, 2)}, {rank(2, 2, 2), rank(1, 1, 1)}};
  CHECK_FALSE(tune::stable_budget(moving).has_value());

  // A later budget may sit on an interval's edge (closed intervals).
  const std::vector<std::vector<stats::Interval>> edge{{rank(1, 1, 1.5), rank(2, 1.5, 2)}, {rank(1.5, 1, 2), rank(1.5, 1, 2)}};
  CHECK(tune::stable_budget(edge) == std::optional<std::size_t>(0));

  // Without intervals (one search per law) nothing is judged; one budget is no curve.
  const std::vector<std::vector<stats::Interval>> bare{{{1, 1, 1, 0}, {2, 2, 2, 0}}, {{1, 1, 1, 0}, {2, 2, 2, 0}}};
  CHECK_FALSE(tune::stable_budget(bare).has_value());
  CHECK_FALSE(tune::stable_budget({{rank(1, 1, 1)}}).has_value());
}
