#include "elbench/study/cross_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "elbench/experiment/run_cells.hpp"

namespace elbench::study {
namespace {

/// The largest relative change of one metric over the joints.
std::optional<double> change_of(const ControllerRun& a, const ControllerRun& b, metrics::Metric id) {
  if (!a.metrics.available(id) || !b.metrics.available(id)) return std::nullopt;
  const double scale = metrics::file_scale(metrics::kMetrics[id].unit);
  // Below a thousandth of the unit shown (deg, deg/s, N·m, ratio, share) a
  // figure is zero for the table: no relative change is read into it.
  constexpr double kFloor = 1e-3;
  double worst = 0.0;
  for (Eigen::Index j = 0; j < a.metrics[id].size(); ++j) {
    const double x = a.metrics[id][j] * scale, y = b.metrics[id][j] * scale;
    // A non-finite figure in one run only is the largest change there is.
    if (!std::isfinite(x) || !std::isfinite(y)) {
      if (!(std::isnan(x) && std::isnan(y)) && x != y) worst = std::numeric_limits<double>::infinity();
      continue;
    }
    if (metrics::kMetrics[id].unit == metrics::Unit::count) {
      // A count moves by whole events: one more or fewer is no change (the
      // golden comparison's bar too), and the floor is one event.
      const double d = std::abs(y - x);
      worst = std::max(worst, d <= 1.0 ? 0.0 : d / std::max(std::abs(x), 1.0));
      continue;
    }
    worst = std::max(worst, std::abs(y - x) / std::max(std::abs(x), kFloor));
  }
  return worst;
}

bool times_differ(double a, double b) {
  return std::abs(a - b) > kCrossCheckTolerance * std::max(std::abs(a), 1e-3);
}

/// Another end or constraint verdict, or a time of either that moved more
/// than the tolerance.
bool verdicts_differ(const sim::RunResult& a, const sim::RunResult& b) {
  if (a.end.reason != b.end.reason || a.constraint.kept != b.constraint.kept) return true;
  if (!a.constraint.kept && (a.constraint.joint != b.constraint.joint ||
                             times_differ(a.constraint.violated_at, b.constraint.violated_at))) {
    return true;
  }
  return !a.completed() && times_differ(a.end.t, b.end.t);
}

}  // namespace

std::string default_check_integrator(const std::string& first) {
  if (first == "dopri5") return "cvode_bdf";
  if (first == "cvode_bdf") return "dopri5";
  return first;
}

std::vector<CrossCheck> cross_check(const scenario::Scenario& s, const std::vector<ControllerRun>& runs,
                                    const std::string& integrator, unsigned threads) {
  std::vector<CrossCheck> out(runs.size());
  experiment::CellLoop loop;
  loop.threads = threads;
  experiment::run_cells(
      runs.size(),
      [&](std::size_t i) {
        const ControllerRun& first = runs[i];
        auto again = std::make_shared<scenario::Scenario>(s);
        scenario::ControllerSpec check_spec = select_controllers(s, {first.name}).front();
        check_spec.integrator = integrator.empty() ? default_check_integrator(first.integrator) : integrator;
        out[i].finer = check_spec.integrator == first.integrator;
        if (out[i].finer) {
          again->simulation.dt /= 10;
          again->simulation.rtol /= 100;
          again->simulation.atol /= 100;
          again->simulation.work_budget *= 10;  // ten times the steps are the point, not a runaway
        }
        return std::vector<experiment::Cell>{{std::move(again), check_spec, 0, ""}};
      },
      [&](std::size_t i, std::size_t, const experiment::Cell&, experiment::CellOutcome&& outcome) {
        CrossCheck& c = out[i];
        c.check = std::move(outcome.run);
        c.outcome_differs = verdicts_differ(runs[i].result, c.check.result);
        for (int id = 0; id < metrics::kMetricCount; ++id) {
          const auto m = static_cast<metrics::Metric>(id);
          c.change.push_back(change_of(runs[i], c.check, m));
          if (c.change.back() && *c.change.back() > cross_check_tolerance(m)) c.dependent.push_back(m);
        }
      },
      loop);
  return out;
}

}  // namespace elbench::study
