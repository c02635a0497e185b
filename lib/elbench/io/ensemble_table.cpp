#include "elbench/io/ensemble_table.hpp"

#include <cmath>
#include <cstdio>

#include "elbench/base/units.hpp"
#include "elbench/io/text_cells.hpp"

namespace elbench::io {
namespace {

constexpr const char* kMissing = "—";

std::string number(double v) {
  if (std::isnan(v)) return kMissing;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// "10/10 [0.69, 1]".
std::string share(const stats::Interval& i) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%ld/%ld [%.2g, %.2g]", std::lround(i.estimate * static_cast<double>(i.n)), i.n,
                i.lo, i.hi);
  return buf;
}

/// "0.1191 [0.119, 0.1192]", or a dash without values.
std::string median(const stats::Interval& i) {
  if (i.n == 0) return kMissing;
  return number(i.estimate) + " [" + number(i.lo) + ", " + number(i.hi) + "]";
}

/// "+2.422 [2.421, 2.424]  0/10  p 0.002".
std::string paired(const stats::PairedComparison& c) {
  if (c.pairs == 0) return kMissing;
  const std::string sign = c.difference.estimate > 0 ? "+" : "";
  char p[32];
  std::snprintf(p, sizeof p, "p %.2g", c.test.p);
  return sign + number(c.difference.estimate) + " [" + number(c.difference.lo) + ", " + number(c.difference.hi) +
         "]  " + std::to_string(c.wins) + "/" + std::to_string(c.pairs) + "  " + (std::isnan(c.test.p) ? "p —" : p);
}

/// Rows of cells, each column padded to its widest cell.
void print_rows(std::ostream& out, const std::vector<std::vector<std::string>>& rows) {
  std::vector<int> widths;
  for (const auto& r : rows) {
    widths.resize(std::max(widths.size(), r.size()), 0);
    for (std::size_t c = 0; c < r.size(); ++c) widths[c] = std::max(widths[c], width(r[c]));
  }
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) line += (c ? "   " : "") + pad(r[c], widths[c], c > 0);
    out << line << '\n';
  }
}

}  // namespace

void print_ensemble(std::ostream& out, const study::EnsembleSummary& e, const study::RepeatOptions& repeat,
                    const std::vector<std::string>& joints) {
  char head[320];
  std::snprintf(head, sizeof head,
                "ensemble of %d replicas: q(0) moved by a uniform draw within ±%g deg per joint, each replica its own "
                "sensor noise;\nmedians over the replicas that completed, with exact order-statistic intervals "
                "(%.1f %% at %d replicas); shares with 95 %% Clopper-Pearson intervals",
                e.replicas, repeat.perturbation * kDegPerRad, 100.0 * stats::median_coverage(e.replicas),
                e.replicas);
  out << "\n" << wrapped(head, kTerminalWidth, 2, false) << "\n";
  const std::size_t n = e.controllers.empty() ? 0 : e.controllers[0].metrics[metrics::rms_e].size();
  const auto joint = [&](std::size_t j) { return j < joints.size() ? joints[j] : "θ" + std::to_string(j + 1); };
  std::vector<std::vector<std::string>> rows{{"controller", "true constraint kept", "completed"}};
  for (std::size_t j = 0; j < n; ++j) rows[0].push_back("RMS e " + joint(j) + " (deg)");
  bool any_identical = false;
  for (const auto& c : e.controllers) {
    std::vector<std::string> r{c.name, share(c.kept), share(c.completed)};
    // Replicas the nudge does not move: a point, not an interval.
    for (const auto& m : c.metrics[metrics::rms_e]) r.push_back(c.identical ? number(m.estimate) + " (identical)" : median(m));
    rows.push_back(r);
    any_identical = any_identical || c.identical;
  }
  print_rows(out, rows);
  if (any_identical) {
    out << wrapped("identical: every replica of the law ended alike with every figure equal to 1e-9 relative (the "
                   "nudge of q(0) does not move it): no interval, and no test against it; draw a real uncertainty "
                   "with a sweep's draws (docs/sweeps.md)",
                   kTerminalWidth, 2, false)
        << "\n";
  }
  if (e.controllers.size() < 2) return;
  const auto identical_to_reference = [&](const study::ControllerEnsemble& c) {
    for (const auto& r : e.controllers) {
      if (r.name == e.reference) return c.identical && r.identical;
    }
    return false;
  };
  out << "\n"
      << wrapped("against " + e.reference + ", over the replicas both completed: median of (law − " + e.reference +
                     ") [95 %], replicas where the law is lower, Wilcoxon signed-rank p",
                 kTerminalWidth, 2, false)
      << "\n";
  rows = {{"controller"}};
  for (std::size_t j = 0; j < n; ++j) rows[0].push_back("RMS e " + joint(j) + " (deg)");
  for (const auto& c : e.controllers) {
    if (c.name == e.reference) continue;
    std::vector<std::string> r{c.name};
    for (const auto& p : c.against[metrics::rms_e]) {
      // Two laws whose replicas are each one run differ by a number, not by a test.
      r.push_back(identical_to_reference(c) && p.pairs > 0
                      ? (p.difference.estimate > 0 ? "+" : "") + number(p.difference.estimate) + "  (identical: no test)"
                      : paired(p));
    }
    rows.push_back(r);
  }
  print_rows(out, rows);
}

}  // namespace elbench::io
