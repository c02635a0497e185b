// What an ensemble says: per controller the shares of the two verdicts with
// their intervals, every metric's median with its interval, and the paired
// difference against a reference law.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "elbench/metrics/metric_schema.hpp"
#include "elbench/stats/intervals.hpp"
#include "elbench/stats/paired.hpp"
#include "elbench/study/run_study.hpp"

namespace elbench::study {

struct ControllerEnsemble {
  std::string name;
  stats::Interval kept;       ///< share of replicas that ran and whose true arm kept its bound up to their end
  stats::Interval completed;  ///< share of replicas that ran to the end
  /// Per metric, per joint: the median over the replicas that completed, in
  /// the units files show (deg, deg/s, N·m, plain).
  std::array<std::vector<stats::Interval>, metrics::kMetricCount> metrics;
  /// Per metric, per joint: this law − the reference law, over the
  /// replicas both completed; empty for the reference itself.
  std::array<std::vector<stats::PairedComparison>, metrics::kMetricCount> against;
  /// Every replica ended alike (reason and verdict) with every metric over
  /// the window equal to kIdentical relative: a law the replicas' nudge does not move. Its
  /// intervals are then points and its tests are of nothing: the tables
  /// say "replicas identical" instead of them.
  bool identical = false;
};

/// Replicas whose figures differ by no more than this (relative) are the same run.
inline constexpr double kIdentical = 1e-9;

struct EnsembleSummary {
  int replicas = 0;
  std::string reference;  ///< the law every other is compared with
  std::vector<ControllerEnsemble> controllers;
};

/// Summarises runs[replica][controller] (every replica the same controllers
/// in the same order) against the controller named `reference` ("" : the
/// first). Throws std::invalid_argument naming the valid names when
/// `reference` is not one of them.
EnsembleSummary summarize_ensemble(const std::vector<std::vector<ControllerRun>>& runs, const std::string& reference);

}  // namespace elbench::study
