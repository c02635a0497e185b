#include "elbench/tune/transfer_output.hpp"

#include "elbench/base/exact_text.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/io/text_rows.hpp"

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
    const long draws = static_cast<long>(s.costs.size());
    return (v < floor ? format(v) : std::string("infeasible")) + " (" + std::to_string(draws - s.infeasible) + "/" +
           std::to_string(draws) + " feasible)";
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
  io::print_text_rows(out, rows);
}

nlohmann::json transfer_json(const LawTuning& t, const std::string& objective) {
  if (!t.transfer) return nullptr;
  nlohmann::json j = scores_json(*t.transfer, objective);
  j["setting"] = "as written";
  j["test_objective"] = t.transfer_objective;
  return j;
}

}  // namespace elbench::tune
