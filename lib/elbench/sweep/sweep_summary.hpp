// Per controller and grid point: how often the bound held, how often the
// run failed, and the distribution of the errors.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "elbench/sim/run_result.hpp"
#include "elbench/stats/intervals.hpp"
#include "elbench/stats/paired.hpp"
#include "elbench/experiment/result_table.hpp"

namespace elbench::sweep {

/// What a sweep is, independent of how it was run (threads, shards).
struct SweepInfo {
  std::string scenario;
  int dofs = 0;  ///< joint count n: runs.csv has each metric for n joints
  long runs = 0;
  long replicas = 1;  ///< of every run and grid point (sweep.repeat)
  std::uint64_t seed = 0;
  long grid_points = 1;
  std::vector<std::string> grid_paths, draw_paths, controllers;
  std::string reference;  ///< the law every other is paired with (`--against`); empty: the first controller

  /// The reference law's name: `reference`, or the first controller.
  const std::string& reference_law() const { return reference.empty() ? controllers.front() : reference; }
};

/// Order statistics of one column over the runs that completed.
struct Distribution {
  long n = 0;
  double median = 0, p95 = 0, worst = 0, cvar90 = 0;  ///< cvar90: mean of the worst 10% (at least one run)
  double median_lo = 0, median_hi = 0;  ///< the median's 95 % percentile-bootstrap interval (stats::bootstrap_median)
};

/// Distribution of `values` (NaNs dropped). p95 interpolates linearly
/// between order statistics.
Distribution distribution_of(std::vector<double> values);

/// The same of values in clusters (a run's replicas): the order statistics
/// over all values, the median's interval by the cluster bootstrap
/// (stats::cluster_bootstrap_median), which resamples whole runs.
Distribution distribution_of(const std::vector<std::vector<double>>& clusters);

/// Everything summary.json and the table say about one controller at one
/// grid point, computed once for both.
struct GroupSummary {
  std::string controller;
  long grid = 0;
  std::vector<std::string> grid_values;
  long runs = 0, invalid = 0;
  std::map<std::string, long> ends;  ///< rows per end reason
  long kept = 0;         ///< rows that ran and whose true arm kept its bound up to their end
  long kept_to_end = 0;  ///< ... and that completed: kept over the whole run
  std::vector<double> end_t, violated_at;  ///< of the runs that ended early (not infeasible), that left the bound
  std::vector<Distribution> rms, peak, peak_tau;  ///< per joint, over the completed runs
  /// kept_to_end over the valid rows with its 95 % interval: Clopper–Pearson
  /// for one replica a run, else counting each run once (stats::clustered_share:
  /// a run's replicas are not independent draws).
  stats::Interval kept_interval, completed_interval;
  double end_t_median = NAN, violated_at_median = NAN;
  /// Per joint, RMS e against the reference law, paired by run (each run's
  /// mean over the replicas both completed); empty for the reference itself.
  std::vector<stats::PairedComparison> against;

  long count(sim::EndReason e) const {
    const auto it = ends.find(sim::to_string(e));
    return it == ends.end() ? 0 : it->second;
  }
};

/// One group per controller and grid point, in the order of
/// `info.controllers` then grid point. Rows must be sorted.
std::vector<GroupSummary> summarize(const SweepInfo& info, const std::vector<experiment::Row>& rows);

/// summary.json text of `groups` (summarize's).
std::string summary_json(const SweepInfo& info, const std::vector<GroupSummary>& groups);

/// The same as a terminal table.
void print_summary(std::ostream& out, const SweepInfo& info, const std::vector<GroupSummary>& groups);

}  // namespace elbench::sweep
