// elbench inspect on an MJCF file: the body tree as MuJoCo compiled it, the
// bodies and sites a chain can end at, and with a tip the chain's joints,
// what the file says of each, what was folded or stood in for, and M(q),
// G(q) at a pose.
#include <algorithm>
#include <iostream>

#include "elbench/base/printable.hpp"
#include "elbench/model/mjcf_chain.hpp"
#include "elbench/model/parameter_error.hpp"
#include "inspect_chain.hpp"

namespace elbench::cli {
namespace {

void print_tree(std::ostream& out, const std::vector<model::MjcfBody>& bodies) {
  std::vector<int> depth(bodies.size(), 0);
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    depth[b] = depth[static_cast<std::size_t>(bodies[b].parent)] + 1;
    out << std::string(static_cast<std::size_t>(2 * depth[b]), ' ');
    for (const auto& j : bodies[b].joints) out << printable(j.name) << " (" << j.type << ") → ";
    out << printable(bodies[b].name);
    if (bodies[b].mass > 0) out << ", " << describe(bodies[b].mass) << " kg";
    for (const auto& s : bodies[b].sites) out << " [site " << printable(s) << "]";
    out << "\n";
  }
}

/// The bodies and sites below the base a chain can end at, with their
/// moving joint counts: each below the base whose path from it has a hinge
/// or slide joint and no free or ball one, found from the tree in one pass.
/// What else the reader refuses of a chain (a coupling, a spring on it) is
/// said when that tip is chosen.
void print_tips(std::ostream& out, const std::string& base, const std::vector<model::MjcfBody>& bodies) {
  int top = 0;
  if (!base.empty()) {
    const auto it = std::find_if(bodies.begin(), bodies.end(), [&](const model::MjcfBody& b) { return b.name == base; });
    if (it == bodies.end()) throw ParameterError("base", "no body '" + printable(base) + "' in the file");
    top = static_cast<int>(it - bodies.begin());
  }
  // Parents come before children: one pass down the list carries each path's count.
  std::vector<int> joints(bodies.size(), -1);  // −1: not below the base, or past a joint a chain cannot have
  joints[static_cast<std::size_t>(top)] = 0;
  std::string tips;
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const int up = joints[static_cast<std::size_t>(bodies[b].parent)];
    if (up < 0 || static_cast<int>(b) == top) continue;
    int count = up;
    for (const auto& j : bodies[b].joints) count = (j.type == "hinge" || j.type == "slide") && count >= 0 ? count + 1 : -1;
    joints[b] = count;
    if (count <= 0) continue;
    tips += (tips.empty() ? "" : ", ") + printable(bodies[b].name) + " (" + std::to_string(count) + ")";
    for (const auto& site : bodies[b].sites) tips += ", " + printable(site) + " (" + std::to_string(count) + ")";
  }
  out << "possible tips from '" << printable(base.empty() ? "world" : base) << "' (moving joints): "
      << (tips.empty() ? "none" : tips) << "\n";
}

}  // namespace

int inspect_mjcf(const po::variables_map& vm, const std::string& file) {
  model::MjcfChainRequest request;
  request.file = file;
  request.base = vm.count("base") ? vm["base"].as<std::string>() : "";
  request.tip = vm.count("tip") ? vm["tip"].as<std::string>() : "";
  request.locked_joints = locked_joints(vm);
  const auto bodies = model::mjcf_bodies(file);
  double mass = 0.0;
  for (const auto& b : bodies) mass += b.mass;
  std::cout << file << ": MJCF, " << bodies.size() - 1 << " bodies, " << describe(mass) << " kg\n";
  print_tree(std::cout, bodies);
  print_tips(std::cout, request.base, bodies);
  if (request.tip.empty()) return 0;
  model::MjcfChain chain = model::read_mjcf_chain(request);
  print_joint_table(std::cout, chain.joints,
                    {{"damping", chain.damping}, {"armature", chain.armature}, {"frictionloss", chain.frictionloss}});
  for (const auto& note : chain.notes) std::cout << "note: " << note << "\n";
  model::ChainPlantOptions o;
  o.gravity = chain.gravity;
  o.viscous_friction = chain.damping;
  o.armature = chain.armature;
  if (chain.home) o.home = *chain.home;
  const model::ChainPlant plant("mjcf", chain.description, chain.joints, o);
  print_dynamics(std::cout, vm, plant, chain.joints);
  return 0;
}

}  // namespace elbench::cli
