#include "elbench/study/ensemble_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace elbench::study {
namespace {

/// Metric m at joint j of controller c over the replicas, in file units;
/// NaN for a replica that did not complete (its figures cover a shorter
/// run, as a sweep's summary leaves them out too).
std::vector<double> values_of(const std::vector<std::vector<ControllerRun>>& runs, std::size_t c, int m, int j) {
  std::vector<double> out;
  const double scale = metrics::file_scale(metrics::kMetrics[static_cast<std::size_t>(m)].unit);
  for (const auto& replica : runs) {
    const ControllerRun& r = replica[c];
    const auto id = static_cast<metrics::Metric>(m);
    const bool has = r.result.completed() && r.metrics.available(id);
    out.push_back(has ? r.metrics[id][j] * scale : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

/// Whether controller c's replicas all ended as the first did and every
/// metric over the window they have agrees to kIdentical relative (the
/// whole run's figures hold the nudge of q(0) itself, at t = 0).
bool replicas_identical(const std::vector<std::vector<ControllerRun>>& runs, std::size_t c, int dofs) {
  const ControllerRun& first = runs[0][c];
  for (const auto& replica : runs) {
    const ControllerRun& r = replica[c];
    if (r.result.end.reason != first.result.end.reason || r.result.constraint.kept != first.result.constraint.kept) {
      return false;
    }
  }
  for (int m = 0; m < metrics::kMetricCount; ++m) {
    if (!metrics::kMetrics[static_cast<std::size_t>(m)].window) continue;
    for (int j = 0; j < dofs; ++j) {
      const std::vector<double> v = values_of(runs, c, m, j);
      double lo = HUGE_VAL, hi = -HUGE_VAL, scale = 0.0;
      for (const double x : v) {
        if (std::isnan(x)) continue;
        lo = std::min(lo, x), hi = std::max(hi, x), scale = std::max(scale, std::abs(x));
      }
      if (hi > lo && hi - lo > kIdentical * scale) return false;
    }
  }
  return true;
}

}  // namespace

EnsembleSummary summarize_ensemble(const std::vector<std::vector<ControllerRun>>& runs, const std::string& reference) {
  EnsembleSummary out;
  out.replicas = static_cast<int>(runs.size());
  if (runs.empty() || runs[0].empty()) return out;
  const std::size_t count = runs[0].size();
  std::size_t ref = 0;
  if (!reference.empty()) {
    while (ref < count && runs[0][ref].name != reference) ++ref;
    if (ref == count) {
      std::string valid;
      for (const auto& r : runs[0]) valid += (valid.empty() ? "" : ", ") + r.name;
      throw std::invalid_argument("unknown controller '" + reference + "' to compare against; this run has: " + valid);
    }
  }
  out.reference = runs[0][ref].name;
  const int dofs = static_cast<int>(runs[0][0].metrics[metrics::rms_e].size());
  for (std::size_t c = 0; c < count; ++c) {
    ControllerEnsemble e;
    e.name = runs[0][c].name;
    long kept = 0, completed = 0;
    for (const auto& replica : runs) {
      // A replica that never ran (infeasible) kept nothing: it counts as not kept.
      kept += replica[c].result.constraint.kept && replica[c].result.end.reason != sim::EndReason::infeasible;
      completed += replica[c].result.completed();
    }
    e.kept = stats::clopper_pearson(kept, out.replicas);
    e.completed = stats::clopper_pearson(completed, out.replicas);
    for (int m = 0; m < metrics::kMetricCount; ++m) {
      for (int j = 0; j < dofs; ++j) {
        const std::vector<double> v = values_of(runs, c, m, j);
        e.metrics[static_cast<std::size_t>(m)].push_back(stats::median_interval(v));
        if (c != ref) {
          e.against[static_cast<std::size_t>(m)].push_back(stats::compare_paired(
              v, values_of(runs, ref, m, j), metrics::kMetrics[static_cast<std::size_t>(m)].higher_is_better));
        }
      }
    }
    e.identical = out.replicas > 1 && replicas_identical(runs, c, dofs);
    out.controllers.push_back(std::move(e));
  }
  return out;
}

}  // namespace elbench::study
