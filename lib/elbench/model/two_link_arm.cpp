#include "elbench/model/two_link_arm.hpp"

#include <cmath>

#include "elbench/model/cylinder_links.hpp"

namespace elbench::model {
namespace {

std::array<double, 2> pair(const std::vector<double>& v) { return {v[0], v[1]}; }

}  // namespace

void validate(const TwoLinkParameters& p) {
  validate_cylinder_links(p.mass, p.length, p.com, p.viscous_friction, p.radius, p.gravity);
  check_joints(p.coulomb, 2);
}

TwoLinkArm::TwoLinkArm(const TwoLinkParameters& p) : Plant({"shoulder", "elbow"}), p_(p) {
  validate(p_);
  const auto& [m1, m2] = p_.mass;
  const auto& [l1, l2] = p_.length;
  const auto& [r1, r2] = p_.com;
  const bool printed = p_.variant == Variant::as_printed;
  const double g = p_.gravity;
  // Unloaded: a = m2 r2. Per kilogram of payload: a gains l2, M22 gains l2²,
  // M11 gains l1² + l2² (link 1 carries the payload's mass at l1).
  unloaded_.m22 = link_inertia(1) + m2 * r2 * r2;
  unloaded_.m11 = link_inertia(0) + m1 * r1 * r1 + m2 * l1 * l1 + unloaded_.m22;
  unloaded_.l1_a = l1 * m2 * r2;
  unloaded_.g_a = g * m2 * r2;
  // Printed G1 link-1 part is m1 g cos θ1 (no r1): a typo, kept for fidelity.
  unloaded_.g_link1 = g * ((printed ? m1 : m1 * r1) + m2 * l1);
  per_kg_ = {l1 * l1 + l2 * l2, l2 * l2, l1 * l2, g * l1, g * l2};
  friction_ = p_.viscous_friction;
  c21_sign_ = printed ? 1.0 : -1.0;
}

double TwoLinkArm::link_inertia(int i) const {
  const double solid_cylinder = p_.mass[i] * (3.0 * p_.radius * p_.radius + p_.length[i] * p_.length[i]);
  return p_.variant == Variant::consistent ? solid_cylinder / 12.0 : solid_cylinder;
}

std::vector<std::string> TwoLinkRegressor::parameter_names() const {
  return {"theta1", "theta2", "theta3", "theta4", "theta5", "gamma1", "gamma2"};
}

Vector TwoLinkRegressor::parameters_at(double payload) const {
  const auto& [m1, m2] = p_.mass;
  const auto& [l1, l2] = p_.length;
  const auto& [r1, r2] = p_.com;
  const double i1 = m1 * (3.0 * p_.radius * p_.radius + l1 * l1) / 12.0;
  const double i2 = m2 * (3.0 * p_.radius * p_.radius + l2 * l2) / 12.0;
  const double a = m2 * r2 + payload * l2;
  Vector theta(7);
  theta << i1 + i2 + m1 * r1 * r1 + m2 * (l1 * l1 + r2 * r2) + payload * (l1 * l1 + l2 * l2), a * l1,
      i2 + m2 * r2 * r2 + payload * l2 * l2, p_.gravity * (m1 * r1 + (m2 + payload) * l1), p_.gravity * a,
      p_.viscous_friction[0], p_.viscous_friction[1];
  return theta;
}

void TwoLinkRegressor::regressor(ConstVecRef q, ConstVecRef qd, ConstVecRef v, ConstVecRef a, MatRef y) const {
  const double c1 = std::cos(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]), c12 = std::cos(q[0] + q[1]);
  y.setZero();
  y(0, 0) = a[0];
  y(0, 1) = c2 * (2.0 * a[0] + a[1]) - s2 * (qd[1] * v[0] + (qd[0] + qd[1]) * v[1]);
  y(0, 2) = a[1];
  y(0, 3) = c1;
  y(0, 4) = c12;
  y(0, 5) = v[0];
  y(1, 1) = c2 * a[0] + s2 * qd[0] * v[0];
  y(1, 2) = a[0] + a[1];
  y(1, 4) = c12;
  y(1, 6) = v[1];
}

PlantType two_link_arm_type() {
  return {"two_link", "the seed paper's planar 2-link arm, closed form (variant: consistent | as_printed)",
          [](ParameterReader& r) -> std::shared_ptr<const Plant> {
            TwoLinkParameters p;
            p.variant = r.choice("variant", "consistent", {"consistent", "as_printed"}, "variant") == "as_printed"
                            ? Variant::as_printed
                            : Variant::consistent;
            // Validation (> 0, within the link) is validate()'s, with its keys.
            p.mass = pair(r.list("mass", {p.mass[0], p.mass[1]}, Rule::finite));
            p.length = pair(r.list("length", {p.length[0], p.length[1]}, Rule::finite));
            p.com = pair(r.list("com", {p.com[0], p.com[1]}, Rule::finite));
            p.radius = r.scalar("radius", p.radius, Rule::finite);
            p.gravity = r.scalar("gravity", p.gravity, Rule::finite);
            p.viscous_friction = pair(r.list("viscous_friction", {0.1, 0.1}, Rule::finite));
            p.coulomb = read_coulomb_friction(r, 2);
            return std::make_shared<TwoLinkArm>(p);
          }};
}

}  // namespace elbench::model
