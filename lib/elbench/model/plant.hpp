// The one interface every plant implements: an Euler–Lagrange system
// M(q) q̈ + C(q, q̇) q̇ + G(q) + F(q̇) = τ with n joints known at run time.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "elbench/base/registry.hpp"
#include "elbench/model/joint_types.hpp"
#include "elbench/model/parameters.hpp"

namespace elbench::model {

/// Each joint's position range (rad or m), −inf/+inf where it has none.
struct JointRange {
  Vector lower, upper;
};

/// A constant model: validated parameters, joint names, and pure, thread-
/// safe dynamics (one plant serves every run of a study at once, so a plant
/// that needs scratch memory keeps it on the stack, as the defaults below
/// do, at most kMaxJoints joints). What changes during a run is an explicit argument: the tip
/// payload m_p (kg), which the simulator takes from the run's schedule; the
/// external disturbance is part of τ. Every output is written into a view
/// of the right size, so the step loop does not allocate.
class Regressor;
class TipKinematics;

class Plant {
 public:
  /// Throws std::invalid_argument past kMaxJoints joints.
  explicit Plant(std::vector<std::string> joint_names);
  virtual ~Plant() = default;

  /// Registry type name, e.g. "two_link".
  virtual std::string type() const = 0;
  /// Number of joints n.
  int dofs() const { return static_cast<int>(joint_names_.size()); }
  /// Joint names, n of them, e.g. "shoulder".
  const std::vector<std::string>& joint_names() const { return joint_names_; }

  /// M(q), n×n (kg·m²).
  virtual void mass_matrix(ConstVecRef q, double payload, MatRef m) const = 0;
  /// C(q, q̇), n×n, a Christoffel factorisation (Ṁ − 2C skew) (N·m·s/rad).
  virtual void coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const = 0;
  /// G(q), dim n (N·m).
  virtual void gravity(ConstVecRef q, double payload, VecRef g) const = 0;
  /// F(q̇), dim n (N·m).
  virtual void friction(ConstVecRef qd, VecRef f) const = 0;
  /// V(q) (J); G = ∂V/∂q for a Lagrangian-consistent plant.
  virtual double potential_energy(ConstVecRef q, double payload) const = 0;

  /// q̈ = M⁻¹ (τ − C q̇ − G − F) (rad/s²), τ the total joint torque. The
  /// default solves with M's Cholesky factor in scratch on the stack (no
  /// allocation); closed forms override it with their own solve.
  virtual void forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const;
  /// τ = M q̈ + C q̇ + G + F (N·m). The default uses the same kind of scratch;
  /// closed forms and recursive algorithms override it.
  virtual void inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const;

  /// The actuators' effort limits (N·m or N) when the plant's description
  /// gives one for every joint (a URDF's <limit effort>); none otherwise.
  virtual std::optional<Vector> effort_limits() const { return std::nullopt; }
  /// The joints' position limits when the plant's description gives any (a
  /// URDF's <limit lower upper>); none otherwise. A scenario's reference
  /// and initial pose are checked against them at load.
  virtual std::optional<JointRange> position_limits() const { return std::nullopt; }
  /// The pose the description calls home (an MJCF keyframe), when it names
  /// one: a scenario that gives no pose starts there.
  virtual std::optional<Vector> home_pose() const { return std::nullopt; }

  /// The plant's dynamics as linear in its parameters (model/regressor.hpp),
  /// for the laws that adapt them (slotine_li); null when it has none yet.
  virtual const Regressor* regressor() const { return nullptr; }
  /// Where its tip is and how it moves (model/tip_kinematics.hpp), for
  /// constraints and laws in task space; null when it has no tip (a Python plant).
  virtual const TipKinematics* tip() const { return nullptr; }

  /// T = ½ q̇ᵀ M q̇ (J). Allocates: for tests and reports, not the step loop.
  double kinetic_energy(ConstVecRef q, ConstVecRef qd, double payload) const;

 private:
  std::vector<std::string> joint_names_;
};

/// A registered kind of plant: `plant: {model: NAME, ...}` in a scenario.
struct PlantType {
  std::string name;
  std::string summary;  ///< one line for --help
  /// Builds the plant from its scenario keys (all of `plant:` but `model`
  /// and `torque_limit`); throws ParameterError naming a bad key.
  std::function<std::shared_ptr<const Plant>(ParameterReader&)> make;
};

/// Every known plant: the library's own, then whatever code outside it adds.
Registry<PlantType>& plant_types();

}  // namespace elbench::model
