// The paper's Table 1 metrics and what a user needs beside them, computed
// on the log grid while the run goes (constant memory).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "elbench/metrics/burst_counter.hpp"
#include "elbench/metrics/metric_schema.hpp"
#include "elbench/sim/run_result.hpp"
#include "elbench/sim/sample.hpp"
#include "elbench/stats/upper_quantile.hpp"

namespace elbench::metrics {

/// A slack above this counts as relaxed: the QPs solve to ~1e-12, so a
/// zero slack comes back below it (../spec/peers.md's 1e-9).
inline constexpr double kRelaxed = 1e-9;

/// Per-joint figures of one run, SI units (rad, rad/s, N·m), indexed by
/// Metric. Window figures are over log samples with t in [t0, t1]; the
/// time outside the bound over the whole run's log samples; |e|/b and the
/// margin from the true constraint's continuous check.
struct TrackingMetrics {
  long window_samples = 0;  ///< 0: the run failed before the window opened
  long run_samples = 0;
  long checked_window_points = 0;  ///< points of the continuous constraint check inside the window
  bool bursts_counted = false;     ///< whether the log rate was known, which the burst count needs
  std::array<Vector, kMetricCount> values;  ///< each of dim n
  /// Window samples whose torque the law got by relaxing its constraints
  /// (a slack above kRelaxed), and the largest slack there (the law's
  /// relaxation_unit()); 0 for a law that never relaxes.
  long relaxed_samples = 0;
  double peak_relaxation = 0.0;

  const Vector& operator[](Metric m) const { return values[m]; }
  /// Whether metric m has a value: its samples exist (for the window's bound
  /// figures, points of the continuous check inside the window).
  bool available(Metric m) const {
    if (m == max_bound_ratio || m == bound_margin) return checked_window_points > 0;
    if (m == bursts) return bursts_counted && window_samples > 0;
    return kMetrics[m].window ? window_samples > 0 : run_samples > 0;
  }
};

/// What a run's metrics need to know of it besides its samples.
struct MetricsPlan {
  double t0 = 0.0, t1 = 0.0;  ///< the metrics window (s)
  /// The log rate (Hz): bounds the window's sample count, so that the 99th
  /// percentile of |τ| keeps its largest 1 % only (without it every sample
  /// is kept), and sizes the bursts' running median; 0: unknown, and no
  /// bursts are counted.
  double log_rate = 0.0;
  /// The actuators' saturation (N·m per joint), whose share of window samples
  /// at the limit is counted; none: never saturated.
  std::optional<Vector> torque_limit;
  BurstRule bursts;
  std::vector<double> payload_changes;  ///< attach and detach times (s), where the bursts' guard applies
};

/// Accumulates TrackingMetrics from the samples it is sent; allocates only
/// when built and when the result is read.
class MetricsAccumulator final : public sim::SampleObserver {
 public:
  MetricsAccumulator(int dofs, MetricsPlan plan);
  /// The window [t0, t1] (s) alone: no saturation, no bursts unless log_rate (Hz) is given.
  MetricsAccumulator(int dofs, double t0, double t1, double log_rate = 0.0);
  void on_sample(const sim::Sample& s) override;
  int dofs() const { return static_cast<int>(sum_e2_.size()); }
  /// The figures so far (a failed run's are those up to its failure), with
  /// the bound figures of the run's constraint check.
  TrackingMetrics result(const sim::ConstraintVerdict& constraint) const;
  /// What the finished run's metric m will be at least, per joint (SI),
  /// from the samples so far, for a window of `window_samples` samples in
  /// all, into `floor` (sized n; no allocation: called per sample): the
  /// window's sums over that count, its maxima as they stand. False, and
  /// `floor` untouched, for a metric no partial run bounds (a share, a
  /// percentile, the constraint's figures).
  bool floor_of(Metric m, long window_samples, Vector& floor) const;

 private:
  double t0_, t1_;
  TrackingMetrics m_;
  Vector sum_e2_, sum_ed2_, sum_tau2_, outside_, last_tau_, saturated_;
  std::optional<Vector> limit_;
  std::vector<stats::UpperQuantile> abs_tau_;  // per joint, the 99th percentile of the window's |τ|
  std::optional<BurstCounter> bursts_;
  Vector ed_;  // the sample's velocity error, for the burst counter
};

}  // namespace elbench::metrics
