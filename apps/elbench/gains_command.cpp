// elbench gains: every gain a controller type reads, with its default, as
// the law itself asks for them (its reader's record, so the list cannot
// drift from the code), and the range elbench tune searches where it does.
#include <iostream>
#include <memory>

#include "cli_support.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/model/two_link_arm.hpp"

namespace elbench::cli {
namespace {

void print_gains(std::ostream& out, const control::ControllerType& t, int dofs) {
  out << t.name << ": " << t.summary << "\n";
  control::ControllerContext ctx;
  ctx.dofs = dofs;
  // A model-based law is built on the two-link arm here: its gains' defaults
  // do not depend on the arm.
  if (t.uses_model) ctx.model = std::make_shared<model::TwoLinkArm>();
  ctx.torque_limit = Vector::Constant(dofs, 1.0);  // a law's tau_max defaults to the plant's: stand-in limits
  ParameterReader reader;
  try {
    (void)t.make(reader, ctx);
  } catch (const std::exception& e) {
    out << "  (cannot be built without gains: " << e.what() << ")\n";
    return;
  }
  for (const auto& asked : reader.asked()) {
    std::string tuned;
    for (const auto& g : t.tunable) {
      if (g.key != asked.key) continue;
      tuned = "tune searches [" + describe(g.low) + ", " + describe(g.high) + "]" + (g.log ? ", log" : "");
    }
    out << "  " << io::pad(asked.key, 18, false) << (tuned.empty() ? asked.fallback : io::pad(asked.fallback, 18, false) + tuned)
        << "\n";
  }
  out << "  " << io::pad("integrator", 18, false) << "the scenario's (simulation.integrator)\n";
  if (t.uses_model) {
    out << "  " << io::pad("model_payload", 18, false) << control::PayloadKnowledge::name(t.default_payload)
        << " (none, true, or a mass in kg: what its model assumes of the payload)\n";
  }
}

}  // namespace

po::options_description gains_options() {
  po::options_description o("gains options");
  o.add_options()("dofs", po::value<int>()->default_value(2), "the joint count the defaults are shown for")(
      "plugin", po::value<std::vector<std::string>>()->composing(), kPluginHelp)("help,h", "print this help");
  return o;
}

int gains_command(const std::vector<std::string>& args) {
  const po::options_description opts = gains_options();
  po::options_description hidden;
  hidden.add_options()("types", po::value<std::vector<std::string>>());
  const po::variables_map vm = parse_command(args, opts, hidden, "types", -1);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  load_plugin_options(vm);
  const int dofs = vm["dofs"].as<int>();
  if (dofs < 1 || dofs > kMaxJoints) throw UsageError("--dofs: must be from 1 to " + std::to_string(kMaxJoints));
  std::vector<const control::ControllerType*> types;
  if (vm.count("types")) {
    for (const auto& name : vm["types"].as<std::vector<std::string>>()) {
      const auto* t = control::controller_types().find(name);
      if (!t) throw UsageError("unknown controller type '" + name + "'; valid types: " + control::controller_types().names());
      types.push_back(t);
    }
  } else {
    for (const auto& t : control::controller_types().entries()) types.push_back(&t);
  }
  std::cout << "gains each controller type reads, with their defaults (" << dofs << " joints; a per-joint gain takes\n"
            << "one number for every joint or a list of one per joint):\n\n";
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (i) std::cout << "\n";
    print_gains(std::cout, *types[i], dofs);
  }
  return 0;
}

}  // namespace elbench::cli
