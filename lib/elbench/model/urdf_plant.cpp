#include "elbench/model/urdf_plant.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "elbench/base/printable.hpp"
#include "elbench/base/say_once.hpp"
#include "elbench/model/kdl_chain.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/model/physical_range.hpp"
#include "elbench/model/tip_kinematics.hpp"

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

/// The chain compiled for the dynamics (the factory has refused a chain
/// longer than the kernel takes, naming the tip).
ChainDynamics compile(const UrdfChain& chain, const UrdfPlantOptions& o) {
  return ChainDynamics(describe_kdl_chain(chain.chain, segment_of(chain.chain, o.payload_link), unit_payload(o)),
                       o.gravity);
}

/// A joint-space vector on the stack, for the friction torque.
using StackVector = LocalVec<Eigen::Dynamic>;

}  // namespace

/// The plant's regressor, with its own copy of the compiled chain (a plant
/// is constant): the chain's inertial regressor, then armature and viscous
/// columns.
class ChainTip final : public TipKinematics {
 public:
  explicit ChainTip(ChainDynamics dynamics) : dynamics_(std::move(dynamics)) {}
  Eigen::Vector3d position(ConstVecRef q) const override { return dynamics_.tip_position(q); }
  void jacobian(ConstVecRef q, MatRef j) const override { dynamics_.tip_jacobian(q, j); }
  Eigen::Vector3d bias_acceleration(ConstVecRef q, ConstVecRef qd) const override {
    return dynamics_.tip_bias_acceleration(q, qd);
  }

 private:
  ChainDynamics dynamics_;
};

class UrdfRegressor final : public Regressor {
 public:
  UrdfRegressor(ChainDynamics dynamics, std::vector<std::string> joints, Vector armature, Vector viscous)
      : dynamics_(std::move(dynamics)), joints_(std::move(joints)), armature_(std::move(armature)),
        viscous_(std::move(viscous)) {}
  int parameters() const override { return 12 * dofs(); }
  std::vector<std::string> parameter_names() const override {
    std::vector<std::string> names;
    for (const auto& j : joints_) {
      for (const char* p : {"m", "hx", "hy", "hz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"}) names.push_back(j + "." + p);
    }
    for (const auto& j : joints_) names.push_back(j + ".armature");
    for (const auto& j : joints_) names.push_back(j + ".viscous");
    return names;
  }
  Vector parameters_at(double payload) const override {
    Vector theta(parameters());
    theta << dynamics_.inertial_parameters(payload), armature_, viscous_;
    return theta;
  }
  void regressor(ConstVecRef q, ConstVecRef qd, ConstVecRef v, ConstVecRef a, MatRef y) const override {
    const int n = dofs();
    dynamics_.inertial_regressor(q, qd, v, a, y.leftCols(10 * n));
    y.rightCols(2 * n).setZero();
    for (int i = 0; i < n; ++i) {
      y(i, 10 * n + i) = a[i];
      y(i, 11 * n + i) = v[i];
    }
  }

 private:
  int dofs() const { return static_cast<int>(joints_.size()); }
  ChainDynamics dynamics_;
  std::vector<std::string> joints_;
  Vector armature_, viscous_;
};

const Regressor* UrdfPlant::regressor() const { return regressor_.get(); }
const TipKinematics* UrdfPlant::tip() const { return tip_.get(); }

UrdfPlant::UrdfPlant(UrdfChain chain, const UrdfPlantOptions& o)
    : Plant(chain.joint_names),
      chain_(std::move(chain)),
      dynamics_(compile(chain_, o)),
      friction_(o.viscous_friction.size() ? o.viscous_friction : chain_.damping),
      coulomb_(o.coulomb),
      armature_(o.armature.size() ? o.armature : Vector::Zero(dofs())) {
  if (friction_.size() != dofs()) {
    throw ParameterError("viscous_friction", "needs " + std::to_string(dofs()) + " values, one per joint");
  }
  if (armature_.size() != dofs()) throw ParameterError("armature", "needs " + std::to_string(dofs()) + " values, one per joint");
  check_joints(coulomb_, dofs());
  // A joint that moves no mass (massless links beyond it, no armature)
  // makes M singular: refused here rather than solved into garbage.
  Matrix m(dofs(), dofs());
  for (const double angle : {0.0, 0.7, -1.9}) {
    const Vector q = Vector::Constant(dofs(), angle);
    mass_matrix(q, 0.0, m);
    const Eigen::LLT<Matrix> llt(m);
    if (llt.info() != Eigen::Success || !(llt.matrixLLT().diagonal().minCoeff() > 0.0)) {
      throw ParameterError("file", "M(q) is not positive definite at q = " + describe(angle) +
                                       " rad on every joint: some joint moves no mass (give the links beyond it "
                                       "their inertia, or the joint an armature)");
    }
  }
  regressor_ = std::make_shared<const UrdfRegressor>(dynamics_, joint_names(), armature_, friction_);
  tip_ = std::make_shared<const ChainTip>(dynamics_);
}

void UrdfPlant::mass_matrix(ConstVecRef q, double payload, MatRef m) const {
  dynamics_.mass_matrix(q, payload, m);
  m.diagonal() += armature_;
}

void UrdfPlant::coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const {
  dynamics_.coriolis_matrix(q, qd, payload, c);
}

void UrdfPlant::gravity(ConstVecRef q, double payload, VecRef g) const { dynamics_.gravity(q, payload, g); }

double UrdfPlant::potential_energy(ConstVecRef q, double payload) const {
  return dynamics_.potential_energy(q, payload);
}

void UrdfPlant::forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const {
  StackVector f(dofs());
  friction(qd, f);
  dynamics_.forward_dynamics(q, qd, tau, payload, armature_, f, qdd);
}

void UrdfPlant::inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const {
  dynamics_.inverse_dynamics(q, qd, qdd, payload, true, tau);
  StackVector f(dofs());
  friction(qd, f);
  tau += f + armature_.cwiseProduct(qdd);
}

PlantType urdf_plant_type() {
  return {"urdf", "a serial arm from a URDF file (Orocos KDL): file, base, tip, locked_joints, payload_link, payload_offset, payload_gyration, gravity",
          [](ParameterReader& r) -> std::shared_ptr<const Plant> {
            UrdfChainRequest request;
            request.file = r.text("file", "");
            if (request.file.empty()) throw ParameterError("file", "a urdf plant needs the URDF file's path");
            request.base = r.text("base", "");
            request.tip = r.text("tip", "");
            if (request.tip.empty()) throw ParameterError("tip", "a urdf plant needs the tip link's name");
            request.allow_inconsistent_inertia =
                r.choice("allow_inconsistent_inertia", "false", {"false", "true"}, "value") == "true";
            request.locked_joints = r.scalars_under("locked_joints", Rule::finite);
            UrdfChain chain = read_urdf_chain(request);
            // The file's names, control characters escaped: a name may hold terminal escape codes.
            for (const auto& w : chain.warnings) say_once("warning: " + request.file + ": " + printable(w));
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
            const auto k = r.list("payload_gyration", {0.0, 0.0, 0.0}, Rule::nonnegative);
            for (int a = 0; a < 3; ++a) require_physical(k[a], "payload_gyration." + std::to_string(a), kGyrationRadius);
            o.payload_gyration = Eigen::Vector3d(k[0], k[1], k[2]);
            // Principal moments k_x², k_y², k_z² (per kg): a body has them
            // only if each is at most the sum of the other two.
            const Eigen::Vector3d moments = o.payload_gyration.cwiseProduct(o.payload_gyration);
            if (2 * moments.maxCoeff() > moments.sum() * (1 + 1e-12)) {
              throw ParameterError("payload_gyration",
                                   "no body has these radii: the largest squared radius must be at most the sum of the "
                                   "other two (the triangle inequality of its principal moments), got " +
                                       describe(k[0]) + ", " + describe(k[1]) + ", " + describe(k[2]) + " m");
            }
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
