// elbench's own rigid-body dynamics of a serial chain (Featherstone's
// spatial algebra, "Rigid Body Dynamics Algorithms", 2008): the chain a
// URDF describes, compiled once into joint axes, fixed transforms and
// spatial inertias, then RNEA (Table 5.1) for inverse dynamics and the bias
// term, CRBA (Table 6.2) for M, and M's Cholesky solve for forward
// dynamics. Every evaluation works in scratch on the stack: no allocation,
// no mutex, no thread_local, so one model serves every thread at once.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "elbench/model/joint_types.hpp"

namespace elbench::model {

/// A body's spatial inertia about its frame's origin, in its frame: mass m
/// (kg), first moment h = m c (kg·m), rotational inertia Ī about the origin (kg·m²).
struct SpatialInertia {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();
};

/// The inertia `i` of a frame whose pose in its parent is (r, p), in the parent's frame.
SpatialInertia in_parent_frame(const SpatialInertia& i, const Eigen::Matrix3d& r, const Eigen::Vector3d& p);

/// One moving body: the joint that moves it and everything rigidly attached
/// beyond that joint up to the next one (fixed URDF joints folded in). Its
/// frame is the joint's (as Featherstone's joint models have it): the joint moves along
/// or about its z axis through its origin, so S = e_z (angular for a
/// revolute joint, linear for a prismatic one) and a pose costs one planar
/// rotation, not a rotation about a general axis.
struct ChainBody {
  /// Its frame's pose in the previous body's (the base's for the first) at
  /// q = 0; at q it is rotation0 · Rz(q) with the same translation
  /// (revolute), or rotation0 with translation0 + q · rotation0 e_z (prismatic).
  Eigen::Matrix3d rotation0 = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation0 = Eigen::Vector3d::Zero();
  bool prismatic = false;
  SpatialInertia inertia;  ///< its links' inertia without a payload, in its frame
};

/// A serial chain as its description gives it, fixed joints folded into
/// the body before them: each moving body in its joint's segment-tip frame
/// F, as a URDF reader (KDL's segments) or an MJCF reader (MuJoCo's bodies)
/// produces it. ChainDynamics compiles it into joint frames.
struct ChainDescription {
  struct Body {
    std::string joint;  ///< its joint's name, for messages
    /// F in the previous body's F (the base's for the first) at q = 0.
    Eigen::Matrix3d rotation0 = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation0 = Eigen::Vector3d::Zero();
    /// The joint's motion per unit of its coordinate, in F: angular ω and the
    /// velocity v of F's origin (a revolute axis through p has v = p × ω).
    Eigen::Vector3d angular = Eigen::Vector3d::Zero(), linear = Eigen::Vector3d::Zero();
    bool prismatic = false;
    SpatialInertia inertia;  ///< its links' inertia in F, fixed links beyond it folded in
  };
  std::vector<Body> bodies;
  /// The links fixed to the base, in the base frame: they move nothing and count in V only.
  std::vector<SpatialInertia> base_links;
  int payload_body = -1;        ///< the body the payload rides on; −1: the base
  SpatialInertia unit_payload;  ///< 1 kg of payload in that body's F (the base's for −1)
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();  ///< the chain's end in the last body's F (the base's without a joint)
};

/// The dynamics of a serial chain of at most kMaxJoints moving bodies.
class ChainDynamics {
 public:
  static constexpr int kMaxJoints = elbench::kMaxJoints;

  /// From a description (model/kdl_chain.hpp makes one of KDL's chain, a
  /// URDF's). `gravity`: in the base frame (m/s²). Throws
  /// std::invalid_argument for more than kMaxJoints joints or a joint whose
  /// motion per unit is not 1 (a scaled joint).
  ChainDynamics(const ChainDescription& chain, const Eigen::Vector3d& gravity);

  int dofs() const { return static_cast<int>(bodies_.size()); }
  const std::vector<ChainBody>& bodies() const { return bodies_; }

  /// M(q) (n×n) of the rigid bodies, payload m_p (kg) included.
  void mass_matrix(ConstVecRef q, double payload, MatRef m) const;
  /// τ = M(q) q̈ + C(q, q̇) q̇ + G(q) when `with_gravity`, else without G (N·m).
  void inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, bool with_gravity,
                        VecRef tau) const;
  /// C(q, q̇), the Christoffel matrix, by polarization of the bias
  /// h(x) = C(q, x) x: column j is ½ [h(v + e_j) − h(v) − h(e_j)].
  void coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const;
  /// G(q) (N·m).
  void gravity(ConstVecRef q, double payload, VecRef g) const;
  /// V(q) (J), every link's mass against gravity, base-fixed links included.
  double potential_energy(ConstVecRef q, double payload) const;
  /// Every body's 10 inertial parameters, payload included, in its frame:
  /// m, h = m c (x, y, z), Ī about the frame's origin (xx, xy, xz, yy, yz, zz).
  Vector inertial_parameters(double payload) const;
  /// Y (n × 10n) with Y φ = M(q) a + C(q, q̇) v + G(q) for those φ: the
  /// RNEA's regressor (Atkeson, An & Hollerbach 1986), linear in the body
  /// accelerations, polarised for the two velocities Slotine–Li needs:
  /// C(q, q̇) v = ¼ [h(q̇ + v) − h(q̇ − v)], h(x) = C(q, x) x the bias at
  /// zero acceleration (the Christoffel form is h's symmetric bilinear
  /// form). Three passes; no allocation.
  void inertial_regressor(ConstVecRef q, ConstVecRef qd, ConstVecRef v, ConstVecRef a, MatRef y) const;
  /// The chain's end (its last segment's tip frame, the scenario's `tip`)
  /// in the base frame (m).
  Eigen::Vector3d tip_position(ConstVecRef q) const;
  /// ∂p/∂q of that point (3 × n): z_i × (p − o_i) for a revolute joint i
  /// (axis z_i through o_i), z_i for a prismatic one.
  void tip_jacobian(ConstVecRef q, MatRef j) const;
  /// The base's origin, each joint frame's origin (on its axis) and the
  /// chain's end, in the base frame (m): the arm as a stick figure.
  std::vector<Eigen::Vector3d> skeleton(ConstVecRef q) const;
  /// J̇ q̇ of that point: its classical acceleration at q̈ = 0 without
  /// gravity, from the RNEA's forward pass (m/s²).
  Eigen::Vector3d tip_bias_acceleration(ConstVecRef q, ConstVecRef qd) const;
  /// q̈ = (M + diag(armature))⁻¹ (τ − C q̇ − G − f) (rad/s²); NaN where that
  /// matrix is not positive definite. `f`: the friction torque at q̇.
  void forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, ConstVecRef armature,
                        ConstVecRef f, VecRef qdd) const;

 private:
  struct Poses;
  void poses(ConstVecRef q, Poses& x) const;
  /// Each body's angular and linear velocity and acceleration in its frame.
  struct Motions {
    std::array<Eigen::Vector3d, kMaxJoints> w, v, dw, dv;
  };
  /// RNEA's forward pass: rates qd, accelerations qdd (either may be null:
  /// zero), the base accelerating against gravity or not.
  void motions(const Poses& x, const double* qd, const double* qdd, bool with_gravity, Motions& m) const;
  /// RNEA with the poses computed: τ for rates qd, accelerations qdd (either may be null: zero).
  void rnea(const Poses& x, const double* qd, const double* qdd, double payload, bool with_gravity, double* tau) const;
  void crba(const Poses& x, double payload, MatRef m) const;
  /// Adds weight × the RNEA's regressor at rates qd, accelerations qdd
  /// (either may be null: zero), gravity or not, into y (n × 10n).
  void add_regressor(const Poses& x, const double* qd, const double* qdd, bool with_gravity, double weight,
                     MatRef y) const;
  SpatialInertia inertia_of(int body, double payload) const;

  std::vector<ChainBody> bodies_;
  int payload_body_ = -1;  ///< the body the payload rides on; −1: the base (it moves nothing, counts in V)
  SpatialInertia unit_payload_;  ///< 1 kg of payload in that body's frame (the base's for −1)
  Eigen::Vector3d gravity_;
  /// The chain's end's origin in the last body's frame (the base's without a joint).
  Eigen::Vector3d tip_translation_ = Eigen::Vector3d::Zero();
  double base_potential_ = 0.0;  ///< V of the links fixed to the base (J)
};

}  // namespace elbench::model
