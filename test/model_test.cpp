// The two-link arm against independent facts: SPD inertia, skew symmetry,
// G = ∇V, power balance, energy conservation, forward dynamics residual.
#include <catch2/catch.hpp>
#include <cmath>

#include <Eigen/LU>

#include "elbench/model/parameter_error.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "test_support.hpp"

using elbench::ParameterError;
using elbench::model::TwoLinkArm;
using elbench::model::TwoLinkParameters;
using elbench::model::Variant;
using elbench::test::V2;
using elbench::test::uniform2;
using M2 = elbench::Mat<2>;

namespace {

constexpr int kRandomStates = 300;
const double kPayloads[] = {0.0, 0.5, 1.5, 0.5 + 1.0 + 1.5};  // the last: all three attached at once

TwoLinkArm arm(TwoLinkParameters p, double payload) { return TwoLinkArm(p, payload); }

}  // namespace

TEST_CASE("mass matrix is symmetric positive definite", "[model]") {
  std::mt19937 rng{42};
  for (const auto& params : {TwoLinkParameters{}, elbench::test::asymmetric()}) {
    for (double payload : kPayloads) {
      const TwoLinkArm a = arm(params, payload);
      for (int k = 0; k < kRandomStates; ++k) {
        const M2 m = a.mass_matrix(uniform2(rng, -M_PI, M_PI));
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
  const M2 m = arm({}, 0.5).mass_matrix(V2(0.0, 0.0));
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
    for (double payload : kPayloads) {
      const TwoLinkArm a = arm(params, payload);
      for (int k = 0; k < kRandomStates; ++k) {
        const V2 q = uniform2(rng, -M_PI, M_PI), qd = uniform2(rng, -3, 3), x = uniform2(rng, -1, 1);
        const M2 mdot = (a.mass_matrix(q + h * qd) - a.mass_matrix(q - h * qd)) / (2 * h);
        CHECK(std::abs(x.dot((mdot - 2 * a.coriolis(q, qd)) * x)) < tolerance);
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
  const M2 mdot = (a.mass_matrix(q + h * qd) - a.mass_matrix(q - h * qd)) / (2 * h);
  CHECK(x.dot((mdot - 2 * a.coriolis(q, qd)) * x) == Approx(2.0).epsilon(1e-6));
}

TEST_CASE("gravity is the gradient of the potential energy", "[model]") {
  std::mt19937 rng{42};
  // Central differences: truncation O(h² |V'''|) ≈ 3e-11, round-off ≈ ε |V| / h ≈ 1e-9.
  constexpr double h = 1e-6, tolerance = 1e-7;
  for (const auto& params : {TwoLinkParameters{}, elbench::test::asymmetric()}) {
    for (double payload : kPayloads) {
      const TwoLinkArm a = arm(params, payload);
      for (int k = 0; k < kRandomStates; ++k) {
        const V2 q = uniform2(rng, -M_PI, M_PI);
        const V2 d0(h, 0), d1(0, h);
        const V2 grad((a.potential_energy(q + d0) - a.potential_energy(q - d0)) / (2 * h),
                      (a.potential_energy(q + d1) - a.potential_energy(q - d1)) / (2 * h));
        CHECK((grad - a.gravity(q)).norm() < tolerance);
      }
    }
  }
}

TEST_CASE("power balance dE/dt = qd'(tau - F - d)", "[model]") {
  std::mt19937 rng{42};
  // dE/dt = ∂E/∂q · q̇ + (M q̇) · q̈, the first term by a central difference of E
  // along q̇ (error ≈ 1e-8 at h = 1e-6 for energies of order 100 J).
  constexpr double h = 1e-6, tolerance = 1e-6;
  for (double payload : kPayloads) {
    const TwoLinkArm a = arm(elbench::test::asymmetric(), payload);
    for (int k = 0; k < kRandomStates; ++k) {
      const double t = std::uniform_real_distribution<double>(0, 150)(rng);
      const V2 q = uniform2(rng, -M_PI, M_PI), qd = uniform2(rng, -3, 3), tau = uniform2(rng, -20, 20);
      const auto energy = [&](const V2& qq) { return a.kinetic_energy(qq, qd) + a.potential_energy(qq); };
      const V2 qdd = a.forward_dynamics(t, q, qd, tau);
      const double de_dt = (energy(q + h * qd) - energy(q - h * qd)) / (2 * h) + (a.mass_matrix(q) * qd).dot(qdd);
      const double power = qd.dot(tau - a.friction(qd) - a.disturbance(t));
      CHECK(de_dt == Approx(power).margin(tolerance).epsilon(1e-8));
    }
  }
}

TEST_CASE("forward dynamics solves M qdd + C qd + G + F + d = tau", "[model]") {
  std::mt19937 rng{42};
  for (const Variant variant : {Variant::consistent, Variant::as_printed}) {
    TwoLinkParameters p = elbench::test::asymmetric();
    p.variant = variant;
    const TwoLinkArm a(p, 1.0);
    for (int k = 0; k < kRandomStates; ++k) {
      const double t = std::uniform_real_distribution<double>(0, 150)(rng);
      const V2 q = uniform2(rng, -M_PI, M_PI), qd = uniform2(rng, -3, 3), tau = uniform2(rng, -20, 20);
      const V2 qdd = a.forward_dynamics(t, q, qd, tau);
      const V2 residual = a.mass_matrix(q) * qdd + a.coriolis(q, qd) * qd + a.gravity(q) + a.friction(qd) +
                          a.disturbance(t) - tau;
      // Round-off of a 2×2 solve with cond(M) ≲ 1e2 on numbers of order 1e2.
      CHECK(residual.norm() < 1e-10);
    }
  }
}

TEST_CASE("a free swing conserves energy", "[model]") {
  const TwoLinkArm a(elbench::test::conservative(), 1.0);
  V2 q(0.3, 1.0), qd(0.0, 0.0);
  const V2 zero = V2::Zero();
  const auto energy = [&] { return a.kinetic_energy(q, qd) + a.potential_energy(q); };
  const double e0 = energy();
  // Classical RK4 on (q, q̇), dt = 1e-4 s for 5 s: global error O(dt⁴ · T · |f⁽⁵⁾|),
  // measured drift ≈ 1e-12 J; 1e-9 J of a ≈ 30 J swing is a loose but meaningful bar
  // (a sign error in C or G gives drifts of order 1 J).
  constexpr double dt = 1e-4;
  double max_drift = 0.0;
  for (int k = 0; k < 50000; ++k) {
    const double t = k * dt;
    const auto f = [&](const V2& qq, const V2& vv, double tt) { return a.forward_dynamics(tt, qq, vv, zero); };
    const V2 k1q = qd, k1v = f(q, qd, t);
    const V2 k2q = qd + 0.5 * dt * k1v, k2v = f(q + 0.5 * dt * k1q, k2q, t + 0.5 * dt);
    const V2 k3q = qd + 0.5 * dt * k2v, k3v = f(q + 0.5 * dt * k2q, k3q, t + 0.5 * dt);
    const V2 k4q = qd + dt * k3v, k4v = f(q + dt * k3q, k4q, t + dt);
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    max_drift = std::max(max_drift, std::abs(energy() - e0));
  }
  CHECK(qd.norm() > 1.0);  // it really swung
  CHECK(max_drift < 1e-9);
}

TEST_CASE("as_printed uses the printed inertia and gravity terms", "[model]") {
  TwoLinkParameters p;
  p.variant = Variant::as_printed;
  const TwoLinkArm printed(p), consistent{TwoLinkParameters{}};
  // Printed I_i = m (3 r² + l²) = 1.0075, twelve times the consistent 0.0839583.
  CHECK(printed.link_inertia(0) == Approx(1.0075).epsilon(1e-14));
  CHECK(consistent.link_inertia(0) == Approx(1.0075 / 12).epsilon(1e-14));
  // Printed G1 at q = 0: g (m1 + m2 l1 + m2 r2) = 9.81 · 2.5; consistent: g (m1 r1 + m2 l1 + m2 r2) = 9.81 · 2.
  CHECK(printed.gravity(V2::Zero())[0] == Approx(9.81 * 2.5).epsilon(1e-14));
  CHECK(consistent.gravity(V2::Zero())[0] == Approx(9.81 * 2.0).epsilon(1e-14));
}

TEST_CASE("bad parameters are rejected with the parameter's name", "[model]") {
  const auto key_of = [](TwoLinkParameters p, double payload = 0) {
    try {
      TwoLinkArm a(p, payload);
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
  CHECK(key_of({}, -0.5) == "payload");
}
