#include "elbench/tune/tune_study.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "elbench/base/exact_text.hpp"
#include "elbench/experiment/run_cells.hpp"
#include "elbench/base/read_file.hpp"
#include "elbench/base/units.hpp"
#include "elbench/experiment/inputs.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/sim/dopri5.hpp"
#include "elbench/stats/cvar.hpp"
#include "elbench/study/run_study.hpp"

namespace elbench::tune {
namespace {

constexpr double kInfeasiblePenalty = 1e6;

/// A journal row's check: what binds it to its journal's fingerprint (a
/// row edited, or copied from another law's or tune's journal, no longer
/// matches). It catches damage and mix-ups, not forgery: anyone can
/// recompute it, so a journal is trusted only as far as its folder is.
std::string row_check(const std::string& fingerprint, const std::string& row) {
  return io::sha256_hex(fingerprint + '\n' + row).substr(0, 16);
}

/// The journal of one law: a fingerprint line, a header, one row per
/// evaluation, each ending in its check.
std::string journal_text(const std::string& fingerprint, const std::vector<control::TunableGain>& space,
                         const std::vector<double>& start_gains, const std::vector<Evaluation>& evaluations) {
  std::ostringstream out;
  out << "# elbench tune journal " << fingerprint << "\n" << "evaluation,stage,cost,pruned";
  for (const auto& g : space) out << ",unit_" << g.key;
  for (const auto& g : space) out << "," << g.key;
  out << ",check\n";
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    const Evaluation& e = evaluations[i];
    std::ostringstream row;
    row << i << "," << e.stage << "," << exact_text(e.cost) << "," << (e.pruned ? 1 : 0);
    for (const double u : e.unit) row << "," << exact_text(u);
    for (const double g : i == 0 ? start_gains : to_gains(space, e.unit)) row << "," << exact_text(g);
    out << row.str() << "," << row_check(fingerprint, row.str()) << "\n";
  }
  return out.str();
}

/// The evaluations of a journal written by the same tune of the same law;
/// empty when there is none. Throws std::runtime_error, naming the file and
/// the line, for a journal of another tune or law, or a row that does not
/// match its check (edited, damaged, or another journal's).
std::vector<Evaluation> read_journal(const std::filesystem::path& path, const std::string& fingerprint,
                                     std::size_t dimensions) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return {};
  std::istringstream in(read_regular_file(path));  // a FIFO is refused, not waited on
  std::string line;
  std::getline(in, line);
  if (line != "# elbench tune journal " + fingerprint) {
    throw std::runtime_error(path.string() + ": a journal of another tune or law (scenario, plant file, --set, "
                             "--budget, --seed, the law or the elbench build differ); remove it or choose another --out");
  }
  std::getline(in, line);  // the header
  std::vector<Evaluation> out;
  for (long number = 3; std::getline(in, line); ++number) {
    const std::string where = path.string() + ":" + std::to_string(number);
    const auto comma = line.rfind(',');
    if (comma == std::string::npos || row_check(fingerprint, line.substr(0, comma)) != line.substr(comma + 1)) {
      throw std::runtime_error(where + ": evaluation " + std::to_string(out.size()) +
                               " does not match its check (edited, damaged, or another journal's row); "
                               "remove the journal to tune afresh");
    }
    std::vector<std::string> f;
    std::istringstream row(line.substr(0, comma));
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    if (f.size() != 4 + 2 * dimensions || f[0] != std::to_string(out.size()) || (f[3] != "0" && f[3] != "1")) {
      throw std::runtime_error(where + ": a malformed row: " + line);
    }
    Evaluation e;
    e.stage = f[1];
    try {
      e.cost = std::stod(f[2]);  // "inf" reads back
      e.pruned = f[3] == "1";
      for (std::size_t k = 0; k < dimensions; ++k) e.unit.push_back(std::stod(f[4 + k]));
    } catch (const std::exception&) {
      throw std::runtime_error(where + ": a malformed row: " + line);
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace

double objective(const DrawScores& scores, double alpha) { return stats::cvar(scores.objective_terms, alpha); }

namespace {

/// A run's loop turned stiff: integrator auto handed it to BDF, or a
/// dopri5 run's mean step is under the same 1/2000 s.
bool turned_stiff(const study::ControllerRun& run) {
  const sim::RunResult& r = run.result;
  if (std::isfinite(r.stiff_at)) return true;
  return run.integrator == "dopri5" && r.accepted_steps > 0 &&
         r.end.t / static_cast<double>(r.accepted_steps) < 1.0 / sim::StiffnessRule{}.steps_per_second;
}

/// The least weight CVaR_α of `draws` values gives its worst one: the
/// objective is at least this times any one draw's value (all are ≥ 0).
double worst_weight(double alpha, long draws) {
  return std::min(1.0, 1.0 / ((1.0 - alpha) * static_cast<double>(draws)));
}

}  // namespace

double penalised_floor(double alpha, long draws) { return kInfeasiblePenalty * worst_weight(alpha, draws); }

std::vector<std::string> gain_sets(const std::string& law, const std::vector<control::TunableGain>& space,
                                   const std::vector<double>& gains, int dofs) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < space.size(); ++i) {
    std::string value = exact_text(gains[i]);
    if (space[i].per_joint) {
      std::string list = "[";
      for (int j = 0; j < dofs; ++j) list += (j ? "," : "") + value;  // no space: one shell word
      value = list + "]";
    }
    out.push_back("controllers." + law + "." + space[i].key + "=" + value);
  }
  return out;
}

DrawScores score(const tune::TunePlan& plan, const sweep::SweepPlan& draws, const std::string& law,
                 const std::vector<std::string>& sets, unsigned threads, const std::atomic<bool>* cancel,
                 double race_above) {
  const auto n = static_cast<std::size_t>(draws.runs());
  DrawScores out;
  out.costs.assign(n, std::numeric_limits<double>::infinity());
  out.objective_terms.assign(n, 2.0 * kInfeasiblePenalty);
  out.ends.assign(n, "not run");
  out.end_t.assign(n, 0.0);
  // A draw's value decides the race once the objective, at least its
  // weight times it, cannot be below the threshold.
  const double decides = race_above / worst_weight(plan.cvar_level(), draws.runs());
  std::atomic<bool> decided{false};
  std::vector<char> stiff(n, 0);
  // A draw whose bound is left, or whose torque budget is broken, costs by
  // how long it held, whatever follows: the rest of its run is not
  // simulated. Its cost is the full run's, bit for bit (the run is the same
  // up to there).
  experiment::StopRule stop;
  stop.at_violation = true;
  stop.torque_p99 = plan.torque_p99();
  stop.torque_rms = plan.torque_rms();
  if (std::isfinite(race_above)) {
    stop.race = plan.objective();
    stop.race_above = decides;
    stop.decided = &decided;
  }
  experiment::CellLoop loop;
  loop.threads = threads;
  loop.cancel = cancel;
  experiment::run_cells(
      n,
      [&](std::size_t i) {
        if (decided.load()) return std::vector<experiment::Cell>{};  // the race is decided: not run
        std::shared_ptr<scenario::Scenario> s;
        try {
          s = std::make_shared<scenario::Scenario>(draws.scenario(static_cast<long>(i), 0, sets));
        } catch (const scenario::ScenarioError&) {
          out.ends[i] = "refused";  // a refused draw: infeasible for every gain alike
          return std::vector<experiment::Cell>{};
        }
        auto spec = study::select_controllers(*s, {law}).front();
        return std::vector<experiment::Cell>{{std::move(s), std::move(spec), 0, "", stop}};
      },
      [&](std::size_t i, std::size_t, const experiment::Cell& cell, experiment::CellOutcome&& outcome) {
        const scenario::Scenario& s = *cell.scenario;
        const study::ControllerRun& run = outcome.run;
        const sim::RunResult& r = run.result;
        out.end_t[i] = r.end.t;
        out.ends[i] = sim::to_string(r.end.reason);
        stiff[i] = turned_stiff(run);
        if (r.end.reason == sim::EndReason::stopped_by_race) {  // this draw's floor, or another draw, decided it
          decided = true;
          return;
        }
        double excess = 0.0;  // how far from feasible, in [0, 1]
        if (!r.completed() || !r.constraint.kept) {
          const double held = r.constraint.kept ? r.end.t : std::min(r.constraint.violated_at, r.end.t);
          excess = std::clamp(1.0 - held / s.simulation.duration, 0.0, 1.0);
          if (excess == 0.0) excess = 1e-9;  // left at the very end: infeasible still
        } else if (std::isnan(plan.objective().worst_joint(run.metrics))) {
          excess = 1.0;
        } else {
          // The larger relative excess of the two torque budgets.
          double ratio = 0.0;
          if (const auto& limit = plan.torque_p99()) {
            ratio = (run.metrics[metrics::p99_tau].array() / limit->array()).maxCoeff();
          }
          if (const auto& limit = plan.torque_rms()) {
            ratio = std::max(ratio, (run.metrics[metrics::rms_tau].array() / limit->array()).maxCoeff());
          }
          if (ratio > 1.0) excess = std::min(1.0, ratio - 1.0);
        }
        if (excess > 0.0) {
          out.objective_terms[i] = kInfeasiblePenalty * (1.0 + excess);
        } else {
          const double cost = plan.objective().worst_joint(run.metrics);
          if (!(cost < penalised_floor(plan.cvar_level(), draws.runs()))) {
            throw std::runtime_error("tune.objective " + plan.objective().key() + ": a feasible draw's value " +
                                     describe(cost) + " is as large as the penalty of an infeasible one (" +
                                     describe(penalised_floor(plan.cvar_level(), draws.runs())) +
                                     "): a search could not tell them apart; tune by another metric");
          }
          out.costs[i] = out.objective_terms[i] = cost;
        }
        if (out.objective_terms[i] >= decides) decided = true;
      },
      loop);
  // Decided by some draw's own value, whichever ran first: the same for any thread count.
  out.pruned = decided.load();
  for (const double t : out.end_t) out.simulated_s += t;  // a draw not run: 0
  out.stiff = std::count(stiff.begin(), stiff.end(), 1);
  out.infeasible = std::count_if(out.costs.begin(), out.costs.end(), [](double c) { return !std::isfinite(c); });
  return out;
}

long evaluations_for(long budget, long training_draws) { return std::max(1L, budget / training_draws); }

namespace {

/// What one law's searches share: the law, its space and defaults, the
/// tune's plan and options, and how a finished batch of runs is told.
struct LawSearch {
  const tune::TunePlan& plan;
  const TuneOptions& options;
  const scenario::Scenario& base;
  const LawTuning& law;
  std::function<void(long simulations, bool replayed)> done_runs;
};

/// One search of the law's gains from search seed `seed`, journalled in
/// `journal` (replayed from it where it holds this search's evaluations),
/// its best gains scored on the test draws.
SeedSearch run_search(const LawSearch& ls, std::uint64_t seed, const std::filesystem::path& journal,
                      const std::string& fingerprint) {
  const LawTuning& t = ls.law;
  const long train_runs = ls.plan.train().runs();
  SeedSearch out;
  out.seed = seed;
  const std::vector<Evaluation> replay =
      journal.empty() ? std::vector<Evaluation>{} : read_journal(journal, fingerprint, t.space.size());
  std::vector<Evaluation> done;  // this search's evaluations so far, journalled as each finishes
  const auto cost = [&](const std::vector<double>& unit, const std::string& stage, double race_above) {
    const std::size_t k = done.size();
    Evaluation e{unit, 0.0, stage};
    const bool replayed = k < replay.size();
    if (replayed) {
      if (replay[k].unit != unit) {
        throw std::runtime_error(journal.string() + ": evaluation " + std::to_string(k) +
                                 " is not the one this tune asks for; remove the journal or choose another --out");
      }
      e.cost = replay[k].cost;
      e.pruned = replay[k].pruned;
      ++out.replayed;
    } else {
      // The start is the law's own default, exactly (not its round trip through the cube).
      const auto gains = k == 0 ? t.default_gains : to_gains(t.space, unit);
      const auto sets = gain_sets(t.law, t.space, gains, ls.base.dofs());
      const DrawScores scores =
          score(ls.plan, ls.plan.train(), t.law, sets, ls.options.threads, ls.options.cancel, race_above);
      out.simulated_s += scores.simulated_s;
      e.pruned = scores.pruned;
      e.cost = scores.pruned ? race_above : objective(scores, ls.plan.cvar_level());
    }
    done.push_back(e);
    if (!journal.empty() && k >= replay.size()) {
      io::write_file_atomically(journal, journal_text(fingerprint, t.space, t.default_gains, done));
    }
    ls.done_runs(train_runs, replayed);
    return Answer{e.cost, e.pruned};
  };
  const long evaluations = evaluations_for(ls.options.budget, train_runs);
  out.evaluations = search(to_unit(t.space, t.default_gains), evaluations, seed, ls.plan.global_search(), cost,
                           ls.plan.prune());
  const std::size_t best_index = best_of(out.evaluations);
  // The start is the default exactly, as it was run (not its round trip through the cube).
  out.tuned_gains = best_index == 0 ? t.default_gains : to_gains(t.space, out.evaluations[best_index].unit);
  out.train_tuned = out.evaluations[best_index].cost;
  out.test_tuned = score(ls.plan, ls.plan.test(), t.law, gain_sets(t.law, t.space, out.tuned_gains, ls.base.dofs()),
                         ls.options.threads, ls.options.cancel);
  out.test_objective = objective(out.test_tuned, ls.plan.cvar_level());
  out.simulated_s += out.test_tuned.simulated_s;
  ls.done_runs(ls.plan.test().runs(), false);
  return out;
}

/// The search whose gains a law keeps: the median by test objective, the
/// lower one of an even count, ties to the earlier seed.
std::size_t median_search(const std::vector<SeedSearch>& searches) {
  std::vector<std::size_t> order(searches.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return searches[a].test_objective < searches[b].test_objective;
  });
  return order[(order.size() - 1) / 2];
}

/// The laws a tune tunes: those named, else every law of the scenario with tunable gains.
std::vector<std::string> laws_to_tune(const scenario::Scenario& base, const TuneOptions& options) {
  std::vector<std::string> laws = options.only;
  if (laws.empty()) {
    for (const auto& c : base.controllers) {
      if (!control::controller_types().find(c.type)->tunable.empty()) laws.push_back(c.name);
    }
  }
  return laws;
}

}  // namespace

void check_budget(const tune::TunePlan& plan, const TuneOptions& options) {
  if (!plan.global_search_named()) return;
  const scenario::Scenario base = plan.train().scenario(0, 0);
  const long draws = plan.train().runs(), evaluations = evaluations_for(options.budget, draws);
  for (const std::string& law : laws_to_tune(base, options)) {
    const auto spec = study::select_controllers(base, {law}).front();
    const auto d = static_cast<unsigned>(control::controller_types().find(spec.type)->tunable.size());
    if (d == 0 || global_stage(evaluations, d) > 0) continue;
    const long least = least_budget_with_global_stage(d);
    throw BudgetError("--budget " + std::to_string(options.budget) + ": " + law + " gets " +
                      std::to_string(evaluations) + " candidate(s) of " + std::to_string(draws) +
                      " training draws; a global stage (tune.global) for its " + std::to_string(d) +
                      " gains needs a population of " + std::to_string(d + 2) + " and as many trials, " +
                      std::to_string(least_global_stage(d)) + " of " + std::to_string(least) +
                      " candidates: at least " + std::to_string(least * draws) +
                      " simulations (or leave tune.global out: the local stage alone)");
  }
}

std::vector<LawTuning> tune(const tune::TunePlan& plan, const TuneOptions& options) {
  check_budget(plan, options);
  const scenario::Scenario base = plan.train().scenario(0, 0);
  const std::vector<std::string> laws = laws_to_tune(base, options);
  const long evaluations = evaluations_for(options.budget, plan.train().runs());
  const long train_runs = plan.train().runs(), test_runs = plan.test().runs(), seeds = plan.seeds();
  if (options.on_start) {
    const long transfer_runs = plan.test_as_written() ? test_runs : 0;
    options.on_start(static_cast<long>(laws.size()) *
                     (seeds * (evaluations * train_runs + test_runs) + test_runs + transfer_runs));
  }
  const auto done_runs = [&](long simulations, bool replayed) {
    if (options.on_done) options.on_done(simulations, replayed);
  };
  std::vector<LawTuning> out;
  for (const std::string& law : laws) {
    const auto spec = study::select_controllers(base, {law}).front();
    LawTuning t;
    t.law = law;
    t.type = spec.type;
    t.space = control::controller_types().find(spec.type)->tunable;
    if (t.space.empty()) throw std::invalid_argument("'" + law + "' (" + spec.type + ") declares no tunable gains");
    control::check_tunable(spec.type, t.space);  // a plugin's declaration is its own
    for (const auto& g : t.space) t.default_gains.push_back(g.default_value);

    const LawSearch ls{plan, options, base, t, done_runs};
    for (long k = 0; k < seeds; ++k) {
      const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(k);
      // One search, one journal: EVALUATIONS-LAW.csv alone, or one per search seed.
      const std::string stem = "evaluations-" + law + (seeds > 1 ? "-seed" + std::to_string(seed) : "") + ".csv";
      const std::filesystem::path journal =
          options.journal_dir.empty() ? "" : std::filesystem::path(options.journal_dir) / stem;
      // Another law's (or search's) journal is another journal, whatever its file is called.
      const std::string name = law + " (" + spec.type + ")" + (k > 0 ? ", search seed " + std::to_string(seed) : "");
      t.searches.push_back(run_search(ls, seed, journal, experiment::identity_of(options.fingerprint, "law", name)));
      t.replayed += t.searches.back().replayed;
      t.simulations += static_cast<long>(t.searches.back().evaluations.size()) * train_runs;
      t.simulated_s += t.searches.back().simulated_s;
      for (const Evaluation& e : t.searches.back().evaluations) t.pruned += e.pruned ? 1 : 0;
    }
    t.median_search = median_search(t.searches);
    const SeedSearch& kept = t.searches[t.median_search];
    t.evaluations = kept.evaluations;
    t.tuned_gains = kept.tuned_gains;
    t.train_default = kept.evaluations.front().cost;
    t.train_tuned = kept.train_tuned;
    t.test_tuned = kept.test_tuned;
    t.test_default = score(plan, plan.test(), law, gain_sets(law, t.space, t.default_gains, base.dofs()), options.threads,
                           options.cancel);
    t.simulated_s += t.test_default.simulated_s;
    done_runs(test_runs, false);
    if (const auto& as_written = plan.test_as_written()) {
      t.transfer = score(plan, *as_written, law, gain_sets(law, t.space, t.tuned_gains, base.dofs()), options.threads,
                         options.cancel);
      t.transfer_objective = objective(*t.transfer, plan.cvar_level());
      t.simulated_s += t.transfer->simulated_s;
      done_runs(test_runs, false);
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace elbench::tune
