// When a run's use is decided before its end: the rule a design gives its
// cells (a tuning candidate's draws, a suite's cells), and the observer that
// applies it to a run's samples. A table's runs have none: they go to their
// end, whatever happens on the way.
#pragma once

#include <atomic>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "elbench/experiment/objective.hpp"
#include "elbench/metrics/tracking_metrics.hpp"

namespace elbench::experiment {

struct StopRule {
  /// End on the step where the true constraint is first left (stopped_at_violation).
  bool at_violation = false;
  /// Torque budgets, N·m per joint, over the metrics window: the run ends
  /// (stopped_over_budget) at the sample from which the completed run's
  /// p99 or RMS |τ| could no longer be within one. A budget broken only by
  /// the interpolation of the completed run's percentile shows at its end.
  std::optional<Vector> torque_p99, torque_rms;
  /// A race: the run ends (stopped_by_race) at the sample from which the
  /// completed run's `race.worst_joint` is sure to be at least
  /// `race_above` (file units); for a metric no partial run bounds
  /// (MetricsAccumulator::floor_of), never. Infinite: no race.
  Objective race{};
  double race_above = std::numeric_limits<double>::infinity();
  /// Set from elsewhere once another run has decided what this one was for
  /// (a sibling draw of a pruned candidate): it ends at its next sample,
  /// stopped_by_race. A flag, not a rule: not in the identity.
  const std::atomic<bool>* decided = nullptr;

  /// Whether any part of the rule can stop a run.
  bool any() const;
  /// The rule in words for a cell's identity, "" when none: a truncated run
  /// is never taken for a complete one, nor one race's run for another's.
  std::string identity() const;
};

/// Applies a rule to one run's samples: sent each sample after the
/// metrics accumulator it reads, it throws sim::StopRun when the rule
/// decides the run.
class StopWatch final : public sim::SampleObserver {
 public:
  /// `window_samples`: the window's samples in a run that reaches its end
  /// (sim::LogGrid::count_in_window); [t0, t1] the window.
  StopWatch(const StopRule& rule, const metrics::MetricsAccumulator& metrics, long window_samples, double t0,
            double t1);
  void on_sample(const sim::Sample& s) override;

 private:
  const StopRule& rule_;
  const metrics::MetricsAccumulator& metrics_;
  long window_samples_;
  double t0_, t1_;
  /// Per joint, window samples with |τ| over its p99 budget, and how many
  /// make the completed run's type-7 99th percentile exceed it.
  std::vector<long> above_p99_;
  long decides_p99_ = 0;
  Vector floor_;  // a metric's floor so far, per joint (sized once)
};

}  // namespace elbench::experiment
