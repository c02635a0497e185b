#include "elbench/experiment/result_table.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "elbench/base/exact_text.hpp"
#include "elbench/metrics/metric_schema.hpp"

namespace elbench::experiment {
namespace {

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

std::string number(double v) { return std::isnan(v) ? "" : exact_text(v); }

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') in_quotes = false;
      else out.back() += c;
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

/// A whole number ≥ 0 in the field, nothing else ("1.9" and "2x" are corruptions).
long parse_index(const std::string& s) {
  long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || v < 0) {
    throw std::invalid_argument("not an index: " + s);
  }
  return v;
}

double parse_number(const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) throw std::invalid_argument("not a number: " + s);
  // The writer leaves a missing figure empty: "nan" or "inf" in a file is
  // a corruption, not a result.
  if (!std::isfinite(v)) throw std::invalid_argument("not a finite number: " + s);
  return v;
}

}  // namespace

std::string ResultTable::csv_header() const {
  std::string h = "run,grid,replica";
  for (const auto& p : grid_paths) h += "," + quoted(p);
  for (const auto& p : draw_paths) h += "," + quoted(p);
  h += ",controller,end,end_t,constraint,violated_at,violated_joint";
  for (const auto& m : metrics::kMetrics) {
    for (int j = 0; j < dofs; ++j) h += "," + metrics::column_name(m, j);
  }
  return h + ",message\n";
}

std::string ResultTable::csv() const {
  std::string text = csv_header();
  for (const Row& r : rows) text += csv_line(r);
  return text;
}

std::string csv_line(const Row& r) {
  std::string l = std::to_string(r.run) + "," + std::to_string(r.grid) + "," + std::to_string(r.replica);
  for (const auto& v : r.grid_values) l += "," + quoted(v);
  for (const auto& v : r.drawn) l += "," + quoted(v);
  l += "," + quoted(r.controller) + "," + r.end + "," + number(r.end_t) + "," + r.constraint + "," +
       number(r.violated_at) + "," + (r.violated_joint ? std::to_string(r.violated_joint) : "");
  for (double m : r.metrics) l += "," + number(m);
  return l + "," + quoted(r.message) + "\n";
}

std::vector<Row> ResultTable::parse(const std::string& text, const std::string& file) const {
  const std::size_t grid_axes = grid_paths.size(), draws = draw_paths.size();
  std::vector<Row> parsed;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  const std::size_t n_metrics = static_cast<std::size_t>(metrics::kMetricCount * dofs);
  const std::size_t width = 3 + grid_axes + draws + 6 + n_metrics + 1;
  for (long n = 2; std::getline(in, line); ++n) {
    const auto f = split_csv(line);
    try {
      if (f.size() != width) throw std::invalid_argument(std::to_string(f.size()) + " fields, expected " + std::to_string(width));
      Row r;
      std::size_t k = 0;
      r.run = parse_index(f[k++]);
      r.grid = parse_index(f[k++]);
      r.replica = parse_index(f[k++]);
      for (std::size_t a = 0; a < grid_axes; ++a) r.grid_values.push_back(f[k++]);
      for (std::size_t d = 0; d < draws; ++d) r.drawn.push_back(f[k++]);
      r.controller = f[k++];
      r.end = f[k++];
      r.end_t = parse_number(f[k++]);
      r.constraint = f[k++];
      r.violated_at = parse_number(f[k++]);
      const double joint = parse_number(f[k++]);
      if (!std::isnan(joint) && (joint < 1 || joint > dofs || joint != std::floor(joint))) {
        throw std::invalid_argument("violated_joint is not a joint: " + f[k - 1]);
      }
      r.violated_joint = std::isnan(joint) ? 0 : static_cast<long>(joint);
      r.metrics.resize(n_metrics);
      for (double& m : r.metrics) m = parse_number(f[k++]);
      r.message = f[k++];
      parsed.push_back(std::move(r));
    } catch (const std::exception& e) {
      throw std::runtime_error(file + ":" + std::to_string(n) + ": malformed sweep row (" + e.what() + ")");
    }
  }
  return parsed;
}

Row row_of(const Row& where, const ControllerRun& run, int dofs) {
  Row row = where;
  row.controller = run.name;
  row.end = sim::to_string(run.result.end.reason);
  row.end_t = run.result.end.t;
  const sim::ConstraintVerdict& c = run.result.constraint;
  row.constraint = c.kept ? kKept : kViolated;
  row.violated_at = c.violated_at;
  row.violated_joint = c.kept ? 0 : c.joint + 1;
  row.message = run.result.end.detail;
  row.metrics.assign(static_cast<std::size_t>(metrics::kMetricCount * dofs), NAN);
  for (int id = 0; id < metrics::kMetricCount; ++id) {
    const auto m = static_cast<metrics::Metric>(id);
    if (!run.metrics.available(m)) continue;
    const double scale = metrics::file_scale(metrics::kMetrics[id].unit);
    for (int j = 0; j < dofs; ++j) row.metrics[metric_column(id, j, dofs)] = run.metrics[m][j] * scale;
  }
  return row;
}

Row invalid_row(const Row& where, const std::string& controller, const std::string& why, int dofs) {
  Row row = where;
  row.controller = controller;
  row.end = kInvalid;
  row.metrics.assign(static_cast<std::size_t>(metrics::kMetricCount * dofs), NAN);
  row.message = why;
  return row;
}

}  // namespace elbench::experiment
