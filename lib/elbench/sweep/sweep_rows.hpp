// One row of a sweep's runs.csv: a run, a grid point, a controller.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace elbench::sweep {

/// Metric columns of runs.csv, per joint (deg, deg/s, N·m; shares and ratios plain).
inline constexpr std::array<const char*, 18> kMetricColumns = {
    "rms_e1_deg", "rms_e2_deg", "rms_ed1_deg_s", "rms_ed2_deg_s", "peak_e1_deg", "peak_e2_deg",
    "peak_ed1_deg_s", "peak_ed2_deg_s", "max_bound_ratio1", "max_bound_ratio2", "outside_share1", "outside_share2",
    "rms_tau1", "rms_tau2", "peak_tau1", "peak_tau2", "tv_tau1", "tv_tau2"};

struct SweepRow {
  long run = 0;
  long grid = 0;
  std::vector<std::string> grid_values;  ///< one per grid axis, as YAML text
  std::vector<std::string> drawn;        ///< one per draw, as YAML text
  std::string controller;
  std::string outcome;  ///< ok | violated | diverged | invalid
  double t_fail = std::numeric_limits<double>::quiet_NaN();
  std::array<double, kMetricColumns.size()> metrics{};  ///< NaN: not available
  std::string message;  ///< why a drawn scenario was invalid
};

/// runs.csv's header for these grid and draw paths.
std::string csv_header(const std::vector<std::string>& grid_paths, const std::vector<std::string>& draw_paths);
/// One CSV line (with '\n'); numbers in shortest exact form, NaN as empty.
std::string csv_line(const SweepRow& r);
/// Parses the rows of a runs.csv-shaped text whose header is `header`
/// (throws std::runtime_error naming `file` and the line).
std::vector<SweepRow> parse_rows(const std::string& text, const std::string& file, std::size_t grid_axes,
                                 std::size_t draws);

}  // namespace elbench::sweep
