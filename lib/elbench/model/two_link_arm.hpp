// The planar two-link arm in a vertical plane of the seed paper's Section 5,
// re-derived from its Lagrangian (docs/model.md, shared/spec/model.md).
#pragma once

#include <array>
#include <cmath>

#include "elbench/model/joint_types.hpp"

namespace elbench::model {

/// Which equations of motion: the re-derived ones, or the paper's as printed.
enum class Variant {
  consistent,  ///< Lagrangian-consistent; M SPD and Ṁ − 2C skew (paper Props. 1, 3)
  as_printed,  ///< printed C21 sign, printed G1 link-1 term, printed I_i without /12
};

/// Constant data of the arm, SI units. Defaults are the paper's values.
struct TwoLinkParameters {
  Variant variant = Variant::consistent;
  std::array<double, 2> mass{1.0, 1.0};              ///< m_i (kg)
  std::array<double, 2> length{1.0, 1.0};            ///< l_i (m)
  std::array<double, 2> com{0.5, 0.5};               ///< r_i, joint to centre of mass (m)
  double radius = 0.05;                              ///< r, link cylinder radius (m)
  double gravity = 9.81;                             ///< g (m/s²), acting along −y
  std::array<double, 2> viscous_friction{0.1, 0.1};  ///< γ_i (N·m·s/rad)
  std::array<double, 2> disturbance_amplitude{2.0, 2.0};  ///< A_i (N·m)
  double disturbance_frequency = 0.1;  ///< w (rad/s): d = [A1 sin(w t), A2 cos(w t)]
};

/// Throws ParameterError naming the first parameter that breaks its rule.
void validate(const TwoLinkParameters& p);

/// The arm: validated parameters plus the tip payload mass, the one thing
/// that changes during a run (payload events). Every dynamics function is
/// pure given those; derived coefficients are cached when either changes.
class TwoLinkArm {
 public:
  static constexpr int dofs = 2;
  using V = Vec<2>;
  using M = Mat<2>;

  /// Validates `p` (throws ParameterError) and attaches `payload_kg` ≥ 0.
  explicit TwoLinkArm(const TwoLinkParameters& p = {}, double payload_kg = 0.0);

  const TwoLinkParameters& parameters() const { return p_; }
  /// Total tip point mass m_p (kg); several payloads add up.
  double payload() const { return payload_; }
  /// Attach a new total tip mass (kg, ≥ 0; throws ParameterError otherwise).
  void set_payload(double payload_kg);

  /// Inertia I_i of link i about its centre of mass (kg·m²), per variant.
  double link_inertia(int i) const;

  /// M(q), 2×2 (kg·m²).
  M mass_matrix(const V& q) const {
    const double c2 = std::cos(q[1]);
    M m;
    m(0, 0) = m11_const_ + 2.0 * l1_a_ * c2;
    m(0, 1) = m(1, 0) = m22_ + l1_a_ * c2;
    m(1, 1) = m22_;
    return m;
  }

  /// C(q, q̇) with the Christoffel factorisation of the spec (N·m·s/rad).
  M coriolis(const V& q, const V& qd) const {
    const double h = -l1_a_ * std::sin(q[1]);
    M c;
    c(0, 0) = h * qd[1];
    c(0, 1) = h * (qd[0] + qd[1]);
    c(1, 0) = c21_sign_ * h * qd[0];
    c(1, 1) = 0.0;
    return c;
  }

  /// G(q) (N·m).
  V gravity(const V& q) const {
    const double c12 = std::cos(q[0] + q[1]);
    return V(g_link1_ * std::cos(q[0]) + g_a_ * c12, g_a_ * c12);
  }

  /// F(q̇) = diag(γ) q̇ (N·m).
  V friction(const V& qd) const {
    return V(p_.viscous_friction[0] * qd[0], p_.viscous_friction[1] * qd[1]);
  }

  /// d(t) = [A1 sin(w t), A2 cos(w t)] (N·m).
  V disturbance(double t) const {
    const double wt = p_.disturbance_frequency * t;
    return V(p_.disturbance_amplitude[0] * std::sin(wt), p_.disturbance_amplitude[1] * std::cos(wt));
  }

  /// q̈ = M⁻¹ (τ − C q̇ − G − F − d(t)) (rad/s²); closed-form 2×2 solve.
  V forward_dynamics(double t, const V& q, const V& qd, const V& tau) const {
    // Two sincos calls instead of four trigonometric ones: this is the
    // simulator's innermost function. cos(θ1+θ2) by the addition theorem.
    const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
    const double c12 = c1 * c2 - s1 * s2;
    const double h = -l1_a_ * s2;
    const double wt = p_.disturbance_frequency * t;
    const double rhs0 = tau[0] - h * qd[1] * qd[0] - h * (qd[0] + qd[1]) * qd[1] - (g_link1_ * c1 + g_a_ * c12) -
                        p_.viscous_friction[0] * qd[0] - p_.disturbance_amplitude[0] * std::sin(wt);
    const double rhs1 = tau[1] - c21_sign_ * h * qd[0] * qd[0] - g_a_ * c12 - p_.viscous_friction[1] * qd[1] -
                        p_.disturbance_amplitude[1] * std::cos(wt);
    const double m11 = m11_const_ + 2.0 * l1_a_ * c2;
    const double m12 = m22_ + l1_a_ * c2;
    const double inv_det = 1.0 / (m11 * m22_ - m12 * m12);
    return V((m22_ * rhs0 - m12 * rhs1) * inv_det, (m11 * rhs1 - m12 * rhs0) * inv_det);
  }

  /// T = ½ q̇ᵀ M q̇ (J).
  double kinetic_energy(const V& q, const V& qd) const { return 0.5 * qd.dot(mass_matrix(q) * qd); }

  /// V(q), zero with both links horizontal (J). Its gradient is G for
  /// `consistent`; for `as_printed` the printed G1 has no potential.
  double potential_energy(const V& q) const {
    return g_link1_ * std::sin(q[0]) + g_a_ * std::sin(q[0] + q[1]);
  }

 private:
  void cache();

  TwoLinkParameters p_;
  double payload_ = 0.0;
  // Derived: M11 = m11_const_ + 2 l1 a cos θ2, M12 = m22_ + l1 a cos θ2, M22 = m22_,
  // with a = m2 r2 + m_p l2; G1 = g_link1_ cos θ1 + g_a_ cos(θ1+θ2), G2 = g_a_ cos(θ1+θ2).
  double m11_const_ = 0.0, m22_ = 0.0, l1_a_ = 0.0, g_link1_ = 0.0, g_a_ = 0.0;
  double c21_sign_ = -1.0;  // consistent C21 = −h θ̇1; the printed one is +h θ̇1
};

}  // namespace elbench::model
