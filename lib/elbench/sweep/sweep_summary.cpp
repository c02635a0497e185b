#include "elbench/sweep/sweep_summary.hpp"

#include "elbench/io/text_cells.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "elbench/metrics/metric_schema.hpp"
#include "elbench/io/stats_json.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/sim/run_result.hpp"
#include "elbench/stats/intervals.hpp"
#include "elbench/stats/sample_quantile.hpp"

namespace elbench::sweep {
namespace {

using io::Json;
using io::maybe;


Json json_of(const Distribution& d) {
  if (d.n == 0) return nullptr;
  return {{"median", d.median}, {"median_interval", {d.median_lo, d.median_hi}}, {"p95", d.p95}, {"worst", d.worst},
          {"cvar90", d.cvar90}};
}

GroupSummary stats_of(const std::vector<const experiment::Row*>& rows, int n, long replicas) {
  GroupSummary g;
  const auto at = [n](const experiment::Row* r, int metric, int j) { return r->metrics[experiment::metric_column(metric, j, n)]; };
  // Per joint, one cluster per run: its completed replicas' values.
  std::vector<std::vector<std::vector<double>>> rms(n), peak(n), tau(n);
  std::vector<std::pair<long, long>> kept_of_run, completed_of_run;  // (count, valid rows) per run
  std::map<long, std::size_t> cluster_of;  // run index -> its cluster, in file order
  const std::string completed = sim::to_string(sim::EndReason::completed);
  for (const experiment::Row* r : rows) {
    ++g.runs;
    if (r->end == experiment::kInvalid) { ++g.invalid; continue; }
    const auto [it, fresh] = cluster_of.emplace(r->run, kept_of_run.size());
    if (fresh) {
      kept_of_run.emplace_back(0, 0);
      completed_of_run.emplace_back(0, 0);
      for (int j = 0; j < n; ++j) rms[j].emplace_back(), peak[j].emplace_back(), tau[j].emplace_back();
    }
    const std::size_t c = it->second;
    ++kept_of_run[c].second;
    ++completed_of_run[c].second;
    ++g.ends[r->end];
    // An infeasible row never ran: it kept nothing (docs/sweeps.md).
    const bool kept = r->constraint == experiment::kKept && r->end != sim::to_string(sim::EndReason::infeasible);
    g.kept += kept;
    if (!kept) g.violated_at.push_back(r->violated_at);
    if (r->end == sim::to_string(sim::EndReason::infeasible)) continue;  // never ran: no end time to count
    if (r->end != completed) {
      g.end_t.push_back(r->end_t);
      continue;
    }
    g.kept_to_end += kept;
    kept_of_run[c].first += kept;
    ++completed_of_run[c].first;
    for (int j = 0; j < n; ++j) {
      rms[j][c].push_back(at(r, metrics::rms_e, j));
      peak[j][c].push_back(at(r, metrics::peak_e, j));
      tau[j][c].push_back(at(r, metrics::peak_tau, j));
    }
  }
  const long valid = g.runs - g.invalid;
  g.kept_interval = replicas > 1 ? stats::clustered_share(kept_of_run) : stats::clopper_pearson(g.kept_to_end, valid);
  g.completed_interval = replicas > 1 ? stats::clustered_share(completed_of_run)
                                      : stats::clopper_pearson(g.count(sim::EndReason::completed), valid);
  for (int j = 0; j < n; ++j) {
    g.rms.push_back(distribution_of(rms[j]));
    g.peak.push_back(distribution_of(peak[j]));
    g.peak_tau.push_back(distribution_of(tau[j]));
  }
  if (!g.end_t.empty()) g.end_t_median = distribution_of(g.end_t).median;
  if (!g.violated_at.empty()) g.violated_at_median = distribution_of(g.violated_at).median;
  return g;
}

/// Rows of (controller, grid point), in file order.
std::vector<const experiment::Row*> select(const std::vector<experiment::Row>& rows, const std::string& controller, long grid) {
  std::vector<const experiment::Row*> out;
  for (const auto& r : rows) {
    if (r.controller == controller && r.grid == grid) out.push_back(&r);
  }
  return out;
}

std::vector<std::string> grid_values_of(const std::vector<experiment::Row>& rows, long grid) {
  for (const auto& r : rows) {
    if (r.grid == grid) return r.grid_values;
  }
  return {};
}

double share(long part, long whole) { return whole ? static_cast<double>(part) / static_cast<double>(whole) : NAN; }

/// law against reference on RMS e_j at grid point g, paired by run: each
/// run's mean over the replicas both laws completed (replicas of a run are
/// one draw), then the paired difference, wins and signed-rank test over runs.
stats::PairedComparison against(const std::vector<experiment::Row>& rows, const std::string& law,
                                const std::string& reference, long g, int j, int n) {
  const std::string completed = sim::to_string(sim::EndReason::completed);
  std::map<std::pair<long, long>, double> ref;  // (run, replica) -> the reference's value
  for (const auto& r : rows) {
    if (r.controller == reference && r.grid == g && r.end == completed) {
      ref[{r.run, r.replica}] = r.metrics[experiment::metric_column(metrics::rms_e, j, n)];
    }
  }
  std::map<long, std::array<double, 3>> runs;  // run -> {Σ law, Σ reference, count}
  for (const auto& r : rows) {
    if (r.controller != law || r.grid != g || r.end != completed) continue;
    const auto it = ref.find({r.run, r.replica});
    const double v = r.metrics[experiment::metric_column(metrics::rms_e, j, n)];
    if (it == ref.end() || std::isnan(v) || std::isnan(it->second)) continue;
    auto& sums = runs[r.run];
    sums[0] += v, sums[1] += it->second, sums[2] += 1.0;
  }
  std::vector<double> law_means, ref_means;
  for (const auto& [run, sums] : runs) law_means.push_back(sums[0] / sums[2]), ref_means.push_back(sums[1] / sums[2]);
  return stats::compare_paired(law_means, ref_means);
}

/// [lo, hi] of a share's 95 % Clopper–Pearson interval; null without trials.
Json interval(const stats::Interval& i) { return i.n ? Json{i.lo, i.hi} : Json(nullptr); }

}  // namespace

Distribution distribution_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::vector<std::vector<double>> singletons;
  for (const double v : values) singletons.push_back({v});
  return distribution_of(singletons);
}

Distribution distribution_of(const std::vector<std::vector<double>>& clusters) {
  std::vector<double> values;
  for (const auto& c : clusters) {
    for (const double v : c) {
      if (!std::isnan(v)) values.push_back(v);
    }
  }
  Distribution d;
  d.n = static_cast<long>(values.size());
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  const stats::Interval median = stats::cluster_bootstrap_median(clusters);
  d.median = median.estimate;
  d.median_lo = median.lo;
  d.median_hi = median.hi;
  d.p95 = stats::sample_quantile(values, 0.95);
  d.worst = values.back();
  const std::size_t tail = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(0.1 * static_cast<double>(values.size()))));
  double sum = 0;
  for (std::size_t k = values.size() - tail; k < values.size(); ++k) sum += values[k];
  d.cvar90 = sum / static_cast<double>(tail);
  return d;
}

std::vector<GroupSummary> summarize(const SweepInfo& info, const std::vector<experiment::Row>& rows) {
  std::vector<GroupSummary> groups;
  const std::string& reference = info.reference_law();
  for (const auto& c : info.controllers) {
    for (long g = 0; g < info.grid_points; ++g) {
      GroupSummary s = stats_of(select(rows, c, g), info.dofs, info.replicas);
      s.controller = c;
      s.grid = g;
      s.grid_values = grid_values_of(rows, g);
      if (c != reference) {
        for (int j = 0; j < info.dofs; ++j) s.against.push_back(against(rows, c, reference, g, j, info.dofs));
      }
      groups.push_back(std::move(s));
    }
  }
  return groups;
}

std::string summary_json(const SweepInfo& info, const std::vector<GroupSummary>& summary) {
  Json groups = Json::array();
  for (const GroupSummary& s : summary) {
    const long valid = s.runs - s.invalid;
    Json rms = Json::array(), peak = Json::array(), peak_tau = Json::array();
    for (int j = 0; j < info.dofs; ++j) {
      rms.push_back(json_of(s.rms[j]));
      peak.push_back(json_of(s.peak[j]));
      peak_tau.push_back(s.peak_tau[j].n ? Json(s.peak_tau[j].median) : Json(nullptr));
    }
    Json ends = Json::object();
    for (const auto e : sim::kEndReasons) ends[sim::to_string(e)] = s.count(e);
    // Against the reference, paired by run: null for the reference itself.
    Json paired = nullptr;
    if (!s.against.empty()) {
      Json per_joint = Json::array();
      for (const auto& p : s.against) per_joint.push_back(io::paired_json(p));
      paired = {{"reference", info.reference_law()}, {"rms_e_deg", per_joint}};
    }
    groups.push_back({
        {"controller", s.controller},
        {"grid_point", s.grid},
        {"grid_values", s.grid_values},
        {"runs", s.runs},
        {"invalid", s.invalid},
        {"end", ends},
        {"constraint_kept", s.kept},
        {"kept_to_end", s.kept_to_end},
        {"kept_bound_share", maybe(share(s.kept_to_end, valid))},
        {"kept_bound_interval", interval(s.kept_interval)},
        {"completed_share", maybe(share(s.count(sim::EndReason::completed), valid))},
        {"completed_interval", interval(s.completed_interval)},
        {"diverged_share", maybe(share(s.count(sim::EndReason::diverged), valid))},
        {"end_t_median_s", maybe(s.end_t_median)},
        {"violated_at_median_s", maybe(s.violated_at_median)},
        {"rms_e_deg", rms},
        {"peak_e_deg", peak},
        {"peak_tau_median", peak_tau},
        {"against_reference", paired},
    });
  }
  const Json doc = {{"scenario", info.scenario}, {"runs", info.runs},        {"replicas", info.replicas}, {"seed", info.seed},
                    {"grid", info.grid_paths},   {"draws", info.draw_paths}, {"reference", info.reference_law()},
                    {"groups", groups}};
  return doc.dump(2) + "\n";
}

void print_summary(std::ostream& out, const SweepInfo& info, const std::vector<GroupSummary>& groups) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s — sweep of %ld runs (seed %llu) × %ld replica(s) × %ld grid point(s); errors over runs that completed;\n"
                "[95 %% intervals]: the share kept by Clopper-Pearson (with replicas, each run counted once), the "
                "median by percentile bootstrap over runs",
                info.scenario.c_str(), info.runs, static_cast<unsigned long long>(info.seed), info.replicas,
                info.grid_points);
  out << io::wrapped(buf, io::kTerminalWidth, 2, false) << "\n\n";
  // A number, or a dash where there is none (no run finished ok, no failure).
  const auto num = [](double v, int width, int decimals) {
    char b[32];
    if (std::isnan(v)) {
      std::snprintf(b, sizeof b, "%*s", width + 2, "—");  // the dash takes 3 bytes for 1 column
    } else {
      std::snprintf(b, sizeof b, "%*.*f", width, decimals, v);
    }
    return std::string(b);
  };
  // One format per quantity of a grid point's table (the RMS errors, the
  // peaks, the paired differences), set by all its rows: 7 columns each.
  std::optional<io::ColumnFormat> rms_format, peak_format, difference_format;
  const auto dist = [](const Distribution& d, double v, const io::ColumnFormat& format) {
    if (!d.n || std::isnan(v)) return std::string("      —");
    return io::pad(format(v), 7);
  };
  // "100 [69,100]": a share in percent with its interval, 13 columns.
  const auto percent = [](const stats::Interval& i) {
    char b[48];
    if (i.n == 0) return std::string("            —");
    std::snprintf(b, sizeof b, "%4.0f [%.0f,%.0f]", 100 * i.estimate, 100 * i.lo, 100 * i.hi);
    return std::string(13 - std::min<std::size_t>(13, std::strlen(b)), ' ') + b;
  };
  // "[0.119, 0.121]": a median's interval, 17 columns.
  const auto around = [](const Distribution& d, const io::ColumnFormat& format) {
    if (d.n == 0) return std::string("                —");
    return io::pad("[" + format(d.median_lo) + ", " + format(d.median_hi) + "]", 17);
  };
  for (long g = 0; g < info.grid_points; ++g) {
    // The groups of grid point g, in controller order.
    std::vector<const GroupSummary*> here;
    for (const auto& s : groups) {
      if (s.grid == g) here.push_back(&s);
    }
    if (here.empty()) continue;
    std::vector<double> rms_values, peak_values, differences;
    for (const GroupSummary* group : here) {
      for (int j = 0; j < info.dofs; ++j) {
        const auto& rms = group->rms[static_cast<std::size_t>(j)];
        const auto& peak = group->peak[static_cast<std::size_t>(j)];
        if (rms.n) rms_values.insert(rms_values.end(), {rms.median, rms.median_lo, rms.median_hi, rms.p95, rms.worst, rms.cvar90});
        if (peak.n) peak_values.insert(peak_values.end(), {peak.median, peak.p95});
      }
      for (const auto& p : group->against) {
        if (p.pairs) differences.insert(differences.end(), {p.difference.estimate, p.difference.lo, p.difference.hi});
      }
    }
    rms_format.emplace(rms_values, 3, 7);
    peak_format.emplace(peak_values, 3, 7);
    difference_format.emplace(differences, 3, 7);
    const auto& values = here.front()->grid_values;
    if (!info.grid_paths.empty()) {
      out << "grid point " << g << ":";
      for (std::size_t a = 0; a < values.size(); ++a) out << " " << info.grid_paths[a] << "=" << values[a];
      out << "\n";
    }
    // The verdicts, a line per controller; then the errors, a line per
    // controller and joint, so every joint is shown in full at any n.
    out << "                 done/   kept bound   domain    floor diverged   end at\n"
        << "controller        runs  % [95 % CI]   exit %      (%)      (%)  med (s)\n";
    for (const GroupSummary* group : here) {
      const GroupSummary& s = *group;
      const long valid = s.runs - s.invalid;
      std::snprintf(buf, sizeof buf, "%-16s %3ld/%-3ld", s.controller.c_str(), s.count(sim::EndReason::completed), valid);
      out << buf << percent(s.kept_interval)
          << num(100 * share(s.count(sim::EndReason::law_domain_exit), valid), 9, 1)
          << num(100 * share(s.count(sim::EndReason::step_floor), valid), 9, 1)
          << num(100 * share(s.count(sim::EndReason::diverged), valid), 9, 1) << num(s.end_t_median, 9, 2) << "\n";
    }
    out << "\n                       ------------------- RMS e (deg) ------------------   - peak e (deg) -  peak τ\n"
        << "controller       joint   median   [95 % CI]           p95   worst  CVaR90   median     p95  median\n";
    for (const GroupSummary* group : here) {
      const GroupSummary& s = *group;
      for (int j = 0; j < info.dofs; ++j) {
        const auto& rms = s.rms[static_cast<std::size_t>(j)];
        const auto& peak = s.peak[static_cast<std::size_t>(j)];
        const auto& tau = s.peak_tau[static_cast<std::size_t>(j)];
        std::snprintf(buf, sizeof buf, "%-16s %5d ", j == 0 ? s.controller.c_str() : "", j + 1);
        out << buf << dist(rms, rms.median, *rms_format) << " " << around(rms, *rms_format) << " "
            << dist(rms, rms.p95, *rms_format) << " " << dist(rms, rms.worst, *rms_format) << " "
            << dist(rms, rms.cvar90, *rms_format) << "  " << dist(peak, peak.median, *peak_format) << " "
            << dist(peak, peak.p95, *peak_format) << " " << num(tau.n ? tau.median : NAN, 7, 1) << "\n";
      }
    }
    // Each law against the reference, paired by run, joint by joint.
    if (info.controllers.size() > 1) {
      out << "against " << info.reference_law()
          << ", paired by run: RMS e (deg) median difference [95 % CI], runs where lower, Wilcoxon p\n";
    }
    for (const GroupSummary* s : here) {
      for (std::size_t j = 0; j < s->against.size(); ++j) {
        const stats::PairedComparison& p = s->against[j];
        const char* name = j == 0 ? s->controller.c_str() : "";
        if (p.pairs == 0) {
          std::snprintf(buf, sizeof buf, "  %-16s %5zu  no run both completed\n", name, j + 1);
        } else {
          const io::ColumnFormat& f = *difference_format;
          const auto signed_text = [&](double v) { return (v > 0 ? "+" : "") + f(v); };
          const std::string interval = "[" + signed_text(p.difference.lo) + ", " + signed_text(p.difference.hi) + "]";
          std::snprintf(buf, sizeof buf, "  %-16s %5zu  %8s %20s  %ld/%ld  p %.2g\n", name, j + 1,
                        signed_text(p.difference.estimate).c_str(), interval.c_str(), p.wins, p.pairs, p.test.p);
        }
        out << buf;
      }
    }
    out << "\n";
  }
  long invalid = 0, infeasible = 0;
  for (const auto& s : groups) {
    invalid += s.invalid;
    infeasible += s.count(sim::EndReason::infeasible);
  }
  if (invalid) {
    out << invalid << " row(s) invalid: the drawn scenario failed validation, or the law raised an error (see runs.csv, "
                      "column message)\n";
  }
  if (infeasible) {
    out << infeasible << " row(s) infeasible: the start broke a law's precondition, not run (see runs.csv, column message)\n";
  }
}

}  // namespace elbench::sweep
