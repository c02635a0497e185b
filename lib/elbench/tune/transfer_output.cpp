#include "elbench/tune/transfer_output.hpp"

#include <cmath>

#include "elbench/base/exact_text.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/stats/intervals.hpp"

namespace elbench::tune {
namespace {

/// The kept search's test objective: its gains are the law's tuned gains.
double kept_objective(const LawTuning& t) { return t.searches[t.median_search].test_objective; }

}  // namespace

void print_transfer_section(std::ostream& out, const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  if (info.conditions.empty()) return;
  const double floor = penalised_floor(info.cvar_level, info.test_draws);
  std::vector<double> values;
  for (const LawTuning& t : tunings) {
    for (const double v : {kept_objective(t), t.transfer_objective}) {
      if (v < floor) values.push_back(v);
    }
  }
  const io::ColumnFormat format(values, 3, 10);
  const auto cell = [&](double v, const DrawScores& s) {
    long feasible = 0;
    for (const double c : s.costs) feasible += std::isfinite(c) ? 1 : 0;
    return (v < floor ? format(v) : std::string("infeasible")) + " (" + std::to_string(feasible) + "/" +
           std::to_string(s.costs.size()) + " feasible)";
  };
  out << "\n"
      << io::wrapped("transfer: each law's tuned gains on the test draws under the conditions it was tuned in and "
                     "as the scenario is written (without tune.conditions): CVaR_" + exact_text(info.cvar_level) +
                         " over the draws of the worst joint's " + info.objective,
                     io::kTerminalWidth, 2, false)
      << "\n";
  std::vector<std::vector<std::string>> rows{{"law", "under the conditions", "as written"}};
  for (const LawTuning& t : tunings) {
    if (!t.transfer) continue;
    rows.push_back({t.law, cell(kept_objective(t), t.test_tuned), cell(t.transfer_objective, *t.transfer)});
  }
  std::vector<int> widths(3, 0);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], io::width(row[c]));
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) line += io::pad(row[c], widths[c] + 2, false);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << "\n";
  }
}

nlohmann::json transfer_json(const LawTuning& t, const std::string& objective) {
  if (!t.transfer) return nullptr;
  nlohmann::json costs = nlohmann::json::array();
  std::vector<double> feasible;
  for (const double c : t.transfer->costs) {
    costs.push_back(std::isfinite(c) ? nlohmann::json(c) : nlohmann::json(nullptr));
    if (std::isfinite(c)) feasible.push_back(c);
  }
  const stats::Interval m = stats::median_interval(feasible);
  return {{"setting", "as written"},
          {"test_objective", t.transfer_objective},
          {"feasible", feasible.size()},
          {"draws", t.transfer->costs.size()},
          {"median_" + objective, m.n ? nlohmann::json(m.estimate) : nlohmann::json(nullptr)},
          {"median_interval_95", m.n ? nlohmann::json::array({m.lo, m.hi}) : nlohmann::json(nullptr)},
          {"worst_joint_" + objective, costs},
          {"end", t.transfer->ends}};
}

}  // namespace elbench::tune
