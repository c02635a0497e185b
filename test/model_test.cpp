// The two-link arm's own facts: hand-computed values at the paper's
// parameters, the as_printed variant's printed terms, parameter errors; and
// the generic properties where this file is stricter than the property
// suite (plant_properties_test.cpp): M's mirrored entries bit-identical,
// skew symmetry to 1e-7 absolute (tighter than the suite's relative bound
// from 1.5 kg up), a 5 s free swing to 1e-9 J, both variants' dynamics
// against their own M, C, G, F; each at every payload the scenarios combine.
// G = ∇V and the power balance are the suite's alone.
#include <catch2/catch.hpp>
#include <cmath>

#include <Eigen/LU>

#include "elbench/model/parameter_error.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "test_support.hpp"

using elbench::Matrix;
using elbench::ParameterError;
using elbench::Vector;
using elbench::model::TwoLinkArm;
using elbench::model::TwoLinkParameters;
using elbench::model::Variant;
using elbench::test::coriolis_matrix;
using elbench::test::friction;
using elbench::test::gravity;
using elbench::test::inverse_dynamics;
using elbench::test::mass_matrix;
using elbench::test::uniform2;
using elbench::test::V2;

namespace {

constexpr int kRandomStates = 300;
const double kPayloads[] = {0.0, 0.5, 1.5, 0.5 + 1.0 + 1.5};  // the last: all three attached at once

}  // namespace

TEST_CASE("mass matrix is symmetric positive definite", "[model]") {
  std::mt19937 rng{42};
  for (const auto& params : {TwoLinkParameters{}, elbench::test::asymmetric()}) {
    const TwoLinkArm a(params);
    for (double payload : kPayloads) {
      for (int k = 0; k < kRandomStates; ++k) {
        const Matrix m = mass_matrix(a, uniform2(rng, -M_PI, M_PI), payload);
        CHECK(m(0, 1) == m(1, 0));  // both entries come from one expression: exact
        CHECK(m(0, 0) > 0.0);
        CHECK(m.determinant() > 0.0);  // with m11 > 0: both eigenvalues positive (Sylvester)
      }
    }
  }
}

TEST_CASE("mass matrix at the paper's values matches a hand computation", "[model]") {
  // I = m (3 r² + l²)/12 = (3·0.0025 + 1)/12 = 0.0839583; q = 0, m_p = 0.5:
  // M11 = 2I + 0.25 + (1 + 0.25 + 1) + 0.5 (1 + 1 + 2) = 4.6679167
  // M12 = I + (0.25 + 0.5) + 0.5 (1 + 1) = 1.8339583, M22 = I + 0.25 + 0.5 = 0.8339583
  const Matrix m = mass_matrix(TwoLinkArm(), V2(0.0, 0.0), 0.5);
  // 1e-12: the sums above are exact to a few ulps of numbers of order 5.
  CHECK(m(0, 0) == Approx(4.6679166666666667).epsilon(1e-12));
  CHECK(m(0, 1) == Approx(1.8339583333333333).epsilon(1e-12));
  CHECK(m(1, 1) == Approx(0.8339583333333333).epsilon(1e-12));
}

TEST_CASE("Mdot - 2C is skew-symmetric for the consistent model (Property 3)", "[model]") {
  std::mt19937 rng{42};
  // Ṁ by central differences along q̇: truncation O(h² |M'''| |q̇|³) ≈ 1e-11,
  // round-off ≈ ε |M| / h ≈ 1e-9 with h = 1e-6, so 1e-7 leaves two decades.
  constexpr double h = 1e-6, tolerance = 1e-7;
  for (const auto& params : {TwoLinkParameters{}, elbench::test::asymmetric()}) {
    const TwoLinkArm a(params);
    for (double payload : kPayloads) {
      for (int k = 0; k < kRandomStates; ++k) {
        const V2 q = uniform2(rng, -M_PI, M_PI), qd = uniform2(rng, -3, 3), x = uniform2(rng, -1, 1);
        const V2 q_plus = q + h * qd, q_minus = q - h * qd;
        const Matrix mdot = (mass_matrix(a, q_plus, payload) - mass_matrix(a, q_minus, payload)) / (2 * h);
        CHECK(std::abs(x.dot((mdot - 2 * coriolis_matrix(a, q, qd, payload)) * x)) < tolerance);
      }
    }
  }
}

TEST_CASE("the as_printed model breaks skew symmetry", "[model]") {
  TwoLinkParameters p;
  p.variant = Variant::as_printed;
  const TwoLinkArm a(p);
  constexpr double h = 1e-6;
  // With the printed C21 = +h θ̇1 the quadratic form is 4 a l1 sin θ2 θ̇1 x1 x2:
  // at θ2 = π/2, θ̇1 = 1, x = (1, 1): 4 · 0.5 · 1 = 2 (instead of 0).
  const V2 q(0.3, M_PI / 2), qd(1.0, 0.0), x(1.0, 1.0);
  const V2 q_plus = q + h * qd, q_minus = q - h * qd;
  const Matrix mdot = (mass_matrix(a, q_plus, 0.0) - mass_matrix(a, q_minus, 0.0)) / (2 * h);
  CHECK(x.dot((mdot - 2 * coriolis_matrix(a, q, qd, 0.0)) * x) == Approx(2.0).epsilon(1e-6));
}

TEST_CASE("forward and inverse dynamics solve M qdd + C qd + G + F = tau", "[model]") {
  // The closed-form solves against the arm's own M, C, G, F, for both
  // variants (plant_properties_test.cpp covers only the consistent one).
  std::mt19937 rng{42};
  constexpr double payload = 1.0;
  for (const Variant variant : {Variant::consistent, Variant::as_printed}) {
    TwoLinkParameters p = elbench::test::asymmetric();
    p.variant = variant;
    const TwoLinkArm a(p);
    for (int k = 0; k < kRandomStates; ++k) {
      const V2 q = uniform2(rng, -M_PI, M_PI), qd = uniform2(rng, -3, 3), tau = uniform2(rng, -20, 20);
      const Vector qdd = elbench::test::forward_dynamics(a, q, qd, tau, payload);
      const Vector lhs = mass_matrix(a, q, payload) * qdd + coriolis_matrix(a, q, qd, payload) * qd +
                         gravity(a, q, payload) + friction(a, qd);
      // Round-off of a 2×2 solve with cond(M) ≲ 1e2 on numbers of order 1e2.
      CHECK((lhs - tau).norm() < 1e-10);
      // Inverse dynamics is a second closed form of the same sum: it differs
      // from lhs only in the order of its roundings, on numbers of order 1e2.
      CHECK((inverse_dynamics(a, q, qd, qdd, payload) - lhs).norm() < 1e-10);
    }
  }
}

TEST_CASE("a free swing conserves energy", "[model]") {
  const TwoLinkArm a(elbench::test::conservative());
  constexpr double payload = 1.0;
  V2 q(0.3, 1.0), qd(0.0, 0.0);
  const V2 zero = V2::Zero();
  const auto energy = [&] { return a.kinetic_energy(q, qd, payload) + a.potential_energy(q, payload); };
  const double e0 = energy();
  // Classical RK4 on (q, q̇), dt = 1e-4 s for 5 s: global error O(dt⁴ · T · |f⁽⁵⁾|),
  // measured drift ≈ 1e-12 J; 1e-9 J of a ≈ 30 J swing is a loose but meaningful bar
  // (a sign error in C or G gives drifts of order 1 J).
  constexpr double dt = 1e-4;
  double max_drift = 0.0;
  const auto f = [&](const V2& qq, const V2& vv) {
    V2 qdd;
    a.forward_dynamics(qq, vv, zero, payload, qdd);
    return qdd;
  };
  for (int k = 0; k < 50000; ++k) {
    const V2 k1q = qd, k1v = f(q, qd);
    const V2 k2q = qd + 0.5 * dt * k1v, k2v = f(q + 0.5 * dt * k1q, k2q);
    const V2 k3q = qd + 0.5 * dt * k2v, k3v = f(q + 0.5 * dt * k2q, k3q);
    const V2 k4q = qd + dt * k3v, k4v = f(q + dt * k3q, k4q);
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    max_drift = std::max(max_drift, std::abs(energy() - e0));
  }
  CHECK(qd.norm() > 1.0);  // it really swung
  CHECK(max_drift < 1e-9);
}

TEST_CASE("Coulomb friction is F_c tanh(q̇/w) and only dissipates: E + W stays E(0)", "[model][friction]") {
  TwoLinkParameters p = elbench::test::conservative();
  p.coulomb.level = {1.5, 0.8};  // N·m
  p.coulomb.width = 0.05;        // rad/s
  const TwoLinkArm a(p);
  // The stated law, at a velocity inside the width and one far beyond it.
  const V2 f = friction(a, V2(0.02, -3.0));
  CHECK(f[0] == Approx(1.5 * std::tanh(0.02 / 0.05)).epsilon(1e-15));
  CHECK(f[1] == Approx(-0.8 * std::tanh(60.0)).epsilon(1e-15));
  // A free swing: the energy E falls by exactly the work W = ∫ q̇ᵀF dt the
  // friction does (integrated with the state, RK4), and W never decreases.
  constexpr double payload = 1.0, dt = 1e-4;
  const V2 zero = V2::Zero();
  V2 q(0.3, 1.0), qd(0.0, 0.0);
  const auto energy = [&](const V2& qq, const V2& vv) { return a.kinetic_energy(qq, vv, payload) + a.potential_energy(qq, payload); };
  const auto accel = [&](const V2& qq, const V2& vv) {
    V2 qdd;
    a.forward_dynamics(qq, vv, zero, payload, qdd);
    return qdd;
  };
  const auto power = [&](const V2& vv) { return vv.dot(friction(a, vv)); };
  const double e0 = energy(q, qd);
  double work = 0.0, worst = 0.0, min_power = 0.0;
  for (int k = 0; k < 50000; ++k) {  // 5 s
    const V2 k1q = qd, k1v = accel(q, qd);
    const V2 k2q = qd + 0.5 * dt * k1v, k2v = accel(q + 0.5 * dt * k1q, k2q);
    const V2 k3q = qd + 0.5 * dt * k2v, k3v = accel(q + 0.5 * dt * k2q, k3q);
    const V2 k4q = qd + dt * k3v, k4v = accel(q + dt * k3q, k4q);
    const double p1 = power(k1q), p2 = power(k2q), p3 = power(k3q), p4 = power(k4q);
    min_power = std::min({min_power, p1, p2, p3, p4});
    work += dt / 6 * (p1 + 2 * p2 + 2 * p3 + p4);
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    worst = std::max(worst, std::abs(energy(q, qd) + work - e0));
  }
  CHECK(min_power >= 0.0);  // q̇ F_c tanh(q̇/w) ≥ 0 at every stage
  CHECK(work > 1.0);        // it did dissipate (J)
  // RK4's error with the friction's curvature near q̇ = 0 (slope F_c/w =
  // 30 N·m·s/rad): measured 4e-11 J over 5 s, with W = 28.6 J dissipated;
  // 1e-7 J still catches a sign error or a missing term (order 1 J).
  CHECK(worst < 1e-7);
}

TEST_CASE("as_printed uses the printed inertia and gravity terms", "[model]") {
  TwoLinkParameters p;
  p.variant = Variant::as_printed;
  const TwoLinkArm printed(p), consistent{TwoLinkParameters{}};
  const V2 zero = V2::Zero();
  // Printed I_i = m (3 r² + l²) = 1.0075, twelve times the consistent 0.0839583.
  CHECK(printed.link_inertia(0) == Approx(1.0075).epsilon(1e-14));
  CHECK(consistent.link_inertia(0) == Approx(1.0075 / 12).epsilon(1e-14));
  // Printed G1 at q = 0: g (m1 + m2 l1 + m2 r2) = 9.81 · 2.5; consistent: g (m1 r1 + m2 l1 + m2 r2) = 9.81 · 2.
  CHECK(gravity(printed, zero, 0.0)[0] == Approx(9.81 * 2.5).epsilon(1e-14));
  CHECK(gravity(consistent, zero, 0.0)[0] == Approx(9.81 * 2.0).epsilon(1e-14));
}

TEST_CASE("bad parameters are rejected with the parameter's name", "[model]") {
  const auto key_of = [](const TwoLinkParameters& p) {
    try {
      TwoLinkArm a(p);
    } catch (const ParameterError& e) {
      return e.key();
    }
    return std::string("accepted");
  };
  TwoLinkParameters p;
  CHECK(key_of(p) == "accepted");
  p.mass[1] = -1;
  CHECK(key_of(p) == "mass.1");
  p = {};
  p.length[0] = 0;
  CHECK(key_of(p) == "length.0");
  p = {};
  p.com[1] = 1.5;  // beyond the 1 m link
  CHECK(key_of(p) == "com.1");
  p = {};
  p.gravity = std::nan("");
  CHECK(key_of(p) == "gravity");
  p = {};
  p.viscous_friction[0] = -0.1;
  CHECK(key_of(p) == "viscous_friction.0");
}
