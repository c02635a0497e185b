// One row of a sweep's runs.csv: a run, a grid point, a controller.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace elbench::sweep {

/// Index of metric `m` at joint `j` in SweepRow::metrics: the schema's
/// metrics in order, each over the n joints (see metrics::kMetrics).
inline std::size_t metric_column(int m, int j, int dofs) { return static_cast<std::size_t>(m * dofs + j); }

/// The end of a row whose drawn scenario failed validation (besides the
/// run ends of sim::to_string).
inline constexpr const char* kInvalid = "invalid";

/// The constraint column's words: the true arm kept its bound up to the
/// row's end, or left it ("" for an invalid row).
inline constexpr const char* kKept = "kept";
inline constexpr const char* kViolated = "violated";

struct SweepRow {
  long run = 0;
  long grid = 0;
  long replica = 0;  ///< 0: the drawn scenario itself; k ≥ 1: study::replica_of(…, k, …)
  std::vector<std::string> grid_values;  ///< one per grid axis, as YAML text
  std::vector<std::string> drawn;        ///< one per draw, as YAML text
  std::string controller;
  std::string end;  ///< sim::to_string(EndReason) or kInvalid
  double end_t = std::numeric_limits<double>::quiet_NaN();        ///< s; NaN for an invalid row
  std::string constraint;                                         ///< kKept, kViolated, or "" (invalid)
  double violated_at = std::numeric_limits<double>::quiet_NaN();  ///< s; NaN when kept
  long violated_joint = 0;                                        ///< 1-based; 0 when kept
  std::vector<double> metrics;  ///< kMetricCount × n, in file units; NaN: not available
  std::string message;  ///< why a drawn scenario was invalid, or the run end's detail
};

/// runs.csv's header for these grid and draw paths and n joints.
std::string csv_header(const std::vector<std::string>& grid_paths, const std::vector<std::string>& draw_paths,
                       int dofs);
/// One CSV line (with '\n'); numbers in shortest exact form, NaN as empty.
std::string csv_line(const SweepRow& r);
/// Parses the rows of a runs.csv-shaped text whose header is `header`
/// (throws std::runtime_error naming `file` and the line).
std::vector<SweepRow> parse_rows(const std::string& text, const std::string& file, std::size_t grid_axes,
                                 std::size_t draws, int dofs);

}  // namespace elbench::sweep
