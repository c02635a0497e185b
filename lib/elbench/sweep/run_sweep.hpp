// Runs a sweep (all of it, or one shard) in parallel, and merges shards.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "elbench/io/progress.hpp"
#include "elbench/sweep/sweep_plan.hpp"
#include "elbench/sweep/sweep_summary.hpp"

namespace elbench::sweep {

struct SweepOptions {
  std::string out_dir;
  unsigned threads = 0;            ///< 0: one per core
  long shard = 0, shards = 1;      ///< run only runs with index % shards == shard
  std::vector<std::string> only;   ///< controller names; empty: all
  std::string against;             ///< the law every other is paired with; empty: the first
  io::ProgressStyle progress = io::ProgressStyle::off;  ///< how progress shows on stderr
  const std::atomic<bool>* cancel = nullptr;  ///< set to stop (study::Cancelled is thrown); null: never
  std::string fingerprint;         ///< identifies the sweep (scenario bytes + overrides)
};

struct SweepResult {
  SweepInfo info;
  experiment::ResultTable table;  ///< its rows sorted by run, grid point, controller order
  std::vector<GroupSummary> summary;  ///< of the rows; empty for a shard, which has no summary
  bool skipped = false;        ///< a complete shard file was already there
  double wall_s = 0.0;
};

/// What the sweep of `plan` with these options is (its controllers,
/// reference, counts), as its outputs record it.
SweepInfo sweep_info(const sweep::SweepPlan& plan, const SweepOptions& options);

/// Runs every (run, grid point) of the plan that belongs to this shard, each
/// controller in turn, on `threads` threads. With shards == 1 writes
/// DIR/runs.csv, DIR/summary.json and DIR/meta.json; otherwise
/// DIR/shard-K-of-N.csv and its marker DIR/shard-K-of-N.json (last, so a
/// shard is complete exactly when its marker exists; a rerun skips it).
SweepResult run_sweep(const sweep::SweepPlan& plan, const SweepOptions& options);

/// Combines the complete shards found in `dirs` into OUT/runs.csv and
/// OUT/summary.json, byte for byte what an unsharded run writes. Throws
/// std::runtime_error when shards are missing, doubled or from another sweep.
SweepResult merge_sweep(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace elbench::sweep
