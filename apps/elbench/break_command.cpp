// elbench break: each law's breaking point along one axis of a scenario.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "elbench/base/exact_text.hpp"
#include "elbench/base/units.hpp"
#include "elbench/base/wrapped_text.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/io/stats_json.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_template.hpp"
#include "elbench/sweep/sweep_plan.hpp"
#include "elbench/study/breaking_point.hpp"
#include "elbench/io/build_json.hpp"

namespace elbench::cli {
namespace {

using io::Json;
using io::maybe;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// The build's provenance and the inputs': the scenario's checksum and overrides.
Json provenance_json(const io::Provenance& provenance) {
  Json p = io::build_json();
  p["scenario_sha256"] = provenance.scenario_sha256;
  p["overrides"] = provenance.overrides;
  return p;
}

/// The runs' length a breaking point is for (s), or none where the axis is
/// the run length itself.
std::optional<double> run_length(const scenario::Scenario& s, const std::string& axis) {
  if (axis == "simulation.duration") return std::nullopt;
  return s.simulation.duration;
}

Json result_json(const std::string& scenario, const std::string& axis, const study::AxisSearch& search,
                 const std::vector<study::BreakingPoint>& found, const io::Provenance& provenance,
                 std::optional<double> duration) {
  Json controllers = Json::array();
  for (const auto& b : found) {
    Json points = Json::array();
    for (const auto& p : b.points) {
      points.push_back({{"value", p.value}, {"kept", p.kept}, {"replicas", p.replicas}, {"holds", p.holds},
                        {"kept_interval", {p.kept_share.lo, p.kept_share.hi}}});
    }
    controllers.push_back({{"name", b.controller}, {"verdict", study::to_string(b.verdict)},
                           {"holds_at", maybe(b.holds_at)}, {"breaks_at", maybe(b.breaks_at)}, {"points", points},
                           {"stopped_early", b.stopped_early.empty() ? Json(nullptr) : Json(b.stopped_early)}});
  }
  return {{"scenario", scenario},
          {"axis", axis},
          {"from", search.from},
          {"to", search.to},
          {"scale", search.log ? "log" : "linear"},
          {"steps", search.steps},
          {"replicas", search.repeat.replicas},
          {"perturbation_deg", search.repeat.perturbation * kDegPerRad},
          {"share", search.share},
          {"duration_s", duration ? Json(*duration) : Json(nullptr)},
          {"controllers", controllers},
          {"provenance", provenance_json(provenance)}};
}

void print_result(std::ostream& out, const std::string& scenario, const std::string& axis,
                  const study::AxisSearch& search, const std::vector<study::BreakingPoint>& found,
                  std::optional<double> duration) {
  // A breaking point is for a run length: a law that holds over 60 s may stop within 150 s.
  const std::string length =
      duration ? "; over runs of " + number(*duration) + " s (a longer run may break sooner: --set simulation.duration)"
               : "";
  out << wrapped("breaking points of " + scenario + " along " + axis + ", from " + number(search.from) + " to " +
                     number(search.to) + (search.log ? " (log scale)" : "") + "; " +
                     std::to_string(search.repeat.replicas) + " replicas a value (q(0) within ±" +
                     number(search.repeat.perturbation * kDegPerRad) + " deg); a law holds where at least " +
                     number(100 * search.share) + " % of them complete with the true bound kept" + length,
                 kTerminalWidth, 2, false)
      << "\n\n";
  for (const auto& b : found) {
    std::string verdict;
    if (b.verdict == study::BreakVerdict::bracketed) {
      verdict = "breaks between " + number(b.holds_at) + " (holds) and " + number(b.breaks_at);
    } else if (b.verdict == study::BreakVerdict::holds_throughout) {
      verdict = "holds up to " + number(search.to);
    } else {
      verdict = "does not hold at " + number(search.from);
    }
    std::string points;
    for (const auto& p : b.points) {
      points += (points.empty() ? "" : ", ") + number(p.value) + ": " + std::to_string(p.kept) + "/" +
                std::to_string(p.replicas);
    }
    char name[32];
    std::snprintf(name, sizeof name, "%-16s ", b.controller.c_str());
    out << name << verdict << "\n" << std::string(17, ' ') << "kept / replicas at " << points << "\n";
    if (!b.stopped_early.empty()) out << std::string(17, ' ') << "bisection stopped: " << b.stopped_early << "\n";
  }
}

}  // namespace

po::options_description break_options() {
  po::options_description o("break options");
  o.add_options()("axis", po::value<std::string>(), "the scenario key to vary (a number), e.g. plant.torque_limit")(
      "from", po::value<double>(), "the easy end of the axis, where the laws should keep their bound")(
      "to", po::value<double>(), "the hard end")("log", "bisect in log space")(
      "steps", po::value<int>()->default_value(6), "bisection steps after the two ends (1 to 30)")(
      "replicas", po::value<int>()->default_value(6), "replicas at each value (1 to 10000)")(
      "share", po::value<double>()->default_value(0.5),
      "a law holds at a value when at least this share of replicas complete with the bound kept (0 < S <= 1)")(
      "perturbation-deg", po::value<double>()->default_value(1e-6), "half-width (deg) of each replica's q(0) move")(
      "controllers", po::value<std::string>(), "comma-separated controller names (default: all)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a scenario value, repeatable")(
      "json", po::value<std::string>(), "write every evaluated point to FILE")(
      "threads", threads_value(), "worker threads (0: one per core)")(
      "plugin", po::value<std::vector<std::string>>()->composing(), kPluginHelp)("quiet,q", "print no table")(
      "help,h", "print this help");
  return o;
}

int break_command(const std::vector<std::string>& args) {
  const po::options_description opts = break_options();
  const po::variables_map vm = parse_scenario_command(args, opts);
  load_plugin_options(vm);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  if (!vm.count("scenario")) throw UsageError("break needs a SCENARIO.yaml");
  for (const char* key : {"axis", "from", "to"}) {
    if (!vm.count(key)) throw UsageError(std::string("break needs --") + key);
  }
  study::AxisSearch search;
  search.from = vm["from"].as<double>();
  search.to = vm["to"].as<double>();
  search.log = vm.count("log") > 0;
  search.steps = vm["steps"].as<int>();
  search.share = vm["share"].as<double>();
  search.repeat.replicas = vm["replicas"].as<int>();
  const double perturbation = vm["perturbation-deg"].as<double>();
  search.repeat.perturbation = perturbation / kDegPerRad;
  if (!std::isfinite(search.from) || !std::isfinite(search.to) || search.from == search.to) {
    throw UsageError("--from and --to: two different finite numbers");
  }
  if (search.log && !(search.from * search.to > 0)) throw UsageError("--log: --from and --to must be non-zero, of one sign");
  if (search.steps < 1 || search.steps > 30) throw UsageError("--steps: must be a whole number from 1 to 30");
  if (search.repeat.replicas < 1 || search.repeat.replicas > 10000) throw UsageError("--replicas: must be from 1 to 10000");
  if (!(search.share > 0 && search.share <= 1)) throw UsageError("--share: must be above 0 and at most 1");
  if (!(perturbation >= 0 && perturbation <= 1)) throw UsageError("--perturbation-deg: must be from 0 to 1 deg");

  const std::string file = vm["scenario"].as<std::string>();
  const std::string axis = vm["axis"].as<std::string>();
  std::vector<std::string> sets = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  const std::string text = scenario::read_scenario_file(file);
  // Parsed once, its plant built once: the search builds a scenario per probe.
  const scenario::ScenarioTemplate base(text, file, sets);
  const auto scenario_at = [&](double v) {
    return base.variant({{"--set", {axis + "=" + exact_text(v)}}});
  };
  // Both ends are checked before the work: a key or value the scenario
  // refuses is exit 2 now, not after minutes of runs.
  const scenario::Scenario s = scenario_at(search.from);
  scenario_at(search.to);
  std::vector<std::string> controllers;
  try {
    for (const auto& c : study::select_controllers(s, vm.count("controllers") ? controller_list(vm) : std::vector<std::string>{})) {
      controllers.push_back(c.name);
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--controllers: ") + e.what());
  }
  const std::string json_path = vm.count("json") ? path_option(vm, "json") : "";
  if (!json_path.empty()) io::check_file_target(json_path);
  if (dry_run()) return dry_run_done("break");
  const auto found = study::find_breaking_points(scenario_at, controllers, search, thread_option(vm));
  if (!vm.count("quiet")) print_result(std::cout, s.name, axis, search, found, run_length(s, axis));
  if (!json_path.empty()) {
    const std::string command = command_line("break", args);
    io::write_file_atomically(json_path,
                              result_json(s.name, axis, search, found, {io::sha256_hex(text), sets, text, command}, run_length(s, axis))
                                      .dump(2) +
                                  "\n");
  }
  return 0;
}

}  // namespace elbench::cli
