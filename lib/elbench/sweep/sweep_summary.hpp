// Per controller and grid point: how often the bound held, how often the
// run failed, and the distribution of the errors.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "elbench/sweep/sweep_rows.hpp"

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

/// summary.json text: one group per controller and grid point, in the
/// order of `info.controllers` then grid point. Rows must be sorted.
std::string summary_json(const SweepInfo& info, const std::vector<SweepRow>& rows);

/// The same as a terminal table.
void print_summary(std::ostream& out, const SweepInfo& info, const std::vector<SweepRow>& rows);

}  // namespace elbench::sweep
