// elbench sweep and elbench merge: robustness sweeps, whole or in shards.
#include <algorithm>
#include <iostream>
#include <tuple>

#include "cli_support.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sweep/sweep_plan.hpp"
#include "elbench/sweep/run_sweep.hpp"
#include "elbench/sweep/sweep_memory.hpp"

namespace elbench::cli {

po::options_description sweep_options() {
  po::options_description o("sweep options");
  o.add_options()("out", po::value<std::string>(), "output directory (default: sweep-NAME)")(
      "threads", threads_value(), "worker threads (0: one per core)")(
      "shard", po::value<std::string>(), "run only shard K of N (K from 0): --shard K/N")(
      "plugin", po::value<std::vector<std::string>>()->composing(), kPluginHelp)(
      "set", po::value<std::vector<std::string>>()->composing(), "override a scenario or sweep value, repeatable")(
      "controllers", po::value<std::string>(), "comma-separated controller names")(
      "against", po::value<std::string>(), "the law every other is paired with (default: the first)")(
      "quiet,q", "print no table")("no-progress", kNoProgressHelp)(
      "help,h", "print this help");
  return o;
}

int sweep_command(const std::vector<std::string>& args) {
  const po::options_description opts = sweep_options();
  const po::variables_map vm = parse_scenario_command(args, opts);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  load_plugin_options(vm);
  if (!vm.count("scenario")) throw UsageError("sweep needs a SCENARIO.yaml");
  const std::string file = vm["scenario"].as<std::string>();
  const auto sets = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  const std::string text = scenario::read_scenario_file(file);
  const sweep::SweepPlan plan = sweep::SweepPlan::parse(text, file, sets);
  sweep::SweepOptions o;
  o.out_dir = vm.count("out") ? path_option(vm, "out") : default_folder("sweep", plan.name());
  o.threads = thread_option(vm);
  if (vm.count("controllers")) {
    o.only = controller_list(vm);
    for (const auto& name : o.only) {
      const auto& known = plan.controller_names();
      if (std::find(known.begin(), known.end(), name) == known.end()) throw UsageError("--controllers: unknown controller '" + name + "'");
    }
  }
  if (vm.count("against")) {
    o.against = vm["against"].as<std::string>();
    const auto& run = o.only.empty() ? plan.controller_names() : o.only;
    if (std::find(run.begin(), run.end(), o.against) == run.end()) {
      throw UsageError("--against: '" + o.against + "' is not one of the controllers run");
    }
  }
  if (vm.count("shard")) std::tie(o.shard, o.shards) = parse_shard(vm["shard"].as<std::string>());
  o.progress = progress_option(vm);
  // Shards computed with other plugin builds are another sweep: never merged or skipped as this one's.
  o.fingerprint = experiment::identity(study_inputs(vm, text, file, sets));
  if (dry_run()) {
    sweep::check_sweep_memory(sweep::sweep_info(plan, o));
    io::check_output_folder(o.out_dir, "sweep");
    return dry_run_done("sweep");
  }
  const sweep::SweepResult r = sweep::run_sweep(plan, o);
  if (r.skipped) {
    std::cerr << "elbench: shard " << o.shard << "/" << o.shards << " is already complete in " << o.out_dir << "\n";
  } else if (o.shards > 1) {
    std::cerr << "elbench: wrote shard " << o.shard << "/" << o.shards << " to " << o.out_dir << "\n";
  } else if (!vm.count("quiet")) {
    sweep::print_summary(std::cout, r.info, r.summary);
    std::cout << "wrote " << o.out_dir << "/runs.csv, summary.json, meta.json\n";
  }
  return 0;
}

int merge_command(const std::vector<std::string>& args) {
  po::options_description opts("merge options");
  opts.add_options()("out", po::value<std::string>(), "output directory (default: the first DIR)")("quiet,q", "print no table")(
      "help,h", "print this help");
  po::options_description hidden;
  hidden.add_options()("dirs", po::value<std::vector<std::string>>());
  const po::variables_map vm = parse_command(args, opts, hidden, "dirs", -1);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  if (!vm.count("dirs")) throw UsageError("merge needs at least one DIR of shards");
  const auto dirs = vm["dirs"].as<std::vector<std::string>>();
  const std::string out = vm.count("out") ? path_option(vm, "out") : dirs.front();
  if (dry_run()) {  // its DIRs are other commands' outputs (shards yet to run): read when it runs
    io::check_output_folder(out, "sweep");
    return dry_run_done("merge");
  }
  sweep::SweepResult r;
  try {
    r = sweep::merge_sweep(dirs, out);
  } catch (const io::WriteError&) {
    throw;  // the merged files could not be written: exit 1, as any output
  } catch (const std::runtime_error& e) {  // the shards' fault, not the command line's: no usage text
    std::cerr << "elbench: " << e.what() << "\n";
    return 2;
  }
  if (!vm.count("quiet")) sweep::print_summary(std::cout, r.info, r.summary);
  return 0;
}

}  // namespace elbench::cli
