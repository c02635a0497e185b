#include "elbench/model/urdf_branches.hpp"

#include <algorithm>
#include <set>

#include "elbench/model/parameter_error.hpp"

namespace elbench::model {
namespace {

using urdf::Joint;

bool moves(const Joint& j) {
  return j.type == Joint::REVOLUTE || j.type == Joint::CONTINUOUS || j.type == Joint::PRISMATIC;
}

bool has_limits(const Joint& j) { return j.limits && j.type != Joint::CONTINUOUS; }

std::string key_of(const Joint& j) { return "locked_joints." + j.name; }

/// Walks the branches below the chain, holding their joints and summing
/// their inertia; one per fold.
class Folder {
 public:
  Folder(const urdf::ModelInterface& model, const KDL::Tree& tree, const std::set<std::string>& on_path,
         const std::map<std::string, double>& positions)
      : model_(model), tree_(tree), on_path_(on_path), positions_(positions) {}

  /// The spatial inertia of the body below `joint` (its child link and
  /// everything below that) in the frame of `joint`'s parent link; the links
  /// with mass are listed in `branch`, the joints held in `locked`.
  KDL::RigidBodyInertia below(const Joint& joint, FoldedBranch& branch, std::vector<LockedJoint>& locked) {
    visited_.insert(joint.name);
    const auto element = tree_.getSegment(joint.child_link_name);
    const KDL::Segment& segment = GetTreeElementSegment(element->second);
    KDL::RigidBodyInertia body = segment.getInertia();
    if (body.getMass() > 0.0) {
      branch.links.push_back(joint.child_link_name);
      branch.mass += body.getMass();
    }
    for (const auto& child : model_.getLink(joint.child_link_name)->child_joints) {
      body = body + below(*child, branch, locked);
    }
    // A massless frame (a TCP, a camera's optical frame) moves nothing:
    // where its joint would be held does not matter, so it is not asked.
    if (body.getMass() == 0.0 && !positions_.count(joint.name)) return body;
    const LockedJoint held = position_of(joint);
    if (!held.unit.empty() || joint.type == Joint::FLOATING || joint.type == Joint::PLANAR) {
      if (body.getMass() > 0.0) locked.push_back(held);
    }
    // kdl_parser made floating and planar joints fixed ones: their pose
    // ignores the position, which is their origin.
    return segment.pose(held.position) * body;
  }

  /// Whether a walk met `joint`: a position may be given only for such a joint.
  bool walked(const std::string& joint) const { return visited_.count(joint) > 0; }

 private:
  /// Where `joint` is held, and why there (memoized: a mimic's leader may be
  /// met twice).
  LockedJoint position_of(const Joint& joint) {
    if (const auto it = held_.find(joint.name); it != held_.end()) return it->second;
    LockedJoint held{joint.name, 0.0, "", ""};
    if (joint.type == Joint::FLOATING || joint.type == Joint::PLANAR) {
      held.why = "at its origin";
      return held_[joint.name] = held;
    }
    if (!moves(joint)) return held;  // fixed
    held.unit = joint.type == Joint::PRISMATIC ? "m" : "rad";
    const auto given = positions_.find(joint.name);
    if (given != positions_.end()) {
      held.position = given->second;
      held.why = "given";
    } else if (joint.mimic) {
      const auto leader = model_.getJoint(joint.mimic->joint_name);
      if (!leader) {
        throw ParameterError(key_of(joint), "joint '" + joint.name + "' mimics '" + joint.mimic->joint_name +
                                                "', which is no joint of the file");
      }
      if (on_path_.count(leader->name)) {
        throw ParameterError(key_of(joint), "joint '" + joint.name + "' off the chain mimics '" + leader->name +
                                                "' on it: a coupling a rigid fold cannot keep (give its position "
                                                "in plant.locked_joints to hold it there)");
      }
      if (!resolving_.insert(joint.name).second) {
        throw ParameterError(key_of(joint), "joint '" + joint.name + "' mimics itself through a cycle of mimic joints");
      }
      held.position = joint.mimic->multiplier * position_of(*leader).position + joint.mimic->offset;
      resolving_.erase(joint.name);
      held.why = "mimics " + leader->name;
    } else {
      held.why = "its zero";
      if (has_limits(joint) && joint.limits->lower > 0.0) {
        held.position = joint.limits->lower;
        held.why = "its lower limit, the nearest to zero";
      } else if (has_limits(joint) && joint.limits->upper < 0.0) {
        held.position = joint.limits->upper;
        held.why = "its upper limit, the nearest to zero";
      }
    }
    if (has_limits(joint) && !(held.position >= joint.limits->lower && held.position <= joint.limits->upper)) {
      throw ParameterError(key_of(joint), "joint '" + joint.name + "' would be held at " + describe(held.position) +
                                              " " + held.unit + " (" + held.why + "), outside its limits [" +
                                              describe(joint.limits->lower) + ", " + describe(joint.limits->upper) +
                                              "] " + held.unit);
    }
    return held_[joint.name] = held;
  }

  const urdf::ModelInterface& model_;
  const KDL::Tree& tree_;
  const std::set<std::string>& on_path_;
  const std::map<std::string, double>& positions_;
  std::map<std::string, LockedJoint> held_;
  std::set<std::string> resolving_;  ///< mimic joints whose leader is being resolved (a cycle guard)
  std::set<std::string> visited_;    ///< every joint of every branch walked
};

/// Each position must name a joint a fold can hold.
void check_positions(const urdf::ModelInterface& model, const std::set<std::string>& on_path,
                     const std::map<std::string, double>& positions) {
  for (const auto& [name, value] : positions) {
    const auto joint = model.getJoint(name);
    const std::string key = "locked_joints." + name;
    if (!joint) throw ParameterError(key, "no joint '" + name + "' in the file");
    if (on_path.count(name)) {
      throw ParameterError(key, "joint '" + name + "' is on the chain from base to tip: it is simulated, not held");
    }
    if (joint->type == Joint::FIXED) throw ParameterError(key, "joint '" + name + "' is fixed: there is nothing to hold");
    if (!moves(*joint)) {
      throw ParameterError(key, "joint '" + name + "' is floating or planar: it is held at its origin, with no position to give");
    }
  }
}

std::string number_and_unit(const LockedJoint& j) {
  return j.unit.empty() ? "" : " at " + describe(j.position) + " " + j.unit;
}

}  // namespace

BranchFolding fold_branches(const urdf::ModelInterface& model, const KDL::Tree& tree,
                            const std::vector<urdf::JointConstSharedPtr>& path,
                            const std::map<std::string, double>& positions, KDL::Chain& chain) {
  std::set<std::string> on_path;
  for (const auto& j : path) on_path.insert(j->name);
  check_positions(model, on_path, positions);
  Folder folder(model, tree, on_path, positions);
  BranchFolding out;
  for (KDL::Segment& segment : chain.segments) {
    FoldedBranch branch{segment.getName(), {}, 0.0};
    KDL::RigidBodyInertia added = KDL::RigidBodyInertia::Zero();
    for (const auto& joint : model.getLink(segment.getName())->child_joints) {
      if (!on_path.count(joint->name)) added = added + folder.below(*joint, branch, out.locked);
    }
    if (branch.links.empty()) continue;
    segment.setInertia(segment.getInertia() + added);
    out.branches.push_back(std::move(branch));
  }
  for (const auto& [name, value] : positions) {
    if (!folder.walked(name)) {
      throw ParameterError("locked_joints." + name, "joint '" + name + "' hangs off no moving link of the chain (it is "
                                                    "above the base link, or off the base itself): nothing folds it, "
                                                    "and nothing there moves");
    }
  }
  return out;
}

std::string describe_folding(const BranchFolding& folding) {
  if (folding.branches.empty()) return "";
  std::string line = "folded";
  for (std::size_t b = 0; b < folding.branches.size(); ++b) {
    const FoldedBranch& branch = folding.branches[b];
    line += std::string(b ? ";" : "") + " into '" + branch.into + "': ";
    for (std::size_t k = 0; k < branch.links.size(); ++k) line += (k ? ", " : "") + branch.links[k];
    line += " (" + describe(branch.mass) + " kg)";
  }
  if (!folding.locked.empty()) {
    line += "; held";
    for (std::size_t k = 0; k < folding.locked.size(); ++k) {
      const LockedJoint& j = folding.locked[k];
      line += std::string(k ? "," : "") + " " + j.name + number_and_unit(j) + " (" + j.why + ")";
    }
    line += " (plant.locked_joints sets them)";
  }
  return line;
}

}  // namespace elbench::model
