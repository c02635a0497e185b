// elbench check: what a run would make of an arm, before it starts. On a
// URDF, every implausible link: what the reading does with it (refuses it,
// or mends it, or keeps it with a note) and the remedy that passes it. On a
// scenario, also the stiffness along its reference, joint by joint: the
// smallest effective inertia, a unit gain's loop rate and the disturbance's
// acceleration there, the explicit step it allows and what a run costs.
// It reports: exit 0 whatever it finds, 2 for a file it cannot read.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_support.hpp"
#include "elbench/base/printable.hpp"
#include "elbench/base/wrapped_text.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/model/mjcf_chain.hpp"
#include "elbench/model/urdf_chain.hpp"
#include "elbench/model/urdf_plant.hpp"
#include "elbench/model/xml_file.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/loop_stiffness.hpp"
#include "elbench/scenario/stiffness_check.hpp"
#include "inertia_flags.hpp"
#include "plugins.hpp"

namespace elbench::cli {
namespace {

/// `text` wrapped to the terminal's width, a line of its own.
void say(std::ostream& out, const std::string& text, int indent) {
  out << wrapped(text, kTerminalWidth, indent, false) << "\n";
}

/// One finding: the reading's outcome as its first word, the remedy below.
void print_finding(std::ostream& out, const model::LinkFinding& f) {
  const char* kind = f.refused ? "refused" : f.remedy.empty() ? "mended " : "note   ";
  say(out, std::string("  ") + kind + "  link '" + printable(f.link) + "': " + printable(f.problem) +
               (f.refused ? "" : "; " + printable(f.outcome)),
                 11);
  if (!f.remedy.empty()) say(out, "           remedy: " + printable(f.remedy), 19);
}

void print_rules(std::ostream& out, double reach) {
  say(out, "rules: a link's mass is 0 (a frame) or within [1e-06, 1e4] kg (below a milligram it is taken as a "
                 "massless frame); its inertia is positive definite, its principal moments meet the triangle "
                 "inequality, and its radius of gyration √(I_max/m) is within the arm's reach (" +
                     describe(reach) + " m)",
                 7);
}

/// MuJoCo's compiler checks an MJCF's inertias as it reads them, and its
/// <compiler> flags are the remedies: what is left to say is that it passed.
int check_mjcf(const std::string& file) {
  const auto bodies = model::mjcf_bodies(file);
  say(std::cout, file + ": " + std::to_string(bodies.size() - 1) +
                           " bodies, compiled by MuJoCo 2.2, whose checks of every inertia passed (its <compiler> "
                           "flags balanceinertia, boundmass and boundinertia are an MJCF's remedies; a refusal names "
                           "them). Check a scenario that uses it for its stiffness",
                       2);
  return 0;
}

int check_urdf(const po::variables_map& vm, const std::string& file) {
  model::UrdfChainRequest request{file, vm.count("base") ? vm["base"].as<std::string>() : "",
                                  vm.count("tip") ? vm["tip"].as<std::string>() : ""};
  request.remedies = inertia_remedies(vm);
  const model::InertialCheck check = model::check_urdf_inertials(request);
  say(std::cout,
      file + ": " + std::to_string(check.links) + " links checked, " +
          (request.tip.empty() ? "every one below the base (--tip checks what one chain moves)"
                               : "those the chain to '" + printable(request.tip) + "' moves"),
      2);
  print_rules(std::cout, check.reach);
  int refused = 0;
  for (const auto& f : check.findings) print_finding(std::cout, f), refused += f.refused;
  if (check.findings.empty()) {
    std::cout << "no finding\n";
  } else {
    say(std::cout, std::to_string(check.findings.size()) + " finding(s), " + std::to_string(refused) +
                         " refused: a run stops at a refused link. A remedy is a plant key of the scenario, the flag of "
                         "the same name here and in inspect (--balance-inertia), and Python's keyword "
                         "(balance_inertia=True)",
                         0);
  }
  return 0;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

void print_joints(std::ostream& out, const scenario::Scenario& s) {
  say(out, "the arm along the reference (101 poses, no payload): a joint is stiff where its effective inertia "
           "m_eff = 1/(M⁻¹)_ii is under " + describe(scenario::kStiffInertia) +
           " kg·m², where a unit gain (1 N·m per rad/s) gives its loop a rate over 1e3 1/s",
      2);
  out << "  " << "joint" << std::string(11, ' ') << io::pad("m_eff (kg·m²)", 14) << io::pad("at (s)", 9)
      << io::pad("unit-gain rate (1/s)", 22) << io::pad("disturbance/m_eff", 19) << io::pad("armature to lift", 18) << "\n";
  for (const auto& j : scenario::joint_stiffness(s)) {
    const std::string name = printable(j.joint);
    out << "  " << name << std::string(static_cast<std::size_t>(std::max(1, 27 - display_width(name))), ' ')
        << io::pad(number(j.inertia), 14) << io::pad(number(j.time), 9) << io::pad(number(j.rate()), 22)
        << io::pad(number(j.acceleration), 19) << io::pad(j.stiff() ? number(j.armature_to_lift()) : "-", 18)
        << (j.stiff() ? "  stiff" : "") << "\n";
  }
}

void print_laws(std::ostream& out, const scenario::Scenario& s) {
  say(out, "each law's loop linearised on the reference (e = 0, its z(0), at 11 times): its fastest rate bounds an "
           "explicit scheme's step to 3.3/rate (dopri5's stability bound), at most simulation.max_step " +
           describe(s.simulation.max_step) + " s; the time is 6 right-hand sides a step at their cost measured here",
      2);
  out << "  " << "law" << std::string(24, ' ') << io::pad("rate (1/s)", 12) << io::pad("at (s)", 9)
      << io::pad("explicit step (s)", 19) << io::pad("steps a run", 13) << io::pad("RHS (µs)", 10) << io::pad("run (s)", 10) << "\n";
  for (const auto& loop : scenario::loop_stiffness(s)) {
    const std::string name = printable(loop.law);
    out << "  " << name << std::string(static_cast<std::size_t>(std::max(1, 27 - display_width(name))), ' ');
    if (!loop.evaluated) {
      out << "  not evaluated: the law is undefined on the reference\n";
      continue;
    }
    out << io::pad(number(loop.rate), 12) << io::pad(number(loop.time), 9) << io::pad(number(loop.explicit_step()), 19)
        << io::pad(number(scenario::least_steps(s, loop)), 13) << io::pad(number(loop.rhs_cost * 1e6), 10)
        << io::pad(number(scenario::least_run_time(s, loop)), 10) << "\n";
  }
  say(out, "(at least: the adaptive states' own rates, an error off the reference and rejected steps come on top; an "
           "implicit scheme, simulation.integrator: cvode_bdf, is not held to the step)",
      3);
}

int check_scenario(const po::variables_map& vm, const std::string& file) {
  const std::vector<std::string> sets = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  const scenario::Scenario s = scenario::parse_scenario(scenario::read_scenario_file(file), file, sets);
  std::cout << file << ": " << printable(s.plant_label) << ", " << s.dofs() << " joints, " << s.controllers.size()
            << " laws, " << describe(s.simulation.duration) << " s\n";
  if (const auto* urdf = dynamic_cast<const model::UrdfPlant*>(s.plant.get())) {
    const auto& warnings = urdf->description().warnings;
    std::cout << (warnings.empty() ? "the plant's file: no finding\n" : "the plant's file:\n");
    for (const auto& w : warnings) say(std::cout, "  " + printable(w), 4);
  }
  print_joints(std::cout, s);
  print_laws(std::cout, s);
  const bool stiff = !scenario::stiffness_warning(s).empty();
  std::cout << (stiff ? "a stiff arm: its warning is said on stderr, as run says it\n" : "no joint is stiff\n");
  return 0;
}

bool is_scenario(const std::string& file) {
  const auto ext = std::filesystem::path(file).extension();
  return ext == ".yaml" || ext == ".yml";
}

}  // namespace

po::options_description check_options() {
  po::options_description o("check options");
  o.add_options()("base", po::value<std::string>(), "the chain's base link (default: the file's root)")(
      "tip", po::value<std::string>(), "check only the links the chain to this tip moves, as a run would")(
      "set", po::value<std::vector<std::string>>()->composing(), "a scenario's override key.path=value, as run's")(
      "plugin", po::value<std::vector<std::string>>()->composing(), kPluginHelp)("help,h", "print this help");
  o.add(inertia_options());
  return o;
}

int check_command(const std::vector<std::string>& args) {
  const po::options_description opts = check_options();
  const po::variables_map vm = parse_scenario_command(args, opts);
  load_plugin_options(vm);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  if (!vm.count("scenario")) throw UsageError("check needs a FILE.urdf or a SCENARIO.yaml");
  const std::string file = vm["scenario"].as<std::string>();
  if (is_scenario(file)) return check_scenario(vm, file);
  if (vm.count("set")) throw UsageError("--set changes a scenario: a URDF or MJCF file takes none");
  try {
    if (model::read_xml_file(file, "URDF or MJCF").shape.root == "mujoco") return check_mjcf(file);
    return check_urdf(vm, file);
  } catch (const ParameterError& e) {  // the file's fault, not the command line's: no usage text
    std::cerr << "elbench: " << file << ": " << e.key() << ": " << printable(e.what()) << "\n";
    return 2;
  }
}

}  // namespace elbench::cli
