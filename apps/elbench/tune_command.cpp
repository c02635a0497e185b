// elbench tune: every law tuned with the same budget on training draws,
// scored on test draws it never saw.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli_support.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/tune/tune_plan.hpp"
#include "elbench/tune/budget_curve.hpp"
#include "elbench/tune/tune_output.hpp"

namespace elbench::cli {
namespace {

/// Every registered law's tunable gains: `elbench tune --list`.
void print_tunables(std::ostream& out) {
  out << "gains elbench tune searches (a per-joint gain takes one value on every joint):\n";
  for (const control::ControllerType& t : control::controller_types().entries()) {
    out << "  " << t.name << (t.tunable.empty() ? ": none (run as given)" : "") << "\n";
    for (const control::TunableGain& g : t.tunable) {
      out << "    " << std::left << std::setw(16) << g.key << "default " << std::setw(8) << g.default_value << "range ["
          << g.low << ", " << g.high << "], " << (g.log ? "log" : "linear") << (g.per_joint ? ", per joint" : "") << "\n";
    }
  }
}

}  // namespace

po::options_description tune_options() {
  po::options_description o("tune options");
  o.add_options()("budget", po::value<std::string>(),
                  "closed-loop simulations per law (required); several, increasing and comma-separated, "
                  "make a budget curve")(
      "out", po::value<std::string>(), "output directory (default: tune-NAME); a rerun resumes from its journals")(
      "controllers", po::value<std::string>(), "comma-separated laws to tune (default: every tunable law)")(
      "threads", threads_value(), "worker threads (0: one per core)")(
      "seed", po::value<long>()->default_value(1), "the global search's seed")(
      "seeds", po::value<long>(), "independent searches per law, from --seed, --seed + 1, ... (tune.seeds; default 1)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a scenario or tune value, repeatable")(
      "plugin", po::value<std::vector<std::string>>()->composing(), kPluginHelp)(
      "list", "list every law's tunable gains and exit")("quiet,q", "print no table")(
      "no-progress", kNoProgressHelp)("help,h", "print this help");
  return o;
}

namespace {

/// --budget's values: one budget, or the increasing budgets of a curve.
std::vector<long> budgets_option(const std::string& text) {
  std::vector<long> out;
  for (const std::string& item : split_commas(text)) {
    long b = 0;
    try {
      std::size_t used = 0;
      b = std::stol(item, &used);
      if (used != item.size()) b = 0;
    } catch (const std::exception&) {
      b = 0;
    }
    if (b < 1 || b > 10000000) throw UsageError("--budget: '" + item + "' must be a whole number from 1 to 10000000");
    if (!out.empty() && b <= out.back()) throw UsageError("--budget: a budget curve's budgets must increase");
    out.push_back(b);
  }
  if (out.empty()) throw UsageError("--budget: must be a whole number from 1 to 10000000");
  return out;
}

/// One tune with one progress count over it, in simulations: every law's search and test scores; a
/// resumed journal's evaluations count as done without weighing on the rate (issue 36). Then, unless
/// quiet, the work line on stderr.
std::vector<tune::LawTuning> tune_with_progress(const tune::TunePlan& plan, tune::TuneOptions o,
                                                io::ProgressStyle style, bool quiet) {
  std::unique_ptr<io::Progress> progress;
  o.on_start = [&](long total) {
    progress = std::make_unique<io::Progress>("simulations", static_cast<std::size_t>(total), style, std::cerr);
  };
  o.on_done = [&](long simulations, bool replayed) { progress->step(static_cast<std::size_t>(simulations), replayed); };
  auto tunings = tune::tune(plan, o);
  if (progress) progress->finish();
  if (!quiet) std::cerr << tune::work_text(tunings, plan) << "\n";
  return tunings;
}

}  // namespace

int tune_command(const std::vector<std::string>& args) {
  const po::options_description opts = tune_options();
  const po::variables_map vm = parse_scenario_command(args, opts);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  load_plugin_options(vm);
  if (vm.count("list")) {
    print_tunables(std::cout);
    return 0;
  }
  if (!vm.count("scenario")) throw UsageError("tune needs a SCENARIO.yaml");
  if (!vm.count("budget")) throw UsageError("tune needs --budget N (closed-loop simulations per law)");
  const std::vector<long> budgets = budgets_option(vm["budget"].as<std::string>());
  const long seed = vm["seed"].as<long>();
  if (seed < 0) throw UsageError("--seed: must be >= 0");
  const std::string file = vm["scenario"].as<std::string>();
  auto sets = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  if (vm.count("seeds")) sets.push_back("tune.seeds=" + std::to_string(vm["seeds"].as<long>()));  // checked as the key
  const std::string text = scenario::read_scenario_file(file);
  const tune::TunePlan plan = tune::TunePlan::parse(text, file, sets);

  tune::TuneOptions o;
  o.seed = static_cast<std::uint64_t>(seed);
  o.threads = thread_option(vm);
  if (vm.count("controllers")) {
    o.only = controller_list(vm);
    const auto& known = plan.train().controller_names();
    for (const auto& name : o.only) {
      if (std::find(known.begin(), known.end(), name) == known.end()) throw UsageError("--controllers: unknown controller '" + name + "'");
    }
  }
  const std::string out_dir = vm.count("out") ? path_option(vm, "out") : default_folder("tune", plan.train().name());
  // A curve's budgets each tune in a folder of their own, DIR/budget-B, beside DIR/budget_curve.json.
  const bool curve = budgets.size() > 1;
  const auto folder_of = [&](long budget) {
    return curve ? (std::filesystem::path(out_dir) / ("budget-" + std::to_string(budget))).string() : out_dir;
  };
  for (const long budget : budgets) {  // a budget too small for the named global stage, before any work
    try {
      o.budget = budget;
      tune::check_budget(plan, o);
    } catch (const tune::BudgetError& e) {
      throw UsageError(e.what());
    }
  }
  if (dry_run()) {
    io::check_output_folder(out_dir, "tune");
    return dry_run_done("tune");
  }
  io::make_output_folder(out_dir, "tune");  // made before the work, as a sweep's
  for (const long budget : budgets) io::make_output_folder(folder_of(budget), "tune");
  const std::string inputs = experiment::identity(study_inputs(vm, text, file, sets));
  const io::ProgressStyle style = progress_option(vm);
  std::vector<tune::BudgetPoint> points;
  std::vector<std::string> laws;
  tune::TuneInfo info;
  for (const long budget : budgets) {
    o.budget = budget;
    o.journal_dir = folder_of(budget);
    // A journal made with another plugin build, plant file or elbench build is another tune's.
    o.fingerprint = tune::tune_fingerprint(inputs, budget, o.seed);
    const auto tunings = tune_with_progress(plan, o, style, vm.count("quiet") > 0);
    std::string command = "elbench tune " + file + " --budget " + std::to_string(budget) + " --seed " + std::to_string(seed);
    for (const auto& s : sets) command += " --set '" + s + "'";
    info = tune::tune_info(plan, command, budget, o.seed);
    tune::write_tune_outputs(folder_of(budget), info, tunings, plan.train().dofs());
    if (!vm.count("quiet")) {
      tune::print_tune_table(std::cout, info, tunings);
      std::cout << "wrote " << folder_of(budget) << "/tuned_sets.txt, summary.json, evaluations-LAW"
                << (plan.seeds() > 1 ? "-seedS" : "") << ".csv\n";
    }
    points.push_back(tune::budget_point(info, tunings));
    laws.clear();
    for (const auto& t : tunings) laws.push_back(t.law);
  }
  if (curve) {
    const tune::BudgetCurve c =
        tune::budget_curve(laws, points, tune::penalised_floor(info.cvar_level, info.test_draws));
    io::write_file_atomically(std::filesystem::path(out_dir) / "budget_curve.json",
                              tune::budget_curve_json(c, info.objective));
    if (!vm.count("quiet")) {
      tune::print_budget_curve(std::cout, c, info.objective);
      std::cout << "wrote " << out_dir << "/budget_curve.json\n";
    }
  }
  return 0;
}

}  // namespace elbench::cli
