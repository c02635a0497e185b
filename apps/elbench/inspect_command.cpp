// elbench inspect: what elbench makes of a URDF file before a scenario
// uses it: the tree, the links a chain can end at, and with a tip the
// chain's joints and limits, what is folded into it, and M(q), G(q) at a
// pose. An MJCF file goes to inspect_mjcf.cpp.
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include "cli_support.hpp"
#include "elbench/base/printable.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/model/urdf_plant.hpp"
#include "elbench/model/xml_file.hpp"
#include "inertia_flags.hpp"
#include "inspect_chain.hpp"

namespace elbench::cli {
namespace {

const char* joint_type(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FIXED: return "fixed";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    default: return "unknown";
  }
}

double mass_of(const urdf::Link& link) { return link.inertial ? link.inertial->mass : 0.0; }

/// The tree from the root, a link per line, indented by depth, with the
/// joint that moves it and its mass.
void print_tree(std::ostream& out, const urdf::ModelInterface& model) {
  const std::function<void(const urdf::LinkConstSharedPtr&, int)> visit = [&](const urdf::LinkConstSharedPtr& link,
                                                                             int depth) {
    out << std::string(static_cast<std::size_t>(2 + 2 * depth), ' ');
    // Names as the file spells them, control characters escaped: a name may hold terminal escape codes.
    if (link->parent_joint) out << printable(link->parent_joint->name) << " (" << joint_type(link->parent_joint->type) << ") → ";
    out << printable(link->name);
    if (mass_of(*link) > 0) out << ", " << describe(mass_of(*link)) << " kg";
    out << "\n";
    for (const auto& child : link->child_links) visit(child, depth + 1);
  };
  visit(model.getRoot(), 0);
}

/// The links a chain from the request's base can end at, with their moving
/// joint counts: those read_urdf_chain accepts (it is asked, so the rule is
/// the run's). A refusal of the file itself is the file's, not a tip's:
/// it is raised, so "none" never hides it.
void print_tips(std::ostream& out, const model::UrdfChainRequest& request, const urdf::ModelInterface& model,
                const std::string& base) {
  std::ostringstream tips;
  int count = 0;
  for (const auto& [name, link] : model.links_) {
    if (name == base) continue;
    model::UrdfChainRequest asked = request;
    asked.tip = name;
    try {
      const auto chain = model::read_urdf_chain(asked);
      tips << (count++ ? ", " : "") << printable(name) << " (" << chain.joint_names.size() << ")";
    } catch (const ParameterError& e) {
      if (e.key() == "file") throw;
      // else not a possible tip: above the base, beside it, or past a joint a chain cannot have
    }
  }
  out << "possible tips from '" << printable(base) << "' (moving joints): " << (count ? tips.str() : "none") << "\n";
}

void print_chain(std::ostream& out, const po::variables_map& vm, const model::UrdfChain& chain) {
  const model::ChainJoints joints{chain.joint_names, chain.lower, chain.upper, chain.effort, chain.prismatic};
  print_joint_table(out, joints, {{"damping", chain.damping}});
  if (!chain.folded.empty()) out << printable(chain.folded) << "\n";
  for (const auto& w : chain.warnings) out << "warning: " << printable(w) << "\n";
  model::UrdfPlantOptions o;
  o.payload_link = chain.chain.segments.back().getName();
  const model::UrdfPlant plant(model::UrdfChain(chain), o);
  print_dynamics(out, vm, plant, joints);
}

}  // namespace

po::options_description inspect_options() {
  po::options_description o("inspect options");
  o.add_options()("base", po::value<std::string>(), "the chain's base link or MJCF body (default: the file's root)")(
      "tip", po::value<std::string>(),
      "the chain's tip link (MJCF: body or site): print its joints, what is folded into it, M(q) and G(q)")(
      "q-deg", po::value<std::vector<double>>()->multitoken()->composing(),
      "the pose for M(q) and G(q), one value per joint (default: each joint's zero, or its limits' middle)")(
      "lock", po::value<std::vector<std::string>>()->composing(),
      "hold a joint off the chain at a position: --lock NAME=VALUE (rad or m), as plant.locked_joints")(
      "help,h", "print this help");
  o.add(inertia_options());
  return o;
}

int inspect_command(const std::vector<std::string>& args) {
  const po::options_description opts = inspect_options();
  const po::variables_map vm = parse_scenario_command(args, opts);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  if (!vm.count("scenario")) throw UsageError("inspect needs a FILE.urdf or FILE.xml (MJCF)");
  const std::string file = vm["scenario"].as<std::string>();
  model::UrdfChainRequest request{file, vm.count("base") ? vm["base"].as<std::string>() : "",
                                  vm.count("tip") ? vm["tip"].as<std::string>() : ""};
  request.remedies = inertia_remedies(vm);
  request.locked_joints = locked_joints(vm);
  try {
    if (model::read_xml_file(file, "URDF or MJCF").shape.root == "mujoco") return inspect_mjcf(vm, file);
    const auto model = model::read_urdf_model(file);
    std::map<std::string, int> types;
    double mass = 0.0;
    for (const auto& [name, joint] : model->joints_) ++types[joint_type(joint->type)];
    for (const auto& [name, link] : model->links_) mass += mass_of(*link);
    std::cout << file << ": " << model->links_.size() << " links, " << model->joints_.size() << " joints (";
    bool first = true;
    for (const auto& [type, count] : types) std::cout << (first ? "" : ", ") << count << " " << type, first = false;
    std::cout << "), " << describe(mass) << " kg\n";
    print_tree(std::cout, *model);
    for (const auto& [name, value] : request.locked_joints) {
      if (!model->getJoint(name)) throw ParameterError("locked_joints." + name, "no joint '" + name + "' in the file");
    }
    const std::string base = request.base.empty() ? model->getRoot()->name : request.base;
    if (!model->getLink(base)) throw ParameterError("base", "no link '" + base + "' in " + file);
    print_tips(std::cout, request, *model, base);
    if (!request.tip.empty()) print_chain(std::cout, vm, model::read_urdf_chain(request));
  } catch (const ParameterError& e) {  // the file's fault, not the command line's: no usage text
    std::cerr << "elbench: " << file << ": " << e.key() << ": " << printable(e.what()) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {  // what the plant refuses of the chain (over 32 joints): the file's too
    std::cerr << "elbench: " << file << ": " << printable(e.what()) << "\n";
    return 2;
  }
  return 0;
}

}  // namespace elbench::cli
