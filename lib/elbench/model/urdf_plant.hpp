// A serial arm from a URDF file: the chain between two links the scenario
// names, read by urdfdom and kdl_parser, with M, C, G and the dynamics from
// elbench's own recursive algorithms (model/chain_dynamics).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "elbench/model/chain_plant.hpp"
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

/// A ChainPlant read from a URDF (model/chain_plant.hpp): the payload, a
/// mass m_p (a point, or a body with radii of gyration) on one link, is
/// added to that link's inertia in every evaluation; M, C, G and V follow.
/// The armature (motor inertia through the gearbox, which a URDF cannot
/// carry) comes from the options. Chains of at most ChainDynamics::kMaxJoints.
class UrdfPlant final : public ChainPlant {
 public:
  /// Throws ParameterError ("payload_link", "viscous_friction", "armature") for a bad option.
  UrdfPlant(UrdfChain chain, const UrdfPlantOptions& options);

  /// The file's chain and limits, per joint: position (rad or m) and effort (N·m or N).
  const UrdfChain& description() const { return chain_; }

 private:
  UrdfChain chain_;
};

/// The registry entry "urdf".
PlantType urdf_plant_type();

}  // namespace elbench::model
