// The tip's kinematics (model/tip_kinematics.hpp) against independent facts:
// KDL's forward kinematics, Jacobian and J̇q̇ solvers on every URDF arm the
// project ships or tests with, finite differences of p and J on every
// plant, and the closed-form two-link arm against the same arm's URDF.
#include <catch2/catch.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <memory>
#include <random>
#include <string>

#include "../test_support.hpp"
#include "elbench/model/tip_kinematics.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "elbench/model/urdf_plant.hpp"
#include "elbench/scenario/load_scenario.hpp"

using namespace elbench;

namespace {

struct Arm {
  const char* file;  // under the source tree
  const char* tip;
};
const Arm kArms[] = {{"models/two_link.urdf", "tool"},
                     {"models/puma560.urdf", "tool"},
                     {"test/data/urdf/spatial_3dof.urdf", "tool"},
                     {"test/data/urdf/spatial_prismatic.urdf", "tool"},
                     {"test/data/urdf/synthetic_7dof.urdf", "link7"},
                     {"models/fr3.urdf", "tool"},
                     {"test/data/urdf/fixed_between.urdf", "tool"}};

model::UrdfChain read(const Arm& arm) {
  model::UrdfChainRequest r;
  r.file = std::string(ELBENCH_SOURCE_DIR) + "/" + arm.file;
  r.tip = arm.tip;
  r.remedies.allow_inconsistent_inertia = true;  // the PUMA's published link 3
  return model::read_urdf_chain(r);
}

model::UrdfPlant plant_of(const Arm& arm) {
  model::UrdfPlantOptions o;
  o.payload_link = arm.tip;
  return model::UrdfPlant(read(arm), o);
}

Vector random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

/// J by central differences of p, and J̇q̇ as d/dh J(q + h q̇) q̇ at h = 0 by
/// central differences (step 1e-6: errors of order 1e-12/1e-6 + 1e-12, well
/// inside the 1e-7 the checks allow).
void check_against_differences(const model::TipKinematics& tip, const Vector& q, const Vector& qd) {
  const int n = static_cast<int>(q.size());
  const double h = 1e-6;
  Matrix j(3, n), jp(3, n), jm(3, n), jd(3, n);
  tip.jacobian(q, j);
  for (int i = 0; i < n; ++i) {
    Vector a = q, b = q;
    a[i] += h, b[i] -= h;
    jd.col(i) = (tip.position(a) - tip.position(b)) / (2 * h);
  }
  CHECK((j - jd).cwiseAbs().maxCoeff() < 1e-7);
  const Vector ahead = q + h * qd, behind = q - h * qd;
  tip.jacobian(ahead, jp);
  tip.jacobian(behind, jm);
  const Eigen::Vector3d jdot_qd = (jp - jm) / (2 * h) * qd;
  CHECK((tip.bias_acceleration(q, qd) - jdot_qd).cwiseAbs().maxCoeff() < 1e-6 * std::max(1.0, jdot_qd.norm()));
}

}  // namespace

TEST_CASE("the kernel's tip position, Jacobian and J̇q̇ equal KDL's on every URDF arm", "[model][kernel][task]") {
  std::mt19937 rng(37);
  for (const Arm& arm : kArms) {
    INFO(arm.file << " to " << arm.tip);
    const model::UrdfChain chain = read(arm);
    const model::UrdfPlant plant = plant_of(arm);
    const model::TipKinematics* tip = plant.tip();
    REQUIRE(tip != nullptr);
    const int n = plant.dofs();
    KDL::ChainFkSolverPos_recursive fk(chain.chain);
    KDL::ChainJntToJacSolver jac(chain.chain);
    KDL::ChainJntToJacDotSolver jacdot(chain.chain);
    jacdot.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);  // reference point the tip, base axes
    for (int k = 0; k < 20; ++k) {
      const Vector q = random_vector(rng, n, 1.5), qd = random_vector(rng, n, 2.0);
      KDL::JntArray kq(static_cast<unsigned>(n)), kqd(static_cast<unsigned>(n));
      kq.data = q, kqd.data = qd;
      KDL::Frame frame;
      REQUIRE(fk.JntToCart(kq, frame) >= 0);
      const Eigen::Vector3d p = tip->position(q);
      // Rounding over a chain of 1 m links: 1e-12 m is far below any bound.
      for (int a = 0; a < 3; ++a) CHECK(std::abs(p[a] - frame.p[static_cast<unsigned>(a)]) < 1e-12);
      KDL::Jacobian kj(static_cast<unsigned>(n));
      REQUIRE(jac.JntToJac(kq, kj) >= 0);
      Matrix j(3, n);
      tip->jacobian(q, j);
      CHECK((j - kj.data.topRows(3)).cwiseAbs().maxCoeff() < 1e-12);
      KDL::Twist jdqd;
      REQUIRE(jacdot.JntToJacDot(KDL::JntArrayVel(kq, kqd), jdqd) >= 0);
      const Eigen::Vector3d a = tip->bias_acceleration(q, qd);
      for (int c = 0; c < 3; ++c) CHECK(std::abs(a[c] - jdqd.vel[static_cast<unsigned>(c)]) < 1e-10 * std::max(1.0, a.norm()));
      check_against_differences(*tip, q, qd);
    }
  }
}

TEST_CASE("the planar arms' tips: finite differences, and the two-link closed form is its URDF's", "[model][task]") {
  std::mt19937 rng(38);
  for (const char* name : {"pick_place.yaml", "three_link_pick_place.yaml"}) {
    INFO(name);
    const auto s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name);
    const model::TipKinematics* tip = s.plant->tip();
    REQUIRE(tip != nullptr);
    for (int k = 0; k < 20; ++k) {
      check_against_differences(*tip, random_vector(rng, s.dofs(), 3.0), random_vector(rng, s.dofs(), 2.0));
    }
  }
  // models/two_link.urdf is the paper's arm in the x–z plane (joints about
  // −y, z up): its tip is the closed form's (x, y) as (x, z).
  const model::TwoLinkArm closed;
  const model::UrdfPlant urdf = plant_of({"models/two_link.urdf", "tool"});
  for (int k = 0; k < 20; ++k) {
    const Vector q = random_vector(rng, 2, 3.0), qd = random_vector(rng, 2, 2.0);
    const Eigen::Vector3d a = closed.tip()->position(q), b = urdf.tip()->position(q);
    CHECK(std::abs(a.x() - b.x()) < 1e-12);
    CHECK(std::abs(a.y() - b.z()) < 1e-12);
    CHECK(a.z() == 0.0);
    const Eigen::Vector3d da = closed.tip()->bias_acceleration(q, qd), db = urdf.tip()->bias_acceleration(q, qd);
    CHECK(std::abs(da.x() - db.x()) < 1e-11);
    CHECK(std::abs(da.y() - db.z()) < 1e-11);
    // Their stick figures too: base, shoulder, elbow, tip, point by point.
    const auto sa = closed.tip()->skeleton(q), sb = urdf.tip()->skeleton(q);
    REQUIRE(sa.size() == 4);
    REQUIRE(sb.size() == 4);
    for (std::size_t i = 0; i < 4; ++i) {
      CHECK(std::abs(sa[i].x() - sb[i].x()) < 1e-12);
      CHECK(std::abs(sa[i].y() - sb[i].z()) < 1e-12);
    }
  }
}

TEST_CASE("a stick figure is rigid: the base, every joint and the tip, its segments the same at every pose",
          "[model][task]") {
  // What the report draws moving: the base's origin first, the tip last, n + 2 points, and the
  // distance between consecutive points (a link's length between its joints' axes) independent of q.
  std::mt19937 rng(39);
  std::vector<std::pair<std::string, std::shared_ptr<const model::Plant>>> plants;
  for (const char* name : {"pick_place.yaml", "three_link_pick_place.yaml", "fr3_pick_place.yaml", "ur5e_pick_place.yaml"}) {
    plants.emplace_back(name, scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name).plant);
  }
  for (const auto& [name, plant] : plants) {
    INFO(name);
    const model::TipKinematics* tip = plant->tip();
    REQUIRE(tip != nullptr);
    const int n = plant->dofs();
    const Vector zero = Vector::Zero(n);
    const auto rest = tip->skeleton(zero);
    REQUIRE(rest.size() == static_cast<std::size_t>(n + 2));
    for (int k = 0; k < 10; ++k) {
      const Vector q = random_vector(rng, n, 3.0);
      const auto points = tip->skeleton(q);
      REQUIRE(points.size() == rest.size());
      CHECK(points.front().norm() == 0.0);
      CHECK((points.back() - tip->position(q)).norm() < 1e-12);
      // The first joint's origin is fixed to the base; every later segment keeps its length.
      CHECK((points[1] - rest[1]).norm() < 1e-12);
      for (std::size_t i = 1; i + 1 < points.size(); ++i) {
        CHECK(std::abs((points[i + 1] - points[i]).norm() - (rest[i + 1] - rest[i]).norm()) < 1e-12);
      }
    }
  }
}
