// Forward dynamics of the arm through the Plant interface: mass matrix,
// Coriolis, gravity, friction and the solve (the disturbance is the run's,
// no longer inside the plant: it is timed in the closed-loop benchmarks).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "elbench/model/kdl_chain.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "elbench/model/urdf_plant.hpp"
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>

using elbench::model::TwoLinkArm;
using elbench::model::TwoLinkParameters;
using elbench::model::Variant;
using V2 = elbench::Vec<2>;

namespace {

void forward_dynamics(benchmark::State& state, Variant variant, double payload) {
  TwoLinkParameters p;
  p.variant = variant;
  const TwoLinkArm arm(p);
  const elbench::model::Plant& plant = arm;  // the virtual call the simulator makes
  V2 q(0.3, -1.2), qd(0.5, -0.4), tau(3.0, 1.0), qdd;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(payload);
    plant.forward_dynamics(q, qd, tau, payload, qdd);
    benchmark::DoNotOptimize(qdd);
  }
}

/// An arm from a URDF file (relative to the source tree): KDL's recursive
/// Newton–Euler and mass matrix, the cost of taking any robot from a file.
std::unique_ptr<elbench::model::UrdfPlant> urdf_arm(const char* file) {
  elbench::model::UrdfChain chain = elbench::model::read_urdf_chain(
      {std::string(ELBENCH_SOURCE_DIR) + "/" + file, "", "tool", /*allow_inconsistent_inertia=*/true});
  elbench::model::UrdfPlantOptions o;
  o.payload_link = "tool";
  return std::make_unique<elbench::model::UrdfPlant>(std::move(chain), o);
}

void urdf_forward_dynamics(benchmark::State& state, const char* file, double payload) {
  const auto arm = urdf_arm(file);
  const elbench::model::Plant& plant = *arm;
  const int n = plant.dofs();
  elbench::Vector q = elbench::Vector::LinSpaced(n, 0.3, -1.2), qd = elbench::Vector::LinSpaced(n, 0.5, -0.4);
  const elbench::Vector tau = elbench::Vector::LinSpaced(n, 3.0, 1.0);
  elbench::Vector qdd(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    plant.forward_dynamics(q, qd, tau, payload, qdd);
    benchmark::DoNotOptimize(qdd);
  }
}

/// KDL's own forward dynamics (ChainFdSolver_RNE: its mass matrix, RNE bias
/// and Cholesky), on the same chain, for the choice urdf_plant.cpp made.
void kdl_fd_solver_rne(benchmark::State& state, const char* file) {
  elbench::model::UrdfChain chain = elbench::model::read_urdf_chain(
      {std::string(ELBENCH_SOURCE_DIR) + "/" + file, "", "tool", /*allow_inconsistent_inertia=*/true});
  KDL::ChainFdSolver_RNE solver(chain.chain, KDL::Vector(0, 0, -9.81));
  const unsigned n = chain.chain.getNrOfJoints();
  KDL::JntArray q(n), qd(n), tau(n), qdd(n);
  q.data = elbench::Vector::LinSpaced(n, 0.3, -1.2);
  qd.data = elbench::Vector::LinSpaced(n, 0.5, -0.4);
  tau.data = elbench::Vector::LinSpaced(n, 3.0, 1.0);
  const KDL::Wrenches f_ext(chain.chain.getNrOfSegments(), KDL::Wrench::Zero());
  for (auto _ : state) {
    benchmark::DoNotOptimize(q.data);
    solver.CartToJnt(q, qd, tau, f_ext, qdd);
    benchmark::DoNotOptimize(qdd.data);
  }
}

/// The own kernel's parts on the same chains: where forward dynamics spends.
enum class Part { mass_matrix, bias, coriolis_matrix };

void chain_part(benchmark::State& state, const char* file, Part part) {
  const auto arm = urdf_arm(file);
  const elbench::model::ChainDynamics& k = arm->dynamics();
  const int n = k.dofs();
  elbench::Vector q = elbench::Vector::LinSpaced(n, 0.3, -1.2), qd = elbench::Vector::LinSpaced(n, 0.5, -0.4);
  const elbench::Vector zero = elbench::Vector::Zero(n);
  elbench::Vector h(n);
  elbench::Matrix m(n, n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    if (part == Part::mass_matrix) k.mass_matrix(q, 0.5, m);
    if (part == Part::bias) k.inverse_dynamics(q, qd, zero, 0.5, true, h);
    if (part == Part::coriolis_matrix) k.coriolis_matrix(q, qd, 0.5, m);
    benchmark::DoNotOptimize(m);
    benchmark::DoNotOptimize(h);
  }
}

/// A synthetic serial chain of n revolute joints (alternating ±90° twists,
/// 0.1 m / 0.2 m offsets, 2 kg links with an off-axis centre): how the cost
/// grows with the joint count, with nothing but n changing.
KDL::Chain synthetic_chain(int n) {
  KDL::Chain c;
  for (int i = 0; i < n; ++i) {
    const KDL::Frame tip(KDL::Rotation::RotX(i % 2 ? -M_PI / 2 : M_PI / 2), KDL::Vector(0.1, 0.0, 0.2));
    const KDL::RigidBodyInertia body(2.0, KDL::Vector(0.05, 0.01, 0.1), KDL::RotationalInertia(0.02, 0.025, 0.01));
    c.addSegment(KDL::Segment("link" + std::to_string(i + 1), KDL::Joint(KDL::Joint::RotZ), tip, body));
  }
  return c;
}

/// Forward dynamics by the own kernel on synthetic_chain(n).
void kernel_forward_dynamics_n(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const KDL::Chain chain = synthetic_chain(n);
  const elbench::model::ChainDynamics k(
      elbench::model::describe_kdl_chain(chain, chain.getNrOfSegments() - 1, KDL::RigidBodyInertia(1.0)),
      Eigen::Vector3d(0, 0, -9.81));
  elbench::Vector q = elbench::Vector::LinSpaced(n, 0.3, -1.2), qd = elbench::Vector::LinSpaced(n, 0.5, -0.4);
  const elbench::Vector tau = elbench::Vector::LinSpaced(n, 3.0, 1.0), zero = elbench::Vector::Zero(n);
  elbench::Vector qdd(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    k.forward_dynamics(q, qd, tau, 0.5, zero, zero, qdd);
    benchmark::DoNotOptimize(qdd);
  }
}

/// KDL's ChainFdSolver_RNE on the same chains: the engine the URDF plant used.
void kdl_forward_dynamics_n(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const KDL::Chain chain = synthetic_chain(n);
  KDL::ChainFdSolver_RNE solver(chain, KDL::Vector(0, 0, -9.81));
  KDL::JntArray q(n), qd(n), tau(n), qdd(n);
  q.data = elbench::Vector::LinSpaced(n, 0.3, -1.2);
  qd.data = elbench::Vector::LinSpaced(n, 0.5, -0.4);
  tau.data = elbench::Vector::LinSpaced(n, 3.0, 1.0);
  const KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  for (auto _ : state) {
    benchmark::DoNotOptimize(q.data);
    solver.CartToJnt(q, qd, tau, f_ext, qdd);
    benchmark::DoNotOptimize(qdd.data);
  }
}

}  // namespace

BENCHMARK(kernel_forward_dynamics_n)->DenseRange(2, 12);
BENCHMARK(kdl_forward_dynamics_n)->DenseRange(2, 12);
BENCHMARK_CAPTURE(chain_part, mass_matrix_2, "models/two_link.urdf", Part::mass_matrix);
BENCHMARK_CAPTURE(chain_part, mass_matrix_7, "test/data/urdf/synthetic_7dof.urdf", Part::mass_matrix);
BENCHMARK_CAPTURE(chain_part, bias_2, "models/two_link.urdf", Part::bias);
BENCHMARK_CAPTURE(chain_part, bias_7, "test/data/urdf/synthetic_7dof.urdf", Part::bias);
BENCHMARK_CAPTURE(chain_part, coriolis_matrix_2, "models/two_link.urdf", Part::coriolis_matrix);
BENCHMARK_CAPTURE(chain_part, coriolis_matrix_7, "test/data/urdf/synthetic_7dof.urdf", Part::coriolis_matrix);

BENCHMARK_CAPTURE(urdf_forward_dynamics, two_link_unloaded, "models/two_link.urdf", 0.0);
BENCHMARK_CAPTURE(urdf_forward_dynamics, two_link_payload, "models/two_link.urdf", 1.5);
BENCHMARK_CAPTURE(urdf_forward_dynamics, puma560_6, "models/puma560.urdf", 0.0);
BENCHMARK_CAPTURE(urdf_forward_dynamics, synthetic_7, "test/data/urdf/synthetic_7dof.urdf", 0.0);
BENCHMARK_CAPTURE(kdl_fd_solver_rne, two_link, "models/two_link.urdf");
BENCHMARK_CAPTURE(kdl_fd_solver_rne, puma560_6, "models/puma560.urdf");
BENCHMARK_CAPTURE(kdl_fd_solver_rne, synthetic_7, "test/data/urdf/synthetic_7dof.urdf");
BENCHMARK_CAPTURE(forward_dynamics, consistent_unloaded, Variant::consistent, 0.0);
BENCHMARK_CAPTURE(forward_dynamics, consistent_payload, Variant::consistent, 1.5);
BENCHMARK_CAPTURE(forward_dynamics, as_printed_unloaded, Variant::as_printed, 0.0);
BENCHMARK_CAPTURE(forward_dynamics, as_printed_payload, Variant::as_printed, 1.5);
