// A serial chain read from an MJCF (MuJoCo) file: MuJoCo 2.2 reads and
// compiles the file (its <default> classes, includes, units and angle
// conventions included), and its compiled bodies, joints and actuators
// become the own kernel's description (model/chain_dynamics.hpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "elbench/model/chain_plant.hpp"

struct mjModel_;

namespace elbench::model {

struct MjcfChainRequest {
  std::string file;
  std::string base;  ///< a body; empty: the world
  std::string tip;   ///< a body (its origin) or a site (its position)
  /// Where joints off the chain are held (rad or m, by joint name); the
  /// others at their reference (MuJoCo's qpos0, the joint's `ref`).
  std::map<std::string, double> locked_joints{};
  std::string payload_body;  ///< the body the payload rides on; empty: the tip's
  /// The payload's centre in that body's frame (m); none: the tip's point
  /// when the payload rides on the tip's body, else the body's origin.
  std::optional<Eigen::Vector3d> payload_offset{};
  Eigen::Vector3d payload_gyration{0, 0, 0};  ///< radii of gyration along that body's axes (m)
};

/// The chain between base and tip, with what the file says of each joint.
struct MjcfChain {
  ChainDescription description;
  ChainJoints joints;
  Vector damping;       ///< `damping` (N·m·s/rad or N·s/m)
  Vector armature;      ///< `armature`, in M as MuJoCo's mass matrix has it (kg·m² or kg)
  Vector frictionloss;  ///< `frictionloss` (N·m or N), a constraint in MuJoCo
  Eigen::Vector3d gravity;  ///< the file's <option gravity>, in the base body's frame
  /// The keyframe named "home", else the first, on the chain's joints.
  std::optional<Vector> home;
  std::vector<std::string> notes;  ///< what was left out, stood in for or held, one line each
};

/// Reads and checks the chain. Throws ParameterError naming the key
/// ("file", "base", "tip", "payload_body", "locked_joints.NAME") with the
/// rule broken: a file MuJoCo 2.2 cannot compile (its message, and the
/// feature when it is one of a later MuJoCo); a file that is not MJCF;
/// a body or site that does not exist; a tip not below the base; a base
/// that moves; a free or ball joint, a joint with a spring, or a joint
/// coupled to another (an equality or tendon) between them; more joints
/// than elbench simulates ("tip", as the couplings and springs: another
/// tip may avoid them); a body whose inertia MuJoCo would take from a mesh
/// the folder does not hold.
MjcfChain read_mjcf_chain(const MjcfChainRequest& request);

/// A body of the file as MuJoCo compiled it, for a look at the tree.
struct MjcfBody {
  struct Joint {
    std::string name, type;  ///< type: "hinge", "slide", "ball" or "free"
  };
  std::string name;
  int parent = -1;                 ///< its parent's index in the list; −1 for the world
  std::vector<Joint> joints;       ///< its joints, in MuJoCo's order
  double mass = 0.0;               ///< kg
  std::vector<std::string> sites;  ///< the sites on it, which a chain can end at too
};

/// Every body of the file, the world first, parents before children.
/// Throws ParameterError("file") as read_mjcf_chain does.
std::vector<MjcfBody> mjcf_bodies(const std::string& file);

/// MuJoCo's own compiled model of the file, missing meshes stood in for as
/// read_mjcf_chain does: for comparing the kernel with MuJoCo's dynamics.
std::shared_ptr<mjModel_> compile_mjcf(const std::string& file);

}  // namespace elbench::model
