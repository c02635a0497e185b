// elbench suite: every law on every scenario of a suite, cells cached, then
// a ranking across scenarios.
#include <filesystem>
#include <iostream>
#include <tuple>

#include "cli_support.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/suite/suite_plan.hpp"
#include "elbench/suite/run_suite.hpp"

namespace elbench::cli {

po::options_description suite_options() {
  po::options_description o("suite options");
  o.add_options()("out", po::value<std::string>(), "output directory (default: suite-NAME); a rerun reuses its cells")(
      "threads", threads_value(), "worker threads (0: one per core)")(
      "shard", po::value<std::string>(), "run only shard K of N of the missing cells (K from 0); rank with a plain run")(
      "plugin", po::value<std::vector<std::string>>()->composing(), kPluginHelp)("quiet,q", "print no table")(
      "no-progress", kNoProgressHelp)("help,h", "print this help");
  return o;
}

int suite_command(const std::vector<std::string>& args) {
  const po::options_description opts = suite_options();
  const po::variables_map vm = parse_scenario_command(args, opts);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  load_plugin_options(vm);
  if (!vm.count("scenario")) throw UsageError("suite needs a SUITE.yaml");
  const std::string file = vm["scenario"].as<std::string>();
  const suite::SuitePlan plan = suite::SuitePlan::parse(scenario::read_scenario_file(file), file);
  suite::SuiteOptions o;
  o.out_dir = vm.count("out") ? path_option(vm, "out") : default_folder("suite", plan.name);
  o.threads = thread_option(vm);
  o.progress = progress_option(vm);  // it read --no-progress and never showed any (issue 36)
  o.registered = plugin_digests(vm);  // a plugin's law is its build's
  if (vm.count("shard")) std::tie(o.shard, o.shards) = parse_shard(vm["shard"].as<std::string>());
  if (dry_run()) {
    io::check_output_folder(o.out_dir, "suite");
    return dry_run_done("suite");
  }
  io::make_output_folder(o.out_dir, "suite");  // before the work
  const suite::SuiteResult result = suite::run_suite(plan, o);
  if (result.missing > 0) {  // a shard: its cells are written, the ranking waits for the others
    std::cerr << "elbench: shard " << o.shard << "/" << o.shards << ": " << result.ran << " cells run, "
              << result.missing << " left to other shards; rank with elbench suite " << file << " --out " << o.out_dir
              << "\n";
    return 0;
  }
  io::write_file_atomically(std::filesystem::path(o.out_dir) / "summary.json", suite::suite_summary_json(plan, result));
  if (!vm.count("quiet")) {
    suite::print_suite_table(std::cout, plan, result);
    std::cout << "wrote " << o.out_dir << "/summary.json, cells/\n";
  }
  return 0;
}

}  // namespace elbench::cli
