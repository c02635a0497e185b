#include "elbench/model/two_link_arm.hpp"

#include <cmath>
#include <sstream>

#include "elbench/model/parameter_error.hpp"

namespace elbench::model {
namespace {

void require(bool ok, const std::string& key, const std::string& rule, double value) {
  if (!ok) throw ParameterError(key, "must be " + rule + ", got " + describe(value));
}

void require_finite(const std::string& key, double v) { require(std::isfinite(v), key, "finite", v); }

}  // namespace

void validate(const TwoLinkParameters& p) {
  for (int i = 0; i < 2; ++i) {
    const std::string idx = "." + std::to_string(i);
    require(std::isfinite(p.mass[i]) && p.mass[i] > 0, "mass" + idx, "> 0", p.mass[i]);
    require(std::isfinite(p.length[i]) && p.length[i] > 0, "length" + idx, "> 0", p.length[i]);
    require(std::isfinite(p.com[i]) && p.com[i] >= 0 && p.com[i] <= p.length[i], "com" + idx,
            "within the link [0, " + describe(p.length[i]) + "] m", p.com[i]);
    require(std::isfinite(p.viscous_friction[i]) && p.viscous_friction[i] >= 0, "viscous_friction" + idx,
            ">= 0", p.viscous_friction[i]);
    require_finite("disturbance.amplitude" + idx, p.disturbance_amplitude[i]);
  }
  require(std::isfinite(p.radius) && p.radius >= 0, "radius", ">= 0", p.radius);
  require(std::isfinite(p.gravity) && p.gravity >= 0, "gravity", ">= 0", p.gravity);
  require(std::isfinite(p.disturbance_frequency) && p.disturbance_frequency >= 0,
          "disturbance.angular_frequency", ">= 0", p.disturbance_frequency);
}

TwoLinkArm::TwoLinkArm(const TwoLinkParameters& p, double payload_kg) : p_(p) {
  validate(p_);
  set_payload(payload_kg);
}

void TwoLinkArm::set_payload(double payload_kg) {
  require(std::isfinite(payload_kg) && payload_kg >= 0, "payload", ">= 0 kg", payload_kg);
  payload_ = payload_kg;
  cache();
}

double TwoLinkArm::link_inertia(int i) const {
  const double solid_cylinder = p_.mass[i] * (3.0 * p_.radius * p_.radius + p_.length[i] * p_.length[i]);
  return p_.variant == Variant::consistent ? solid_cylinder / 12.0 : solid_cylinder;
}

void TwoLinkArm::cache() {
  const auto& [m1, m2] = p_.mass;
  const auto& [l1, l2] = p_.length;
  const auto& [r1, r2] = p_.com;
  const double mp = payload_;
  const double a = m2 * r2 + mp * l2;
  m22_ = link_inertia(1) + m2 * r2 * r2 + mp * l2 * l2;
  m11_const_ = link_inertia(0) + m1 * r1 * r1 + (m2 + mp) * l1 * l1 + m22_;
  l1_a_ = l1 * a;
  g_a_ = p_.gravity * a;
  const bool printed = p_.variant == Variant::as_printed;
  // Printed G1 link-1 part is m1 g cos θ1 (no r1): a typo, kept for fidelity.
  g_link1_ = p_.gravity * ((printed ? m1 : m1 * r1) + (m2 + mp) * l1);
  c21_sign_ = printed ? 1.0 : -1.0;
}

}  // namespace elbench::model
