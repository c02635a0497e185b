// The paper's Table 1 metrics and what a user needs beside them, computed
// on the log grid while the run goes (constant memory).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "elbench/metrics/metric_schema.hpp"
#include "elbench/sim/run_result.hpp"
#include "elbench/sim/sample.hpp"

namespace elbench::metrics {

/// Per-joint figures of one run, SI units (rad, rad/s, N·m), indexed by
/// Metric. Window figures are over log samples with t in [t0, t1]; the
/// time outside the bound over the whole run's log samples; |e|/b and the
/// margin from the true constraint's continuous check.
struct TrackingMetrics {
  long window_samples = 0;  ///< 0: the run failed before the window opened
  long run_samples = 0;
  long checked_window_points = 0;  ///< points of the continuous constraint check inside the window
  std::array<Vector, kMetricCount> values;  ///< each of dim n

  const Vector& operator[](Metric m) const { return values[m]; }
  /// Whether metric m has a value: its samples exist (for the window's bound
  /// figures, points of the continuous check inside the window).
  bool available(Metric m) const {
    if (m == max_bound_ratio || m == bound_margin) return checked_window_points > 0;
    return kMetrics[m].window ? window_samples > 0 : run_samples > 0;
  }
};

/// Accumulates TrackingMetrics from the samples it is sent; allocates only
/// when built, given the log rate (Hz) that sizes the window's |τ| samples
/// kept for their 99th percentile (without it they grow as they come).
class MetricsAccumulator final : public sim::SampleObserver {
 public:
  /// `torque_limit`: the actuators' saturation (N·m per joint), whose share
  /// of window samples at the limit is counted; none: never saturated.
  MetricsAccumulator(int dofs, double t0, double t1, double log_rate = 0.0,
                     std::optional<Vector> torque_limit = std::nullopt);
  void on_sample(const sim::Sample& s) override;
  /// The figures so far (a failed run's are those up to its failure), with
  /// the bound figures of the run's constraint check.
  TrackingMetrics result(const sim::ConstraintVerdict& constraint) const;

 private:
  double t0_, t1_;
  TrackingMetrics m_;
  Vector sum_e2_, sum_ed2_, sum_tau2_, outside_, last_tau_, saturated_;
  std::optional<Vector> limit_;
  std::vector<std::vector<double>> abs_tau_;  // per joint, the window's |τ| samples
};

}  // namespace elbench::metrics
