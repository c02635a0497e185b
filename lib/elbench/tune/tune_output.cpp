#include "elbench/tune/tune_output.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "elbench/experiment/inputs.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/stats/intervals.hpp"

namespace elbench::tune {
namespace {

/// Three decimals, or three significant digits below 0.01 (a tuned error
/// of 1e-4° printed "0.000" before).
std::string fixed(double v, int digits) { return std::isfinite(v) ? io::figure(v, digits) : "—"; }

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

nlohmann::json budget_json(const std::optional<Vector>& budget) {
  if (!budget) return nullptr;
  return std::vector<double>(budget->data(), budget->data() + budget->size());
}

std::string global_name(GlobalSearch g) { return g == GlobalSearch::crs2 ? "crs2" : "esch"; }

}  // namespace

TuneInfo tune_info(const tune::TunePlan& plan, const std::string& command, long budget, std::uint64_t seed) {
  TuneInfo info;
  info.scenario = plan.train().name();
  info.command = command;
  info.budget = budget;
  info.train_draws = plan.train().runs();
  info.test_draws = plan.test().runs();
  info.train_seed = plan.train().seed();
  info.test_seed = plan.test().seed();
  info.seed = seed;
  info.cvar_level = plan.cvar_level();
  info.torque_p99 = plan.torque_p99();
  info.torque_rms = plan.torque_rms();
  info.global_search = plan.global_search();
  return info;
}

std::string tune_fingerprint(const std::string& inputs_identity, long budget, std::uint64_t seed) {
  return experiment::identity_of(inputs_identity, "tune", "budget " + std::to_string(budget) + ", seed " + std::to_string(seed));
}

void write_tune_outputs(const std::string& dir, const TuneInfo& info, const std::vector<LawTuning>& tunings, int dofs) {
  const std::filesystem::path d(dir);
  io::write_file_atomically(d / "tuned_sets.txt", tuned_sets_text(info, tunings, dofs));
  io::write_file_atomically(d / "summary.json", tune_summary_json(info, tunings));
}

void print_tune_table(std::ostream& out, const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  out << info.scenario << ": every law tuned with " << info.budget << " simulations (" << info.train_draws
      << " training draws, seed " << info.train_seed << "), scored on " << info.test_draws
      << " test draws (seed " << info.test_seed << ")\n"
      << "objective: CVaR_" << info.cvar_level
      << " over the draws of the worst joint's RMS e (deg); an infeasible draw (bound left, run stopped"
      << (info.torque_p99 ? ", p99 |tau| over budget" : "") << (info.torque_rms ? ", RMS |tau| over budget" : "")
      << ") costs 1e6 to 2e6 by how far; search: " << global_name(info.global_search) << ", then local\n"
      << "test: feasible draws and the median worst-joint RMS e (deg) [95 % bootstrap]\n\n";
  // Columns as wide as their widest cell and two spaces apart: a long
  // gain list (three gains of 1e-6 precision) ran into the objective.
  std::vector<std::vector<std::string>> rows{
      {"law", "gains: default -> tuned", "train objective", "test, default", "test, tuned"}};
  for (const LawTuning& t : tunings) {
    std::string gains;
    for (std::size_t i = 0; i < t.space.size(); ++i) {
      gains += (i ? ", " : "") + t.space[i].key + " " + gain_text(t.default_gains[i]) + "->" + gain_text(t.tuned_gains[i]);
    }
    rows.push_back({t.law, gains, gain_text(t.train_default) + " -> " + gain_text(t.train_tuned), test_cell(t.test_default),
                    test_cell(t.test_tuned)});
  }
  std::vector<int> widths(rows.front().size(), 0);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], io::width(row[c]));
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += c + 1 < row.size() ? io::pad(row[c], widths[c] + 2, false) : row[c];
    }
    out << line << "\n";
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
                            {"torque_p99", budget_json(info.torque_p99)},
                            {"torque_rms", budget_json(info.torque_rms)},
                            {"global_search", global_name(info.global_search)},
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
