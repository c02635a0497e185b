// The closed-form model against planar Newton–Euler: an independent
// derivation from forces and moments, written only from the kinematics.
#include <catch2/catch.hpp>

#include "elbench/model/two_link_arm.hpp"
#include "test_support.hpp"

using elbench::Vector;
using elbench::model::TwoLinkArm;
using elbench::model::TwoLinkParameters;
using elbench::test::V2;
using elbench::test::uniform2;

namespace {

double cross(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }
V2 along(double angle) { return V2(std::cos(angle), std::sin(angle)); }
V2 normal(double angle) { return V2(-std::sin(angle), std::cos(angle)); }

/// Inverse dynamics τ = ID(q, q̇, q̈) without friction, by
/// recursive Newton–Euler: gravity enters as an upward base acceleration g;
/// the payload is a point mass at the tip of link 2.
V2 newton_euler(const TwoLinkParameters& p, double payload, const V2& q, const V2& qd, const V2& qdd) {
  const double phi1 = q[0], phi2 = q[0] + q[1];    // absolute link angles
  const double w1 = qd[0], w2 = qd[0] + qd[1];     // absolute angular velocities
  const double al1 = qdd[0], al2 = qdd[0] + qdd[1];  // absolute angular accelerations
  const auto& [m1, m2] = p.mass;
  const auto& [l1, l2] = p.length;
  const auto& [r1, r2] = p.com;
  const double i1 = m1 * (3 * p.radius * p.radius + l1 * l1) / 12;
  const double i2 = m2 * (3 * p.radius * p.radius + l2 * l2) / 12;

  // Acceleration of a point at distance r along a link rotating about a joint
  // that accelerates with a_joint: a_joint + α r n̂ − ω² r û.
  const auto point = [](const V2& a_joint, double r, double angle, double w, double al) -> V2 {
    return a_joint + al * r * normal(angle) - w * w * r * along(angle);
  };
  const V2 a0(0.0, p.gravity);
  const V2 a_c1 = point(a0, r1, phi1, w1, al1);
  const V2 a_j2 = point(a0, l1, phi1, w1, al1);
  const V2 a_c2 = point(a_j2, r2, phi2, w2, al2);
  const V2 a_tip = point(a_j2, l2, phi2, w2, al2);

  // Backward: the force joint 2 passes to link 2 and the moments about each joint.
  const V2 f2 = m2 * a_c2 + payload * a_tip;
  const double tau2 = i2 * al2 + cross(r2 * along(phi2), m2 * a_c2) + cross(l2 * along(phi2), payload * a_tip);
  const double tau1 = tau2 + i1 * al1 + cross(r1 * along(phi1), m1 * a_c1) + cross(l1 * along(phi1), f2);
  return V2(tau1, tau2);
}

}  // namespace

TEST_CASE("closed-form model equals recursive Newton-Euler", "[model][second_formulation]") {
  std::mt19937 rng{42};
  for (const auto& params : {TwoLinkParameters{}, elbench::test::asymmetric()}) {
    const TwoLinkArm arm(params);
    for (double payload : {0.0, 1.5, 3.0}) {
      for (int k = 0; k < 300; ++k) {
        const V2 q = uniform2(rng, -M_PI, M_PI), qd = uniform2(rng, -3, 3), qdd = uniform2(rng, -10, 10);
        const Vector closed_form = elbench::test::mass_matrix(arm, q, payload) * qdd +
                                   elbench::test::coriolis_matrix(arm, q, qd, payload) * qd +
                                   elbench::test::gravity(arm, q, payload);
        const V2 reference = newton_euler(params, payload, q, qd, qdd);
        // Two exact formulas differing only in round-off on terms of order 1e2.
        CHECK((closed_form - reference).norm() < 1e-10 * (1.0 + reference.norm()));
        // The arm's own inverse dynamics (the computed-torque law's model) is
        // a third closed form of the same sum, friction added: same bar.
        const Vector by_inverse =
            elbench::test::inverse_dynamics(arm, q, qd, qdd, payload) - elbench::test::friction(arm, qd);
        CHECK((by_inverse - reference).norm() < 1e-10 * (1.0 + reference.norm()));
      }
    }
  }
}
