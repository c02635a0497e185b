#include "elbench/sweep/sweep_memory.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "elbench/io/text_cells.hpp"
#include "elbench/metrics/metric_schema.hpp"

namespace elbench::sweep {
namespace {

/// A row's metrics for n joints: every metric of the schema per joint.
double metric_columns(int dofs) { return static_cast<double>(metrics::kMetricCount) * dofs; }

std::string gigabytes(double bytes) { return io::figure(bytes / 1e9, 1) + " GB"; }

}  // namespace

double row_bytes(int dofs, std::size_t texts) {
  // A row's fixed part (its fields, the CSV line's fixed columns, the
  // summary's pointers), each metric column (8 bytes as a double, ~20 as
  // text, its copy in the summary) and each grid or draw value (a string
  // and its text).
  return 832.0 + 32.0 * metric_columns(dofs) + 128.0 * static_cast<double>(texts);
}

double sweep_memory_bound() {
  const char* env = std::getenv("ELBENCH_SWEEP_MEMORY_GB");
  if (!env || !*env) return 8e9;
  char* end = nullptr;
  const double gb = std::strtod(env, &end);
  if (*end != '\0' || !std::isfinite(gb) || gb <= 0) {
    throw std::runtime_error(std::string("ELBENCH_SWEEP_MEMORY_GB: must be a number of gigabytes > 0, got '") + env + "'");
  }
  return gb * 1e9;
}

void check_sweep_memory(const SweepInfo& info) {
  const double rows = static_cast<double>(info.runs) * static_cast<double>(info.replicas) *
                      static_cast<double>(info.grid_points) * static_cast<double>(info.controllers.size());
  const double each = row_bytes(info.dofs, info.grid_paths.size() + info.draw_paths.size());
  const double bound = sweep_memory_bound();
  if (rows * each <= bound) return;
  throw std::runtime_error("the sweep would hold " + std::to_string(static_cast<long long>(rows)) + " rows in memory (runs × replicas × grid points × " +
                           "controllers), about " + gigabytes(rows * each) + " at " + io::figure(each / 1e3, 1) +
                           " kB each; the bound is " + gigabytes(bound) +
                           " (ELBENCH_SWEEP_MEMORY_GB): fewer runs, replicas, grid points or controllers, or a "
                           "larger bound on a machine that has the memory");
}

}  // namespace elbench::sweep
