// The metrics of a run, named and sized once: every writer (table, JSON,
// CSV, sweep rows, plots) loops over this list.
#pragma once

#include <array>
#include <string>

namespace elbench::metrics {

/// What a metric measures, which fixes how it is shown.
enum class Unit {
  angle,   ///< rad inside, deg shown
  rate,    ///< rad/s inside, deg/s shown
  torque,  ///< N·m
  ratio,   ///< dimensionless
  share,   ///< fraction of samples; the table shows percent
  count,   ///< events counted (bursts)
};

/// One per-joint metric of a run.
struct MetricInfo {
  const char* key;       ///< base name, e.g. "rms_e"
  const char* json_key;  ///< key in the JSON summary, e.g. "rms_e_deg"
  Unit unit;
  bool window;           ///< over the metrics window (else over the whole run)
  int table;             ///< which terminal table shows it: 1 (the paper's), 2, 0 (files only)
  int decimals;          ///< digits the table prints
  const char* title;     ///< column group title in the table
  bool higher_is_better = false;  ///< for paired comparisons: a margin; errors and costs are better lower
};

/// Metric ids, in schema order.
enum Metric {
  rms_e,
  rms_ed,
  peak_e,
  peak_ed,
  max_bound_ratio,
  max_bound_ratio_run,
  bound_margin,
  outside_share,
  rms_tau,
  peak_tau,
  p99_tau,
  bursts,
  saturated_share,
  tv_tau,
  kMetricCount
};

inline constexpr std::array<MetricInfo, kMetricCount> kMetrics = {{
    {"rms_e", "rms_e_deg", Unit::angle, true, 1, 3, "RMS error (deg)"},
    {"rms_ed", "rms_ed_deg", Unit::rate, true, 1, 3, "RMS vel. err (deg/s)"},
    {"peak_e", "peak_e_deg", Unit::angle, true, 1, 3, "Peak error (deg)"},
    {"peak_ed", "peak_ed_deg", Unit::rate, true, 1, 3, "Peak vel. err (deg/s)"},
    {"max_bound_ratio", "max_bound_ratio", Unit::ratio, true, 2, 3, "max |e|/b (window)"},
    {"max_bound_ratio_run", "max_bound_ratio_run", Unit::ratio, false, 2, 3, "max |e|/b (t > 0)"},
    {"bound_margin", "bound_margin", Unit::ratio, true, 0, 3, "min (b−|e|)/b (window)", true},
    {"outside_share", "outside_share", Unit::share, false, 2, 2, "time |e| ≥ b (%)"},
    {"rms_tau", "rms_tau", Unit::torque, true, 2, 2, "τ RMS (N·m)"},
    {"peak_tau", "peak_tau", Unit::torque, true, 2, 2, "τ peak (N·m)"},
    {"p99_tau", "p99_tau", Unit::torque, true, 2, 2, "τ p99 (N·m)"},
    {"bursts", "bursts", Unit::count, true, 2, 0, "τ bursts"},
    {"saturated_share", "saturated_share", Unit::share, true, 0, 2, "time at τ limit (%)"},
    {"tv_tau", "tv_tau", Unit::torque, true, 2, 1, "τ tot. var. (N·m)"},
}};

/// Factor from SI to the unit files show (deg for angles and rates; shares
/// and ratios plain).
double file_scale(Unit u);

/// The runs.csv column of a metric at joint j (0-based): "rms_e1_deg",
/// "rms_ed2_deg_s", "max_bound_ratio1", "rms_tau3".
std::string column_name(const MetricInfo& m, int joint);

}  // namespace elbench::metrics
