#include "elbench/model/mjcf_plant.hpp"

#include "elbench/base/printable.hpp"
#include "elbench/base/say_once.hpp"
#include "elbench/model/chain_plant.hpp"
#include "elbench/model/mjcf_chain.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/model/payload_gyration.hpp"
#include "elbench/model/physical_range.hpp"

namespace elbench::model {
namespace {

Eigen::Vector3d vector3(const std::vector<double>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

/// A per-joint option: the scenario's when it gives one, else the file's,
/// each within its physical range.
Vector per_joint(ParameterReader& r, const std::string& key, const Vector& from_file, const PhysicalRange& range,
                 const std::vector<std::string>& joints) {
  const int n = static_cast<int>(from_file.size());
  if (r.has(key)) {
    Vector v = r.per_joint(key, n, 0.0, Rule::nonnegative);
    for (int i = 0; i < n; ++i) require_physical(v[i], key + "." + std::to_string(i), range);
    return v;
  }
  for (int i = 0; i < n; ++i) {
    if (!(from_file[i] <= range.high)) {
      throw ParameterError("file", "joint '" + printable(joints[static_cast<std::size_t>(i)]) + "': " + key + " " +
                                       describe(from_file[i]) + " " + range.unit + " is more than " +
                                       describe(range.high) + " (" + range.why + "); plant." + key + " overrides it");
    }
  }
  return from_file;
}

std::shared_ptr<const Plant> make(ParameterReader& r) {
  MjcfChainRequest request;
  request.file = r.text("file", "");
  if (request.file.empty()) throw ParameterError("file", "an mjcf plant needs the MJCF file's path");
  request.base = r.text("base", "");
  request.tip = r.text("tip", "");
  if (request.tip.empty()) throw ParameterError("tip", "an mjcf plant needs the tip: a body's or a site's name");
  request.locked_joints = r.scalars_under("locked_joints", Rule::finite);
  request.payload_body = r.text("payload_body", "");
  if (r.has("payload_offset")) request.payload_offset = vector3(r.list("payload_offset", {0.0, 0.0, 0.0}, Rule::finite));
  request.payload_gyration = read_payload_gyration(r);
  MjcfChain chain = read_mjcf_chain(request);
  for (const auto& note : chain.notes) say_once("note: " + request.file + ": " + note);

  ChainPlantOptions o;
  o.gravity = chain.gravity;
  if (chain.home) o.home = *chain.home;
  if (r.has("gravity")) o.gravity = vector3(r.list("gravity", {0.0, 0.0, -9.81}, Rule::finite));
  require_physical(o.gravity.norm(), "gravity", kGravity);
  const auto& names = chain.joints.names;
  o.viscous_friction = per_joint(r, "viscous_friction", chain.damping, kViscousFriction, names);
  o.armature = per_joint(r, "armature", chain.armature, kArmature, names);
  const int n = static_cast<int>(names.size());
  o.coulomb = read_coulomb_friction(r, n);
  if (!r.has("coulomb_friction") && (chain.frictionloss.array() > 0).any()) {
    // MuJoCo's frictionloss is a constraint on the joint's velocity; elbench
    // has no constraint solver, so it becomes the smooth Coulomb friction
    // F_c tanh(q̇ / w) (model/coulomb_friction.hpp) with the same level.
    o.coulomb.level.assign(chain.frictionloss.data(), chain.frictionloss.data() + n);
    for (std::size_t i = 0; i < o.coulomb.level.size(); ++i) {
      if (!(o.coulomb.level[i] / o.coulomb.width <= kViscousFriction.high)) {
        throw ParameterError("file", "joint '" + printable(names[i]) + "': frictionloss " + describe(o.coulomb.level[i]) +
                                         " N·m with coulomb_width " + describe(o.coulomb.width) +
                                         " rad/s acts near rest as a viscous friction of more than " +
                                         describe(kViscousFriction.high) + " N·m·s/rad: widen plant.coulomb_width");
      }
    }
    say_once("note: " + request.file + ": frictionloss (a constraint in MuJoCo) is Coulomb friction F_c tanh(q̇/w) "
             "here, w = " + describe(o.coulomb.width) + " rad/s (plant.coulomb_width); plant.coulomb_friction overrides it");
  }
  return std::make_shared<ChainPlant>("mjcf", chain.description, std::move(chain.joints), o);
}

}  // namespace

PlantType mjcf_plant_type() {
  return {"mjcf",
          "a serial arm from an MJCF (MuJoCo) file: file, base, tip (a body or a site), locked_joints, payload_body, "
          "payload_offset, payload_gyration, gravity, viscous_friction, armature, coulomb_friction, coulomb_width",
          make};
}

}  // namespace elbench::model
