#include "elbench/io/table.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "elbench/study/improvement.hpp"

namespace elbench::io {
namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr const char* kMissing = "—";

/// Display width of UTF-8 text: code points, combining marks (U+0300–U+036F) counted as 0.
int width(const std::string& s) {
  int w = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c & 0xC0) == 0x80) continue;
    const bool combining = c == 0xCC || (c == 0xCD && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) < 0xB0);
    if (!combining) ++w;
  }
  return w;
}

std::string pad(const std::string& s, int w, bool right = true) {
  const std::string fill(static_cast<std::size_t>(std::max(0, w - width(s))), ' ');
  return right ? fill + s : s + fill;
}

std::string fixed(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string cell(std::optional<double> v, int decimals = 3) { return v ? fixed(*v, decimals) : kMissing; }

constexpr int kName = 17, kOutcome = 22, kNum = 9, kGap = 3;

void row(std::ostream& out, const std::string& name, const std::string& outcome,
         const std::vector<std::string>& cells, int per_group = 2) {
  out << pad(name, kName, false) << pad(outcome, kOutcome, false);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0 && i % per_group == 0) out << std::string(kGap, ' ');
    out << pad(cells[i], kNum);
  }
  out << '\n';
}

void group_header(std::ostream& out, const std::vector<std::string>& groups, const std::vector<std::string>& joints) {
  const int group_w = 2 * kNum;
  out << std::string(kName + kOutcome, ' ');
  for (std::size_t g = 0; g < groups.size(); ++g) out << (g ? std::string(kGap, ' ') : "") << pad(groups[g], group_w);
  out << '\n';
  std::vector<std::string> cells;
  for (std::size_t g = 0; g < groups.size(); ++g) cells.push_back(joints[2 * g]), cells.push_back(joints[2 * g + 1]);
  row(out, "controller", "outcome", cells);
}

const scenario::PublishedRow* published_row(const scenario::Scenario& s, const std::string& name) {
  if (!s.published) return nullptr;
  for (const auto& r : s.published->rows) {
    if (r.controller == name) return &r;
  }
  return nullptr;
}

std::string describe_setup(const scenario::Scenario& s) {
  const auto& o = s.simulation;
  char buf[256];
  const char* variant = s.plant.variant == model::Variant::consistent ? "consistent" : "as_printed";
  switch (o.integrator) {
    case sim::Integrator::dopri5:
      std::snprintf(buf, sizeof buf, "dopri5 (rtol %g, atol %g, max step %g s)", o.rtol, o.atol, o.max_step);
      break;
    case sim::Integrator::rk4: std::snprintf(buf, sizeof buf, "rk4 (dt %g s)", o.dt); break;
    case sim::Integrator::sampled:
      std::snprintf(buf, sizeof buf, "sampled at %g Hz, zero-order hold (plant rk4, dt %g s)", o.control_rate, o.dt);
      break;
  }
  char head[512];
  std::snprintf(head, sizeof head, "%s — %s model, %s, %g s; metrics over [%g, %g] s", s.name.c_str(), variant, buf,
                o.duration, s.window_start, s.window_end);
  return head;
}

}  // namespace

std::string outcome_text(const sim::RunResult& r) {
  if (r.outcome == sim::Outcome::ok) return "ok";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s at %.4g s", sim::to_string(r.outcome), r.t_fail);
  return buf;
}

void print_table(std::ostream& out, const scenario::Scenario& s, const std::vector<study::ControllerRun>& runs) {
  out << describe_setup(s) << "\n\n";
  const std::vector<std::string> joints{"θ1", "θ2", "θ̇1", "θ̇2", "θ1", "θ2", "θ̇1", "θ̇2"};
  group_header(out, {"RMS error (deg)", "RMS vel. err (deg/s)", "Peak error (deg)", "Peak vel. err (deg/s)"}, joints);
  for (const auto& r : runs) {
    const auto& m = r.metrics;
    const bool has = m.window_samples > 0;
    const auto v = [&](double x) { return has ? fixed(x * kDeg) : std::string(kMissing); };
    row(out, r.name, outcome_text(r.result),
        {v(m.rms_e[0]), v(m.rms_e[1]), v(m.rms_ed[0]), v(m.rms_ed[1]), v(m.peak_e[0]), v(m.peak_e[1]),
         v(m.peak_ed[0]), v(m.peak_ed[1])});
    if (const auto* p = published_row(s, r.name)) {
      std::vector<std::string> cells;
      for (const char* key : {"rms_e_deg", "rms_ed_deg", "peak_e_deg", "peak_ed_deg"}) {
        const auto it = p->metrics.find(key);
        for (int j = 0; j < 2; ++j) cells.push_back(it == p->metrics.end() ? kMissing : fixed(it->second[j]));
      }
      row(out, "  paper", "", cells);
    }
  }
  const auto imp = study::improvement_pct(runs);
  // The paper's row: RMS columns only, against the better of ablf and asmc.
  row(out, "% improvement", "vs best of ablf/asmc", {cell(imp[0], 2), cell(imp[1], 2), cell(imp[2], 2), cell(imp[3], 2)});
  if (s.published && s.published->improvement_pct.size() == 4) {
    const auto& p = s.published->improvement_pct;
    row(out, "  paper", "", {fixed(p[0], 2), fixed(p[1], 2), fixed(p[2], 2), fixed(p[3], 2)});
  }
  if (s.published && !s.published->source.empty()) out << "paper: " << s.published->source << "\n";
  if (s.published && !s.published->note.empty()) out << "       " << s.published->note << "\n";

  out << '\n';
  group_header(out, {"max |e|/b (t ≥ 0)", "time |e| ≥ b (%)", "τ RMS (N·m)", "τ peak (N·m)", "τ tot. var. (N·m)"},
               {"θ1", "θ2", "θ1", "θ2", "τ1", "τ2", "τ1", "τ2", "τ1", "τ2"});
  for (const auto& r : runs) {
    const auto& m = r.metrics;
    const bool run = m.run_samples > 0, win = m.window_samples > 0;
    const auto b = [&](double x, double scale, int d) { return run ? fixed(x * scale, d) : std::string(kMissing); };
    const auto w = [&](double x, int d) { return win ? fixed(x, d) : std::string(kMissing); };
    row(out, r.name, outcome_text(r.result),
        {b(m.max_bound_ratio[0], 1, 3), b(m.max_bound_ratio[1], 1, 3), b(m.outside_share[0], 100, 2),
         b(m.outside_share[1], 100, 2), w(m.rms_tau[0], 2), w(m.rms_tau[1], 2), w(m.peak_tau[0], 2),
         w(m.peak_tau[1], 2), w(m.tv_tau[0], 1), w(m.tv_tau[1], 1)});
  }
  out << '\n' << pad("controller", kName, false) << pad("steps accepted", 16) << pad("rejected", 12)
      << pad("rhs evals", 12) << pad("wall (s)", 10) << '\n';
  for (const auto& r : runs) {
    out << pad(r.name, kName, false) << pad(std::to_string(r.result.accepted_steps), 16)
        << pad(std::to_string(r.result.rejected_steps), 12) << pad(std::to_string(r.result.rhs_evaluations), 12)
        << pad(fixed(r.wall_s, 3), 10) << '\n';
  }
}

}  // namespace elbench::io
