// The physics every plant must satisfy, run over every plant through the
// Plant interface only; then the closed forms against PlanarChain, a second
// formulation (Jacobians and Newton–Euler).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>

#include "elbench/model/three_link_arm.hpp"
#include "elbench/model/urdf_plant.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "planar_chain_plant.hpp"
#include "test_support.hpp"

using elbench::Matrix;
using elbench::Vector;
using elbench::model::Plant;
using elbench::test::PlanarChain;

namespace {

// By-value wrappers over the interface's views.
Matrix mass(const Plant& p, const Vector& q, double mp) {
  Matrix m(p.dofs(), p.dofs());
  p.mass_matrix(q, mp, m);
  return m;
}
Matrix coriolis(const Plant& p, const Vector& q, const Vector& qd, double mp) {
  Matrix c(p.dofs(), p.dofs());
  p.coriolis_matrix(q, qd, mp, c);
  return c;
}
Vector gravity(const Plant& p, const Vector& q, double mp) {
  Vector g(p.dofs());
  p.gravity(q, mp, g);
  return g;
}
Vector friction(const Plant& p, const Vector& qd) {
  Vector f(p.dofs());
  p.friction(qd, f);
  return f;
}
Vector forward(const Plant& p, const Vector& q, const Vector& qd, const Vector& tau, double mp) {
  Vector qdd(p.dofs());
  p.forward_dynamics(q, qd, tau, mp, qdd);
  return qdd;
}
Vector inverse(const Plant& p, const Vector& q, const Vector& qd, const Vector& qdd, double mp) {
  Vector tau(p.dofs());
  p.inverse_dynamics(q, qd, qdd, mp, tau);
  return tau;
}
double energy(const Plant& p, const Vector& q, const Vector& qd, double mp) {
  return p.kinetic_energy(q, qd, mp) + p.potential_energy(q, mp);
}

Vector unit(int n, int k) { return Vector::Unit(n, k); }
double max_abs(const Matrix& m) { return m.cwiseAbs().maxCoeff(); }


// Ṁ = Σ_k ∂M/∂q_k q̇_k, central differences with step 1e-5 rad: truncation
// h²/6·|∂³M| ≤ 1.7e-11·scale and rounding ≈ eps·scale/h ≈ 2e-11·scale,
// per unit of |q̇_k|.
Matrix mass_rate(const Plant& p, const Vector& q, const Vector& qd, double mp) {
  const double h = 1e-5;
  Matrix rate = Matrix::Zero(p.dofs(), p.dofs());
  for (int k = 0; k < p.dofs(); ++k) {
    rate += (mass(p, q + h * unit(p.dofs(), k), mp) - mass(p, q - h * unit(p.dofs(), k), mp)) / (2 * h) * qd[k];
  }
  return rate;
}

/// A plant of the suite; `frictionless` sets every γ_i and Coulomb level to zero.
struct PlantCase {
  std::string name;
  std::function<std::shared_ptr<const Plant>(bool frictionless)> make;
};

std::shared_ptr<const Plant> chain(std::vector<double> m, std::vector<double> l, std::vector<double> r, double radius,
                                   std::vector<double> gamma, bool frictionless) {
  if (frictionless) std::fill(gamma.begin(), gamma.end(), 0.0);
  return std::make_shared<PlanarChain>(m, l, r, radius, 9.81, gamma);
}

elbench::model::TwoLinkParameters asymmetric_two_link() {
  elbench::model::TwoLinkParameters p;
  p.mass = {1.3, 0.7};
  p.length = {1.1, 0.8};
  p.com = {0.45, 0.3};
  p.radius = 0.04;
  // Coulomb friction whose width the samples' |q̇| ≤ 2 rad/s cross.
  p.coulomb.level = {0.8, 0.5};
  p.coulomb.width = 0.5;
  return p;
}

/// Unequal links with centres of mass off the middle, so that a slip
/// between r_i and l_i/2 or between links would show.
elbench::model::ThreeLinkParameters asymmetric_three_link() {
  elbench::model::ThreeLinkParameters p;
  p.mass = {1.4, 0.9, 0.35};
  p.length = {0.9, 0.75, 0.5};
  p.com = {0.3, 0.5, 0.1};
  p.radius = 0.03;
  return p;
}

/// A URDF plant from the repository (`models/` or `test/data/urdf/`).
std::shared_ptr<const Plant> urdf_arm(const std::string& file, const std::string& tip, bool frictionless,
                                  std::vector<double> coulomb = {}) {
  using elbench::model::UrdfPlant;
  elbench::model::UrdfChain chain = elbench::model::read_urdf_chain({std::string(ELBENCH_SOURCE_DIR) + "/" + file, "", tip});
  elbench::model::UrdfPlantOptions o;
  o.payload_link = tip;
  if (frictionless) o.viscous_friction = Vector::Zero(static_cast<Eigen::Index>(chain.joint_names.size()));
  if (!frictionless) o.coulomb.level = std::move(coulomb);
  return std::make_shared<UrdfPlant>(std::move(chain), o);
}

std::vector<PlantCase> plant_cases() {
  using elbench::model::ThreeLinkArm;
  using elbench::model::TwoLinkArm;
  const auto two_link = [](elbench::model::TwoLinkParameters p) {
    return [p](bool frictionless) mutable -> std::shared_ptr<const Plant> {
      if (frictionless) p.viscous_friction = {0.0, 0.0};
      if (frictionless) p.coulomb.level.clear();
      return std::make_shared<TwoLinkArm>(p);
    };
  };
  return {
      {"two_link consistent", two_link({})},
      {"two_link asymmetric", two_link(asymmetric_two_link())},
      {"three_link",
       [](bool frictionless) -> std::shared_ptr<const Plant> {
         elbench::model::ThreeLinkParameters p;
         p.coulomb.level = {0.5, 0.3, 0.1};
         if (frictionless) p.viscous_friction = {0.0, 0.0, 0.0};
         if (frictionless) p.coulomb.level.clear();
         return std::make_shared<ThreeLinkArm>(p);
       }},
      {"planar_chain n=4",
       [](bool frictionless) {
         return chain({1.2, 0.9, 0.6, 0.3}, {0.9, 0.7, 0.5, 0.3}, {0.4, 0.35, 0.2, 0.15}, 0.04, {0.1, 0.08, 0.05, 0.03},
                      frictionless);
       }},
      {"planar_chain n=1", [](bool frictionless) { return chain({0.8}, {0.6}, {0.25}, 0.03, {0.05}, frictionless); }},
      {"urdf two_link", [](bool frictionless) { return urdf_arm("models/two_link.urdf", "tool", frictionless); }},
      {"urdf spatial_3dof (oblique axis, inertia products)",
       [](bool frictionless) { return urdf_arm("test/data/urdf/spatial_3dof.urdf", "tool", frictionless, {0.6, 0.4, 0.2}); }},
      {"urdf spatial_prismatic (a sliding joint)",
       [](bool frictionless) { return urdf_arm("test/data/urdf/spatial_prismatic.urdf", "tool", frictionless); }},
      {"urdf synthetic_7dof (seven joints)",
       [](bool frictionless) { return urdf_arm("test/data/urdf/synthetic_7dof.urdf", "tool", frictionless); }},
  };
}

/// A seeded state: q ∈ [−π, π]ⁿ rad, q̇ ∈ [−2, 2]ⁿ rad/s, and u ∈ [−5, 5]ⁿ
/// (a test direction, an acceleration in rad/s² or a torque in N·m).
struct Sample {
  Vector q, qd, u;
};

std::vector<Sample> samples(int n) {
  std::mt19937 rng{42};
  const double pi = std::acos(-1.0);
  std::uniform_real_distribution<double> angle(-pi, pi), rate(-2.0, 2.0), other(-5.0, 5.0);
  const auto draw = [&](auto& dist) {
    Vector v(n);
    for (int i = 0; i < n; ++i) v[i] = dist(rng);
    return v;
  };
  std::vector<Sample> out;
  for (int s = 0; s < 200; ++s) {
    Sample x{draw(angle), draw(rate), draw(other)};
    out.push_back(std::move(x));
  }
  return out;
}

// Scales for the tolerances: the largest entry of M and of G over the seeded
// states. For the planar arms every entry of M and every ∂V/∂q is a sum of
// amplitudes times cosines of joint-angle sums, so these are within a few
// tens of percent of M(0)₁₁ and G(0)₁, which bound every entry and
// derivative; a spatial arm has no such pose (its yaw joint feels no
// gravity), so the scale is measured rather than taken at q = 0.
double inertia_scale(const Plant& p, double mp) {
  double scale = 0.0;
  for (const Sample& s : samples(p.dofs())) scale = std::max(scale, max_abs(mass(p, s.q, mp)));
  return scale;
}

double gravity_scale(const Plant& p, double mp) {
  double scale = 0.0;
  for (const Sample& s : samples(p.dofs())) scale = std::max(scale, max_abs(gravity(p, s.q, mp)));
  return scale;
}

}  // namespace

TEST_CASE("every plant satisfies the Euler–Lagrange properties", "[model][properties]") {
  const PlantCase c = GENERATE(from_range(plant_cases()));
  const double payload = GENERATE(0.0, 1.5);
  INFO(c.name << ", payload " << payload << " kg");
  const std::shared_ptr<const Plant> plant = c.make(false);
  const Plant& p = *plant;
  const int n = p.dofs();
  const double m_scale = inertia_scale(p, payload);
  const double g_scale = gravity_scale(p, payload);

  SECTION("M is symmetric positive definite") {
    double asymmetry = 0.0, smallest = std::numeric_limits<double>::infinity();
    for (const Sample& s : samples(n)) {
      const Matrix m = mass(p, s.q, payload);
      asymmetry = std::max(asymmetry, max_abs(m - m.transpose()) / max_abs(m));
      smallest = std::min(smallest, Eigen::SelfAdjointEigenSolver<Matrix>(m).eigenvalues().minCoeff());
    }
    // Mirrored entries are the same expressions, or sums of the same
    // products in another order: a few eps at most.
    CHECK(asymmetry < 1e-12);
    CHECK(smallest > 0.0);
  }

  SECTION("xᵀ (Ṁ − 2C) x = 0") {
    double worst = 0.0;
    for (const Sample& s : samples(n)) {
      const Matrix skew = mass_rate(p, s.q, s.qd, payload) - 2.0 * coriolis(p, s.q, s.qd, payload);
      const double bound = m_scale * s.qd.lpNorm<1>() * std::pow(s.u.lpNorm<1>(), 2);
      worst = std::max(worst, std::abs(s.u.dot(skew * s.u)) / bound);
    }
    // mass_rate errs by ≲ 4e-11·scale·‖q̇‖₁ per entry, so xᵀ(·)x by that
    // times ‖x‖₁²; 1e-9 leaves a factor of 25.
    CHECK(worst < 1e-9);
  }

  SECTION("G = ∂V/∂q") {
    const double h = 1e-5;  // rad
    double worst = 0.0;
    for (const Sample& s : samples(n)) {
      const Vector g = gravity(p, s.q, payload);
      for (int k = 0; k < n; ++k) {
        const Vector dq = h * unit(n, k), up = s.q + dq, down = s.q - dq;
        const double dv = (p.potential_energy(up, payload) - p.potential_energy(down, payload)) / (2 * h);
        worst = std::max(worst, std::abs(dv - g[k]) / g_scale);
      }
    }
    // Truncation h²/6·|V'''| ≤ 1.7e-11·scale; rounding of V (≤ n + 1 terms,
    // each ≤ scale) over 2h ≲ 6·eps/h ≈ 1.3e-10·scale. 1e-9: a factor of 7.
    CHECK(worst < 1e-9);
  }

  SECTION("inverse_dynamics undoes forward_dynamics") {
    double worst = 0.0;
    for (const Sample& s : samples(n)) {
      const Vector& tau = s.u;
      const Vector qdd = forward(p, s.q, s.qd, tau, payload);
      const Vector back = inverse(p, s.q, s.qd, qdd, payload);
      // Rounding is relative to the size of the terms that cancel.
      const double size = (mass(p, s.q, payload).cwiseAbs() * qdd.cwiseAbs()).maxCoeff() +
                          (coriolis(p, s.q, s.qd, payload).cwiseAbs() * s.qd.cwiseAbs()).maxCoeff() +
                          gravity(p, s.q, payload).cwiseAbs().maxCoeff() + tau.cwiseAbs().maxCoeff();
      worst = std::max(worst, (back - tau).cwiseAbs().maxCoeff() / size);
    }
    // A backward-stable Cholesky solve leaves a residual of a few n·eps of
    // |M||q̈| (Higham, Accuracy and Stability, ch. 10), and each formulation
    // rounds its sums by n·eps. PlanarChain's inverse is Newton–Euler and its
    // forward uses M, C, G, so this also checks that the two agree.
    // 1e-12 ≈ 4500 eps.
    CHECK(worst < 1e-12);
  }

  SECTION("power balance dE/dt = q̇ᵀ (τ − F)") {
    double worst = 0.0;
    for (const Sample& s : samples(n)) {
      // The τ that gives q̈ = u: the stencil's truncation grows with ‖q̈‖²,
      // so a moderate acceleration keeps it small.
      const Vector tau = inverse(p, s.q, s.qd, s.u, payload);
      const Vector qdd = forward(p, s.q, s.qd, tau, payload);
      // dE/dt along the flow's exact tangent (q̇, q̈), 5-point stencil.
      const double h = 1e-4;  // s
      const auto e = [&](double t) { return energy(p, s.q + t * s.qd, s.qd + t * qdd, payload); };
      const double rate = (e(-2 * h) - 8 * e(-h) + 8 * e(h) - e(2 * h)) / (12 * h);
      const double power = s.qd.dot(tau - friction(p, s.qd));
      const double size = m_scale * std::pow(s.qd.lpNorm<1>() + qdd.lpNorm<1>(), 2) + g_scale;
      worst = std::max(worst, std::abs(rate - power) / size);
    }
    // Rounding: E's terms are ≤ `size` (J), so 18·eps·size/(12h) ≈ 3e-12·size;
    // truncation h⁴/30·|E⁽⁵⁾| ≈ 3e-18·size·(‖q̇‖₁ + ‖q̈‖₁)³ ≲ 1e-12·size
    // for these samples. 1e-10: a factor of 25.
    CHECK(worst < 1e-10);
  }

  SECTION("a free swing conserves energy (RK4)") {
    const std::shared_ptr<const Plant> conservative = c.make(true);
    const Vector start_q = Vector::LinSpaced(n, -0.9, 0.6), zero = Vector::Zero(n);
    Vector q = start_q, qd = Vector::LinSpaced(n, 1.0, -1.5);
    const double e0 = energy(*conservative, q, qd, payload);
    const auto accel = [&](const Vector& x, const Vector& v) { return forward(*conservative, x, v, zero, payload); };
    const double dt = 1e-4;  // s
    double drift = 0.0;
    for (int step = 0; step < 20000; ++step) {  // 2 s
      const Vector a1 = accel(q, qd);
      const Vector v2 = qd + 0.5 * dt * a1, a2 = accel(q + 0.5 * dt * qd, v2);
      const Vector v3 = qd + 0.5 * dt * a2, a3 = accel(q + 0.5 * dt * v2, v3);
      const Vector v4 = qd + dt * a3, a4 = accel(q + dt * v3, v4);
      q += dt / 6 * (qd + 2 * v2 + 2 * v3 + v4);
      qd += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      drift = std::max(drift, std::abs(energy(*conservative, q, qd, payload) - e0));
    }
    // RK4's energy error is O(dt⁴) and truncation-bound here: 4× the step
    // drifts ≈ 240× more (4⁴ = 256). At dt = 1e-4 s the worst case (4 links,
    // 1.5 kg, |E| ≈ 53 J, link rates up to 30 rad/s) drifts 6e-11 J, and
    // rounding over 2e4 steps is ≈ √(2e4)·eps·|E| ≈ 2e-12 J. 1e-8 J leaves a
    // factor of 150; a slip in one Coriolis entry drifts by ≳ 1e-2 J.
    CHECK(drift < 1e-8);
  }
}

namespace {

/// Largest difference between two plants over the seeded states, each
/// relative to its scale (see inertia_scale, gravity_scale).
struct Agreement {
  double mass = 0, coriolis = 0, gravity = 0, potential = 0, forward = 0;
};

Agreement compare(const Plant& a, const Plant& b, double mp) {
  Agreement d;
  const double m_scale = inertia_scale(b, mp), g_scale = gravity_scale(b, mp);
  for (const Sample& s : samples(b.dofs())) {
    const double rates = s.qd.lpNorm<1>();
    d.mass = std::max(d.mass, max_abs(mass(a, s.q, mp) - mass(b, s.q, mp)) / m_scale);
    d.coriolis =
        std::max(d.coriolis, max_abs(coriolis(a, s.q, s.qd, mp) - coriolis(b, s.q, s.qd, mp)) / (m_scale * rates));
    d.gravity = std::max(d.gravity, max_abs(gravity(a, s.q, mp) - gravity(b, s.q, mp)) / g_scale);
    d.potential = std::max(d.potential, std::abs(a.potential_energy(s.q, mp) - b.potential_energy(s.q, mp)) / g_scale);
    const Vector qdd = forward(b, s.q, s.qd, s.u, mp);
    d.forward = std::max(d.forward, max_abs(forward(a, s.q, s.qd, s.u, mp) - qdd) / max_abs(qdd));
  }
  return d;
}

// Both formulations round at a few eps of these scales; the forward
// dynamics adds cond(M) ≲ 1e3 for these arms. 1e-10 is far above both and
// far below any modelling slip (≳ 1e-3).
void check_agreement(const Agreement& d) {
  CHECK(d.mass < 1e-10);
  CHECK(d.coriolis < 1e-10);
  CHECK(d.gravity < 1e-10);
  CHECK(d.potential < 1e-10);
  CHECK(d.forward < 1e-10);
}

template <std::size_t N>
PlanarChain chain_like(const std::array<double, N>& m, const std::array<double, N>& l, const std::array<double, N>& r,
                       double radius, double g, const std::array<double, N>& gamma) {
  const auto vec = [](const std::array<double, N>& a) { return std::vector<double>(a.begin(), a.end()); };
  return PlanarChain(vec(m), vec(l), vec(r), radius, g, vec(gamma));
}

}  // namespace

TEST_CASE("the three-link closed form agrees with the planar chain", "[model][second_formulation]") {
  using elbench::model::ThreeLinkParameters;
  const ThreeLinkParameters p = GENERATE(ThreeLinkParameters{}, asymmetric_three_link());
  const double payload = GENERATE(0.0, 1.5);
  INFO("com " << p.com[0] << ", " << p.com[1] << ", " << p.com[2] << "; payload " << payload << " kg");
  const elbench::model::ThreeLinkArm arm(p);
  check_agreement(compare(arm, chain_like(p.mass, p.length, p.com, p.radius, p.gravity, p.viscous_friction), payload));
}

TEST_CASE("the URDF plant of models/two_link.urdf is the two-link closed form", "[model][second_formulation][urdf]") {
  // KDL's recursive algorithms on the file against the paper's closed form
  // (variant consistent), M, C (by polarization), G, V and the forward
  // dynamics with friction, at 200 seeded states and three payloads.
  const double payload = GENERATE(0.0, 0.5, 1.5);
  INFO("payload " << payload << " kg");
  const elbench::model::TwoLinkArm arm;
  const auto from_file = urdf_arm("models/two_link.urdf", "tool", false);
  check_agreement(compare(*from_file, arm, payload));
  const Vector qd = Vector::LinSpaced(2, -1.3, 0.7);
  CHECK(max_abs(elbench::test::friction(*from_file, qd) - elbench::test::friction(arm, qd)) == 0.0);
}

TEST_CASE("the two-link closed form agrees with the planar chain", "[model][second_formulation]") {
  using elbench::model::TwoLinkParameters;
  TwoLinkParameters p = GENERATE(TwoLinkParameters{}, asymmetric_two_link());
  p.coulomb.level.clear();  // the planar chain has viscous friction only
  const double payload = GENERATE(0.0, 1.5);
  INFO("com " << p.com[0] << ", " << p.com[1] << "; payload " << payload << " kg");
  const elbench::model::TwoLinkArm arm(p);
  check_agreement(compare(arm, chain_like(p.mass, p.length, p.com, p.radius, p.gravity, p.viscous_friction), payload));
}
