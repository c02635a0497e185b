#include "elbench/model/three_link_arm.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "elbench/model/cylinder_links.hpp"

namespace elbench::model {
namespace {

std::array<double, 3> triple(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }
std::vector<double> as_list(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

void validate(const ThreeLinkParameters& p) {
  validate_cylinder_links(p.mass, p.length, p.com, p.viscous_friction, p.radius, p.gravity);
  check_joints(p.coulomb, 3);
}

/// Three sincos calls; the sums of angles by the addition theorems.
struct ThreeLinkArm::Angles {
  double c2, c3, c23, s2, s3, s23;  // relative: cos θ2, cos θ3, cos(θ2+θ3), …
  double c1, c12, c123;             // absolute: cos φ1, cos φ2, cos φ3
  double s1, s12, s123;             // absolute: sin φ1, sin φ2, sin φ3

  explicit Angles(ConstVecRef q)
      : c2(std::cos(q[1])),
        c3(std::cos(q[2])),
        s2(std::sin(q[1])),
        s3(std::sin(q[2])),
        c1(std::cos(q[0])),
        s1(std::sin(q[0])) {
    c23 = c2 * c3 - s2 * s3;
    s23 = s2 * c3 + c2 * s3;
    c12 = c1 * c2 - s1 * s2;
    s12 = s1 * c2 + c1 * s2;
    c123 = c12 * c3 - s12 * s3;
    s123 = s12 * c3 + c12 * s3;
  }
};

/// The arm's regressor: its own copy of the coefficients (a plant is
/// constant), evaluated through the arm's own M, C and G at unit coefficients.
class ThreeLinkRegressor final : public Regressor {
 public:
  using Coefficients = ThreeLinkArm::Coefficients;
  ThreeLinkRegressor(const Coefficients& unloaded, const Coefficients& per_kg, const std::array<double, 3>& viscous)
      : unloaded_(unloaded), per_kg_(per_kg), viscous_(viscous) {}
  int parameters() const override { return 12; }
  std::vector<std::string> parameter_names() const override {
    return {"b1", "b2", "b3", "l1a2", "l1a3", "l2a3", "e1", "e2", "e3", "gamma1", "gamma2", "gamma3"};
  }
  Vector parameters_at(double payload) const override {
    Vector theta(12);
    for (int j = 0; j < 9; ++j) theta[j] = unloaded_.*kFields[j] + payload * per_kg_.*kFields[j];
    for (int j = 0; j < 3; ++j) theta[9 + j] = viscous_[static_cast<std::size_t>(j)];
    return theta;
  }
  void regressor(ConstVecRef q, ConstVecRef qd, ConstVecRef v, ConstVecRef a, MatRef y) const override {
    const ThreeLinkArm::Angles angles(q);
    const Vec<3> acc = a, rate = v;
    y.setZero();
    for (int j = 0; j < 9; ++j) {
      Coefficients unit{};
      unit.*kFields[j] = 1.0;
      y.col(j) = ThreeLinkArm::mass3(unit, angles) * acc + ThreeLinkArm::coriolis3(unit, angles, qd) * rate +
                 ThreeLinkArm::gravity3(unit, angles);
    }
    for (int i = 0; i < 3; ++i) y(i, 9 + i) = v[i];
  }

  /// The coefficients in θ's order.
  static constexpr double Coefficients::*kFields[9] = {&Coefficients::b1,   &Coefficients::b2,   &Coefficients::b3,
                                                       &Coefficients::l1a2, &Coefficients::l1a3, &Coefficients::l2a3,
                                                       &Coefficients::e1,   &Coefficients::e2,   &Coefficients::e3};

 private:
  Coefficients unloaded_, per_kg_;
  std::array<double, 3> viscous_;
};

const Regressor* ThreeLinkArm::regressor() const { return regressor_.get(); }

ThreeLinkArm::ThreeLinkArm(const ThreeLinkParameters& p) : Plant({"shoulder", "elbow", "wrist"}), p_(p) {
  validate(p_);
  const auto& [m1, m2, m3] = p_.mass;
  const auto& [l1, l2, l3] = p_.length;
  const auto& [r1, r2, r3] = p_.com;
  const double g = p_.gravity;
  // a_i: first moment about joint i of link i and all it carries (kg·m).
  const double a2 = m2 * r2 + m3 * l2, a3 = m3 * r3;
  unloaded_.b3 = link_inertia(2) + m3 * r3 * r3;
  unloaded_.b2 = link_inertia(1) + m2 * r2 * r2 + m3 * l2 * l2;
  unloaded_.b1 = link_inertia(0) + m1 * r1 * r1 + (m2 + m3) * l1 * l1;
  unloaded_.l1a2 = l1 * a2;
  unloaded_.l1a3 = l1 * a3;
  unloaded_.l2a3 = l2 * a3;
  unloaded_.e1 = g * (m1 * r1 + (m2 + m3) * l1);
  unloaded_.e2 = g * a2;
  unloaded_.e3 = g * a3;
  // Per kilogram at the tip: a point at l_i on every link, so a2 and a3 gain
  // l2 and l3, and b_i gains l_i².
  per_kg_ = {l1 * l1, l2 * l2, l3 * l3, l1 * l2, l1 * l3, l2 * l3, g * l1, g * l2, g * l3};
  regressor_ = std::make_shared<const ThreeLinkRegressor>(unloaded_, per_kg_, p_.viscous_friction);
}

double ThreeLinkArm::link_inertia(int i) const {
  return p_.mass[i] * (3.0 * p_.radius * p_.radius + p_.length[i] * p_.length[i]) / 12.0;
}

ThreeLinkArm::Coefficients ThreeLinkArm::at(double payload) const {
  const Coefficients& u = unloaded_;
  const Coefficients& d = per_kg_;
  return {u.b1 + payload * d.b1,     u.b2 + payload * d.b2,     u.b3 + payload * d.b3,
          u.l1a2 + payload * d.l1a2, u.l1a3 + payload * d.l1a3, u.l2a3 + payload * d.l2a3,
          u.e1 + payload * d.e1,     u.e2 + payload * d.e2,     u.e3 + payload * d.e3};
}

// M = Sᵀ K(φ) S with S the lower-triangular ones (ω = S q̇), so M_ij is the
// sum of K_ab cos(φ_a − φ_b) over a ≥ i, b ≥ j; φ1 − φ2 = −θ2, φ2 − φ3 = −θ3.
Mat<3> ThreeLinkArm::mass3(const Coefficients& k, const Angles& a) {
  const double k12 = k.l1a2 * a.c2, k13 = k.l1a3 * a.c23, k23 = k.l2a3 * a.c3;
  Mat<3> m;
  m(2, 2) = k.b3;
  m(1, 2) = m(2, 1) = k.b3 + k23;
  m(0, 2) = m(2, 0) = k.b3 + k23 + k13;
  m(1, 1) = k.b2 + k.b3 + 2.0 * k23;
  m(0, 1) = m(1, 0) = k.b2 + k.b3 + 2.0 * k23 + k12 + k13;
  m(0, 0) = k.b1 + k.b2 + k.b3 + 2.0 * (k12 + k13 + k23);
  return m;
}

// Christoffel symbols are a tensor, so C = Sᵀ C_φ S with C_φ those of the
// absolute angles: C_φ,ab = h_ab ω_b, h_ab = K_ab sin(φ_a − φ_b) (h_ba =
// −h_ab, h_aa = 0). Summed out as for M.
Mat<3> ThreeLinkArm::coriolis3(const Coefficients& k, const Angles& a, ConstVecRef qd) {
  const double h12 = -k.l1a2 * a.s2, h13 = -k.l1a3 * a.s23, h23 = -k.l2a3 * a.s3;
  const double w1 = qd[0], w2 = w1 + qd[1], w3 = w2 + qd[2];  // absolute rates ω_i (rad/s)
  Mat<3> c;
  c(0, 0) = h12 * qd[1] + h13 * (qd[1] + qd[2]) + h23 * qd[2];
  c(0, 1) = h12 * w2 + h13 * w3 + h23 * qd[2];
  c(0, 2) = (h13 + h23) * w3;
  c(1, 0) = -(h12 + h13) * w1 + h23 * qd[2];
  c(1, 1) = h23 * qd[2];
  c(1, 2) = h23 * w3;
  c(2, 0) = -h13 * w1 - h23 * w2;
  c(2, 1) = -h23 * w2;
  c(2, 2) = 0.0;
  return c;
}

// G_i = ∂V/∂θ_i = Σ_{a ≥ i} e_a cos φ_a.
Vec<3> ThreeLinkArm::gravity3(const Coefficients& k, const Angles& a) {
  const double g3 = k.e3 * a.c123;
  const double g2 = k.e2 * a.c12 + g3;
  return Vec<3>(k.e1 * a.c1 + g2, g2, g3);
}

void ThreeLinkArm::mass_matrix(ConstVecRef q, double payload, MatRef m) const { m = mass3(at(payload), Angles(q)); }

void ThreeLinkArm::coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const {
  c = coriolis3(at(payload), Angles(q), qd);
}

void ThreeLinkArm::gravity(ConstVecRef q, double payload, VecRef g) const { g = gravity3(at(payload), Angles(q)); }

void ThreeLinkArm::friction(ConstVecRef qd, VecRef f) const {
  for (int i = 0; i < 3; ++i) f[i] = p_.viscous_friction[i] * qd[i] + p_.coulomb.at(i, qd[i]);
}

double ThreeLinkArm::potential_energy(ConstVecRef q, double payload) const {
  const Coefficients k = at(payload);
  const Angles a(q);
  return k.e1 * a.s1 + k.e2 * a.s12 + k.e3 * a.s123;
}

void ThreeLinkArm::forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const {
  const Coefficients k = at(payload);
  const Angles a(q);
  Vec<3> rhs = tau - coriolis3(k, a, qd) * qd - gravity3(k, a);
  for (int i = 0; i < 3; ++i) rhs[i] -= p_.viscous_friction[i] * qd[i] + p_.coulomb.at(i, qd[i]);
  // M is SPD (a kinetic energy), so Cholesky needs no pivoting.
  qdd = Eigen::LLT<Mat<3>>(mass3(k, a)).solve(rhs);
}

void ThreeLinkArm::inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const {
  const Coefficients k = at(payload);
  const Angles a(q);
  Vec<3> t = mass3(k, a) * qdd + coriolis3(k, a, qd) * qd + gravity3(k, a);
  for (int i = 0; i < 3; ++i) t[i] += p_.viscous_friction[i] * qd[i] + p_.coulomb.at(i, qd[i]);
  tau = t;
}

PlantType three_link_arm_type() {
  return {"three_link", "a planar 3-link arm (shoulder, elbow, wrist), closed form",
          [](ParameterReader& r) -> std::shared_ptr<const Plant> {
            ThreeLinkParameters p;
            // Validation (> 0, within the link) is validate()'s, with its keys.
            p.mass = triple(r.list("mass", as_list(p.mass), Rule::finite));
            p.length = triple(r.list("length", as_list(p.length), Rule::finite));
            p.com = triple(r.list("com", as_list(p.com), Rule::finite));
            p.radius = r.scalar("radius", p.radius, Rule::finite);
            p.gravity = r.scalar("gravity", p.gravity, Rule::finite);
            p.viscous_friction = triple(r.list("viscous_friction", as_list(p.viscous_friction), Rule::finite));
            p.coulomb = read_coulomb_friction(r, 3);
            return std::make_shared<ThreeLinkArm>(p);
          }};
}

}  // namespace elbench::model
