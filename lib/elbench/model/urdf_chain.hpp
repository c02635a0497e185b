// A serial chain read from a URDF file between a base and a tip link, with
// everything a plant needs from the file checked and kept.
#pragma once

#include <kdl/chain.hpp>
#include <map>
#include <memory>
#include <string>
#include <urdf_model/model.h>
#include <vector>

#include "elbench/model/joint_types.hpp"
#include "elbench/model/link_inertia.hpp"

namespace elbench::model {

/// What to read: the file, the chain's ends, and what to do with links
/// whose inertial is implausible (link_inertia.hpp).
struct UrdfChainRequest {
  std::string file;
  std::string base;  ///< empty: the URDF's root link
  std::string tip;
  InertiaRemedies remedies{};
  /// Where joints off the chain are held (rad or m, by joint name); the
  /// others at their zero (urdf_branches.hpp).
  std::map<std::string, double> locked_joints{};
};

/// The chain between base and tip: KDL's segments (fixed joints folded in as
/// segments without a joint), and per actuated joint (revolute, continuous
/// or prismatic, in base-to-tip order) its name, limits and damping.
struct UrdfChain {
  KDL::Chain chain;
  std::vector<std::string> joint_names;
  Vector lower, upper;  ///< position limits (rad or m); ±inf for continuous joints
  Vector effort;        ///< effort limits (N·m or N); +inf when the file gives none
  Vector damping;       ///< viscous friction (N·m·s/rad or N·s/m); 0 when none
  std::vector<bool> prismatic;  ///< per joint: moves along its axis (m), not about it (rad)
  std::vector<std::string> warnings;  ///< what the reading found and did, urdfdom's notes too, one line each
  /// Of those, the inconsistent inertias the request accepted as given
  /// (allow_inconsistent_inertia): asked for, so a run says them in one note.
  std::vector<LinkFinding> accepted;
  std::string folded;  ///< what was folded into the chain and which joints were held, one line; "" when nothing was
};

/// The file as urdfdom reads it, after the checks every use needs: a
/// regular, bounded, UTF-8 file urdfdom parses without error, whose links
/// form a tree. The links let go of each other when the last handle goes.
/// Throws ParameterError("file") naming what is wrong.
std::shared_ptr<urdf::ModelInterface> read_urdf_model(const std::string& file);

/// urdfdom's and kdl_parser's warnings since this thread's last
/// read_urdf_model, as they wrote them.
std::vector<std::string> parse_warnings();

/// Reads and checks the chain, with every branch off it folded into the
/// link it hangs from (urdf_branches.hpp). Throws ParameterError naming the
/// key ("file", "base", "tip", "locked_joints.NAME") with the rule broken:
/// a file that is not a bounded, UTF-8 URDF urdfdom parses without error;
/// joints that form a cycle; a link that does not exist or a tip not below
/// the base; a floating, planar or mimic joint between them; and in what
/// moves (the first chain link and everything below it): inverted limits,
/// negative damping, a link whose mass is negative or outside [1e-6, 1e4]
/// kg, or whose inertia is not positive definite or breaks the triangle
/// inequality of its principal moments, unless a remedy passes or mends it
/// (link_inertia.hpp; each said in `warnings`).
UrdfChain read_urdf_chain(const UrdfChainRequest& request);

/// What check_urdf_inertials found, in how many links, and the reach (m)
/// the placeholder rule held them to.
struct InertialCheck {
  std::vector<LinkFinding> findings;
  std::size_t links = 0;
  double reach = 0.0;
};

/// What the request's remedies find in the inertials of the links its chain
/// moves, or without a tip of every link below the base, refusals included
/// instead of raised: what `elbench check` lists. Throws ParameterError
/// only for the file itself, the base, the tip or a link_inertia entry.
InertialCheck check_urdf_inertials(const UrdfChainRequest& request);

}  // namespace elbench::model
