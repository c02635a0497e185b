#include "elbench/report/report_sections.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <sys/utsname.h>
#include <thread>
#include <unistd.h>

#include "elbench/experiment/build.hpp"
#include "elbench/report/html.hpp"
#include "elbench/report/motion_view.hpp"
#include "elbench/report/svg_chart.hpp"

namespace elbench::report {
namespace {

using nlohmann::json;
constexpr std::size_t kBuckets = 400;  // points per curve: twice this, about the figure's width in pixels
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A number, or one written as text (a sweep's grid values keep their text); NaN otherwise.
double number(const json& j) {
  if (j.is_number()) return j.get<double>();
  if (!j.is_string()) return kNaN;
  const std::string& text = j.get_ref<const std::string&>();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? v : kNaN;
}
std::string str(const json& j) { return j.is_string() ? j.get<std::string>() : j.is_null() ? "" : j.dump(); }
double at(const json& j, std::size_t i) { return j.is_array() && i < j.size() ? number(j[i]) : kNaN; }

std::string sig(double v, int digits = 3) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

std::string id_of(const std::string& text) {
  std::string out;
  for (const char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}

std::string verdict_text(json& c) {
  json& k = c["constraint"];
  if (k.is_object() && k.value("kept", false) == false && !k["violated_at"].is_null()) {
    if (str(k["space"]) == "task") {  // a task-space scenario: the tip's box, by axis
      return "left the tip's box at " + sig(number(k["violated_at"]), 4) + " s (axis " + str(k["axis"]) + ")";
    }
    return "left the bound at " + sig(number(k["violated_at"]), 4) + " s (joint " + str(k["joint"]) + ")";
  }
  return str(k["space"]) == "task" ? "kept the tip's box" : "kept the bound";
}

std::string end_text(json& c) {
  json& e = c["end"];
  const std::string reason = str(e["reason"]);
  if (reason == "completed") return "completed";
  std::string out = reason + " at " + sig(number(e["t"]), 4) + " s";
  if (!e["detail"].is_null()) out += " (" + str(e["detail"]) + ")";
  return out;
}

/// The q-th quantile of the finite values (q in [0, 1]).
double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  const auto k = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

/// A metric's columns: (title with its unit, JSON key, digits).
struct MetricColumn {
  const char* title;
  const char* key;
};
/// From this many joints on, the run's metrics fold to a row per law.
constexpr std::size_t kFoldFromJoints = 4;

constexpr MetricColumn kRunMetrics[] = {{"RMS e (deg)", "rms_e_deg"},         {"peak e (deg)", "peak_e_deg"},
                                        {"RMS ė (deg/s)", "rms_ed_deg"},      {"max |e|/b", "max_bound_ratio"},
                                        {"time outside (%)", "outside_share"}, {"τ RMS (N·m)", "rms_tau"},
                                        {"τ p99 (N·m)", "p99_tau"},           {"τ peak (N·m)", "peak_tau"},
                                        {"τ bursts", "bursts"}};

/// One y range for a row of small multiples (log axes: positive values
/// only), so a law's chart reads against its neighbours'.
void share_y_range(std::vector<Chart>& row) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const Chart& c : row) {
    for (const Line& l : c.lines) {
      for (const double v : l.y) {
        if (std::isfinite(v) && v > 0.0) lo = std::min(lo, v), hi = std::max(hi, v);
      }
    }
  }
  if (!(hi > lo)) return;
  for (Chart& c : row) c.y_min = lo, c.y_max = hi;
}

}  // namespace

Markup run_section(const Input& input, std::vector<ReadFile>& files) {
  json s = input.summary;  // a copy: a key it lacks reads as null (a const json's [] would not)
  json& joints = s["joints"];
  const std::size_t n = joints.size();
  Html h;
  const std::string name = str(s["scenario"]);
  h << "<section id=\"run-" << id_of(name) << "\">\n<h2>Run: " << name << "</h2>\n<dl>"
    << "<dt>input</dt><dd>" << input.path << "</dd><dt>plant</dt><dd>" << str(s["plant"])
    << "</dd><dt>joints</dt><dd>";
  for (std::size_t j = 0; j < n; ++j) h << (j ? ", " : "") << str(joints[j]);
  h << "</dd><dt>duration</dt><dd>" << sig(number(s["duration_s"]), 6) << " s, metrics over [" << sig(at(s["window_s"], 0), 6)
    << ", " << sig(at(s["window_s"], 1), 6) << "] s</dd><dt>payloads</dt><dd>";
  if (s["payloads"].empty()) h << "none";
  for (auto& p : s["payloads"]) {
    h << sig(number(p["mass"])) << " kg on [" << sig(number(p["attach"])) << ", " << sig(number(p["detach"])) << ") s; ";
  }
  h << "</dd></dl>\n";

  Table verdicts{"Verdicts: did the true arm keep its bound, and did the run complete (docs/verdicts.md)",
                 {"controller", "type", "integrator", "constraint", "run", "wall (s)", "rhs evaluations"},
                 {}};
  for (auto& c : s["controllers"]) {
    verdicts.add({text_cell(str(c["name"])), text_cell(str(c["type"])), text_cell(str(c["integrator"])),
                             text_cell(verdict_text(c)), text_cell(end_text(c)), number_cell(number(c["wall_s"])),
                             number_cell(c["steps"].is_object() ? number(c["steps"]["rhs_evaluations"]) : kNaN, 6)});
  }
  h << table_html(verdicts);

  // Published figures (the paper's table), by controller and metric.
  json* published = s.contains("published") && s["published"].is_object() ? &s["published"] : nullptr;
  Table metrics{"Metrics over the window, one row per controller and joint" +
                    std::string(published ? "; “published”: the scenario's published figures (" +
                                                str((*published)["source"]) + ")"
                                          : ""),
                {"controller", "joint"},
                {}};
  for (auto& m : kRunMetrics) metrics.headers.push_back(m.title);
  if (published) metrics.headers.insert(metrics.headers.end(), {"RMS e, published", "peak e, published"});
  for (auto& c : s["controllers"]) {
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<Cell> row{text_cell(str(c["name"])), text_cell(str(joints[j]))};
      for (auto& m : kRunMetrics) {
        const double scale = std::string(m.key) == "outside_share" ? 100.0 : 1.0;
        row.push_back(number_cell(scale * at(c["metrics"][m.key], j), 4));
      }
      if (published) {
        json& rows = (*published)["controllers"];
        json* mine = rows.is_object() && rows.contains(str(c["name"])) ? &rows[str(c["name"])] : nullptr;
        row.push_back(number_cell(mine && mine->contains("rms_e_deg") ? at((*mine)["rms_e_deg"], j) : kNaN, 4));
        row.push_back(number_cell(mine && mine->contains("peak_e_deg") ? at((*mine)["peak_e_deg"], j) : kNaN, 4));
      }
      metrics.add(std::move(row));
    }
  }
  // From four joints on, a row per law and joint is a long table (72 rows for twelve laws on six
  // joints): one row per law with its worst joint shown, the joints on demand (<details>).
  if (n >= kFoldFromJoints) {
    Table worst{"Metrics over the window, one row per controller: each figure its worst joint's (the largest over "
                    "the joints; the joints below)",
                {"controller"},
                {}};
    for (auto& m : kRunMetrics) worst.headers.push_back(m.title);
    for (auto& c : s["controllers"]) {
      std::vector<Cell> row{text_cell(str(c["name"]))};
      for (auto& m : kRunMetrics) {
        const double scale = std::string(m.key) == "outside_share" ? 100.0 : 1.0;
        double largest = kNaN;
        for (std::size_t j = 0; j < n; ++j) {
          const double v = at(c["metrics"][m.key], j);
          if (std::isfinite(v) && !(largest >= v)) largest = v;  // NaN-safe: the first finite, then larger ones
        }
        row.push_back(number_cell(scale * largest, 4));
      }
      worst.add(std::move(row));
    }
    h << table_html(worst) << "<details><summary>Every joint (" << static_cast<double>(n) << " per controller)</summary>\n"
      << table_html(metrics) << "</details>\n";
  } else {
    h << table_html(metrics);
  }
  h << margin_heatmap(s);
  h << motion_section(s, input.path);

  // Replicas (run --repeat R): each figure's median with its interval.
  if (s.contains("ensemble") && s["ensemble"].is_object()) {
    json& e = s["ensemble"];
    const auto interval = [](json& m) { return "[" + sig(number(m["lo"]), 4) + ", " + sig(number(m["hi"]), 4) + "]"; };
    Table t{"Over " + str(e["replicas"]) + " replicas (q(0) moved by at most " + sig(number(e["perturbation_deg"])) +
                " deg): the share that kept the bound and that completed with their " + sig(100 * number(e["level"])) +
                " % intervals, and each figure's median over replicas with its order-statistic interval",
            {"controller", "joint", "kept the bound", "interval", "completed", "interval", "RMS e median (deg)",
             "interval", "peak e median (deg)", "interval", "τ p99 median (N·m)", "interval"},
            {}};
    for (auto& c : e["controllers"]) {
      for (std::size_t j = 0; j < n; ++j) {
        json& m = c["metrics"];
        json& rms = m["rms_e_deg"][j];
        json& peak = m["peak_e_deg"][j];
        json& p99 = m["p99_tau"][j];
        t.add({text_cell(str(c["name"])), text_cell(str(joints[j])), number_cell(number(c["kept"]["share"])),
                          text_cell(interval(c["kept"])), number_cell(number(c["completed"]["share"])),
                          text_cell(interval(c["completed"])), number_cell(number(rms["median"]), 4),
                          text_cell(interval(rms)), number_cell(number(peak["median"]), 4), text_cell(interval(peak)),
                          number_cell(number(p99["median"]), 4), text_cell(interval(p99))});
      }
    }
    h << table_html(t);
  }

  // The traces: one controller's file at a time, thinned as it is read.
  // errors[j]: joint j's small multiples, one chart per law, each with its own axes.
  std::vector<std::vector<Chart>> errors(n);
  std::vector<Chart> torques(n);
  std::vector<std::vector<double>> torque_values(n);
  std::vector<Chart> estimates;
  bool any_trace = false;
  for (std::size_t k = 0; k < input.tables.size(); ++k) {
    if (input.tables[k].empty()) continue;
    any_trace = true;
    const std::string law = str(s["controllers"][k]["name"]);
    const NumericCsv trace = read_trace(input.tables[k], files);
    const std::vector<double>* t = trace.find("t");
    if (!t) throw InputError(input.tables[k] + ": no column t");
    const int color = static_cast<int>(k);
    for (std::size_t j = 0; j < n; ++j) {
      const std::string J = std::to_string(j + 1);
      if (const auto* e = trace.find("e" + J)) {
        Chart c;
        c.small = true;
        c.title = law + ": |e" + J + "| (" + str(joints[j]) + ")";
        c.description = "The absolute tracking error of joint " + J + " (" + str(joints[j]) + ") of " + law +
                        " against time, log scale, with its time-varying bound dashed; where the curve is above the "
                        "dashed one it has left the bound. Every law's chart of this joint has the same axes.";
        c.x_label = "t (s)";
        c.y_label = "|e| (deg)";
        c.log_y = true;
        Line l{law, *t, *e, color};
        for (double& v : l.y) v = std::abs(v);
        thin(l.x, l.y, kBuckets);
        c.lines.push_back(std::move(l));
        if (const auto* b = trace.find("b" + J)) {
          Line bound{"bound b" + J, *t, *b, -1, true};
          thin(bound.x, bound.y, kBuckets);
          c.lines.push_back(std::move(bound));
        }
        errors[j].push_back(std::move(c));
      }
      if (const auto* tau = trace.find("tau" + J)) {
        torque_values[j].insert(torque_values[j].end(), tau->begin(), tau->end());
        Line l{law, *t, *tau, color};
        thin(l.x, l.y, kBuckets);
        torques[j].lines.push_back(std::move(l));
      }
    }
    // Whatever the trace has beyond the state, reference, bound and torque
    // is the law's adaptive state (docs/cli.md, the trace columns).
    Chart est;
    for (std::size_t c = 0; c < trace.names.size(); ++c) {
      const std::string& col = trace.names[c];
      bool known = col == "t";
      for (const char* prefix : {"q_ref", "qd_ref", "q", "qd", "e", "ed", "b", "tau"}) {
        const std::string p(prefix);
        if (col.size() > p.size() && col.compare(0, p.size(), p) == 0 &&
            std::all_of(col.begin() + static_cast<long>(p.size()), col.end(), ::isdigit)) {
          known = true;
        }
      }
      if (known) continue;
      Line l{col, *t, trace.columns[c], static_cast<int>(est.lines.size())};
      thin(l.x, l.y, kBuckets);
      est.lines.push_back(std::move(l));
    }
    if (!est.lines.empty()) {
      est.title = law + ": adaptive estimates";
      est.description = "The adaptive state of " + law + " against time: " + std::to_string(est.lines.size()) +
                        " estimate(s), as the trace logs them.";
      est.x_label = "t (s)";
      est.y_label = "estimate";
      estimates.push_back(std::move(est));
    }
  }
  if (any_trace) {
    h << "<h3>Tracking errors against their bounds, one law per chart</h3>\n";
    for (std::size_t j = 0; j < n; ++j) {
      share_y_range(errors[j]);
      // From four joints on, a joint's row folds, as the metrics do; the first stays open.
      const std::string title = "Joint " + std::to_string(j + 1) + " (" + str(joints[j]) + "): |e| and its bound, log scale";
      if (n >= kFoldFromJoints) {
        h << (j == 0 ? "<details open>" : "<details>") << "<summary>" << title << "</summary>\n";
      } else {
        h << "<h4>" << title << "</h4>\n";
      }
      h << "<div class=\"multiples\">\n";
      for (const Chart& c : errors[j]) h << figure(c);
      h << "</div>\n" << (n >= kFoldFromJoints ? "</details>\n" : "");
    }
    h << "<h3>Torques</h3>\n";
    for (std::size_t j = 0; j < n; ++j) {
      Chart& c = torques[j];
      // The central 99 % of every law's samples: a burst of a few samples
      // would flatten the rest (its value is the table's τ peak).
      const double lo = quantile(torque_values[j], 0.005), hi = quantile(torque_values[j], 0.995);
      const double pad = 0.1 * (hi - lo);
      c.y_min = lo - pad;
      c.y_max = hi + pad;
      c.title = "τ" + std::to_string(j + 1) + " (" + str(joints[j]) + "); the axis spans the central 99 % of samples";
      c.description = "The torque of joint " + std::to_string(j + 1) + " of every controller against time; peaks "
                      "beyond the axis are drawn at its edge and given in the metrics table.";
      c.x_label = "t (s)";
      c.y_label = "τ (N·m)";
      h << figure(c);
    }
    if (!estimates.empty()) {
      h << "<h3>Adaptive estimates</h3>\n";
      for (const Chart& c : estimates) h << figure(c);
    }
  } else {
    h << "<p>No traces: give the folder of <code>elbench run --csv DIR</code> for the figures.</p>\n";
  }
  h << "</section>\n";
  return std::move(h).done();
}

Markup sweep_section(const Input& input, std::vector<ReadFile>& files) {
  json s = input.summary;  // a copy: a key it lacks reads as null (a const json's [] would not)
  Html h;
  const std::string name = str(s["scenario"]);
  std::vector<std::string> grid;
  for (auto& g : s["grid"]) grid.push_back(str(g));
  std::vector<std::string> draws;
  for (auto& d : s["draws"]) draws.push_back(str(d));
  h << "<section id=\"sweep-" << id_of(name) << "\">\n<h2>Sweep: " << name << "</h2>\n<dl><dt>input</dt><dd>"
    << input.path << "</dd><dt>runs</dt><dd>" << str(s["runs"]) << " per grid point, " << str(s["replicas"])
    << " replica(s), seed " << str(s["seed"]) << "</dd><dt>grid</dt><dd>";
  for (std::size_t i = 0; i < grid.size(); ++i) h << (i ? ", " : "") << grid[i];
  h << (grid.empty() ? "none" : "") << "</dd><dt>draws</dt><dd>";
  for (std::size_t i = 0; i < draws.size(); ++i) h << (i ? ", " : "") << draws[i];
  h << (draws.empty() ? "none" : "") << "</dd><dt>paired against</dt><dd>" << str(s["reference"]) << "</dd></dl>\n";

  json& groups = s["groups"];
  const std::size_t n = groups.empty() ? 0 : groups[0]["rms_e_deg"].size();
  Table t{"Per controller, grid point and joint: the share of runs that kept the bound and that completed, with their "
          "95 % intervals; the joint's RMS e over the runs (deg): median [95 % bootstrap interval], "
          "95th percentile, worst",
          {"controller"},
          {}};
  for (auto& g : grid) t.headers.push_back(g);
  t.headers.insert(t.headers.end(), {"joint", "runs", "kept bound", "kept, 95 %", "completed", "RMS e median",
                                     "median 95 %", "RMS e p95", "RMS e worst", "peak e median"});
  for (auto& g : groups) {
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<Cell> row{text_cell(str(g["controller"]))};
      for (std::size_t i = 0; i < grid.size(); ++i) row.push_back(number_cell(at(g["grid_values"], i), 4));
      json& e = g["rms_e_deg"][j];
      row.push_back(number_cell(static_cast<double>(j + 1)));
      row.push_back(number_cell(number(g["runs"]), 6));
      row.push_back(number_cell(number(g["kept_bound_share"])));
      row.push_back(text_cell("[" + sig(at(g["kept_bound_interval"], 0)) + ", " + sig(at(g["kept_bound_interval"], 1)) + "]"));
      row.push_back(number_cell(number(g["completed_share"])));
      row.push_back(number_cell(number(e["median"]), 4));
      row.push_back(text_cell("[" + sig(at(e["median_interval"], 0), 4) + ", " + sig(at(e["median_interval"], 1), 4) + "]"));
      row.push_back(number_cell(number(e["p95"]), 4));
      row.push_back(number_cell(number(e["worst"]), 4));
      row.push_back(number_cell(number(g["peak_e_deg"][j]["median"]), 4));
      t.add(std::move(row));
    }
  }
  h << table_html(t);

  // The figure: against the one grid variable, medians with their bands;
  // without a grid, each run against the first drawn value.
  std::vector<std::string> laws;
  for (auto& g : groups) {
    if (std::find(laws.begin(), laws.end(), str(g["controller"])) == laws.end()) laws.push_back(str(g["controller"]));
  }
  const auto color_of = [&](const std::string& law) {
    return static_cast<int>(std::find(laws.begin(), laws.end(), law) - laws.begin());
  };
  if (grid.size() == 1) {
    for (std::size_t j = 0; j < n; ++j) {
      Chart c;
      c.title = "Median RMS e" + std::to_string(j + 1) + " against " + grid[0] + ", with its 95 % interval";
      c.description = "For each controller, the median over the runs of joint " + std::to_string(j + 1) +
                      "'s RMS tracking error at each value of " + grid[0] + ", shaded by the median's 95 % bootstrap interval.";
      c.x_label = grid[0];
      c.y_label = "RMS e (deg)";
      c.log_y = true;
      for (auto& law : laws) {
        Line l{law, {}, {}, color_of(law)};
        Band b{{}, {}, {}, color_of(law)};
        for (auto& g : groups) {
          if (str(g["controller"]) != law) continue;
          json& e = g["rms_e_deg"][j];
          l.x.push_back(at(g["grid_values"], 0));
          l.y.push_back(number(e["median"]));
          b.x.push_back(l.x.back());
          b.lo.push_back(at(e["median_interval"], 0));
          b.hi.push_back(at(e["median_interval"], 1));
        }
        c.lines.push_back(std::move(l));
        c.bands.push_back(std::move(b));
      }
      h << figure(c);
    }
  } else if (grid.empty() && !draws.empty()) {
    const TextCsv runs = parse_text_csv(read_recorded(input.tables[0], files), input.tables[0]);
    const int x = runs.index(draws[0]), law = runs.index("controller");
    for (std::size_t j = 0; j < n && x >= 0 && law >= 0; ++j) {
      const int y = runs.index("rms_e" + std::to_string(j + 1) + "_deg");
      if (y < 0) continue;
      Chart c;
      c.title = "RMS e" + std::to_string(j + 1) + " of each run against " + draws[0];
      c.description = "One dot per run and controller: joint " + std::to_string(j + 1) +
                      "'s RMS tracking error against the run's drawn " + draws[0] + ".";
      c.x_label = draws[0];
      c.y_label = "RMS e (deg)";
      c.log_y = true;
      std::map<std::string, Line> by_law;
      for (auto& row : runs.rows) {
        Line& l = by_law[row[static_cast<std::size_t>(law)]];
        l.x.push_back(std::strtod(row[static_cast<std::size_t>(x)].c_str(), nullptr));
        l.y.push_back(std::strtod(row[static_cast<std::size_t>(y)].c_str(), nullptr));
      }
      for (auto& name_of : laws) {
        Line l = by_law[name_of];
        l.label = name_of;
        l.color = color_of(name_of);
        l.points = true;
        c.lines.push_back(std::move(l));
      }
      h << figure(c);
    }
  } else if (grid.size() > 1) {
    h << "<p>A grid of " << grid.size() << " variables: the table gives every point.</p>\n";
  }
  h << "</section>\n";
  return std::move(h).done();
}

Markup tune_section(const Input& input, std::vector<ReadFile>& files) {
  json s = input.summary;  // a copy: a key it lacks reads as null (a const json's [] would not)
  Html h;
  const std::string name = str(s["scenario"]);
  const auto budget_text = [&](const char* key) {
    const json& b = s.contains(key) ? s[key] : json();
    if (!b.is_array()) return std::string("none");
    std::string out;
    for (std::size_t i = 0; i < b.size(); ++i) out += (i ? ", " : "") + sig(number(b[i]));
    return out + " N·m";
  };
  // The metric tuned by (summary.json's "objective"; before it had one, RMS e).
  const std::string objective = s["objective"].is_string() ? str(s["objective"]) : std::string("rms_e_deg");
  h << "<section id=\"tune-" << id_of(name) << "\">\n<h2>Tune: " << name << "</h2>\n<dl><dt>input</dt><dd>"
    << input.path << "</dd><dt>command</dt><dd><code>" << str(s["command"]) << "</code></dd>"
    << "<dt>budget</dt><dd>" << str(s["budget_simulations"]) << " closed-loop simulations per law</dd>"
    << "<dt>draws</dt><dd>" << str(s["train"]["draws"]) << " training (seed " << str(s["train"]["seed"]) << "), "
    << str(s["test"]["draws"]) << " test (seed " << str(s["test"]["seed"]) << ")</dd><dt>objective</dt><dd>CVaR at "
    << sig(number(s["cvar_level"])) << " of the worst joint's " << objective << "; infeasible: bound left, run stopped, p99 |τ| over "
    << budget_text("torque_p99") << ", RMS |τ| over " << budget_text("torque_rms") << "</dd><dt>search</dt><dd>"
    << (s.contains("global_search") ? str(s["global_search"]) : std::string("crs2")) << ", then a local stage</dd></dl>\n";
  Table t{"Default against tuned gains; test: feasible draws, and the median worst joint's " + objective +
              " over the feasible ones with its 95 % order-statistic interval",
          {"law", "gains: default → tuned", "evaluations", "train objective, default", "train objective, tuned",
           "test feasible, default", "test median, default", "95 %, default", "test feasible, tuned",
           "test median, tuned", "95 %, tuned"},
          {}};
  // Several searches per law (tune.seeds): the kept gains are the median search's; its spread is a column.
  const bool seeded = s["seeds"].is_number() && number(s["seeds"]) > 1;
  if (seeded) t.headers.push_back("test objective over searches: median [95 %] (min–max)");
  for (auto& law : s["laws"]) {
    std::string gains;
    for (auto& g : law["gains"]) {
      gains += (gains.empty() ? "" : ", ") + str(g["key"]) + " " + sig(number(g["default"])) + " → " + sig(number(g["tuned"]));
    }
    std::vector<Cell> row{text_cell(str(law["name"])), text_cell(gains), number_cell(number(law["evaluations"]), 6),
                          number_cell(number(law["train_objective"]["default"])),
                          number_cell(number(law["train_objective"]["tuned"]))};
    for (const char* which : {"default", "tuned"}) {
      json& score = law["test"][which];
      row.push_back(text_cell(str(score["feasible"]) + "/" + str(score["draws"])));
      row.push_back(number_cell(number(score["median_" + objective])));
      row.push_back(text_cell(score["median_interval_95"].is_array()
                                  ? "[" + sig(at(score["median_interval_95"], 0)) + ", " + sig(at(score["median_interval_95"], 1)) + "]"
                                  : "—"));
    }
    if (seeded) {
      json& o = law["over_seeds"];
      row.push_back(text_cell(o.is_object() ? sig(number(o["median_test_objective"])) + " [" + sig(at(o["interval_95"], 0)) +
                                                  ", " + sig(at(o["interval_95"], 1)) + "] (" + sig(number(o["min"])) +
                                                  "–" + sig(number(o["max"])) + ")"
                                            : "—"));
    }
    t.add(std::move(row));
  }
  h << table_html(t);
  Chart c;
  c.title = "Best objective so far against evaluations";
  c.description = "For each law, the lowest training objective found after each evaluation; values of 1e6 and above "
                  "are infeasible gains, below them the tail of the error in degrees.";
  c.x_label = "evaluation";
  c.y_label = "best objective";
  c.log_y = true;
  for (std::size_t k = 0; k < input.tables.size(); ++k) {
    if (input.tables[k].empty()) continue;
    std::string text = read_recorded(input.tables[k], files);
    text.erase(0, text.find('\n') + 1);  // the journal's fingerprint line
    const TextCsv journal = parse_text_csv(text, input.tables[k]);
    const int e = journal.index("evaluation"), cost = journal.index("cost");
    if (e < 0 || cost < 0) throw InputError(input.tables[k] + ": not a tune journal (no evaluation, cost columns)");
    Line l{str(s["laws"][k]["name"]), {}, {}, static_cast<int>(k)};
    double best = std::numeric_limits<double>::infinity();
    for (auto& row : journal.rows) {
      best = std::min(best, std::strtod(row[static_cast<std::size_t>(cost)].c_str(), nullptr));
      l.x.push_back(std::strtod(row[static_cast<std::size_t>(e)].c_str(), nullptr));
      l.y.push_back(best);
    }
    c.lines.push_back(std::move(l));
  }
  if (!c.lines.empty()) h << figure(c);
  h << "</section>\n";
  return std::move(h).done();
}

Markup suite_section(const Input& input) {
  json s = input.summary;  // a copy: a key it lacks reads as null (a const json's [] would not)
  Html h;
  const std::string name = str(s["suite"]), metric = str(s["metric"]);
  std::vector<std::string> laws, scenarios;
  for (auto& l : s["laws"]) laws.push_back(str(l));
  for (auto& f : s["scenarios"]) scenarios.push_back(str(f));
  h << "<section id=\"suite-" << id_of(name) << "\">\n<h2>Suite: " << name << "</h2>\n<dl><dt>input</dt><dd>"
    << input.path << "</dd><dt>ranked by</dt><dd>the worst joint's " << metric
    << " (median over replicas); a law that left its bound or stopped ranks last</dd><dt>cells</dt><dd>"
    << laws.size() << " laws × " << scenarios.size() << " scenarios × " << str(s["replicas"]) << " replica(s): "
    << str(s["ran"]) << " run, " << str(s["reused"]) << " reused from the cache</dd></dl>\n";
  json& rank = s["ranking"];
  json& taus = s["profile"]["tau"];
  const auto rho_at = [&](std::size_t l, double tau) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < taus.size(); ++i) {
      if (std::abs(std::log(number(taus[i]) / tau)) < std::abs(std::log(number(taus[best]) / tau))) best = i;
    }
    return at(s["profile"]["rho"][l], best);
  };
  Table t{"Ranking across scenarios: mean rank with its 95 % interval (bootstrap over families, then scenarios); "
          "ρ(τ): the share of scenarios where the law is within τ times the best; the mean rank by each metric (how the ranking moves with it)",
          {"law", "mean rank", "95 %", "ρ(1): best", "ρ(2)", "ρ(10)"},
          {}};
  json& by = s["mean_rank_by_metric"];
  for (auto& [key, value] : by.items()) t.headers.push_back("mean rank by " + key);
  for (std::size_t l = 0; l < laws.size(); ++l) {
    std::vector<Cell> row{text_cell(laws[l]), number_cell(at(rank["mean_rank"], l)),
                          text_cell("[" + sig(at(rank["interval_95"][0], l)) + ", " + sig(at(rank["interval_95"][1], l)) + "]"),
                          number_cell(rho_at(l, 1.0)), number_cell(rho_at(l, 2.0)), number_cell(rho_at(l, 10.0))};
    for (auto& [key, value] : by.items()) row.push_back(number_cell(at(value, l)));
    t.add(std::move(row));
  }
  h << table_html(t);
  Chart c;
  c.title = "Performance profile by " + metric + " (Dolan & Moré 2002)";
  c.description = "For each law, the share of scenarios (y) where its score is within a factor tau of the best law's, "
                  "against log10 tau (x); higher and further left is better, and the value at x = 0 is the share it wins.";
  c.x_label = "log10 τ (score / best score)";
  c.y_label = "ρ(τ): share of scenarios";
  for (std::size_t l = 0; l < laws.size(); ++l) {
    Line line{laws[l], {}, {}, static_cast<int>(l)};
    for (std::size_t i = 0; i < taus.size(); ++i) {
      line.x.push_back(std::log10(number(taus[i])));
      line.y.push_back(at(s["profile"]["rho"][l], i));
    }
    c.lines.push_back(std::move(line));
  }
  c.y_min = -0.02;
  c.y_max = 1.02;
  h << figure(c);
  Table scores{"Scores by " + metric + ": the worst joint's value, median over replicas; “failed”: the law left its "
               "bound or stopped in half the replicas or more",
               {"scenario"},
               {}};
  scores.headers.insert(scores.headers.end(), laws.begin(), laws.end());
  json& table = s["scores"][metric];
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    std::vector<Cell> row{text_cell(scenarios[k])};
    for (std::size_t l = 0; l < laws.size(); ++l) {
      const double v = at(table[k], l);
      row.push_back(std::isfinite(v) ? number_cell(v, 4) : Cell{"failed", std::numeric_limits<double>::max(), true});
    }
    scores.add(std::move(row));
  }
  h << table_html(scores);
  Table wins{"Wins: the number of scenarios where the row's law scored strictly below the column's", {"law"}, {}};
  wins.headers.insert(wins.headers.end(), laws.begin(), laws.end());
  for (std::size_t a = 0; a < laws.size(); ++a) {
    std::vector<Cell> row{text_cell(laws[a])};
    for (std::size_t b = 0; b < laws.size(); ++b) row.push_back(number_cell(number(rank["wins"][a][b]), 6));
    wins.add(std::move(row));
  }
  h << table_html(wins) << "</section>\n";
  return std::move(h).done();
}

Markup provenance_section(const std::vector<Input>& inputs, const std::vector<ReadFile>& files,
                               const std::string& command) {
  Html h;
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  utsname u{};
  uname(&u);
  std::string cpu;
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; cpu.empty() && std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0) cpu = line.substr(line.find(':') + 2);
  }
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const experiment::BuildInfo& build = experiment::this_build();
  h << "<section id=\"provenance\">\n<h2>Provenance</h2>\n<dl><dt>report made by</dt><dd><code>" << command
    << "</code></dd><dt>elbench</dt><dd>" << build.version << ", commit " << build.commit << ", " << build.compiler << ", "
    << build.build_type << "</dd><dt>date</dt><dd>" << date << " (the report's; each input's files are checksummed below)"
    << "</dd><dt>machine</dt><dd>" << host << ": " << u.sysname << " " << u.release << " "
    << u.machine << (cpu.empty() ? std::string() : ", " + cpu) << ", " << std::thread::hardware_concurrency()
    << " hardware threads</dd></dl>\n";
  for (const Input& in : inputs) {
    const json& p = in.summary.contains("provenance") ? in.summary["provenance"] : json();
    h << "<h3>" << in.path << "</h3>\n<dl>";
    if (p.is_object()) {
      for (const char* key : {"version", "git", "compiler", "build_type", "command", "scenario_sha256"}) {
        if (p.contains(key)) h << "<dt>" << key << "</dt><dd>" << str(p[key]) << "</dd>";
      }
      if (p.contains("overrides") && !p["overrides"].empty()) {
        h << "<dt>overrides</dt><dd>";
        for (auto& o : p["overrides"]) h << "<code>--set " << str(o) << "</code> ";
        h << "</dd>";
      }
    }
    if (in.summary.contains("command")) h << "<dt>command</dt><dd><code>" << str(in.summary["command"]) << "</code></dd>";
    h << "</dl>\n";
    if (p.is_object() && p.contains("scenario_text")) {
      h << "<details><summary>The scenario as it ran (before its overrides)</summary><pre>" << str(p["scenario_text"])
        << "</pre></details>\n";
    }
  }
  Table t{"Every file this report read, with its size and SHA-256", {"file", "bytes", "SHA-256"}, {}};
  for (const ReadFile& f : files) {
    t.add({text_cell(f.path), number_cell(static_cast<double>(f.bytes), 15), text_cell(f.sha256)});
  }
  h << table_html(t) << "</section>\n";
  return std::move(h).done();
}

}  // namespace elbench::report
