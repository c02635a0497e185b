#include "elbench/tune/tune_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "elbench/experiment/inputs.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/io/text_rows.hpp"
#include "elbench/stats/intervals.hpp"
#include "elbench/stats/tuned_ranking.hpp"
#include "elbench/tune/transfer_output.hpp"

namespace elbench::tune {
namespace {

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

/// An objective at or above the penalised floor holds an infeasible draw's
/// penalty: said so, not as a number (summary.json keeps it).
std::string objective_text(double v, double floor, const io::ColumnFormat& format) {
  return v >= floor ? "infeasible" : format(v);
}

std::string test_cell(const DrawScores& s, const io::ColumnFormat& format) {
  const auto f = feasible(s);
  const stats::Interval m = stats::median_interval(f);
  return std::to_string(f.size()) + "/" + std::to_string(s.costs.size()) + "  " +
         (m.n ? format(m.estimate) + " [" + format(m.lo) + ", " + format(m.hi) + "]" : std::string("—"));
}

/// A law's test objectives over its searches: the median with its exact
/// order-statistic interval over seeds, and the least and largest.
struct OverSeeds {
  stats::Interval median;
  double min = 0.0, max = 0.0;
};

OverSeeds over_seeds(const LawTuning& t) {
  std::vector<double> v;
  for (const SeedSearch& s : t.searches) v.push_back(s.test_objective);
  return {stats::median_interval(v), *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
}

/// One format for the training objectives of every law, one for every test figure.
io::ColumnFormat train_format(const std::vector<LawTuning>& tunings, double floor) {
  std::vector<double> values;
  for (const LawTuning& t : tunings) {
    for (const double v : {t.train_default, t.train_tuned}) {
      if (v < floor) values.push_back(v);
    }
  }
  return io::ColumnFormat(values, 3, 10);
}

io::ColumnFormat test_format(const std::vector<LawTuning>& tunings) {
  std::vector<double> values;
  for (const LawTuning& t : tunings) {
    for (const DrawScores* s : {&t.test_default, &t.test_tuned}) {
      const stats::Interval m = stats::median_interval(feasible(*s));
      if (m.n) values.insert(values.end(), {m.estimate, m.lo, m.hi});
    }
  }
  return io::ColumnFormat(values, 3, 10);
}

}  // namespace

nlohmann::json scores_json(const DrawScores& s, const std::string& objective) {
  const auto f = feasible(s);
  const stats::Interval m = stats::median_interval(f);
  nlohmann::json costs = nlohmann::json::array();
  for (const double c : s.costs) costs.push_back(std::isfinite(c) ? nlohmann::json(c) : nlohmann::json(nullptr));
  return {{"feasible", f.size()},
          {"draws", s.costs.size()},
          {"median_" + objective, m.n ? nlohmann::json(m.estimate) : nlohmann::json(nullptr)},
          {"median_interval_95", m.n ? nlohmann::json::array({m.lo, m.hi}) : nlohmann::json(nullptr)},
          {"worst_joint_" + objective, costs},
          {"end", s.ends},
          {"end_t", s.end_t},
          {"turned_stiff", s.stiff}};
}

namespace {

nlohmann::json budget_json(const std::optional<Vector>& budget) {
  if (!budget) return nullptr;
  return std::vector<double>(budget->data(), budget->data() + budget->size());
}


/// Every search of a law: its seed, tuned gains, best training objective,
/// and its gains on the test draws (objective and figures).
nlohmann::json searches_json(const LawTuning& t, const std::string& objective) {
  nlohmann::json out = nlohmann::json::array();
  for (const SeedSearch& s : t.searches) {
    out.push_back({{"seed", s.seed},
                   {"tuned", s.tuned_gains},
                   {"evaluations", s.evaluations.size()},
                   {"train_objective", s.train_tuned},
                   {"test_objective", s.test_objective},
                   {"test", scores_json(s.test_tuned, objective)}});
  }
  return out;
}

nlohmann::json over_seeds_json(const LawTuning& t) {
  const OverSeeds o = over_seeds(t);
  return {{"searches", t.searches.size()},
          {"median_test_objective", o.median.estimate},
          {"interval_95", {o.median.lo, o.median.hi}},
          {"interval_coverage", stats::median_coverage(static_cast<long>(t.searches.size()))},
          {"min", o.min},
          {"max", o.max}};
}

}  // namespace

std::optional<stats::TunedRanking> ranking_of(const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  if (info.seeds < 2 || tunings.size() < 2) return std::nullopt;
  std::vector<stats::SearchTerms> laws;
  for (const LawTuning& t : tunings) {
    stats::SearchTerms terms;
    for (const SeedSearch& s : t.searches) terms.push_back(s.test_tuned.objective_terms);
    laws.push_back(std::move(terms));
  }
  return stats::rank_tuned_laws(laws, info.cvar_level);
}

namespace {

nlohmann::json interval_json(const stats::Interval& i) {
  return {{"estimate", i.estimate}, {"interval_95", {i.lo, i.hi}}};
}

nlohmann::json ranking_json(const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  const auto r = ranking_of(info, tunings);
  if (!r) return nullptr;
  nlohmann::json laws = nlohmann::json::array(), ranks = nlohmann::json::array(), p = nlohmann::json::array();
  for (std::size_t a = 0; a < tunings.size(); ++a) {
    laws.push_back(tunings[a].law);
    ranks.push_back(interval_json(r->rank[a]));
    nlohmann::json row = nlohmann::json::array();
    for (std::size_t b = 0; b < tunings.size(); ++b) row.push_back(interval_json(r->improvement[a][b]));
    p.push_back(row);
  }
  return {{"laws", laws}, {"rank", ranks}, {"probability_of_improvement", p}};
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
  info.objective = plan.objective().key();
  info.seeds = plan.seeds();
  info.torque_p99 = plan.torque_p99();
  info.torque_rms = plan.torque_rms();
  info.global_search = plan.global_search();
  info.prune = plan.prune();
  info.conditions = plan.conditions();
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

namespace {

/// After the table: each law's rank over its searches and the test draws
/// with its interval, and P(row's tune beats column's), starred where its
/// interval leaves out 0.5 (one law's tunes better than the other's).
void print_ranking_section(std::ostream& out, const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  const auto r = ranking_of(info, tunings);
  if (!r) return;
  out << "\n"
      << io::wrapped("ranking over " + std::to_string(info.seeds) + " searches per law and the test draws (bootstrap, "
                     "95 %): rank [interval], and P(the row's tune scores below the column's), * where its interval "
                     "(an expanded percentile, for few searches) leaves out 0.5",
                     io::kTerminalWidth, 2, false)
      << "\n";
  std::vector<std::vector<std::string>> rows{{"law", "rank [95 %]"}};
  for (std::size_t b = 0; b < tunings.size(); ++b) rows.front().push_back(std::to_string(b + 1));
  const auto f = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", v);
    return std::string(text);
  };
  for (std::size_t a = 0; a < tunings.size(); ++a) {
    std::vector<std::string> row{std::to_string(a + 1) + " " + tunings[a].law,
                                 f(r->rank[a].estimate) + " [" + f(r->rank[a].lo) + ", " + f(r->rank[a].hi) + "]"};
    for (std::size_t b = 0; b < tunings.size(); ++b) {
      const stats::Interval& p = r->improvement[a][b];
      row.push_back(a == b ? "-" : f(p.estimate) + (p.lo > 0.5 || p.hi < 0.5 ? "*" : ""));
    }
    rows.push_back(std::move(row));
  }
  std::vector<std::size_t> columns(rows.front().size());
  for (std::size_t c = 0; c < columns.size(); ++c) columns[c] = c;
  io::print_text_rows(out, rows, columns);
}

/// The laws whose budget held no global stage (search.hpp: too few
/// candidates for a population and as many trials), said after the search.
std::string local_only_text(const std::vector<LawTuning>& tunings) {
  std::string laws;
  for (const LawTuning& t : tunings) {
    const bool global = std::any_of(t.evaluations.begin(), t.evaluations.end(),
                                    [](const Evaluation& e) { return e.stage == "global"; });
    if (!global) laws += (laws.empty() ? "" : ", ") + t.law;
  }
  return laws.empty() ? "" : " (" + laws + ": no global stage, too few candidates for a population and as many trials)";
}

/// The header and a row per law: gains, training objective, test scores
/// (and over searches), in sections where wider than the terminal.
void print_law_rows(std::ostream& out, const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  std::ostringstream head;
  head << info.scenario << ": every law tuned with " << info.budget << " simulations (" << info.train_draws
       << " training draws, seed " << info.train_seed << "), scored on " << info.test_draws << " test draws (seed "
       << info.test_seed << ")\nobjective: CVaR_" << info.cvar_level
       << " over the draws of the worst joint's " << info.objective << "; an infeasible draw (bound left, run stopped"
       << (info.torque_p99 ? ", p99 |tau| over budget" : "") << (info.torque_rms ? ", RMS |tau| over budget" : "")
       << ") costs 1e6 to 2e6 by how far (\"infeasible\" below; summary.json has each value); search: "
       << global_name(info.global_search) << ", then local" << local_only_text(tunings)
       << (info.prune == Prune::race ? ", racing (a candidate's runs end once it cannot matter to the search)" : "")
       << "\n"
       << "test: feasible draws and the median worst joint's " << info.objective << " [95 % order-statistic interval]";
  if (!info.conditions.empty()) {
    head << "\nevery run under tune.conditions, over the scenario's own:";
    for (std::size_t i = 0; i < info.conditions.size(); ++i) head << (i ? ", " : " ") << info.conditions[i];
  }
  out << io::wrapped(head.str(), io::kTerminalWidth, 2, false) << "\n\n";
  std::vector<std::vector<std::string>> rows{
      {"law", "gains: default -> tuned", "train objective", "test, default", "test, tuned"}};
  const double floor = penalised_floor(info.cvar_level, info.train_draws);
  const io::ColumnFormat train = train_format(tunings, floor), test = test_format(tunings);
  // Over seeds: each search's objective on the test draws, its own floor (the test draws' count).
  const double test_floor = penalised_floor(info.cvar_level, info.test_draws);
  std::vector<double> seed_values;
  for (const LawTuning& t : tunings) {
    for (const SeedSearch& s : t.searches) {
      if (s.test_objective < test_floor) seed_values.push_back(s.test_objective);
    }
  }
  const io::ColumnFormat seed_format(seed_values, 3, 10);
  const bool seeded = info.seeds > 1;
  if (seeded) {
    // Below 6 searches no order-statistic interval reaches 95 %: its own coverage is said.
    char seeds_head[96];
    std::snprintf(seeds_head, sizeof seeds_head, "test objective over %ld seeds: median [%.3g %%] (min-max)",
                  info.seeds, 100.0 * stats::median_coverage(info.seeds));
    rows.front().push_back(seeds_head);
  }
  for (const LawTuning& t : tunings) {
    std::string gains;
    for (std::size_t i = 0; i < t.space.size(); ++i) {
      gains += (i ? ", " : "") + t.space[i].key + " " + gain_text(t.default_gains[i]) + "->" + gain_text(t.tuned_gains[i]);
    }
    rows.push_back({t.law, gains, objective_text(t.train_default, floor, train) + " -> " + objective_text(t.train_tuned, floor, train),
                    test_cell(t.test_default, test), test_cell(t.test_tuned, test)});
    if (seeded) {
      const OverSeeds o = over_seeds(t);
      const auto text = [&](double v) { return objective_text(v, test_floor, seed_format); };
      rows.back().push_back(text(o.median.estimate) + " [" + text(o.median.lo) + ", " + text(o.median.hi) + "] (" +
                            text(o.min) + "-" + text(o.max) + ")");
    }
  }
  std::vector<std::size_t> all{0, 1, 2, 3, 4}, scores{0, 2, 3, 4};
  if (seeded) all.push_back(5), scores.push_back(5);
  if (io::text_rows_width(rows, all) <= io::kTerminalWidth) {
    io::print_text_rows(out, rows, all);
    return;
  }
  // Too wide for the terminal: the gains first, wrapped in their column, then the scores.
  io::print_text_rows(out, rows, {0, 1});
  out << "\n";
  if (seeded && io::text_rows_width(rows, scores) > io::kTerminalWidth) {  // then the seeds apart too
    scores.pop_back();
    io::print_text_rows(out, rows, scores);
    out << "\n";
    io::print_text_rows(out, rows, {0, 5});
    return;
  }
  io::print_text_rows(out, rows, scores);
}

}  // namespace

/// The laws whose tuned loop turned stiff on test draws, flagged: gains a
/// real (sampled) controller could not run as they ran here.
void print_stiff_note(std::ostream& out, const std::vector<LawTuning>& tunings) {
  std::string laws;
  for (const LawTuning& t : tunings) {
    if (t.test_tuned.stiff == 0) continue;
    laws += (laws.empty() ? "" : ", ") + t.law + " (" + std::to_string(t.test_tuned.stiff) + "/" +
            std::to_string(t.test_tuned.costs.size()) + ")";
  }
  if (laws.empty()) return;
  out << "\n"
      << io::wrapped("stiff: the tuned loops of " + laws +
                         " turned stiff on the test draws (explicit steps under 0.5 ms): dynamics faster than a "
                         "1 kHz digital controller could act on; gains tuned under sampled control are gains one "
                         "can run (docs/tuning.md)",
                     io::kTerminalWidth, 2, false)
      << "\n";
}

void print_tune_table(std::ostream& out, const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  print_law_rows(out, info, tunings);
  print_stiff_note(out, tunings);
  print_ranking_section(out, info, tunings);
  print_transfer_section(out, info, tunings);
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
                    {"pruned", t.pruned},
                    {"train_objective", {{"default", t.train_default}, {"tuned", t.train_tuned}}},
                    {"test", {{"default", scores_json(t.test_default, info.objective)},
                              {"tuned", scores_json(t.test_tuned, info.objective)}}},
                    {"searches", searches_json(t, info.objective)},
                    {"kept_search", t.median_search},
                    {"over_seeds", over_seeds_json(t)},
                    {"transfer", transfer_json(t, info.objective)}});
  }
  const nlohmann::json j = {{"scenario", info.scenario},
                            {"command", info.command},
                            {"budget_simulations", info.budget},
                            {"train", {{"draws", info.train_draws}, {"seed", info.train_seed}}},
                            {"test", {{"draws", info.test_draws}, {"seed", info.test_seed}}},
                            {"seed", info.seed},
                            {"seeds", info.seeds},
                            {"objective", info.objective},
                            {"cvar_level", info.cvar_level},
                            {"torque_p99", budget_json(info.torque_p99)},
                            {"torque_rms", budget_json(info.torque_rms)},
                            {"global_search", global_name(info.global_search)},
                            {"prune", info.prune == Prune::race ? "race" : "none"},
                            {"conditions", info.conditions},
                            {"laws", laws},
                            {"ranking", ranking_json(info, tunings)}};
  return j.dump(2) + "\n";
}

std::string tuned_sets_text(const TuneInfo& info, const std::vector<LawTuning>& tunings, int dofs) {
  std::string out = "# " + info.command + "\n";
  for (const LawTuning& t : tunings) {
    for (const std::string& s : gain_sets(t.law, t.space, t.tuned_gains, dofs)) out += s + "\n";
  }
  return out;
}

std::string work_text(const std::vector<LawTuning>& tunings, const TunePlan& plan) {
  const double duration = plan.train().scenario(0, 0).simulation.duration;
  double simulated = 0.0, whole = 0.0;
  long evaluations = 0, pruned = 0, replayed = 0;
  for (const LawTuning& t : tunings) {
    simulated += t.simulated_s;
    for (const SeedSearch& s : t.searches) evaluations += static_cast<long>(s.evaluations.size());
    pruned += t.pruned;
    replayed += t.replayed;
    // Every training run, and the test runs: each search's tuned gains and the defaults.
    whole += duration * static_cast<double>(t.simulations + plan.test().runs() * (static_cast<long>(t.searches.size()) + 1));
  }
  std::ostringstream out;
  out << "work: " << std::llround(simulated) << " simulated s run, " << std::llround(100.0 * simulated / whole)
      << " % of every run to its end (" << std::llround(whole) << " s); the race pruned " << pruned << " of "
      << evaluations << " evaluations";
  if (replayed > 0) out << "; " << replayed << " replayed from the journals";
  return out.str();
}

}  // namespace elbench::tune
