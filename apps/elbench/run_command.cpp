// elbench run: one scenario, every controller, the table and its files.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <iostream>
#include <memory>

#include "cli_support.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/sim/scheme.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/base/units.hpp"
#include "elbench/base/wrapped_text.hpp"
#include "elbench/io/ensemble_table.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/io/table.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/loop_stiffness.hpp"
#include "elbench/study/ensemble.hpp"
#include "elbench/study/ensemble_summary.hpp"
#include "elbench/study/run_study.hpp"

namespace elbench::cli {
namespace {

/// --csv DIR is replaced whole, so DIR may only be new, empty, or an earlier
/// trace folder: files named *.csv and summary.json, nothing else. A
/// folder with anything more (notes, plots) or a symbolic link is refused.
/// The file that says a folder holds traces elbench wrote, and may replace.
constexpr const char* kTraceMarker = ".elbench-traces";

void check_trace_folder(const std::filesystem::path& dir, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = dir.parent_path();
  if (dry_run() && !parent.empty() && !fs::exists(parent, ec)) return io::check_output_folder(parent, "");  // made by a run
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create " + parent.string() + ": " + ec.message());
  if (fs::is_symlink(dir, ec)) throw std::runtime_error(option + " " + dir.string() + ": a symbolic link; name the folder itself");
  io::check_folder_target(dir);
  if (!fs::exists(dir, ec) || fs::is_empty(dir, ec)) return;
  // Replaced whole: only a folder an earlier run wrote (it has the marker)
  // may go, or a user's own CSV files beside our traces would go with it.
  if (!fs::is_regular_file(dir / kTraceMarker, ec)) {
    throw std::runtime_error(option + " " + dir.string() + ": the folder was not written by elbench run (no " +
                             kTraceMarker + "); it would be replaced whole, so name a new or empty folder");
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path& p = entry.path();
    const bool trace = entry.is_regular_file() &&
                       (p.extension() == ".csv" || p.extension() == ".npy" || p.filename() == "summary.json" ||
                        p.filename() == kTraceMarker);
    if (!trace) {
      throw std::runtime_error(option + " " + dir.string() + ": the folder holds " + p.filename().string() +
                               ", not only traces; it would be replaced whole, so name a new or empty folder");
    }
  }
}

/// Traces past 100 MB are said before the run, with the option that shrinks
/// them (one two-link study at 1 kHz writes 196 MB of CSV).
void say_trace_size(const scenario::Scenario& s, const std::vector<scenario::ControllerSpec>& laws,
                    const metrics::TraceSpec& trace) {
  const double rate = trace.rate > 0 ? std::min(trace.rate, s.simulation.log_rate) : s.simulation.log_rate;
  const double rows = std::floor(s.simulation.duration * rate) + 1;
  // A CSV value takes about 11 bytes (9 significant digits, a sign or point, a comma), an .npy one 8.
  const double bytes_per_value = trace.format == metrics::TraceFormat::csv ? 11.0 : 8.0;
  double bytes = 0;
  for (const auto& law : laws) bytes += rows * (1 + 6 * s.dofs() + law.law->adaptive_size()) * bytes_per_value;
  if (bytes < 100e6) return;
  const auto mb = [](double b) { return std::to_string(std::lround(b / 1e6)) + " MB"; };
  std::string note = "note: the traces will take about " + mb(bytes) + " (" + std::to_string(std::lround(rows)) +
                     " rows for each of " + std::to_string(laws.size()) + " laws at " + describe(rate) + " Hz)";
  if (rate > 100) note += "; --trace-rate 100 writes about " + mb(bytes * 100 / rate);
  if (trace.format == metrics::TraceFormat::csv) note += "; --npy writes about three quarters of it";
  std::cerr << wrapped(note) << "\n";
}

/// --trace-rate: a positive number of Hz, or `log` (0: every logged sample).
double trace_rate(const po::variables_map& vm) {
  const std::string text = vm["trace-rate"].as<std::string>();
  if (text == "log") return 0.0;
  std::size_t used = 0;
  double rate = 0.0;
  try {
    rate = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(rate > 0.0) || !std::isfinite(rate)) {
    throw UsageError("--trace-rate: '" + text + "' is neither a number of Hz > 0 nor 'log'");
  }
  return rate;
}

}  // namespace

po::options_description run_options() {
  po::options_description o("run options");
  o.add_options()("controllers", po::value<std::string>(), "comma-separated controller names to run, in this order")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "override a scenario value: --set key.path=value (YAML flow syntax; list indices from 0; "
      "controllers by name), repeatable")("json", po::value<std::string>(), "write the JSON summary to FILE")(
      "csv", po::value<std::string>(), "write DIR/NAME.csv traces (at --trace-rate)")(
      "npy", po::value<std::string>(),
      "write DIR/NAME.npy traces instead (NumPy structured arrays with the CSV's columns: np.load(f)[\"e1\"])")(
      "trace-rate", po::value<std::string>()->default_value("log"),
      "samples per second of the traces (Hz), at most the log rate; `log` (the default): every logged sample")(
      "threads", threads_value(), "worker threads (0: one per core)")(
      "plugin", po::value<std::vector<std::string>>()->composing(), kPluginHelp)(
      "cross-check", po::value<std::string>()->implicit_value(""),
      "rerun every controller by a second integrator (--cross-check=NAME; default dopri5 <-> cvode_bdf, "
      "otherwise the same scheme finer) and name the figures that move by more than 1 %")(
      "repeat", po::value<int>()->default_value(1),
      "run R replicas of every controller, q(0) moved within +-perturbation and the sensor noise redrawn per "
      "replica (replica 0 is the scenario as written), and print medians, shares and paired differences with "
      "95 % intervals")(
      "perturbation-deg", po::value<double>()->default_value(1e-6),
      "--repeat: half-width (deg) of the uniform move of each q_i(0)")(
      "against", po::value<std::string>(), "--repeat: the law every other is compared with (default: the first)")(
      "quiet,q", "print no table")("no-progress", kNoProgressHelp)("help,h", "print this help");
  return o;
}

int run_command(const std::vector<std::string>& args) {
  const po::options_description opts = run_options();
  const po::variables_map vm = parse_scenario_command(args, opts);
  load_plugin_options(vm);  // before --help, so it lists the plugins' parts too
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts << "\ncontroller types: " << control::controller_types().names()
              << "\nplant models: " << model::plant_types().names()
              << "\nintegrators: " << sim::scheme_types().names() << "\n";
    return 0;
  }
  // --cross-check takes the next word as its integrator: a scenario file there is a slip.
  const bool checking = vm.count("cross-check") > 0;
  const std::string check_integrator = checking ? vm["cross-check"].as<std::string>() : "";
  if (!check_integrator.empty() && !sim::scheme_types().find(check_integrator)) {
    throw UsageError("--cross-check: unknown integrator '" + check_integrator + "'; valid: " +
                     sim::scheme_types().names() + " (alone, put it after the scenario or write --cross-check=)");
  }
  if (!vm.count("scenario")) throw UsageError("run needs a SCENARIO.yaml");
  const std::string file = vm["scenario"].as<std::string>();
  const std::vector<std::string> sets = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};

  const std::string text = scenario::read_scenario_file(file);
  const scenario::Scenario s = scenario::parse_scenario(text, file, sets);
  if (const std::string why = scenario::rk4_lag_problem(s, check_integrator); !why.empty()) {
    throw UsageError("--cross-check=" + check_integrator + ": actuation.time_constant " + why);
  }
  study::StudyOptions options;
  options.trace.motion = true;  // the summary draws each law's arm moving (the report's motion view)
  if (vm.count("controllers")) options.only = controller_list(vm);
  options.threads = thread_option(vm);
  std::vector<std::string> chosen;
  try {
    for (const auto& c : study::select_controllers(s, options.only)) chosen.push_back(c.name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--controllers: ") + e.what());
  }
  study::RepeatOptions repeat;
  repeat.replicas = vm["repeat"].as<int>();
  repeat.perturbation = vm["perturbation-deg"].as<double>() / kDegPerRad;
  if (repeat.replicas < 1 || repeat.replicas > 100000) throw UsageError("--repeat: must be a whole number from 1 to 100000");
  if (!(vm["perturbation-deg"].as<double>() >= 0.0 && vm["perturbation-deg"].as<double>() <= 1.0)) {
    throw UsageError("--perturbation-deg: must be from 0 to 1 deg (it models what no sensor resolves)");
  }
  const std::string against = vm.count("against") ? vm["against"].as<std::string>() : "";
  if (!against.empty() && repeat.replicas < 2) throw UsageError("--against: compares replicas; it needs --repeat 2 or more");
  if (!against.empty() && std::find(chosen.begin(), chosen.end(), against) == chosen.end()) {
    throw UsageError("--against: '" + against + "' is not one of the controllers run");
  }
  if (const std::string note = scenario::slow_loop_note(s, study::select_controllers(s, options.only)); !note.empty()) {
    std::cerr << wrapped(note, kTerminalWidth, 2, false) << "\n";
  }
  // Output places are checked before the work, not after it.
  std::unique_ptr<io::StagedFolder> traces;  // --csv or --npy DIR, swapped in whole when complete
  std::filesystem::path trace_dir;
  if (vm.count("csv") && vm.count("npy")) throw UsageError("--csv and --npy: one trace format per run");
  if (!vm["trace-rate"].defaulted() && !vm.count("csv") && !vm.count("npy")) {
    throw UsageError("--trace-rate: sets the rate of --csv or --npy traces; give one of them");
  }
  if (vm.count("csv") || vm.count("npy")) {
    const char* option = vm.count("csv") ? "csv" : "npy";
    options.trace.format = vm.count("csv") ? metrics::TraceFormat::csv : metrics::TraceFormat::npy;
    options.trace.rate = trace_rate(vm);
    say_trace_size(s, study::select_controllers(s, options.only), options.trace);
    trace_dir = std::filesystem::absolute(path_option(vm, option)).lexically_normal();
    if (trace_dir.filename().empty()) trace_dir = trace_dir.parent_path();  // "out/" is "out"
    check_trace_folder(trace_dir, std::string("--") + option);
    if (!dry_run()) {  // a dry run makes nothing
      traces = std::make_unique<io::StagedFolder>(trace_dir);
      options.csv_dir = traces->path().string();
      std::ofstream(traces->path() / kTraceMarker) << "traces written by elbench run; the next run into this "
                                                      "folder replaces it whole\n";
    }
  }
  const std::string json_path = vm.count("json") ? path_option(vm, "json") : "";
  // A JSON file inside the trace folder is written once that folder is in place.
  const bool json_in_traces = !trace_dir.empty() && !json_path.empty() &&
                              std::filesystem::absolute(json_path).lexically_normal().parent_path() == trace_dir;
  if (!json_path.empty() && !json_in_traces) io::check_file_target(json_path);
  if (!json_path.empty()) io::check_not_an_input(json_path, "--json", command_inputs(vm, file, s.plant_file));
  if (dry_run()) return dry_run_done("run");
  io::Progress progress("runs", chosen.size() * static_cast<std::size_t>(repeat.replicas), progress_option(vm), std::cerr);
  options.on_run_done = [&progress] { progress.step(); };
  const auto replicas = study::run_replicas(s, options, repeat);
  progress.finish();
  const std::vector<study::ControllerRun>& runs = replicas.front();
  std::vector<study::CrossCheck> checks;
  if (checking) checks = study::cross_check(s, runs, check_integrator, options.threads);
  if (!vm.count("quiet")) io::print_table(std::cout, s, runs, checking ? &checks : nullptr);
  if (checking && !vm.count("quiet")) io::print_cross_check(std::cout, runs, checks);
  std::optional<study::EnsembleSummary> ensemble;
  if (repeat.replicas > 1) {
    ensemble = study::summarize_ensemble(replicas, against);
    if (!vm.count("quiet")) io::print_ensemble(std::cout, *ensemble, repeat, s.plant->joint_names());
  }
  const std::optional<io::EnsembleReport> report =
      ensemble ? std::optional<io::EnsembleReport>(io::EnsembleReport{replicas, *ensemble, repeat}) : std::nullopt;
  const std::string command = command_line("run", args);
  const std::string summary = io::json_summary(s, runs, {io::sha256_hex(text), sets, text, command}, checking ? &checks : nullptr,
                                               report ? &*report : nullptr);
  if (traces) {
    // Beside the traces, so scripts/plot knows outcomes, payloads and the window.
    io::write_file_atomically(traces->path() / "summary.json", summary);
    traces->commit();
  }
  if (!json_path.empty()) io::write_file_atomically(json_path, summary);
  return 0;
}

}  // namespace elbench::cli
