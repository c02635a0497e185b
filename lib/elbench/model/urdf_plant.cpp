#include "elbench/model/urdf_plant.hpp"

#include <algorithm>
#include <stdexcept>

#include "elbench/base/printable.hpp"
#include "elbench/base/say_once.hpp"
#include "elbench/model/kdl_chain.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/model/payload_gyration.hpp"
#include "elbench/model/physical_range.hpp"

namespace elbench::model {
namespace {

KDL::Vector to_kdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

/// The index of `link`'s segment in the chain.
std::size_t segment_of(const KDL::Chain& chain, const std::string& link) {
  for (std::size_t i = 0; i < chain.segments.size(); ++i) {
    if (chain.segments[i].getName() == link) return i;
  }
  throw ParameterError("payload_link", "'" + link + "' is not a link of the chain below the base");
}

/// 1 kg at the payload point with its radii of gyration, in its link's frame.
KDL::RigidBodyInertia unit_payload(const UrdfPlantOptions& o) {
  const Eigen::Vector3d& k = o.payload_gyration;
  return KDL::RigidBodyInertia(1.0, to_kdl(o.payload_offset),
                               KDL::RotationalInertia(k.x() * k.x(), k.y() * k.y(), k.z() * k.z()));
}

/// The chain as the kernel's description (the factory has refused a chain
/// longer than the kernel takes, naming the tip).
ChainDescription description_of(const UrdfChain& chain, const UrdfPlantOptions& o) {
  return describe_kdl_chain(chain.chain, segment_of(chain.chain, o.payload_link), unit_payload(o));
}

ChainJoints joints_of(const UrdfChain& chain) {
  return {chain.joint_names, chain.lower, chain.upper, chain.effort, chain.prismatic};
}

/// What the reading found, said once per process: a warning a finding, and
/// the inconsistencies the scenario accepted as given in one note (its
/// author's choice, not news at every run). The file's names are escaped:
/// a name may hold terminal escape codes.
void say_findings(const std::string& file, const UrdfChain& chain) {
  std::string accepted;
  for (const auto& f : chain.accepted) accepted += (accepted.empty() ? "" : ", ") + f.link;
  for (const auto& w : chain.warnings) {
    const bool asked = std::any_of(chain.accepted.begin(), chain.accepted.end(),
                                   [&](const LinkFinding& f) { return f.line() == w; });
    if (!asked) say_once("warning: " + file + ": " + printable(w));
  }
  if (!accepted.empty()) {
    say_once("note: " + file + ": inertia taken as given (allow_inconsistent_inertia) for " + printable(accepted) +
             "; elbench check says why");
  }
}

/// The inertia remedies a scenario's plant section asks for (link_inertia.hpp).
InertiaRemedies read_inertia_remedies(ParameterReader& r) {
  InertiaRemedies out;
  out.allow_inconsistent_inertia = r.choice("allow_inconsistent_inertia", "false", {"false", "true"}, "value") == "true";
  out.balance_inertia = r.choice("balance_inertia", "false", {"false", "true"}, "value") == "true";
  out.bound_mass = r.scalar("bound_mass", 0.0, Rule::nonnegative);
  if (out.bound_mass != 0.0) require_physical(out.bound_mass, "bound_mass", kUrdfLinkMass);
  out.bound_inertia = r.scalar("bound_inertia", 0.0, Rule::nonnegative);
  for (const auto& [link, entries] : r.lists_under("link_inertia", 6, Rule::finite)) {
    std::copy(entries.begin(), entries.end(), out.link_inertia[link].begin());
  }
  return out;
}

ChainPlantOptions chain_options(const UrdfChain& chain, const UrdfPlantOptions& o) {
  return {o.gravity, o.viscous_friction.size() ? o.viscous_friction : chain.damping, o.coulomb, o.armature, Vector()};
}

}  // namespace

UrdfPlant::UrdfPlant(UrdfChain chain, const UrdfPlantOptions& o)
    : ChainPlant("urdf", description_of(chain, o), joints_of(chain), chain_options(chain, o)), chain_(std::move(chain)) {}

PlantType urdf_plant_type() {
  return {"urdf", "a serial arm from a URDF file (Orocos KDL): file, base, tip, locked_joints, payload_link, payload_offset, payload_gyration, gravity, allow_inconsistent_inertia, balance_inertia, bound_mass, bound_inertia, link_inertia",
          [](ParameterReader& r) -> std::shared_ptr<const Plant> {
            UrdfChainRequest request;
            request.file = r.text("file", "");
            if (request.file.empty()) throw ParameterError("file", "a urdf plant needs the URDF file's path");
            request.base = r.text("base", "");
            request.tip = r.text("tip", "");
            if (request.tip.empty()) throw ParameterError("tip", "a urdf plant needs the tip link's name");
            request.remedies = read_inertia_remedies(r);
            request.locked_joints = r.scalars_under("locked_joints", Rule::finite);
            UrdfChain chain = read_urdf_chain(request);
            say_findings(request.file, chain);
            if (!chain.folded.empty()) say_once("note: " + request.file + ": " + printable(chain.folded));
            if (chain.joint_names.size() > static_cast<std::size_t>(kMaxJoints)) {
              throw ParameterError("tip", "the chain to '" + request.tip + "' has " +
                                              std::to_string(chain.joint_names.size()) + " joints; elbench simulates at most " +
                                              std::to_string(kMaxJoints));
            }
            UrdfPlantOptions o;
            o.payload_link = r.text("payload_link", request.tip);
            const auto offset = r.list("payload_offset", {0.0, 0.0, 0.0}, Rule::finite);
            o.payload_offset = Eigen::Vector3d(offset[0], offset[1], offset[2]);
            o.payload_gyration = read_payload_gyration(r);
            const auto g = r.list("gravity", {0.0, 0.0, -9.81}, Rule::finite);
            o.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
            require_physical(o.gravity.norm(), "gravity", kGravity);
            const int n = static_cast<int>(chain.joint_names.size());
            o.viscous_friction = r.has("viscous_friction") ? r.per_joint("viscous_friction", n, 0.0, Rule::nonnegative)
                                                           : chain.damping;
            o.armature = r.per_joint("armature", n, 0.0, Rule::nonnegative);
            o.coulomb = read_coulomb_friction(r, n);
            for (int i = 0; i < n; ++i) {
              const std::string idx = "." + std::to_string(i);
              if (r.has("viscous_friction")) {
                require_physical(o.viscous_friction[i], "viscous_friction" + idx, kViscousFriction);
              } else if (!(o.viscous_friction[i] <= kViscousFriction.high)) {  // the file's <dynamics damping> (>= 0 by read_urdf_chain)
                throw ParameterError("file", "joint '" + chain.joint_names[static_cast<std::size_t>(i)] + "': damping " +
                                                 describe(o.viscous_friction[i]) + " N·m·s/rad is more than " +
                                                 describe(kViscousFriction.high) + " (" + kViscousFriction.why +
                                                 "); plant.viscous_friction overrides it");
              }
              require_physical(o.armature[i], "armature" + idx, kArmature);
            }
            return std::make_shared<UrdfPlant>(std::move(chain), o);
          }};
}

}  // namespace elbench::model
