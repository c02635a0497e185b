// Branches off a URDF chain (a gripper, fingers, a sensor, a tool flange)
// folded into the chain link they hang from, as Pinocchio's
// buildReducedModel and Drake's welds do: every joint in a branch is held
// at one position and the branch's mass and inertia join that link's.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/tree.hpp>
#include <map>
#include <string>
#include <urdf_model/model.h>
#include <vector>

namespace elbench::model {

/// A joint off the chain and the position it is held at.
struct LockedJoint {
  std::string name;
  double position = 0.0;  ///< rad (revolute, continuous) or m (prismatic); 0 for floating and planar joints
  std::string unit;       ///< "rad", "m", or "" for a joint with no position (floating, planar)
  std::string why;        ///< how the position was chosen ("given", "its zero", "mimics X", ...)
};

/// What was folded into one chain link.
struct FoldedBranch {
  std::string into;                ///< the chain link the branch hangs from
  std::vector<std::string> links;  ///< the branch's links that carry mass
  double mass = 0.0;               ///< their mass (kg)
};

/// Everything folded, and the joints held to do it.
struct BranchFolding {
  std::vector<FoldedBranch> branches;  ///< one per chain link that gained mass, base to tip
  std::vector<LockedJoint> locked;     ///< the moving joints held under mass, depth first from the base
};

/// Adds every massive branch below a chain link to that link's segment of
/// `chain` (exact: each body's spatial inertia moved into the link's frame,
/// the parallel-axis theorem in KDL's Frame * RigidBodyInertia). `path`
/// holds the joints from base to tip; `tree` is kdl_parser's reading of
/// `model`. Each moving joint in a branch is held at `positions[name]`,
/// else, for a mimic joint, at its multiplier times its leader's position
/// plus its offset, else at its zero (at the nearest limit when zero is
/// outside them). Branches off the base are left out: the base does not
/// move. Throws ParameterError ("locked_joints.NAME") for a position that
/// names no joint of the file, a joint on the chain, a fixed, floating or
/// planar joint, a value outside the joint's limits, or a mimic joint whose
/// leader is on the chain (a coupling a rigid fold cannot keep).
BranchFolding fold_branches(const urdf::ModelInterface& model, const KDL::Tree& tree,
                            const std::vector<urdf::JointConstSharedPtr>& path,
                            const std::map<std::string, double>& positions, KDL::Chain& chain);

/// One line for the user: what was folded where, with its mass, and which
/// joints were held at what; "" when nothing with mass was folded.
std::string describe_folding(const BranchFolding& folding);

}  // namespace elbench::model
