// elbench tune: every law tuned with the same budget on training draws,
// scored on test draws it never saw.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <unistd.h>

#include "cli_support.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/tune_plan.hpp"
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
  o.add_options()("budget", po::value<long>(), "closed-loop simulations per law (required)")(
      "out", po::value<std::string>(), "output directory (default: tune-NAME); a rerun resumes from its journals")(
      "controllers", po::value<std::string>(), "comma-separated laws to tune (default: every tunable law)")(
      "threads", threads_value(), "worker threads (0: one per core)")(
      "seed", po::value<long>()->default_value(1), "the global search's seed")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a scenario or tune value, repeatable")(
      "plugin", po::value<std::vector<std::string>>()->composing(), kPluginHelp)(
      "list", "list every law's tunable gains and exit")("quiet,q", "print no table")("help,h", "print this help");
  return o;
}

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
  const long budget = vm["budget"].as<long>();
  if (budget < 1 || budget > 10000000) throw UsageError("--budget: must be a whole number from 1 to 10000000");
  const long seed = vm["seed"].as<long>();
  if (seed < 0) throw UsageError("--seed: must be >= 0");
  const std::string file = vm["scenario"].as<std::string>();
  const auto sets = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  const std::string text = scenario::read_scenario_file(file);
  const scenario::TunePlan plan = scenario::TunePlan::parse(text, file, sets);

  tune::TuneOptions o;
  o.budget = budget;
  o.seed = static_cast<std::uint64_t>(seed);
  o.threads = thread_option(vm);
  if (vm.count("controllers")) {
    o.only = controller_list(vm);
    const auto& known = plan.train().controller_names();
    for (const auto& name : o.only) {
      if (std::find(known.begin(), known.end(), name) == known.end()) throw UsageError("--controllers: unknown controller '" + name + "'");
    }
  }
  const std::string out_dir = vm.count("out") ? path_option(vm, "out") : "tune-" + plan.train().name();
  // As sweep does: missing parents are made, then the folder is checked before the work.
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(out_dir).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create " + parent.string() + ": " + ec.message());
  io::check_folder_target(out_dir);
  std::filesystem::create_directories(out_dir);
  o.journal_dir = out_dir;
  std::string identity = text + std::string("\0budget\0", 8) + std::to_string(budget) + std::string("\0seed\0", 6) +
                         std::to_string(seed);
  for (const auto& s : sets) identity += '\0' + s;
  identity += plugin_identity(vm);  // a journal made with another plugin build is another tune's
  o.fingerprint = io::sha256_hex(identity);
  const bool live = !vm.count("quiet") && isatty(STDERR_FILENO);
  if (live) {
    o.progress = [](const std::string& law, long done, long total) {
      std::cerr << "\rtune " << law << ": evaluation " << done << "/" << total << "   " << std::flush;
    };
  }
  const auto tunings = tune::tune(plan, o);
  if (live) std::cerr << "\r\033[K";

  tune::TuneInfo info;
  info.scenario = plan.train().name();
  info.command = "elbench tune " + file + " --budget " + std::to_string(budget) + " --seed " + std::to_string(seed);
  for (const auto& s : sets) info.command += " --set '" + s + "'";
  info.budget = budget;
  info.train_draws = plan.train().runs();
  info.test_draws = plan.test().runs();
  info.train_seed = plan.train().seed();
  info.test_seed = plan.test().seed();
  info.seed = o.seed;
  info.cvar_level = plan.cvar_level();
  info.torque_budget = plan.torque_p99().has_value();
  const std::filesystem::path dir(out_dir);
  io::write_file_atomically(dir / "tuned_sets.txt", tune::tuned_sets_text(info, tunings, plan.train().dofs()));
  io::write_file_atomically(dir / "summary.json", tune::tune_summary_json(info, tunings));
  if (!vm.count("quiet")) {
    tune::print_tune_table(std::cout, info, tunings);
    std::cout << "wrote " << out_dir << "/tuned_sets.txt, summary.json, evaluations-LAW.csv\n";
  }
  return 0;
}

}  // namespace elbench::cli
