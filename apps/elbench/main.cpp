// The elbench command line: wires arguments to the library, nothing more.
// Exit codes: 0 every controller ran (whatever its outcome); 1 the run could
// not start or its output could not be written; 2 bad command line or scenario.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <boost/program_options.hpp>

#include "elbench/control/factory.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/io/table.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/scenario/sweep_plan.hpp"
#include "elbench/study/run_study.hpp"
#include "elbench/sweep/run_sweep.hpp"
#include "elbench/version.hpp"

#include <unistd.h>

namespace po = boost::program_options;
using namespace elbench;

namespace {

constexpr const char* kUsage =
    "usage: elbench run SCENARIO.yaml [--controllers a,b,...] [--set key.path=value ...]\n"
    "                                 [--json FILE] [--csv DIR] [--quiet]\n"
    "       elbench sweep SCENARIO.yaml [--out DIR] [--threads N] [--shard K/N] [--set ...] [--controllers ...]\n"
    "       elbench merge DIR... [--out DIR]\n"
    "       elbench --help | --version\n";

/// Bad command-line usage: exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<std::string> split_commas(const std::string& list) {
  std::vector<std::string> out;
  std::istringstream is(list);
  for (std::string item; std::getline(is, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

po::options_description run_options() {
  po::options_description o("run options");
  o.add_options()("controllers", po::value<std::string>(), "comma-separated controller names to run, in this order")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "override a scenario value: --set key.path=value (YAML flow syntax; list indices from 0; "
      "controllers by name), repeatable")("json", po::value<std::string>(), "write the JSON summary to FILE")(
      "csv", po::value<std::string>(), "write DIR/NAME.csv traces at the log rate")(
      "threads", po::value<unsigned>()->default_value(0), "worker threads (0: one per core)")(
      "quiet,q", "print no table")("help,h", "print this help");
  return o;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

int run(const std::vector<std::string>& args) {
  po::options_description opts = run_options();
  po::options_description hidden;
  hidden.add_options()("scenario", po::value<std::string>());
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description positional;
  positional.add("scenario", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts << "\ncontroller types: " << control::controller_type_list<model::TwoLinkArm>()
              << "\n";
    return 0;
  }
  if (!vm.count("scenario")) throw UsageError("run needs a SCENARIO.yaml");
  const std::string file = vm["scenario"].as<std::string>();
  const std::vector<std::string> sets = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};

  const std::string text = scenario::read_scenario_file(file);
  const scenario::Scenario s = scenario::parse_scenario(text, file, sets);
  study::StudyOptions options;
  if (vm.count("controllers")) options.only = split_commas(vm["controllers"].as<std::string>());
  options.threads = vm["threads"].as<unsigned>();
  try {
    study::select_controllers(s, options.only);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--controllers: ") + e.what());
  }
  if (vm.count("csv")) {
    options.csv_dir = vm["csv"].as<std::string>();
    std::error_code ec;
    std::filesystem::create_directories(options.csv_dir, ec);
    if (ec) throw std::runtime_error("cannot create " + options.csv_dir + ": " + ec.message());
  }
  const auto runs = study::run_study(s, options);
  if (!vm.count("quiet")) io::print_table(std::cout, s, runs);
  const std::string summary = io::json_summary(s, runs, {io::sha256_hex(text), sets});
  if (vm.count("json")) write_file(vm["json"].as<std::string>(), summary);
  // Beside the traces, so scripts/plot knows outcomes, payloads and the window.
  if (!options.csv_dir.empty()) write_file(options.csv_dir + "/summary.json", summary);
  return 0;
}

po::options_description sweep_options() {
  po::options_description o("sweep options");
  o.add_options()("out", po::value<std::string>(), "output directory (default: sweep-NAME)")(
      "threads", po::value<unsigned>()->default_value(0), "worker threads (0: one per core)")(
      "shard", po::value<std::string>(), "run only shard K of N (K from 0): --shard K/N")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a scenario or sweep value, repeatable")(
      "controllers", po::value<std::string>(), "comma-separated controller names")("quiet,q", "print no table")(
      "help,h", "print this help");
  return o;
}

/// Parses "K/N" with 0 <= K < N.
std::pair<long, long> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    std::size_t used_k = 0, used_n = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const long k = std::stol(text.substr(0, slash), &used_k), n = std::stol(text.substr(slash + 1), &used_n);
    if (used_k != slash || used_n != text.size() - slash - 1 || n < 1 || k < 0 || k >= n) throw std::invalid_argument("range");
    return {k, n};
  } catch (const std::exception&) {
    throw UsageError("--shard: expected K/N with 0 <= K < N, got '" + text + "'");
  }
}

int run_sweep_command(const std::vector<std::string>& args) {
  po::options_description opts = sweep_options();
  po::options_description all;
  all.add(opts).add_options()("scenario", po::value<std::string>());
  po::positional_options_description positional;
  positional.add("scenario", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  if (!vm.count("scenario")) throw UsageError("sweep needs a SCENARIO.yaml");
  const std::string file = vm["scenario"].as<std::string>();
  const auto sets = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  const std::string text = scenario::read_scenario_file(file);
  const scenario::SweepPlan plan = scenario::SweepPlan::parse(text, file, sets);
  sweep::SweepOptions o;
  o.out_dir = vm.count("out") ? vm["out"].as<std::string>() : "sweep-" + plan.name();
  o.threads = vm["threads"].as<unsigned>();
  if (vm.count("controllers")) {
    o.only = split_commas(vm["controllers"].as<std::string>());
    for (const auto& name : o.only) {
      const auto& known = plan.controller_names();
      if (std::find(known.begin(), known.end(), name) == known.end()) throw UsageError("--controllers: unknown controller '" + name + "'");
    }
  }
  if (vm.count("shard")) std::tie(o.shard, o.shards) = parse_shard(vm["shard"].as<std::string>());
  o.progress = !vm.count("quiet") && isatty(STDERR_FILENO);
  std::string identity = text;
  for (const auto& s : sets) identity += '\0' + s;
  o.fingerprint = io::sha256_hex(identity);
  const sweep::SweepResult r = sweep::run_sweep(plan, o);
  if (r.skipped) {
    std::cerr << "elbench: shard " << o.shard << "/" << o.shards << " is already complete in " << o.out_dir << "\n";
  } else if (o.shards > 1) {
    std::cerr << "elbench: wrote shard " << o.shard << "/" << o.shards << " to " << o.out_dir << "\n";
  } else if (!vm.count("quiet")) {
    sweep::print_summary(std::cout, r.info, r.rows);
    std::cout << "wrote " << o.out_dir << "/runs.csv, summary.json, meta.json\n";
  }
  return 0;
}

int run_merge_command(const std::vector<std::string>& args) {
  po::options_description opts("merge options");
  opts.add_options()("out", po::value<std::string>(), "output directory (default: the first DIR)")("quiet,q", "print no table")(
      "help,h", "print this help");
  po::options_description all;
  all.add(opts).add_options()("dirs", po::value<std::vector<std::string>>());
  po::positional_options_description positional;
  positional.add("dirs", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  if (!vm.count("dirs")) throw UsageError("merge needs at least one DIR of shards");
  const auto dirs = vm["dirs"].as<std::vector<std::string>>();
  const std::string out = vm.count("out") ? vm["out"].as<std::string>() : dirs.front();
  sweep::SweepResult r;
  try {
    r = sweep::merge_sweep(dirs, out);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  if (!vm.count("quiet")) sweep::print_summary(std::cout, r.info, r.rows);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "run") return run({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "sweep") return run_sweep_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "merge") return run_merge_command({args.begin() + 1, args.end()});
    po::options_description global("Options");
    global.add_options()("help,h", "print this help and exit")("version", "print the version and exit");
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(global).run(), vm);
    if (vm.count("help")) {
      std::cout << "elbench — benchmark controllers of Euler–Lagrange systems\n\n"
                << kUsage << "\n" << global << "\n" << run_options() << "\n" << sweep_options();
      return 0;
    }
    if (vm.count("version")) {
      std::cout << "elbench " << kVersion << " (git " << kGitCommit << ", " << kCompiler << ", " << kBuildType << ")\n";
      return 0;
    }
    throw UsageError(args.empty() ? "no command given" : "unknown command '" + args[0] + "'");
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const po::error& e) {
    std::cerr << "elbench: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "elbench: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "elbench: " << e.what() << "\n";
    return 1;
  }
}
