// A third engine: MuJoCo (Debian's 2.2) loads the same URDF files, and its
// joint-space inertia and bias forces must equal the URDF plant's (elbench's
// own kernel; KDL is the second, in chain_dynamics_test.cpp).
#include <catch2/catch.hpp>

#include <memory>
#include <mujoco/mujoco.h>
#include <random>
#include <string>
#include <utility>

#include "elbench/model/urdf_plant.hpp"
#include "test_support.hpp"

using namespace elbench;

namespace {

std::string source(const std::string& file) { return std::string(ELBENCH_SOURCE_DIR) + "/" + file; }

struct MujocoArm {
  explicit MujocoArm(const std::string& file) {
    char error[1000] = "";
    model.reset(mj_loadXML(source(file).c_str(), nullptr, error, sizeof error));
    INFO(error);
    REQUIRE(model);
    data.reset(mj_makeData(model.get()));
  }
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> model{nullptr, mj_deleteModel};
  std::unique_ptr<mjData, decltype(&mj_deleteData)> data{nullptr, mj_deleteData};
};

/// The largest differences between MuJoCo's M and bias forces and the
/// plant's over 100 random states, relative to their sizes.
std::pair<double, double> worst_differences(MujocoArm& mj, const model::UrdfPlant& plant) {
  const int n = plant.dofs();
  REQUIRE(mj.model->nv == n);
  std::mt19937 rng{11};
  double worst_m = 0.0, worst_bias = 0.0;
  for (int k = 0; k < 100; ++k) {
    const Vector q = test::uniform(rng, n, -M_PI, M_PI), qd = test::uniform(rng, n, -2, 2);
    for (int i = 0; i < n; ++i) {
      mj.data->qpos[i] = q[i];
      mj.data->qvel[i] = qd[i];
    }
    mj_forward(mj.model.get(), mj.data.get());
    Matrix m_mj(n, n);
    mj_fullM(mj.model.get(), m_mj.data(), mj.data->qM);  // row-major; M is symmetric
    const Matrix m = test::mass_matrix(plant, q, 0.0);
    const Vector zero = Vector::Zero(n);
    const Vector bias = test::inverse_dynamics(plant, q, qd, zero, 0.0) - test::friction(plant, qd);
    const Vector bias_mj = Eigen::Map<const Vector>(mj.data->qfrc_bias, n);
    worst_m = std::max(worst_m, (m - m_mj).cwiseAbs().maxCoeff() / m.cwiseAbs().maxCoeff());
    worst_bias = std::max(worst_bias, (bias - bias_mj).cwiseAbs().maxCoeff() / bias.cwiseAbs().maxCoeff());
  }
  return {worst_m, worst_bias};
}

}  // namespace

TEST_CASE("MuJoCo's M(q) and bias forces equal the URDF plant's", "[model][urdf][mujoco]") {
  // MuJoCo computes M by its composite-rigid-body algorithm and
  // qfrc_bias = C(q, q̇) q̇ + G(q) by its own recursive Newton–Euler, from its
  // own URDF parser. Joint damping is MuJoCo's passive force, not bias, so
  // the plant's friction is left out of the comparison; neither side has
  // armature here. The PUMA 560 is not compared: MuJoCo, like elbench,
  // refuses link 3's inertia (A + B < C) unless told to rebalance it, which
  // would change the arm. spatial_3dof has an oblique axis and rotated
  // principal axes (products of inertia in the link frames); its prismatic
  // variant a sliding joint.
  // The FR3's links carry large products of inertia, which MuJoCo's URDF
  // import diagonalises (principal moments and a quaternion, by its own
  // Jacobi iteration): that round trip reproduces the file's inertias only
  // to 1.6e-7 of link 1's and 1.1e-6 of link 7's (measured from the loaded
  // model's body_inertia and body_iquat): measured, M agrees to 2.7e-8 and
  // the bias to 3.0e-8 of their sizes (the other arms: 2e-15), so 1e-7
  // leaves ~3× room. The kernel matches KDL on the FR3 to 1e-12
  // (chain_dynamics_test.cpp).
  const auto [file, bar] = GENERATE(table<const char*, double>({{"models/two_link.urdf", 1e-9},
                                                                {"test/data/urdf/spatial_3dof.urdf", 1e-9},
                                                                {"test/data/urdf/spatial_prismatic.urdf", 1e-9},
                                                                {"test/data/urdf/synthetic_7dof.urdf", 1e-9},
                                                                {"models/fr3.urdf", 1e-7}}));
  INFO(file);
  MujocoArm mj(file);
  model::UrdfPlantOptions o;
  o.payload_link = "tool";
  const model::UrdfPlant plant(model::read_urdf_chain({source(file), "", "tool"}), o);
  const auto [worst_m, worst_bias] = worst_differences(mj, plant);
  // Two double-precision recursions over at most seven bodies, from the same
  // file's decimal numbers: agreement to ~1e-14; 1e-9 flags any modelling
  // difference (a dropped inertia product moves M by ≳ 1e-3).
  CHECK(worst_m < bar);
  CHECK(worst_bias < bar);
}

TEST_CASE("a gripper folded into its links moves as MuJoCo's arm with the gripper welded", "[model][urdf][mujoco]") {
  // gripper_arm_welded.urdf is gripper_arm.urdf with each joint off the
  // chain made fixed where elbench holds it (the camera at its lower limit,
  // the fingers 3 cm open), from MuJoCo's own parser. The file tells MuJoCo
  // to keep the welded bodies as bodies (fusestatic="false"): fused, their
  // summed inertia is diagonalised by MuJoCo's Jacobi iteration and agrees
  // only to 1.1e-9 (M) and 2.4e-9 (bias), measured. Kept apart, tolerance as
  // above: the same kind of recursion, over seven bodies.
  MujocoArm mj("test/data/urdf/gripper_arm_welded.urdf");
  model::UrdfChainRequest r{source("test/data/urdf/gripper_arm.urdf"), "", "tool"};
  r.locked_joints = {{"left_finger_joint", 0.03}};
  model::UrdfPlantOptions o;
  o.payload_link = "tool";
  const model::UrdfPlant folded(model::read_urdf_chain(r), o);
  const auto [worst_m, worst_bias] = worst_differences(mj, folded);
  CHECK(worst_m < 1e-9);
  CHECK(worst_bias < 1e-9);
  // The check can fail: held closed instead, the fingers' 6 cm of travel
  // moves M by more than the bar.
  r.locked_joints = {};
  const model::UrdfPlant closed(model::read_urdf_chain(r), o);
  CHECK(worst_differences(mj, closed).first > 1e-6);
}
