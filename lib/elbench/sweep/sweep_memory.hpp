// The memory a sweep holds: every row until the summary is written (its
// medians and bootstrap intervals need them all). A sweep too large for
// the stated bound is refused before it runs, not killed by the kernel
// hours in.
#pragma once

#include <cstddef>

#include "elbench/sweep/sweep_summary.hpp"

namespace elbench::sweep {

/// Bytes one row holds while a sweep of n joints with `texts` grid and draw
/// columns runs or merges: the row, its runs.csv line and the summary's
/// copies. A model fitted to peak resident memory (GNU time's maximum RSS
/// against the row count, over two sizes of a sweep), rounded up: measured
/// 1.9 kB per row for the two-link arm with five such columns
/// (test/data/sweep_small.yaml) and 3.3 kB for the PUMA 560 with one; the
/// model says 2.4 and 3.6.
double row_bytes(int dofs, std::size_t texts);

/// The bound in bytes: $ELBENCH_SWEEP_MEMORY_GB (a number > 0) gigabytes,
/// else 8 GB. Throws std::runtime_error for a bad value, naming it.
double sweep_memory_bound();

/// Throws std::runtime_error when `info`'s rows (runs × replicas × grid
/// points × controllers) would take more than the bound, with the numbers
/// and what to change.
void check_sweep_memory(const SweepInfo& info);

}  // namespace elbench::sweep
