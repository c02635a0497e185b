#include "elbench/study/breaking_point.hpp"

#include <cmath>
#include <limits>

#include "elbench/scenario/scenario_error.hpp"

namespace elbench::study {
namespace {

AxisPoint evaluate(const std::function<scenario::Scenario(double)>& scenario_at, const std::string& controller,
                   double value, const AxisSearch& search, unsigned threads) {
  StudyOptions options;
  options.only = {controller};
  options.threads = threads;
  const auto runs = run_replicas(scenario_at(value), options, search.repeat);
  long kept = 0;
  for (const auto& replica : runs) kept += replica[0].result.completed() && replica[0].result.constraint.kept;
  const auto replicas = static_cast<long>(runs.size());
  return {value, kept, replicas, static_cast<double>(kept) >= search.share * static_cast<double>(replicas) - 1e-12,
          stats::clopper_pearson(kept, replicas)};
}

}  // namespace

std::vector<BreakingPoint> find_breaking_points(const std::function<scenario::Scenario(double)>& scenario_at,
                                                const std::vector<std::string>& controllers, const AxisSearch& search,
                                                unsigned threads) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<BreakingPoint> out;
  for (const std::string& name : controllers) {
    BreakingPoint b;
    b.controller = name;
    b.holds_at = b.breaks_at = kNaN;
    const auto at = [&](double v) {
      b.points.push_back(evaluate(scenario_at, name, v, search, threads));
      return b.points.back().holds;
    };
    if (!at(search.from)) {
      b.verdict = BreakVerdict::fails_at_from;
    } else if (at(search.to)) {
      b.verdict = BreakVerdict::holds_throughout;
    } else {
      double lo = search.from, hi = search.to;
      for (int k = 0; k < search.steps; ++k) {
        const double mid = search.log ? std::copysign(std::sqrt(lo * hi), lo) : 0.5 * (lo + hi);
        try {
          (at(mid) ? lo : hi) = mid;
        } catch (const scenario::ScenarioError& e) {
          b.stopped_early = e.what();
          break;
        }
      }
      b.holds_at = lo;
      b.breaks_at = hi;
    }
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace elbench::study
