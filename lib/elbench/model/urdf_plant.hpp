// A serial arm from a URDF file: the chain between two links the scenario
// names, read by urdfdom and kdl_parser, with M, C, G and the dynamics from
// elbench's own recursive algorithms (model/chain_dynamics).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "elbench/model/chain_dynamics.hpp"
#include "elbench/model/coulomb_friction.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/model/regressor.hpp"
#include "elbench/model/urdf_chain.hpp"

namespace elbench::model {

/// Where the payload sits and what pulls on the arm.
struct UrdfPlantOptions {
  std::string payload_link;              ///< the link the payload rides on (the tip by default)
  Eigen::Vector3d payload_offset{0, 0, 0};  ///< the payload's centre of mass in that link's frame (m)
  /// The payload's radii of gyration (m) about its centre, along that link's
  /// axes: its inertia is m_p diag(kx², ky², kz²). Zero: a point mass.
  Eigen::Vector3d payload_gyration{0, 0, 0};
  Eigen::Vector3d gravity{0, 0, -9.81};  ///< gravity in the base frame (m/s²)
  Vector viscous_friction;               ///< per joint; empty: the URDF's damping
  CoulombFriction coulomb;               ///< F_c,i tanh(q̇_i / w), none by default
  Vector armature;                       ///< per joint, added to M's diagonal (kg·m²); empty: none
};

class UrdfRegressor;
class ChainTip;

/// The payload, a mass m_p (a point, or a body with radii of gyration) on one
/// link, is added to that link's inertia in every evaluation; M, C, G and V
/// follow. C(q, v) is the Christoffel matrix, by polarization of the bias
/// term h(x) = C(q, x) x (zero gravity, q̈ = 0): h is quadratic in x and the
/// Christoffel symbols are symmetric in their last two indices, so column j
/// is C(q, v) e_j = ½ [h(v + e_j) − h(v) − h(e_j)], exact up to rounding.
/// The armature (motor inertia through the gearbox, which a URDF cannot
/// carry) adds to M's diagonal: a constant, so C, G and V do not change.
/// The dynamics keep their scratch on the stack: the plant is constant and
/// thread-safe, without locks. Chains of at most ChainDynamics::kMaxJoints.
class UrdfPlant final : public Plant {
 public:
  /// Throws ParameterError ("payload_link", "viscous_friction", "armature") for a bad option.
  UrdfPlant(UrdfChain chain, const UrdfPlantOptions& options);

  std::string type() const override { return "urdf"; }

  void mass_matrix(ConstVecRef q, double payload, MatRef m) const override;
  void coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const override;
  void gravity(ConstVecRef q, double payload, VecRef g) const override;
  void friction(ConstVecRef qd, VecRef f) const override {
    for (int i = 0; i < dofs(); ++i) f[i] = friction_[i] * qd[i] + coulomb_.at(static_cast<std::size_t>(i), qd[i]);
  }
  double potential_energy(ConstVecRef q, double payload) const override;
  void forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const override;
  void inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const override;

  /// The file's effort limits when it gives one for every joint.
  std::optional<Vector> effort_limits() const override {
    if (!chain_.effort.allFinite()) return std::nullopt;
    return chain_.effort;
  }
  /// The file's position limits, when it gives one for some joint.
  std::optional<JointRange> position_limits() const override {
    if (chain_.lower.array().isInf().all() && chain_.upper.array().isInf().all()) return std::nullopt;
    return JointRange{chain_.lower, chain_.upper};
  }

  /// 12 parameters per joint: its body's 10 inertial ones (ChainDynamics::
  /// inertial_parameters, payload-free), then every joint's armature, then
  /// every joint's viscous friction; Coulomb friction stays out.
  const Regressor* regressor() const override;
  /// The chain's end: the scenario's `tip` link's frame origin.
  const TipKinematics* tip() const override;
  /// The file's chain and limits, per joint: position (rad or m) and effort (N·m or N).
  const UrdfChain& description() const { return chain_; }
  /// The compiled chain the dynamics run on.
  const ChainDynamics& dynamics() const { return dynamics_; }

 private:
  UrdfChain chain_;
  ChainDynamics dynamics_;
  Vector friction_;
  CoulombFriction coulomb_;
  Vector armature_;  ///< motor inertia reflected through the gearbox, Jm G² (a URDF has no element for it)
  std::shared_ptr<const UrdfRegressor> regressor_;
  std::shared_ptr<const ChainTip> tip_;
};

/// The registry entry "urdf".
PlantType urdf_plant_type();

}  // namespace elbench::model
