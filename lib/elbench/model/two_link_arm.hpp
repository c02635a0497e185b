// The planar two-link arm in a vertical plane of the seed paper's Section 5,
// re-derived from its Lagrangian (docs/model.md).
#pragma once

#include <array>
#include <cmath>

#include "elbench/base/sincos_pair.hpp"
#include "elbench/model/coulomb_friction.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/model/regressor.hpp"
#include "elbench/model/tip_kinematics.hpp"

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
  CoulombFriction coulomb;                           ///< F_c,i tanh(θ̇_i / w), none by default
};

/// Throws ParameterError naming the first parameter that breaks its rule.
void validate(const TwoLinkParameters& p);

/// The two-link arm's regressor in closed form (docs/controllers.md,
/// slotine_li): 7 parameters, θ = (θ1 … θ5, γ1, γ2) with A = m2 r2 + m_p l2,
///   θ1 = I1 + I2 + m1 r1² + m2 (l1² + r2²) + m_p (l1² + l2²),  θ2 = A l1,
///   θ3 = I2 + m2 r2² + m_p l2²,  θ4 = g (m1 r1 + (m2 + m_p) l1),  θ5 = g A,
/// so M11 = θ1 + 2θ2 cos q2, M12 = θ3 + θ2 cos q2, M22 = θ3, h = −θ2 sin q2,
/// G1 = θ4 cos q1 + θ5 cos(q1+q2), G2 = θ5 cos(q1+q2). Always the
/// consistent equations, I_i = m_i (3r² + l_i²)/12 included: for the
/// as_printed variant it is what a law that does not know the typos uses.
class TwoLinkRegressor final : public Regressor {
 public:
  explicit TwoLinkRegressor(const TwoLinkParameters& p) : p_(p) {}
  int parameters() const override { return 7; }
  std::vector<std::string> parameter_names() const override;
  Vector parameters_at(double payload) const override;
  void regressor(ConstVecRef q, ConstVecRef qd, ConstVecRef v, ConstVecRef a, MatRef y) const override;

 private:
  TwoLinkParameters p_;
};

/// The arm in closed form. Every coefficient of M and G is affine in the
/// tip payload m_p, so both parts are computed once and each evaluation
/// combines them: the payload is an argument, not state.
class TwoLinkArm final : public Plant {
 public:
  using V = Vec<2>;

  /// Validates `p` (throws ParameterError).
  explicit TwoLinkArm(const TwoLinkParameters& p = {});

  std::string type() const override { return "two_link"; }

  /// Inertia I_i of link i about its centre of mass (kg·m²), per variant.
  double link_inertia(int i) const;

  void mass_matrix(ConstVecRef q, double payload, MatRef m) const override {
    const Coefficients k = at(payload);
    const double c2 = std::cos(q[1]);
    m(0, 0) = k.m11 + 2.0 * k.l1_a * c2;
    m(0, 1) = m(1, 0) = k.m22 + k.l1_a * c2;
    m(1, 1) = k.m22;
  }

  void coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const override {
    const double h = -at(payload).l1_a * std::sin(q[1]);
    c(0, 0) = h * qd[1];
    c(0, 1) = h * (qd[0] + qd[1]);
    c(1, 0) = c21_sign_ * h * qd[0];
    c(1, 1) = 0.0;
  }

  void gravity(ConstVecRef q, double payload, VecRef g) const override {
    const Coefficients k = at(payload);
    const double c12 = std::cos(q[0] + q[1]);
    g[0] = k.g_link1 * std::cos(q[0]) + k.g_a * c12;
    g[1] = k.g_a * c12;
  }

  void friction(ConstVecRef qd, VecRef f) const override {
    f[0] = friction_[0] * qd[0] + p_.coulomb.at(0, qd[0]);
    f[1] = friction_[1] * qd[1] + p_.coulomb.at(1, qd[1]);
  }

  /// Zero with both links horizontal. Its gradient is G for both variants
  /// (the printed G1's link-1 term m1 g cos θ1 is a gradient too); what
  /// as_printed breaks is the skew symmetry of Ṁ − 2C.
  double potential_energy(ConstVecRef q, double payload) const override {
    const Coefficients k = at(payload);
    return k.g_link1 * std::sin(q[0]) + k.g_a * std::sin(q[0] + q[1]);
  }

  /// Closed-form 2×2 solve: this is the simulator's innermost function.
  void forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const override {
    // Both angles' sin and cos in one vectorised call; cos(θ1+θ2) by the
    // addition theorem.
    const Coefficients k = at(payload);
    const auto [s1, c1, s2, c2] = sincos_pair(q[0], q[1]);
    const double c12 = c1 * c2 - s1 * s2;
    const double h = -k.l1_a * s2;
    const double rhs0 = tau[0] - h * qd[1] * qd[0] - h * (qd[0] + qd[1]) * qd[1] - (k.g_link1 * c1 + k.g_a * c12) -
                        friction_[0] * qd[0] - p_.coulomb.at(0, qd[0]);
    const double rhs1 =
        tau[1] - c21_sign_ * h * qd[0] * qd[0] - k.g_a * c12 - friction_[1] * qd[1] - p_.coulomb.at(1, qd[1]);
    const double m11 = k.m11 + 2.0 * k.l1_a * c2;
    const double m12 = k.m22 + k.l1_a * c2;
    const double inv_det = 1.0 / (m11 * k.m22 - m12 * m12);
    qdd[0] = (k.m22 * rhs0 - m12 * rhs1) * inv_det;
    qdd[1] = (m11 * rhs1 - m12 * rhs0) * inv_det;
  }

  void inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const override {
    const Coefficients k = at(payload);
    const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
    const double c12 = c1 * c2 - s1 * s2;
    const double h = -k.l1_a * s2;
    const double m11 = k.m11 + 2.0 * k.l1_a * c2;
    const double m12 = k.m22 + k.l1_a * c2;
    tau[0] = m11 * qdd[0] + m12 * qdd[1] + h * qd[1] * qd[0] + h * (qd[0] + qd[1]) * qd[1] +
             (k.g_link1 * c1 + k.g_a * c12) + friction_[0] * qd[0] + p_.coulomb.at(0, qd[0]);
    tau[1] = m12 * qdd[0] + k.m22 * qdd[1] + c21_sign_ * h * qd[0] * qd[0] + k.g_a * c12 + friction_[1] * qd[1] +
             p_.coulomb.at(1, qd[1]);
  }

  /// θ's 7 parameters, M, C, G and F_v linear in them (TwoLinkRegressor).
  const Regressor* regressor() const override { return &regressor_; }
  /// The end of link 2, where the payload rides.
  const TipKinematics* tip() const override { return &tip_; }

 private:
  /// M11 = m11 + 2 l1 a cos θ2, M12 = m22 + l1 a cos θ2, M22 = m22, with
  /// a = m2 r2 + m_p l2; G1 = g_link1 cos θ1 + g_a cos(θ1+θ2), G2 = g_a cos(θ1+θ2).
  struct Coefficients {
    double m11, m22, l1_a, g_link1, g_a;
  };
  /// The coefficients at payload m_p: unloaded + m_p · per_kg.
  Coefficients at(double payload) const {
    return {unloaded_.m11 + payload * per_kg_.m11, unloaded_.m22 + payload * per_kg_.m22,
            unloaded_.l1_a + payload * per_kg_.l1_a, unloaded_.g_link1 + payload * per_kg_.g_link1,
            unloaded_.g_a + payload * per_kg_.g_a};
  }

  TwoLinkParameters p_;
  TwoLinkRegressor regressor_{p_};
  PlanarTip tip_{{p_.length[0], p_.length[1]}};
  Coefficients unloaded_{}, per_kg_{};
  std::array<double, 2> friction_{};
  double c21_sign_ = -1.0;  // consistent C21 = −h θ̇1; the printed one is +h θ̇1
};

/// The registry entry "two_link" (keys: variant, mass, length, com, radius,
/// gravity, viscous_friction, coulomb_friction, coulomb_width).
PlantType two_link_arm_type();

}  // namespace elbench::model
