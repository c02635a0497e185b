// Every controller rerun by a second integrator, and how far each table
// figure moved: results that depend on the solver are named as such.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "elbench/metrics/metric_schema.hpp"
#include "elbench/study/run_study.hpp"

namespace elbench::study {

/// A figure that moved more than this (relative) depends on the solver: 1 %,
/// the golden tolerance of the error metrics (a change a reader of the
/// table's three significant digits would see).
inline constexpr double kCrossCheckTolerance = 0.01;

/// The tolerance of metric m: kCrossCheckTolerance, but 10 % for a count of
/// events (bursts) of a chaotic loop: proposed's on pick_place counts 136-145
/// and 65-71 over dopri5 and cvode_bdf at rtol 1e-7 to 1e-11 and on the URDF
/// plant, a spread of 7-9 % that is the system's, not one solver's.
inline double cross_check_tolerance(metrics::Metric m) {
  return metrics::kMetrics[m].unit == metrics::Unit::count ? 0.10 : kCrossCheckTolerance;
}

/// One controller's two runs compared.
struct CrossCheck {
  ControllerRun check;  ///< the second run (its `integrator` names the scheme)
  bool finer = false;   ///< the run's own scheme again, at dt/10 and rtol, atol/100
  /// Per metric: the largest relative change over the joints, |b − a| /
  /// max(|a|, floor) in the units files show (floors: 1e-3 of that unit;
  /// counts: one event, and a change of one event is none); nullopt when
  /// either run has no value for it.
  std::vector<std::optional<double>> change;
  /// Another end or constraint verdict, or a time of either (end, crossing)
  /// that moved more than the tolerance.
  bool outcome_differs = false;
  std::vector<metrics::Metric> dependent;  ///< metrics whose change exceeds their cross_check_tolerance

  bool solver_dependent() const { return outcome_differs || !dependent.empty(); }
};

/// The second scheme for a run by `first` when none is named: dopri5 ↔
/// cvode_bdf; any other scheme (rk4, or a registered one) → itself with
/// finer settings.
std::string default_check_integrator(const std::string& first);

/// Reruns each of `runs` (results of `s`'s controllers, in any order) by
/// `integrator` ("" : default_check_integrator of each), in parallel, and
/// compares. A rerun by the run's own scheme is made finer: dt/10 and
/// rtol, atol/100 (each scheme reads the settings it has).
std::vector<CrossCheck> cross_check(const scenario::Scenario& s, const std::vector<ControllerRun>& runs,
                                    const std::string& integrator, unsigned threads = 0);

}  // namespace elbench::study
