// A serial arm whose dynamics run on elbench's own kernel
// (model/chain_dynamics), whatever file described it: the URDF plant
// (model/urdf_plant) and the MJCF plant (model/mjcf_plant) are this plant
// with their own reader in front.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "elbench/model/chain_dynamics.hpp"
#include "elbench/model/coulomb_friction.hpp"
#include "elbench/model/plant.hpp"

namespace elbench::model {

/// Per actuated joint, in base-to-tip order: what the file says of it.
struct ChainJoints {
  std::vector<std::string> names;
  Vector lower, upper;          ///< position limits (rad or m); ±inf where none
  Vector effort;                ///< effort limits (N·m or N); +inf where none
  std::vector<bool> prismatic;  ///< moves along its axis (m), not about it (rad)
};

/// What acts on the chain besides its rigid bodies.
struct ChainPlantOptions {
  Eigen::Vector3d gravity{0, 0, -9.81};  ///< in the base frame (m/s²)
  Vector viscous_friction;               ///< per joint (N·m·s/rad or N·s/m)
  CoulombFriction coulomb;               ///< F_c,i tanh(q̇_i / w), none by default
  Vector armature;                       ///< per joint, added to M's diagonal (kg·m²); empty: none
  Vector home;                           ///< the description's home pose; empty: it names none
};

class ChainRegressor;
class ChainTip;

/// C(q, v) is the Christoffel matrix, by polarization of the bias term
/// h(x) = C(q, x) x (zero gravity, q̈ = 0): h is quadratic in x and the
/// Christoffel symbols are symmetric in their last two indices, so column j
/// is C(q, v) e_j = ½ [h(v + e_j) − h(v) − h(e_j)], exact up to rounding.
/// The armature (motor inertia through the gearbox) adds to M's diagonal: a
/// constant, so C, G and V do not change. The dynamics keep their scratch
/// on the stack: the plant is constant and thread-safe, without locks.
class ChainPlant : public Plant {
 public:
  /// `type`: the registry's name for it. Throws ParameterError
  /// ("viscous_friction", "armature", "coulomb_friction") for a vector of
  /// the wrong size, and ("file") when M(q) is not positive definite.
  ChainPlant(std::string type, const ChainDescription& chain, ChainJoints joints, const ChainPlantOptions& options);

  std::string type() const override { return type_; }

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
    if (!joints_.effort.allFinite()) return std::nullopt;
    return joints_.effort;
  }
  /// The file's position limits, when it gives one for some joint.
  std::optional<JointRange> position_limits() const override {
    if (joints_.lower.array().isInf().all() && joints_.upper.array().isInf().all()) return std::nullopt;
    return JointRange{joints_.lower, joints_.upper};
  }

  std::optional<Vector> home_pose() const override { return home_; }

  /// 12 parameters per joint: its body's 10 inertial ones (ChainDynamics::
  /// inertial_parameters, payload-free), then every joint's armature, then
  /// every joint's viscous friction; Coulomb friction stays out.
  const Regressor* regressor() const override;
  /// The chain's end (the scenario's `tip`).
  const TipKinematics* tip() const override;
  /// The compiled chain the dynamics run on.
  const ChainDynamics& dynamics() const { return dynamics_; }

 private:
  std::string type_;
  ChainJoints joints_;
  ChainDynamics dynamics_;
  Vector friction_;
  CoulombFriction coulomb_;
  Vector armature_;
  std::optional<Vector> home_;
  std::shared_ptr<const ChainRegressor> regressor_;
  std::shared_ptr<const ChainTip> tip_;
};

}  // namespace elbench::model
