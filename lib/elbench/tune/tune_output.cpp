#include "elbench/tune/tune_output.hpp"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "elbench/stats/intervals.hpp"

namespace elbench::tune {
namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

/// Three significant digits: gains span decades.
std::string gain_text(double v) {
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}

std::vector<double> feasible(const DrawScores& s) {
  std::vector<double> out;
  for (const double c : s.costs) {
    if (std::isfinite(c)) out.push_back(c);
  }
  return out;
}

std::string test_cell(const DrawScores& s) {
  const auto f = feasible(s);
  const stats::Interval m = stats::bootstrap_median(f);
  return std::to_string(f.size()) + "/" + std::to_string(s.costs.size()) + "  " +
         (m.n ? fixed(m.estimate, 3) + " [" + fixed(m.lo, 3) + ", " + fixed(m.hi, 3) + "]" : std::string("—"));
}

nlohmann::json scores_json(const DrawScores& s) {
  const auto f = feasible(s);
  const stats::Interval m = stats::bootstrap_median(f);
  nlohmann::json costs = nlohmann::json::array();
  for (const double c : s.costs) costs.push_back(std::isfinite(c) ? nlohmann::json(c) : nlohmann::json(nullptr));
  return {{"feasible", f.size()},
          {"draws", s.costs.size()},
          {"median_rms_e_deg", m.n ? nlohmann::json(m.estimate) : nlohmann::json(nullptr)},
          {"median_interval_95", m.n ? nlohmann::json::array({m.lo, m.hi}) : nlohmann::json(nullptr)},
          {"worst_joint_rms_e_deg", costs}};
}

}  // namespace

void print_tune_table(std::ostream& out, const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  out << info.scenario << ": every law tuned with " << info.budget << " simulations (" << info.train_draws
      << " training draws, seed " << info.train_seed << "), scored on " << info.test_draws
      << " test draws (seed " << info.test_seed << ")\n"
      << "objective: CVaR_" << info.cvar_level
      << " over the draws of the worst joint's RMS e (deg); an infeasible draw (bound left, run stopped"
      << (info.torque_budget ? ", p99 |tau| over budget" : "") << ") costs 1e6 to 2e6 by how far\n"
      << "test: feasible draws and the median worst-joint RMS e (deg) [95 % bootstrap]\n\n";
  out << std::left << std::setw(16) << "law" << std::setw(48) << "gains: default -> tuned" << std::setw(24)
      << "train objective" << std::setw(32) << "test, default" << "test, tuned\n";
  for (const LawTuning& t : tunings) {
    std::string gains;
    for (std::size_t i = 0; i < t.space.size(); ++i) {
      gains += (i ? ", " : "") + t.space[i].key + " " + gain_text(t.default_gains[i]) + "->" + gain_text(t.tuned_gains[i]);
    }
    out << std::setw(16) << t.law << std::setw(48) << gains << std::setw(24)
        << (gain_text(t.train_default) + " -> " + gain_text(t.train_tuned)) << std::setw(32) << test_cell(t.test_default)
        << test_cell(t.test_tuned) << "\n";
  }
}

std::string tune_summary_json(const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  nlohmann::json laws = nlohmann::json::array();
  for (const LawTuning& t : tunings) {
    nlohmann::json gains = nlohmann::json::array();
    for (std::size_t i = 0; i < t.space.size(); ++i) {
      const auto& g = t.space[i];
      gains.push_back({{"key", g.key}, {"default", t.default_gains[i]}, {"tuned", t.tuned_gains[i]}, {"low", g.low},
                       {"high", g.high}, {"scale", g.log ? "log" : "linear"}, {"per_joint", g.per_joint}});
    }
    laws.push_back({{"name", t.law},
                    {"type", t.type},
                    {"gains", gains},
                    {"evaluations", t.evaluations.size()},
                    {"simulations", t.simulations},
                    {"train_objective", {{"default", t.train_default}, {"tuned", t.train_tuned}}},
                    {"test", {{"default", scores_json(t.test_default)}, {"tuned", scores_json(t.test_tuned)}}}});
  }
  const nlohmann::json j = {{"scenario", info.scenario},
                            {"command", info.command},
                            {"budget_simulations", info.budget},
                            {"train", {{"draws", info.train_draws}, {"seed", info.train_seed}}},
                            {"test", {{"draws", info.test_draws}, {"seed", info.test_seed}}},
                            {"seed", info.seed},
                            {"cvar_level", info.cvar_level},
                            {"torque_budget", info.torque_budget},
                            {"laws", laws}};
  return j.dump(2) + "\n";
}

std::string tuned_sets_text(const TuneInfo& info, const std::vector<LawTuning>& tunings, int dofs) {
  std::string out = "# " + info.command + "\n";
  for (const LawTuning& t : tunings) {
    for (const std::string& s : gain_sets(t.law, t.space, t.tuned_gains, dofs)) out += s + "\n";
  }
  return out;
}

}  // namespace elbench::tune
