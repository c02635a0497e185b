// A task-space box as the true constraint (Problem::task_bound): the tip's
// verdict against positions KDL computes from the logged joint angles, the
// joints' bound still judged beside it, and a run whose tip leaves its box
// while every joint stays inside its own band.
#include <algorithm>
#include <catch2/catch.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>

#include "../sim_support.hpp"
#include "elbench/model/urdf_plant.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/simulate.hpp"

using namespace elbench;

namespace {

const std::string kTaskSpace = std::string(ELBENCH_SOURCE_DIR) + "/configs/fr3_task_space.yaml";

const scenario::ControllerSpec& law(const scenario::Scenario& s, const std::string& name) {
  return *std::find_if(s.controllers.begin(), s.controllers.end(), [&](const auto& c) { return c.name == name; });
}

}  // namespace

TEST_CASE("the tip leaves its box while every joint stays inside its band, judged as KDL places the tip",
          "[sim][task]") {
  // ppc keeps the FR3's 1° joint bands from the start, and its flange leaves
  // the 50 mm box within 0.2 s: the joints' verdict does not say the tip's.
  const auto s = scenario::load_scenario(kTaskSpace, {"simulation.duration=1", "metrics.window=[0,1]"});
  REQUIRE(s.problem.task_bound);
  test::Recorder samples;
  const sim::RunResult r = sim::simulate(*s.plant, *law(s, "ppc").law, s.problem, s.simulation, samples);
  CHECK(r.constraint.space == sim::ConstraintSpace::task);
  REQUIRE_FALSE(r.constraint.kept);
  CHECK(r.joint_constraint.space == sim::ConstraintSpace::joint);
  CHECK(r.joint_constraint.kept);
  CHECK(r.joint_constraint.max_ratio_run.maxCoeff() < 1.0);
  CHECK(r.constraint.max_ratio_run[r.constraint.joint] >= 1.0);

  // The flange by KDL's own forward kinematics of the URDF chain, at every
  // logged sample: inside the box before the crossing, outside within one
  // log period after it, on the axis the verdict names.
  const auto& urdf = dynamic_cast<const model::UrdfPlant&>(*s.plant);
  KDL::ChainFkSolverPos_recursive fk(urdf.description().chain);
  const auto tip_at = [&](const Vector& q) {
    KDL::JntArray j(static_cast<unsigned>(q.size()));
    j.data = q;
    KDL::Frame f;
    fk.JntToCart(j, f);
    return Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z());
  };
  const double period = 1.0 / s.simulation.log_rate;
  Vector b(3), bd(3), bdd(3);
  bool left = false;
  for (const sim::Sample& x : samples.samples) {
    s.problem.task_bound->at(x.t, b, bd, bdd);
    const Eigen::Vector3d e = tip_at(x.q) - tip_at(x.q_ref);
    const bool outside = (e.cwiseAbs().array() >= b.array()).any();
    if (x.t < r.constraint.violated_at) {
      CHECK_FALSE(outside);
    } else if (!left && outside) {
      left = true;
      CHECK(x.t - r.constraint.violated_at <= period);
      CHECK(std::abs(e[r.constraint.joint]) >= b[r.constraint.joint]);
    }
    CHECK(((x.q - x.q_ref).cwiseAbs().array() < x.b.array()).all());  // every joint inside its band, always
  }
  CHECK(left);
}

TEST_CASE("without a task-space box the true constraint is the joints' bound", "[sim][task]") {
  const auto s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml",
                                         {"simulation.duration=2", "metrics.window=[0,2]"});
  CHECK_FALSE(s.problem.task_bound);
  test::Recorder none;
  const sim::RunResult r = sim::simulate(*s.plant, *law(s, "asmc").law, s.problem, s.simulation, none);
  CHECK(r.constraint.space == sim::ConstraintSpace::joint);
  CHECK(r.constraint.kept == r.joint_constraint.kept);
  CHECK(r.constraint.violated_at == r.joint_constraint.violated_at);
  CHECK(r.constraint.max_ratio_run == r.joint_constraint.max_ratio_run);
}

TEST_CASE("the stop rule ends a task-space run where the tip leaves its box", "[sim][task][stop_rule]") {
  const auto s = scenario::load_scenario(kTaskSpace, {"simulation.duration=1", "metrics.window=[0,1]"});
  test::Recorder whole, stopped;
  const sim::RunResult a = sim::simulate(*s.plant, *law(s, "ppc").law, s.problem, s.simulation, whole);
  REQUIRE_FALSE(a.constraint.kept);
  sim::SimulationOptions rule = s.simulation;
  rule.stop_at_violation = true;
  const sim::RunResult b = sim::simulate(*s.plant, *law(s, "ppc").law, s.problem, rule, stopped);
  CHECK(b.end.reason == sim::EndReason::stopped_at_violation);
  CHECK(b.end.t == a.constraint.violated_at);
  CHECK_THAT(b.end.detail, Catch::Matchers::StartsWith("the tip left its box (axis "));
}

TEST_CASE("a task-space box on a plant without a tip is refused by the simulator", "[sim][task]") {
  struct NoTip final : model::Plant {
    NoTip() : Plant({"a", "b"}) {}
    std::string type() const override { return "no_tip"; }
    void mass_matrix(ConstVecRef, double, MatRef m) const override { m.setIdentity(); }
    void coriolis_matrix(ConstVecRef, ConstVecRef, double, MatRef c) const override { c.setZero(); }
    void gravity(ConstVecRef, double, VecRef g) const override { g.setZero(); }
    void friction(ConstVecRef, VecRef f) const override { f.setZero(); }
    double potential_energy(ConstVecRef, double) const override { return 0.0; }
  } plant;
  const auto s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml",
                                         {"simulation.duration=0.1", "metrics.window=[0,0.1]"});
  sim::Problem p = s.problem;
  p.task_bound = control::ErrorBound{Vector::Constant(3, 1.0), Vector::Constant(3, 1.0), Vector::Zero(3)};
  test::Recorder none;
  CHECK_THROWS_WITH(sim::simulate(plant, *law(s, "pd_gravity").law, p, s.simulation, none),
                    Catch::Matchers::Contains("a task-space box needs the plant's tip kinematics"));
}
