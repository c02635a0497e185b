// A planar three-link arm in a vertical plane, in closed form: the two-link
// arm of docs/model.md with a wrist link added (same link model).
#pragma once

#include <array>
#include <memory>

#include "elbench/model/coulomb_friction.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/model/regressor.hpp"
#include "elbench/model/tip_kinematics.hpp"

namespace elbench::model {

/// Constant data of the arm, SI units.
struct ThreeLinkParameters {
  std::array<double, 3> mass{1.0, 1.0, 0.5};              ///< m_i (kg)
  std::array<double, 3> length{1.0, 0.8, 0.4};            ///< l_i (m)
  std::array<double, 3> com{0.5, 0.4, 0.2};               ///< r_i, joint to centre of mass (m)
  double radius = 0.05;                                   ///< r, link cylinder radius (m)
  double gravity = 9.81;                                  ///< g (m/s²), acting along −y
  std::array<double, 3> viscous_friction{0.1, 0.1, 0.1};  ///< γ_i (N·m·s/rad)
  CoulombFriction coulomb;                                ///< F_c,i tanh(θ̇_i / w), none by default
};

/// Throws ParameterError naming the first parameter that breaks its rule.
void validate(const ThreeLinkParameters& p);

class ThreeLinkRegressor;

/// q = [θ1, θ2, θ3]: θ1 from the horizontal x axis, θ2 and θ3 relative to
/// the previous link; a point payload m_p at the tip of link 3. As in the
/// two-link arm every coefficient is affine in m_p, so the payload is an
/// argument, not state. Evaluations do not allocate.
class ThreeLinkArm final : public Plant {
 public:
  /// Validates `p` (throws ParameterError).
  explicit ThreeLinkArm(const ThreeLinkParameters& p = {});

  std::string type() const override { return "three_link"; }

  /// Inertia I_i of link i about its centre of mass (kg·m²): solid cylinder.
  double link_inertia(int i) const;

  void mass_matrix(ConstVecRef q, double payload, MatRef m) const override;
  void coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const override;
  void gravity(ConstVecRef q, double payload, VecRef g) const override;
  void friction(ConstVecRef qd, VecRef f) const override;
  /// Zero with all links horizontal; its gradient is G.
  double potential_energy(ConstVecRef q, double payload) const override;
  /// Fixed-size 3×3 Cholesky solve, no allocation.
  void forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const override;
  void inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const override;
  /// 12 parameters: the nine coefficients below (b1 … e3) and γ1 … γ3;
  /// Y's column j is M a + C v + G with coefficient j set to 1 and the
  /// others 0 (each enters M, C and G linearly), F_v v's for the γ's.
  const Regressor* regressor() const override;
  /// The end of link 3, where the payload rides.
  const TipKinematics* tip() const override { return &tip_; }

 private:
  friend class ThreeLinkRegressor;
  /// In absolute link angles φ_i the kinetic energy is ½ Σ K_ab ω_a ω_b
  /// cos(φ_a − φ_b): b_i = K_ii, and K_ab = l_a a_b (a < b), where a_b is the
  /// first moment of link b and everything beyond it about joint b.
  /// V = Σ e_i sin φ_i (J).
  struct Coefficients {
    double b1, b2, b3;        // kg·m²
    double l1a2, l1a3, l2a3;  // kg·m²
    double e1, e2, e3;        // N·m
  };
  struct Angles;  // the trigonometry of one q, shared by the terms below

  /// The coefficients at payload m_p: unloaded + m_p · per_kg.
  Coefficients at(double payload) const;
  static Mat<3> mass3(const Coefficients& k, const Angles& a);
  static Mat<3> coriolis3(const Coefficients& k, const Angles& a, ConstVecRef qd);
  static Vec<3> gravity3(const Coefficients& k, const Angles& a);

  ThreeLinkParameters p_;
  Coefficients unloaded_{}, per_kg_{};
  std::shared_ptr<const ThreeLinkRegressor> regressor_;
  PlanarTip tip_{{p_.length[0], p_.length[1], p_.length[2]}};
};

/// The registry entry "three_link" (keys: mass, length, com, radius,
/// gravity, viscous_friction, coulomb_friction, coulomb_width; lists of 3).
PlantType three_link_arm_type();

}  // namespace elbench::model
