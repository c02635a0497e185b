// A test-only planar n-link chain, derived independently of the closed forms:
// M, C and G from the bodies' Jacobians, inverse dynamics by recursive
// Newton–Euler. Same link model as the arms, so it must agree with them.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <vector>

#include "elbench/model/plant.hpp"
#include "elbench/model/tip_kinematics.hpp"

namespace elbench::test {

/// Planar chain of n ≥ 1 links in a vertical plane (gravity along −y),
/// angles as in the closed-form arms (θ1 from the x axis, the rest relative),
/// each link a solid cylinder (m_i kg, l_i m, centre of mass r_i m from its
/// joint, radius r m), viscous friction γ_i (N·m·s/rad), and a point payload
/// m_p (kg) at the tip of link n. Allocates freely: for tests only.
class PlanarChain final : public model::Plant {
 public:
  using V2 = Eigen::Vector2d;

  PlanarChain(std::vector<double> mass, std::vector<double> length, std::vector<double> com, double radius,
              double gravity, std::vector<double> friction)
      : Plant(names(mass.size())),
        mass_(std::move(mass)),
        length_(std::move(length)),
        com_(std::move(com)),
        radius_(radius),
        gravity_(gravity),
        friction_(std::move(friction)) {
    assert(!mass_.empty() && length_.size() == mass_.size() && com_.size() == mass_.size() &&
           friction_.size() == mass_.size());
  }

  std::string type() const override { return "planar_chain"; }

  // M = Σ_b m_b J_bᵀ J_b + I_b w_bᵀ w_b, w_b the body's angular Jacobian
  // (ones up to its link: every joint turns every link beyond it).
  void mass_matrix(ConstVecRef q, double payload, MatRef m) const override {
    m.setZero();
    for (const Body& b : bodies(payload)) {
      const Eigen::Matrix2Xd j = jacobian(q, b);
      Vector w = Vector::Zero(dofs());
      w.head(b.link + 1).setOnes();
      m += b.mass * j.transpose() * j + b.inertia * w * w.transpose();
    }
  }

  // Christoffel symbols of the first kind from the exact ∂M/∂q_k.
  void coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const override {
    const int n = dofs();
    std::vector<Matrix> dm;
    for (int k = 0; k < n; ++k) dm.push_back(mass_derivative(q, payload, k));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        c(i, j) = 0.0;
        for (int k = 0; k < n; ++k) c(i, j) += 0.5 * (dm[k](i, j) + dm[j](i, k) - dm[i](j, k)) * qd[k];
      }
    }
  }

  // G_j = ∂V/∂q_j = g Σ_b m_b ∂y_b/∂q_j: the y row of each Jacobian.
  void gravity(ConstVecRef q, double payload, VecRef g) const override {
    g.setZero();
    for (const Body& b : bodies(payload)) g += gravity_ * b.mass * jacobian(q, b).row(1).transpose();
  }

  void friction(ConstVecRef qd, VecRef f) const override {
    for (int i = 0; i < dofs(); ++i) f[i] = friction_[i] * qd[i];
  }

  /// The end of the last link, where the payload rides (angles from x, y up, as V's).
  const model::TipKinematics* tip() const override { return &tip_; }

  /// V = g Σ_b m_b y_b (J): zero with all links horizontal.
  double potential_energy(ConstVecRef q, double payload) const override {
    double v = 0.0;
    for (const Body& b : bodies(payload)) v += gravity_ * b.mass * position(q, b).y();
    return v;
  }

  // Recursive Newton–Euler: gravity as an upward base acceleration; outward
  // pass for the accelerations, inward pass for forces and joint moments.
  void inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const override {
    const int n = dofs();
    std::vector<double> phi(n), alpha(n);
    std::vector<V2> a_com(n), a_joint(n + 1);  // a_joint[i]: joint i's origin; a_joint[n]: the tip
    a_joint[0] = V2(0.0, gravity_);
    double angle = 0.0, w = 0.0, al = 0.0;
    for (int i = 0; i < n; ++i) {
      angle += q[i], w += qd[i], al += qdd[i];
      phi[i] = angle, alpha[i] = al;
      // A point at distance s along a link: a_joint + α s n̂ − ω² s û.
      a_com[i] = a_joint[i] + com_[i] * (al * normal(angle) - w * w * along(angle));
      a_joint[i + 1] = a_joint[i] + length_[i] * (al * normal(angle) - w * w * along(angle));
    }
    // Force (N) and moment (N·m) the bodies beyond link i take through joint
    // i + 1; once link i is added, those through joint i.
    V2 force = payload * a_joint[n];
    double moment = 0.0;
    for (int i = n - 1; i >= 0; --i) {
      const V2 f_com = mass_[i] * a_com[i];
      moment +=
          link_inertia(i) * alpha[i] + cross(com_[i] * along(phi[i]), f_com) + cross(length_[i] * along(phi[i]), force);
      force += f_com;
      tau[i] = moment + friction_[i] * qd[i];
    }
  }

 private:
  /// A point mass with inertia on link `link` at `along` m from its joint:
  /// a link's centre of mass, or the payload (no inertia) at the tip.
  struct Body {
    double mass, inertia;
    int link;
    double along;
  };

  static std::vector<std::string> names(std::size_t n) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back("joint" + std::to_string(i + 1));
    return out;
  }
  static V2 along(double angle) { return V2(std::cos(angle), std::sin(angle)); }
  static V2 normal(double angle) { return V2(-std::sin(angle), std::cos(angle)); }
  static V2 perp(const V2& v) { return V2(-v.y(), v.x()); }  // ẑ × v
  static double cross(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

  double link_inertia(int i) const { return mass_[i] * (3.0 * radius_ * radius_ + length_[i] * length_[i]) / 12.0; }

  std::vector<Body> bodies(double payload) const {
    std::vector<Body> out;
    for (int i = 0; i < dofs(); ++i) out.push_back({mass_[i], link_inertia(i), i, com_[i]});
    out.push_back({payload, 0.0, dofs() - 1, length_.back()});
    return out;
  }

  /// Joint origins o_0 … o_{link} (m): o_0 at the base, o_{i+1} = o_i + l_i û(φ_i).
  std::vector<V2> joints(ConstVecRef q, int link) const {
    std::vector<V2> o{V2::Zero()};
    double angle = 0.0;
    for (int i = 0; i < link; ++i) {
      angle += q[i];
      o.push_back(o.back() + length_[i] * along(angle));
    }
    return o;
  }
  V2 position(ConstVecRef q, const Body& b) const {
    return joints(q, b.link).back() + b.along * along(q.head(b.link + 1).sum());
  }

  /// ∂p_b/∂q (2×n): turning joint j moves p by ẑ × (p − o_j), for j ≤ link.
  Eigen::Matrix2Xd jacobian(ConstVecRef q, const Body& b) const {
    const std::vector<V2> o = joints(q, b.link);
    const V2 p = position(q, b);
    Eigen::Matrix2Xd j = Eigen::Matrix2Xd::Zero(2, dofs());
    for (int c = 0; c <= b.link; ++c) j.col(c) = perp(p - o[c]);
    return j;
  }

  /// ∂M/∂q_k, exact: ∂/∂q_k of column j, ẑ × (p − o_j), is ẑ × (ẑ × (p − o_k)
  /// − [k < j] ẑ × (o_j − o_k)) = −(p − o_max(j,k)) for j, k ≤ link.
  Matrix mass_derivative(ConstVecRef q, double payload, int k) const {
    Matrix dm = Matrix::Zero(dofs(), dofs());
    for (const Body& b : bodies(payload)) {
      if (k > b.link) continue;
      const std::vector<V2> o = joints(q, b.link);
      const V2 p = position(q, b);
      const Eigen::Matrix2Xd j = jacobian(q, b);
      Eigen::Matrix2Xd dj = Eigen::Matrix2Xd::Zero(2, dofs());
      for (int c = 0; c <= b.link; ++c) dj.col(c) = -(p - o[std::max(c, k)]);
      dm += b.mass * (dj.transpose() * j + j.transpose() * dj);
    }
    return dm;
  }

  std::vector<double> mass_, length_, com_;
  model::PlanarTip tip_{length_};
  double radius_, gravity_;
  std::vector<double> friction_;
};

}  // namespace elbench::test
