#include "elbench/tune/search.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <nlopt.hpp>

namespace elbench::tune {
namespace {

/// What NLopt's callback needs: the user's cost, the evaluations so far,
/// the budget, and the first exception (NLopt's C++ wrapper would swallow it).
struct Stage {
  const SearchCost* cost;
  std::vector<Evaluation>* evaluations;
  long budget;
  std::string name;
  nlopt::opt* optimizer = nullptr;
  std::exception_ptr error;
  /// The race's threshold for the next candidate (+inf: none).
  std::function<double()> race_above = [] { return HUGE_VAL; };
};

double call(unsigned n, const double* x, double*, void* data) {
  auto& stage = *static_cast<Stage*>(data);
  if (static_cast<long>(stage.evaluations->size()) >= stage.budget) {
    stage.optimizer->force_stop();
    return HUGE_VAL;
  }
  Evaluation e{std::vector<double>(x, x + n), 0.0, stage.name};
  // A point asked for again (CRS2 takes the start into its population)
  // costs what it cost: no simulation, and no share of the budget. (A
  // pruned one's threshold was at least any threshold since: the stage
  // treats it as it treated it then.)
  for (const Evaluation& seen : *stage.evaluations) {
    if (seen.unit == e.unit) return seen.cost;
  }
  try {
    const Answer a = (*stage.cost)(e.unit, stage.name, stage.race_above());
    e.cost = a.cost;
    e.pruned = a.pruned;
  } catch (...) {
    stage.error = std::current_exception();
    stage.optimizer->force_stop();
    return HUGE_VAL;
  }
  stage.evaluations->push_back(e);
  return e.cost;
}

/// The best cost of `out` (+inf when empty).
double incumbent(const std::vector<Evaluation>& out) {
  double best = HUGE_VAL;
  for (const Evaluation& e : out) best = std::min(best, e.cost);
  return best;
}

/// CRS2's population's worst once it is whole: the population is the x it
/// started from (out[first - 1]) and its first `population` − 1 points, and
/// each later point replaces the worst if below it, so the worst is the
/// population-th smallest cost of all of them. +inf before.
double crs2_worst(const std::vector<Evaluation>& out, std::size_t first, unsigned population) {
  if (first == 0 || out.size() - first + 1 < population) return HUGE_VAL;
  std::vector<double> costs;
  for (std::size_t i = first - 1; i < out.size(); ++i) costs.push_back(out[i].cost);
  std::nth_element(costs.begin(), costs.begin() + (population - 1), costs.end());
  return costs[population - 1];
}

}  // namespace

unsigned global_population(unsigned d, long evaluations) {
  // NLopt's default population, 10 (d + 1) for CRS2, would spend a small
  // budget on the first population alone; 4 (d + 1) leaves it room to
  // contract (ESCH: as many parents, 1.5 times as many offspring). Where the
  // stage holds less than two such populations, half the stage: the other
  // half is the method's own trials, not its random start.
  const long half = evaluations / 2;
  return static_cast<unsigned>(std::max<long>(d + 2, std::min<long>(4 * (d + 1), half)));
}

long least_global_stage(unsigned d) { return 2 * (static_cast<long>(d) + 2); }

long global_stage(long budget, unsigned d) {
  const auto g = static_cast<long>(std::floor(kGlobalShare * static_cast<double>(std::max(0L, budget - 1))));
  return g >= least_global_stage(d) ? g : 0;
}

long least_budget_with_global_stage(unsigned d) {
  long budget = 1;
  while (global_stage(budget, d) == 0) ++budget;
  return budget;
}

namespace {

/// Runs `algorithm` from x for at most `evaluations` more evaluations (a
/// global stage's x is the start, out's last evaluation).
void run_stage(nlopt::algorithm algorithm, const std::string& name, std::vector<double> x, long evaluations,
               const SearchCost& cost, std::vector<Evaluation>& out, Prune prune) {
  const auto d = static_cast<unsigned>(x.size());
  nlopt::opt opt(algorithm, d);
  Stage stage{&cost, &out, static_cast<long>(out.size()) + evaluations, name, &opt, nullptr};
  opt.set_lower_bounds(std::vector<double>(d, 0.0));
  opt.set_upper_bounds(std::vector<double>(d, 1.0));
  opt.set_min_objective(call, &stage);
  opt.set_maxeval(static_cast<int>(evaluations));
  opt.set_xtol_abs(1e-6);  // a millionth of a range (a decade for log gains): no finer
  if (algorithm == nlopt::GN_CRS2_LM || algorithm == nlopt::GN_ESCH) {
    const unsigned population = global_population(d, evaluations);
    opt.set_population(population);
    if (prune == Prune::race && algorithm == nlopt::GN_CRS2_LM) {
      const std::size_t first = out.size();
      stage.race_above = [&out, first, population] { return crs2_worst(out, first, population); };
    }
  } else {
    if (prune == Prune::race) stage.race_above = [&out] { return incumbent(out); };
    opt.set_initial_step(std::vector<double>(d, 0.1));
  }
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {  // the budget, or the cost's exception
  } catch (const nlopt::roundoff_limited&) {  // converged as far as doubles go: keep what it found
  }
  if (stage.error) std::rethrow_exception(stage.error);
}

}  // namespace

std::vector<double> to_gains(const std::vector<control::TunableGain>& space, const std::vector<double>& unit) {
  std::vector<double> g(space.size());
  for (std::size_t i = 0; i < space.size(); ++i) {
    const auto& s = space[i];
    g[i] = s.log ? std::exp(std::log(s.low) + unit[i] * (std::log(s.high) - std::log(s.low)))
                 : s.low + unit[i] * (s.high - s.low);
  }
  return g;
}

std::vector<double> to_unit(const std::vector<control::TunableGain>& space, const std::vector<double>& gains) {
  std::vector<double> u(space.size());
  for (std::size_t i = 0; i < space.size(); ++i) {
    const auto& s = space[i];
    u[i] = s.log ? (std::log(gains[i]) - std::log(s.low)) / (std::log(s.high) - std::log(s.low))
                 : (gains[i] - s.low) / (s.high - s.low);
    u[i] = std::clamp(u[i], 0.0, 1.0);
  }
  return u;
}

std::size_t best_of(const std::vector<Evaluation>& evaluations) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < evaluations.size(); ++i) {
    if (evaluations[i].cost < evaluations[best].cost) best = i;
  }
  return best;
}

std::vector<Evaluation> search(const std::vector<double>& start, long budget, std::uint64_t seed, GlobalSearch global,
                               const SearchCost& cost, Prune prune) {
  std::vector<Evaluation> out;
  const Answer first = cost(start, "start", HUGE_VAL);
  out.push_back({start, first.cost, "start", first.pruned});
  const long d = static_cast<long>(start.size());
  const long global_budget = global_stage(budget, static_cast<unsigned>(d));
  // NLopt's generator is process-wide: seeded here, just before the stage
  // that draws, so its points depend on the seed alone.
  nlopt::srand(static_cast<unsigned long>(seed));
  if (global_budget > 0) {
    run_stage(global == GlobalSearch::crs2 ? nlopt::GN_CRS2_LM : nlopt::GN_ESCH, "global", start, global_budget,
              cost, out, prune);
  }
  const long local = budget - static_cast<long>(out.size());
  // BOBYQA needs d + 2 interpolation points before its first step, and two
  // dimensions (Powell's method); one gain gets COBYLA's linear model.
  if (local >= d + 2) {
    run_stage(d >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, "local", out[best_of(out)].unit, local, cost, out, prune);
  }
  return out;
}

}  // namespace elbench::tune
