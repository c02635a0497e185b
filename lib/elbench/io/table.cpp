#include "elbench/io/table.hpp"

#include "elbench/base/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "elbench/io/text_cells.hpp"
#include "elbench/sim/scheme.hpp"
#include "elbench/study/improvement.hpp"

namespace elbench::io {
namespace {

constexpr const char* kMissing = "—";

std::string fixed(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string cell(std::optional<double> v, int decimals = 3) { return v ? fixed(*v, decimals) : kMissing; }

// "violated at 125.9 s (j2)" and "budget_exhausted at 149.9 s" fit.
constexpr int kName = 17, kConstraint = 29, kEnd = 29, kNum = 9, kGap = 3;

const scenario::PublishedRow* published_row(const scenario::Scenario& s, const std::string& name) {
  if (!s.published) return nullptr;
  for (const auto& r : s.published->rows) {
    if (r.controller == name) return &r;
  }
  return nullptr;
}

/// A row of an across table: the name, then the cells in groups of `per_group`.
void row(std::ostream& out, const std::string& name, const std::vector<std::string>& cells, int per_group) {
  out << pad(name, kName, false);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0 && i % static_cast<std::size_t>(per_group) == 0) out << std::string(kGap, ' ');
    out << pad(cells[i], kNum);
  }
  out << '\n';
}

/// Group titles over `per_group` columns each, then the column labels.
void group_header(std::ostream& out, const std::vector<std::string>& groups, const std::vector<std::string>& labels,
                  int per_group) {
  const int group_w = per_group * kNum;
  out << std::string(kName, ' ');
  for (std::size_t g = 0; g < groups.size(); ++g) out << (g ? std::string(kGap, ' ') : "") << pad(groups[g], group_w);
  out << '\n';
  row(out, "controller", labels, per_group);
}

/// The metrics table `table` of the schema shows, in schema order.
std::vector<metrics::Metric> table_metrics(int table) {
  std::vector<metrics::Metric> out;
  for (int id = 0; id < metrics::kMetricCount; ++id) {
    if (metrics::kMetrics[id].table == table) out.push_back(static_cast<metrics::Metric>(id));
  }
  return out;
}

/// Column labels: θ1..θn for angles and bound use, θ̇i for rates, τi for torques and their bursts.
std::vector<std::string> labels_of(const std::vector<metrics::Metric>& ids, int n) {
  std::vector<std::string> out;
  for (const auto id : ids) {
    const metrics::Unit u = metrics::kMetrics[id].unit;
    const bool torque = u == metrics::Unit::torque || u == metrics::Unit::count;
    const std::string stem = u == metrics::Unit::rate ? "θ̇" : torque ? "τ" : "θ";
    for (int i = 1; i <= n; ++i) out.push_back(stem + std::to_string(i));
  }
  return out;
}

/// One controller's figures of a table, metric by metric, each over the
/// joints, in the units the table shows (NaN: not available); `marked`:
/// those its cross-check found solver-dependent.
struct Figures {
  std::vector<double> values;
  std::vector<bool> marked;
};

Figures figures_of(const study::ControllerRun& r, const std::vector<metrics::Metric>& ids,
                   const study::CrossCheck* check) {
  Figures out;
  for (const auto id : ids) {
    const metrics::MetricInfo& info = metrics::kMetrics[id];
    const double scale = info.unit == metrics::Unit::share ? 100.0 : metrics::file_scale(info.unit);
    const bool marked = check && std::find(check->dependent.begin(), check->dependent.end(), id) != check->dependent.end();
    for (const double v : r.metrics[id]) {
      out.values.push_back(r.metrics.available(id) ? v * scale : std::nan(""));
      out.marked.push_back(marked);
    }
  }
  return out;
}

/// The paper's figures of `ids` for a row, as figures_of lays them out; NaN where it gives none.
std::vector<double> paper_figures(const scenario::PublishedRow& p, const std::vector<metrics::Metric>& ids, int n) {
  std::vector<double> out;
  for (const auto id : ids) {
    const auto it = p.metrics.find(metrics::kMetrics[id].json_key);
    for (int j = 0; j < n; ++j) out.push_back(it == p.metrics.end() ? std::nan("") : it->second[static_cast<std::size_t>(j)]);
  }
  return out;
}

/// The rows of one table, each controller's figures and under it the
/// paper's where the scenario has them, with one format per printed column:
/// a metric's joint (`joints_across`, the paper's layout) or the metric.
struct FigureRows {
  std::vector<std::string> names;            ///< the controller's name, or "  paper"
  std::vector<std::vector<std::string>> cells;
  bool marked = false;                       ///< some cell is marked solver-dependent
};

FigureRows figure_rows(const std::vector<study::ControllerRun>& runs, const std::vector<metrics::Metric>& ids, int n,
                       bool joints_across, const scenario::Scenario* with_published,
                       const std::vector<study::CrossCheck>* checks) {
  std::vector<Figures> rows;
  FigureRows out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    rows.push_back(figures_of(runs[i], ids, checks ? &(*checks)[i] : nullptr));
    out.names.push_back(runs[i].name);
    const scenario::PublishedRow* p = with_published ? published_row(*with_published, runs[i].name) : nullptr;
    if (!p) continue;
    const std::vector<double> paper = paper_figures(*p, ids, n);
    rows.push_back({paper, std::vector<bool>(paper.size(), false)});
    out.names.push_back("  paper");
  }
  const std::size_t columns = ids.size() * static_cast<std::size_t>(n);
  const auto printed = [&](std::size_t c) { return joints_across ? c : c / static_cast<std::size_t>(n); };
  std::vector<std::vector<double>> column(joints_across ? columns : ids.size());
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < columns; ++c) column[printed(c)].push_back(r.values[c]);
  }
  std::vector<ColumnFormat> formats;
  for (std::size_t k = 0; k < column.size(); ++k) {
    // Room for a cross-check's mark and a space before the next column.
    const int decimals = metrics::kMetrics[ids[joints_across ? k / static_cast<std::size_t>(n) : k]].decimals;
    formats.emplace_back(column[k], decimals, kNum - 2);
  }
  for (const auto& r : rows) {
    std::vector<std::string> cells;
    for (std::size_t c = 0; c < columns; ++c) {
      if (std::isnan(r.values[c])) {
        cells.push_back(kMissing);
        continue;
      }
      cells.push_back(formats[printed(c)](r.values[c]) + (r.marked[c] ? "*" : ""));
      out.marked = out.marked || r.marked[c];
    }
    out.cells.push_back(std::move(cells));
  }
  return out;
}

/// " (τ at limit 97 %)" for a law that kept its bound with some joint's
/// torque at its actuator's limit in at least a tenth of the window: kept,
/// but as a bang-bang law the scenario's saturation made of it.
std::string saturation_note(const study::ControllerRun& r) {
  if (!r.result.constraint.kept || !r.metrics.available(metrics::saturated_share)) return "";
  const double worst = r.metrics[metrics::saturated_share].maxCoeff();
  if (worst < 0.1) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, " (τ at limit %.0f %%)", 100 * worst);
  return buf;
}

/// Metric groups per section of an across table: as many as fit the
/// terminal beside the controller's name (n = 2: five, n = 3: three).
int groups_per_section(int n) {
  const int group = n * kNum + kGap;
  return std::max(1, (kTerminalWidth - kName + kGap) / group);
}

/// One of the metrics tables, the verdicts left to the table before it,
/// its groups in sections that fit the terminal; returns whether a cell
/// was marked. With `improvement`, the paper's row after the first section.
bool metrics_table(std::ostream& out, const std::vector<study::ControllerRun>& runs, int table, int n,
                   const scenario::Scenario* with_published, const std::vector<study::CrossCheck>* checks,
                   const std::function<void(std::ostream&)>& after_first_section = nullptr) {
  const auto ids = table_metrics(table);
  const int per = groups_per_section(n);
  bool marked = false;
  for (std::size_t from = 0; from < ids.size(); from += static_cast<std::size_t>(per)) {
    const std::vector<metrics::Metric> part(ids.begin() + static_cast<std::ptrdiff_t>(from),
                                            ids.begin() + static_cast<std::ptrdiff_t>(std::min(ids.size(), from + per)));
    if (from > 0) out << '\n';
    std::vector<std::string> titles;
    for (const auto id : part) titles.push_back(metrics::kMetrics[id].title);
    group_header(out, titles, labels_of(part, n), n);
    const FigureRows rows = figure_rows(runs, part, n, true, with_published, checks);
    for (std::size_t r = 0; r < rows.names.size(); ++r) row(out, rows.names[r], rows.cells[r], n);
    marked = marked || rows.marked;
    if (from == 0 && after_first_section) after_first_section(out);
  }
  return marked;
}

/// Joints past which the tables turn to one row per controller and joint:
/// at three, the paper's layout of the second table is 240 columns wide.
constexpr int kMostJointsAcross = 3;

/// A metric's column in the row-per-joint layout: its title's head over its
/// unit ("RMS error" over "(deg)"), wide enough for either.
struct JointRowColumn {
  std::string head, unit;
  int width;
};

JointRowColumn joint_row_column(const metrics::MetricInfo& m) {
  const std::string title = m.title;
  const auto open = title.rfind(" (");
  JointRowColumn c{title.substr(0, open), open == std::string::npos ? "" : title.substr(open + 1), 0};
  c.width = std::max({kNum + 1, width(c.head) + 2, width(c.unit) + 2});
  return c;
}

/// One of the metrics tables with a row per controller and joint (the
/// joints named as the plant names them), for arms too wide for the
/// paper's layout; returns whether a cell was marked.
bool joint_rows_table(std::ostream& out, const std::vector<study::ControllerRun>& runs, int table,
                      const std::vector<std::string>& joints, const scenario::Scenario* with_published,
                      const std::vector<study::CrossCheck>* checks) {
  const auto ids = table_metrics(table);
  const int n = static_cast<int>(joints.size());
  int joint_w = width("joint") + 2;
  for (const auto& j : joints) joint_w = std::max(joint_w, width(j) + 2);
  std::vector<JointRowColumn> columns;
  for (const auto id : ids) columns.push_back(joint_row_column(metrics::kMetrics[id]));
  const auto line = [&](const std::string& name, const std::string& joint, const std::vector<std::string>& cells) {
    out << pad(name, kName, false) << pad(joint, joint_w, false);
    for (std::size_t c = 0; c < columns.size(); ++c) out << pad(cells[c], columns[c].width);
    out << '\n';
  };
  std::vector<std::string> heads, units;
  for (const auto& c : columns) heads.push_back(c.head), units.push_back(c.unit);
  line("", "", heads);
  line("controller", "joint", units);
  // figure_rows lists metric by metric, each over the joints: joint j of metric c is cells[c n + j].
  const FigureRows rows = figure_rows(runs, ids, n, false, with_published, checks);
  const auto joint_cells = [&](std::size_t r, int j) {
    std::vector<std::string> cells;
    for (std::size_t c = 0; c < ids.size(); ++c) cells.push_back(rows.cells[r][c * static_cast<std::size_t>(n) + j]);
    return cells;
  };
  for (std::size_t r = 0; r < rows.names.size(); ++r) {
    if (rows.names[r] == "  paper") continue;  // under its controller's joints, below
    const bool paper = r + 1 < rows.names.size() && rows.names[r + 1] == "  paper";
    for (int j = 0; j < n; ++j) {
      line(j == 0 ? rows.names[r] : "", joints[static_cast<std::size_t>(j)], joint_cells(r, j));
      if (paper) line("  paper", "", joint_cells(r + 1, j));
    }
  }
  return rows.marked;
}

/// The verdicts, a row per controller, before the metrics tables (which
/// leave them out, so they fit the terminal); in a task-space scenario the
/// joints' bound beside the tip's box.
void verdicts_table(std::ostream& out, const std::vector<study::ControllerRun>& runs, bool task_space) {
  out << pad("controller", kName, false) << pad(task_space ? "tip's box (true constraint)" : "true constraint", kConstraint, false)
      << (task_space ? pad("run's end", kEnd, false) + "joints' bound" : "run's end") << '\n';
  for (const auto& r : runs) {
    std::string joints;
    if (task_space) {
      sim::RunResult j = r.result;
      j.constraint = r.result.joint_constraint;
      joints = constraint_text(j);
    }
    out << pad(r.name, kName, false) << pad(constraint_text(r.result) + saturation_note(r), kConstraint, false)
        << pad(end_text(r.result.end), task_space ? kEnd : 0, false) << joints << '\n';
  }
  out << '\n';
}

/// In a scenario with a task-space box: the tip's figures per base axis.
void tip_table(std::ostream& out, const std::vector<study::ControllerRun>& runs) {
  const std::vector<std::string> groups = {"tip's max |e|/b (window)", "RMS tip error (mm)", "peak tip error (mm)"};
  std::vector<std::string> labels;
  for (int g = 0; g < 3; ++g) labels.insert(labels.end(), {"x", "y", "z"});
  group_header(out, groups, labels, 3);
  for (const auto& r : runs) {
    if (!r.tip) continue;
    std::vector<std::string> cells;
    const sim::ConstraintVerdict& c = r.result.constraint;
    for (int k = 0; k < 3; ++k) cells.push_back(c.window_points ? fixed(c.max_ratio_window[k]) : kMissing);
    for (const Eigen::Vector3d* v : {&r.tip->rms, &r.tip->peak}) {
      for (int k = 0; k < 3; ++k) cells.push_back(r.tip->window_samples ? fixed(1e3 * (*v)[k], 2) : kMissing);
    }
    row(out, r.name, cells, 3);
  }
}

/// The footnote of a table with marked cells.
void solver_footnote(std::ostream& out, bool marked) {
  if (marked) out << "* moves by more than its tolerance between integrators (the cross-check below): one solver's figure\n";
}

std::string describe_setup(const scenario::Scenario& s, const std::vector<study::ControllerRun>& runs) {
  const auto& o = s.simulation;
  // The scenario's scheme, then each other scheme with the runs it integrated.
  std::string integrator = sim::describe_scheme(o.integrator, o);
  std::map<std::string, std::string> own;  // scheme -> "name, name"
  for (const auto& r : runs) {
    if (r.integrator != o.integrator) own[r.integrator] += (own[r.integrator].empty() ? "" : ", ") + r.name;
  }
  for (const auto& [scheme, names] : own) integrator += ", " + names + " by " + sim::describe_scheme(scheme, o);
  std::string control = "continuous control";
  if (o.control == sim::ControlMode::sampled) {
    char c[128];
    std::snprintf(c, sizeof c, "sampled at %g Hz, zero-order hold", o.control_rate);
    control = c;
  }
  char head[1024];
  std::snprintf(head, sizeof head, "%s — %s; %s, plant by %s, %g s; metrics over [%g, %g] s", s.name.c_str(),
                s.plant_label.c_str(), control.c_str(), integrator.c_str(), o.duration, s.window_start, s.window_end);
  return head;
}

/// The two verdicts in two words: "kept/completed", "violated/step_floor".
std::string verdict_word(const sim::RunResult& r) {
  return std::string(r.constraint.kept ? "kept" : "violated") + "/" + sim::to_string(r.end.reason);
}

/// "k periods" or "1 period".
std::string periods(int k) { return std::to_string(k) + (k == 1 ? " period" : " periods"); }

/// The list of numbers "40, 30", or one number when all are equal.
std::string numbers(const Vector& v) {
  std::string out;
  const bool same = (v.array() == v[0]).all();
  for (Eigen::Index i = 0; i < (same ? 1 : v.size()); ++i) {
    char c[32];
    std::snprintf(c, sizeof c, "%s%g", i ? ", " : "", v[i]);
    out += c;
  }
  return out;
}

/// What stands between plant and controller, when anything does: one line
/// under the set-up, so a table says under which conditions it was made.
std::string describe_conditions(const sim::Problem& p) {
  std::vector<std::string> parts;
  const auto& se = p.sensing;
  if (se.noise_q.size() > 0) parts.push_back("position noise σ " + numbers(se.noise_q * kDegPerRad) + " deg");
  if (se.noise_qd.size() > 0) parts.push_back("velocity noise σ " + numbers(se.noise_qd * kDegPerRad) + " deg/s");
  if (se.encoder_counts > 0) {
    parts.push_back("encoders of " + std::to_string(static_cast<long long>(se.encoder_counts)) + " counts");
  }
  if (se.velocity == sim::VelocitySource::difference) {
    parts.push_back("velocity by difference" +
                    (se.velocity_cutoff > 0 ? ", " + numbers(Vector::Constant(1, se.velocity_cutoff)) + " Hz low-pass" : ""));
  }
  if (se.delay_periods > 0) parts.push_back("measurement delay " + periods(se.delay_periods));
  if (p.torque_limit) parts.push_back("torque limit " + numbers(*p.torque_limit) + " N·m");
  const auto& a = p.actuation;
  if (a.delay_periods > 0) parts.push_back("actuation delay " + periods(a.delay_periods));
  if (a.rate_limit.size() > 0) parts.push_back("rate limit " + numbers(a.rate_limit) + " N·m/s");
  if (a.time_constant > 0) parts.push_back("actuator lag " + numbers(Vector::Constant(1, a.time_constant)) + " s");
  std::string out;
  for (const auto& part : parts) out += (out.empty() ? "conditions: " : "; ") + part;
  return out;
}

}  // namespace

std::string constraint_text(const sim::RunResult& r) {
  char buf[64];
  const sim::ConstraintVerdict& c = r.constraint;
  if (!c.kept && c.space == sim::ConstraintSpace::task) {
    std::snprintf(buf, sizeof buf, "violated at %.4g s (tip %c)", c.violated_at, "xyz"[c.joint]);
  } else if (!c.kept) {
    std::snprintf(buf, sizeof buf, "violated at %.4g s (j%d)", c.violated_at, c.joint + 1);
  } else if (r.end.reason == sim::EndReason::infeasible) {
    return "not run";
  } else if (!r.completed()) {
    std::snprintf(buf, sizeof buf, "kept to %.4g s", r.end.t);  // credited with the horizon it ran
  } else {
    return "kept";
  }
  return buf;
}

std::string end_text(const sim::RunEnd& end) {
  if (end.reason == sim::EndReason::completed) return sim::to_string(end.reason);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s at %.4g s", sim::to_string(end.reason), end.t);
  return buf;
}

void print_table(std::ostream& out, const scenario::Scenario& s, const std::vector<study::ControllerRun>& runs,
                 const std::vector<study::CrossCheck>* checks) {
  const int n = s.dofs();
  out << wrapped(describe_setup(s, runs)) << "\n";
  if (const std::string conditions = describe_conditions(s.problem); !conditions.empty()) out << wrapped(conditions) << "\n";
  out << "\n";
  verdicts_table(out, runs, s.problem.task_bound.has_value());
  const bool across = n <= kMostJointsAcross;
  const auto& joints = s.plant->joint_names();
  // The paper's row, where the scenario carries the paper's figures: RMS
  // columns only, against the better of ablf and asmc.
  std::vector<std::string> imp, paper;
  if (s.published) {
    for (const auto& v : study::improvement_pct(runs, n)) imp.push_back(cell(v, 2));
    if (s.published->improvement_pct.size() == imp.size()) {
      for (const double v : s.published->improvement_pct) paper.push_back(fixed(v, 2));
    }
  }
  const auto improvement_rows = [&](std::ostream& o) {  // under the RMS columns, the first two groups
    row(o, "% improvement", imp, n);
    if (!paper.empty()) row(o, "  paper", paper, n);
  };
  const std::function<void(std::ostream&)> after_rms = s.published ? std::function<void(std::ostream&)>(improvement_rows)
                                                                   : nullptr;
  const bool marked = across ? metrics_table(out, runs, 1, n, &s, checks, after_rms)
                             : joint_rows_table(out, runs, 1, joints, &s, checks);
  if (s.published && !across) {  // one row per joint: its RMS error and RMS rate error
    for (int j = 0; j < n; ++j) {
      out << pad(j == 0 ? "% improvement" : "", kName, false) << pad(joints[static_cast<std::size_t>(j)], 16, false)
          << pad(imp[static_cast<std::size_t>(j)], kNum) << pad(imp[static_cast<std::size_t>(n + j)], kNum)
          << (paper.empty() ? "" : "   paper " + paper[static_cast<std::size_t>(j)] + " " +
                                       paper[static_cast<std::size_t>(n + j)])
          << '\n';
    }
  }
  if (s.published) out << "% improvement: the proposed law's RMS figures against the better of ablf and asmc\n";
  if (s.published && !s.published->source.empty()) out << wrapped("paper: " + s.published->source, kTerminalWidth, 7) << "\n";
  if (s.published && !s.published->note.empty()) out << wrapped("       " + s.published->note, kTerminalWidth, 7) << "\n";
  solver_footnote(out, marked);
  for (const auto& r : runs) {
    if (!r.result.end.detail.empty()) out << wrapped(r.name + ": " + end_text(r.result.end) + ", " + r.result.end.detail) << "\n";
  }
  for (const auto& r : runs) {  // the laws that relax their constraints where they cannot all hold
    if (r.relaxation_unit.empty() || r.metrics.window_samples == 0) continue;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: constraints relaxed at %.2f %% of the window's samples (peak slack %.3g %s)\n",
                  r.name.c_str(), 100.0 * static_cast<double>(r.metrics.relaxed_samples) /
                                      static_cast<double>(r.metrics.window_samples),
                  r.metrics.peak_relaxation, r.relaxation_unit.c_str());
    out << buf;
  }

  out << '\n';
  solver_footnote(out, across ? metrics_table(out, runs, 2, n, nullptr, checks)
                              : joint_rows_table(out, runs, 2, joints, nullptr, checks));
  if (s.problem.task_bound) {
    out << '\n';
    tip_table(out, runs);
  }
  out << '\n' << pad("controller", kName, false) << pad("integrator", 12, false) << pad("steps accepted", 16)
      << pad("rejected", 12) << pad("rhs evals", 12) << pad("wall (s)", 10) << '\n';
  for (const auto& r : runs) {
    out << pad(r.name, kName, false) << pad(r.integrator, 12, false) << pad(std::to_string(r.result.accepted_steps), 16)
        << pad(std::to_string(r.result.rejected_steps), 12) << pad(std::to_string(r.result.rhs_evaluations), 12)
        << pad(fixed(r.wall_s, 3), 10) << '\n';
  }
}

void print_cross_check(std::ostream& out, const std::vector<study::ControllerRun>& runs,
                       const std::vector<study::CrossCheck>& checks) {
  char head[160];
  std::snprintf(head, sizeof head,
                "cross-check: each controller rerun by a second integrator; largest change over the joints (%%), "
                "* above %g %% (counts: %g %%)\n",
                100 * study::kCrossCheckTolerance, 100 * study::cross_check_tolerance(metrics::bursts));
  out << '\n' << head;
  constexpr int kSchemes = 28, kVerdicts = 44;
  const auto cell_width = [](const metrics::MetricInfo& m) { return std::max(kNum, width(m.key) + 2); };
  out << pad("controller", kName, false) << pad("integrators", kSchemes, false) << pad("verdicts", kVerdicts, false);
  for (const auto& m : metrics::kMetrics) out << pad(m.key, cell_width(m) - 1) << ' ';
  out << '\n';
  std::string dependent;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const study::CrossCheck& c = checks[i];
    const std::string outcomes = verdict_word(runs[i].result) + " → " + verdict_word(c.check.result) +
                                 (c.outcome_differs ? " *" : "");
    const std::string schemes = runs[i].integrator + " → " + c.check.integrator + (c.finer ? " finer" : "");
    out << pad(runs[i].name, kName, false) << pad(schemes, kSchemes, false)
        << pad(outcomes, kVerdicts, false);
    for (int id = 0; id < metrics::kMetricCount; ++id) {
      const auto& v = c.change[static_cast<std::size_t>(id)];
      const bool flagged = v && *v > study::cross_check_tolerance(static_cast<metrics::Metric>(id));
      out << pad(v ? fixed(100 * *v, 2) + (flagged ? "*" : " ") : std::string(kMissing) + " ",
                 cell_width(metrics::kMetrics[static_cast<std::size_t>(id)]));
    }
    out << '\n';
    if (!c.solver_dependent()) continue;
    std::string what = c.outcome_differs ? "verdicts" : "";
    for (const auto m : c.dependent) what += (what.empty() ? "" : ", ") + std::string(metrics::kMetrics[m].key);
    dependent += (dependent.empty() ? "" : "; ") + runs[i].name + " (" + what + ")";
  }
  out << (dependent.empty() ? "no figure depends on the solver beyond the tolerance\n"
                            : "solver-dependent: " + dependent + "\n");
}

}  // namespace elbench::io
