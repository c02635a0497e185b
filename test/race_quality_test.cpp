// The race's quality (tune.prune: race), measured as issue 35 asks: on a
// fixed list of candidates, raced as the local stage races them (each
// against the incumbent), over 100 repeats with their own training draws
// and order, the race keeps the true best (by its test objective) as often
// as evaluating every candidate in full does (at least 95 %), picks the
// same winner every time (its bound is exact), and takes far fewer
// simulated seconds. Slow (thousands of short runs): the slow binary.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "elbench/control/controller_types.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/tune/tune_study.hpp"

using namespace elbench;

namespace {

const std::string kSmall = std::string(ELBENCH_SOURCE_DIR) + "/test/data/tune_small.yaml";

/// The first index of the least value.
std::size_t first_least(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
}

}  // namespace

TEST_CASE("racing a fixed candidate list keeps the true best and the unpruned winner at a fraction of the runs",
          "[tune][race]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  const auto& space = control::controller_types().find("asmc")->tunable;
  // Twelve asmc candidates spread over its space: some leave the bound, the
  // rest differ by a few percent to several times in cost.
  std::mt19937 pick(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<std::string>> candidates;
  for (int k = 0; k < 12; ++k) {
    std::vector<double> u(space.size());
    for (double& x : u) x = unit(pick);
    candidates.push_back(tune::gain_sets("asmc", space, tune::to_gains(space, u), 2));
  }
  const auto base = tune::TunePlan::parse(text, kSmall, {});
  std::vector<double> test(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    test[k] = tune::objective(tune::score(base, base.test(), "asmc", candidates[k], 2), base.cvar_level());
  }
  const std::size_t true_best = first_least(test);
  REQUIRE(test[true_best] < tune::penalised_floor(base.cvar_level(), base.test().runs()));  // a feasible best

  int plain_keeps = 0, raced_keeps = 0, same = 0, pruned = 0;
  double plain_s = 0.0, raced_s = 0.0;
  constexpr int kRepeats = 100;
  for (int r = 0; r < kRepeats; ++r) {
    const auto plan = tune::TunePlan::parse(text, kSmall, {"tune.train.seed=" + std::to_string(100 + r)});
    std::vector<std::size_t> order(candidates.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(static_cast<unsigned>(r)));
    std::vector<double> full(candidates.size()), raced(candidates.size());
    double incumbent = std::numeric_limits<double>::infinity();
    for (const std::size_t k : order) {
      const auto all = tune::score(plan, plan.train(), "asmc", candidates[k], 2);
      full[k] = tune::objective(all, plan.cvar_level());
      plain_s += all.simulated_s;
      const auto race = tune::score(plan, plan.train(), "asmc", candidates[k], 2, nullptr, incumbent);
      raced_s += race.simulated_s;
      raced[k] = race.pruned ? incumbent : tune::objective(race, plan.cvar_level());
      if (race.pruned) {
        ++pruned;
        CHECK(full[k] >= incumbent);  // pruned only where it could not win
      } else {
        CHECK(raced[k] == full[k]);
      }
      incumbent = std::min(incumbent, raced[k]);
    }
    // Winners in evaluation order, first among equals, as best_of takes them.
    const auto winner = [&](const std::vector<double>& cost) {
      std::size_t best = order.front();
      for (const std::size_t k : order) {
        if (cost[k] < cost[best]) best = k;
      }
      return best;
    };
    const std::size_t w_full = winner(full), w_raced = winner(raced);
    same += w_full == w_raced;
    plain_keeps += w_full == true_best;
    raced_keeps += w_raced == true_best;
  }
  CHECK(same == kRepeats);
  CHECK(raced_keeps == plain_keeps);
  CHECK(raced_keeps >= 95);
  CHECK(pruned > 0);
  // A candidate raced against the incumbent costs a share of its runs: measured 48 % of the
  // simulated seconds in all (a run stops once its window's error so far decides it, late for a
  // near miss; which sibling runs stop where depends on the threads, a little).
  CHECK(raced_s < 0.6 * plain_s);
  WARN("race: " << raced_s << " of " << plain_s << " simulated s (" << 100.0 * raced_s / plain_s << " %), "
                << pruned << " of " << kRepeats * candidates.size() << " evaluations pruned; true best kept "
                << raced_keeps << " times raced, " << plain_keeps << " in full");
}
