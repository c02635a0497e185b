// elbench's own recursive dynamics against Orocos KDL's (a second engine,
// written independently: ChainDynParam's composite inertias and KDL's RNE)
// on every shipped arm at random states, with the payload on the tip or on
// an inner link at an offset, and against physics: Ṁ − 2C skew, G = ∂V/∂q.
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <random>
#include <string>

#include "elbench/model/chain_dynamics.hpp"
#include "elbench/model/kdl_chain.hpp"
#include "elbench/model/urdf_chain.hpp"

using namespace elbench;

namespace {

struct Arm {
  const char* file;  // under the source tree
  const char* payload_link;
};

// Every URDF the project ships or tests with, tip "tool" (the synthetic
// 7-joint arm's last link otherwise).
const Arm kArms[] = {{"models/two_link.urdf", "tool"},
                     {"models/puma560.urdf", "tool"},
                     {"models/puma560.urdf", "link3"},
                     {"test/data/urdf/spatial_3dof.urdf", "tool"},
                     {"test/data/urdf/spatial_3dof.urdf", "link2"},
                     {"test/data/urdf/spatial_prismatic.urdf", "tool"},
                     {"test/data/urdf/synthetic_7dof.urdf", "link7"},
                     {"models/fr3.urdf", "tool"},
                     {"models/fr3.urdf", "link4"},
                     {"test/data/urdf/fixed_between.urdf", "bracket"},
                     {"test/data/urdf/fixed_between.urdf", "tool"}};

model::UrdfChain read(const Arm& arm) {
  model::UrdfChainRequest r;
  r.file = std::string(ELBENCH_SOURCE_DIR) + "/" + arm.file;
  r.tip = arm.payload_link == std::string("link7") ? "link7" : "tool";
  r.remedies.allow_inconsistent_inertia = true;  // the PUMA's published link 3 breaks the triangle inequality
  return model::read_urdf_chain(r);
}

std::size_t segment_of(const KDL::Chain& c, const std::string& link) {
  for (std::size_t i = 0; i < c.segments.size(); ++i) {
    if (c.segments[i].getName() == link) return i;
  }
  FAIL("no segment " << link);
  return 0;
}

/// ‖a − b‖∞ / max(‖b‖∞, floor): relative to the figure's own size.
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), floor);
}

}  // namespace

TEST_CASE("the recursive kernel equals KDL's M, C q̇, G and inverse dynamics on every shipped arm", "[model][kernel]") {
  // Both engines sum the same products in other orders: round-off of a few
  // ulp of the largest term, far inside 1e-12 of the figure's size.
  constexpr double kTolerance = 1e-12;
  const KDL::Vector g(0.3, -0.4, -9.81);  // off the base's z: every axis feels it
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0), payload_kg(0.0, 3.0);
  for (const Arm& arm : kArms) {
    INFO(arm.file << ", payload on " << arm.payload_link);
    const model::UrdfChain urdf = read(arm);
    const std::size_t segment = segment_of(urdf.chain, arm.payload_link);
    const KDL::RigidBodyInertia unit(1.0, KDL::Vector(0.02, -0.03, 0.05), KDL::RotationalInertia(1e-3, 2e-3, 2.5e-3));
    const model::ChainDynamics kernel(model::describe_kdl_chain(urdf.chain, segment, unit),
                                      Eigen::Vector3d(g.x(), g.y(), g.z()));
    const int n = kernel.dofs();
    REQUIRE(n == static_cast<int>(urdf.chain.getNrOfJoints()));
    for (int trial = 0; trial < 20; ++trial) {
      const double mp = trial == 0 ? 0.0 : payload_kg(rng);
      KDL::Chain loaded = urdf.chain;  // KDL's: the payload folded into its segment's inertia
      loaded.segments[segment].setInertia(loaded.segments[segment].getInertia() + mp * unit);
      KDL::ChainDynParam params(loaded, g);
      KDL::ChainIdSolver_RNE rne(loaded, g);
      KDL::JntArray q(n), qd(n), qdd(n), out(n);
      for (int i = 0; i < n; ++i) q(i) = angle(rng), qd(i) = rate(rng), qdd(i) = rate(rng);
      const bool prismatic = std::string(arm.file).find("prismatic") != std::string::npos;
      if (prismatic) q.data *= 0.1;  // metres, not radians, on its sliding joint: stay near the file's range

      KDL::JntSpaceInertiaMatrix m_kdl(n);
      REQUIRE(params.JntToMass(q, m_kdl) >= 0);
      Eigen::MatrixXd m(n, n);
      kernel.mass_matrix(q.data, mp, m);
      CHECK(relative(m, m_kdl.data, 1e-9) < kTolerance);

      KDL::JntArray g_kdl(n), c_kdl(n);
      REQUIRE(params.JntToGravity(q, g_kdl) >= 0);
      REQUIRE(params.JntToCoriolis(q, qd, c_kdl) >= 0);
      Eigen::VectorXd gq(n), cq(n);
      kernel.gravity(q.data, mp, gq);
      CHECK(relative(gq, g_kdl.data, 1e-9) < kTolerance);
      Eigen::MatrixXd c(n, n);
      kernel.coriolis_matrix(q.data, qd.data, mp, c);
      cq = c * qd.data;
      CHECK(relative(cq, c_kdl.data, 1e-9) < kTolerance);

      KDL::Wrenches none(loaded.getNrOfSegments(), KDL::Wrench::Zero());
      REQUIRE(rne.CartToJnt(q, qd, qdd, none, out) >= 0);
      Eigen::VectorXd tau(n);
      kernel.inverse_dynamics(q.data, qd.data, qdd.data, mp, true, tau);
      CHECK(relative(tau, out.data, 1e-9) < kTolerance);

      // Forward dynamics inverts the inverse: M q̈ + C q̇ + G + f = τ, with an armature and friction.
      const Eigen::VectorXd armature = Eigen::VectorXd::Constant(n, 0.05), f = 0.3 * qd.data;
      Eigen::VectorXd qdd_back(n);
      const Eigen::VectorXd applied = out.data + armature.cwiseProduct(qdd.data) + f;
      kernel.forward_dynamics(q.data, qd.data, applied, mp, armature, f, qdd_back);
      // The solve loses cond(M) ~ 1e3 of relative accuracy: 1e-9 of the accelerations' size.
      CHECK(relative(qdd_back, qdd.data, 1.0) < 1e-9);
    }
  }
}

TEST_CASE("the kernel's C makes Ṁ − 2C skew, and its G is the gradient of its V", "[model][kernel]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0);
  for (const Arm& arm : kArms) {
    INFO(arm.file);
    const model::UrdfChain urdf = read(arm);
    const model::ChainDynamics kernel(
        model::describe_kdl_chain(urdf.chain, segment_of(urdf.chain, arm.payload_link),
                                  KDL::RigidBodyInertia(1.0, KDL::Vector(0.01, 0.0, 0.02))),
        {0.0, 0.0, -9.81});
    const int n = kernel.dofs();
    const double mp = 1.2, h = 1e-6;
    Eigen::VectorXd q(n), qd(n);
    for (int i = 0; i < n; ++i) q[i] = 0.3 * angle(rng), qd[i] = rate(rng);
    // Ṁ by central differences along q̇: error O(h²) ~ 1e-12 of M's size, rounding ~ 1e-16/h = 1e-10.
    Eigen::MatrixXd mp_plus(n, n), mp_minus(n, n), c(n, n);
    const Eigen::VectorXd q_plus = q + h * qd, q_minus = q - h * qd;
    kernel.mass_matrix(q_plus, mp, mp_plus);
    kernel.mass_matrix(q_minus, mp, mp_minus);
    kernel.coriolis_matrix(q, qd, mp, c);
    const Eigen::MatrixXd n_matrix = (mp_plus - mp_minus) / (2 * h) - 2 * c;
    CHECK((n_matrix + n_matrix.transpose()).cwiseAbs().maxCoeff() < 1e-7 * std::max(1.0, c.cwiseAbs().maxCoeff()));
    // G = ∂V/∂q by central differences: the same error budget.
    Eigen::VectorXd g(n);
    kernel.gravity(q, mp, g);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd a = q, b = q;
      a[i] += h;
      b[i] -= h;
      const double dv = (kernel.potential_energy(a, mp) - kernel.potential_energy(b, mp)) / (2 * h);
      CHECK(dv == Approx(g[i]).margin(1e-7 * std::max(1.0, g.cwiseAbs().maxCoeff())));
    }
  }
}

TEST_CASE("the kernel's V(q) is KDL's forward kinematics of every mass, base-fixed links and payloads included",
          "[model][kernel]") {
  // V = −Σ m g·c over every segment with mass (the old URDF plant's
  // definition, through KDL's ChainFkSolverPos), with the payload's 1 kg
  // folded into its segment, on the base plate, on a bracket between two
  // joints, and on the tool: an absolute check that G = ∂V/∂q cannot make.
  const Eigen::Vector3d g(0.3, -0.4, -9.81);
  const KDL::RigidBodyInertia unit(1.0, KDL::Vector(0.02, -0.03, 0.05));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (const char* link : {"plate", "bracket", "tool"}) {
    INFO("payload on " << link);
    const model::UrdfChain urdf = read({"test/data/urdf/fixed_between.urdf", link});
    const std::size_t segment = segment_of(urdf.chain, link);
    const model::ChainDynamics kernel(model::describe_kdl_chain(urdf.chain, segment, unit), g);
    const double mp = 1.7;
    KDL::Chain loaded = urdf.chain;
    loaded.segments[segment].setInertia(loaded.segments[segment].getInertia() + mp * unit);
    KDL::ChainFkSolverPos_recursive fk(loaded);
    for (int trial = 0; trial < 10; ++trial) {
      KDL::JntArray q(kernel.dofs());
      for (int i = 0; i < kernel.dofs(); ++i) q(i) = angle(rng);
      double v = 0.0;
      for (unsigned k = 0; k < loaded.getNrOfSegments(); ++k) {
        const KDL::RigidBodyInertia& in = loaded.getSegment(k).getInertia();
        KDL::Frame frame;
        REQUIRE(fk.JntToCart(q, frame, static_cast<int>(k) + 1) >= 0);
        const KDL::Vector c = frame * in.getCOG();
        v -= in.getMass() * (g.x() * c.x() + g.y() * c.y() + g.z() * c.z());
      }
      // Sums of ten terms of ~100 J: round-off ~1e-13 J.
      CHECK(kernel.potential_energy(q.data, mp) == Approx(v).margin(1e-11));
    }
  }
}
