// One row schema for a study's results, and the table of them: each row a
// cell's two verdicts (the true constraint, the run's end) and the metric
// schema's figures, with where in its design it stands. A sweep's runs.csv
// is this table as CSV; a run becomes a row in one place (row_of).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "elbench/experiment/run_cell.hpp"

namespace elbench::experiment {

/// Index of metric `m` at joint `j` in Row::metrics: the schema's
/// metrics in order, each over the n joints (see metrics::kMetrics).
inline std::size_t metric_column(int m, int j, int dofs) { return static_cast<std::size_t>(m * dofs + j); }

/// The end of a row whose drawn scenario failed validation (besides the
/// run ends of sim::to_string).
inline constexpr const char* kInvalid = "invalid";

/// The constraint column's words: the true arm kept its bound up to the
/// row's end, or left it ("" for an invalid row).
inline constexpr const char* kKept = "kept";
inline constexpr const char* kViolated = "violated";

struct Row {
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

/// `where`'s row for one law's run: its verdicts, its metrics in file units
/// (NaN where unavailable) and the run end's detail as its message.
Row row_of(const Row& where, const ControllerRun& run, int dofs);

/// `where`'s row for `controller` without a result: its drawn scenario was
/// refused, or its law raised (`why`).
Row invalid_row(const Row& where, const std::string& controller, const std::string& why, int dofs);

/// A study's rows and what names their columns: the design's grid and draw
/// paths (a sweep's; none for other designs) and the joint count.
struct ResultTable {
  std::vector<std::string> grid_paths, draw_paths;
  int dofs = 0;
  std::vector<Row> rows;

  /// The CSV's header: run, grid, replica, the grid and draw paths, the
  /// controller, the verdicts, every metric at every joint, the message.
  std::string csv_header() const;
  /// The header and a line per row: a sweep's runs.csv.
  std::string csv() const;
  /// The rows of a CSV of these columns, header first (throws
  /// std::runtime_error naming `file` and the line of a malformed row).
  std::vector<Row> parse(const std::string& text, const std::string& file) const;
};

/// One CSV line (with '\n'); numbers in shortest exact form, NaN as empty.
std::string csv_line(const Row& r);

}  // namespace elbench::experiment
