// The URDF plant's reading of files: what it keeps (joints, limits,
// damping), what it refuses and how it says so, and where a scenario finds
// the file.
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "elbench/base/units.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/model/urdf_plant.hpp"
#include "elbench/scenario/joint_limits.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/sim/simulate.hpp"
#include "sim_support.hpp"
#include "test_support.hpp"

using namespace elbench;

namespace {

std::string data(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/test/data/urdf/" + name; }

ParameterValue text(const std::string& s) {
  ParameterValue v;
  v.text = s;
  v.is_text = true;
  return v;
}

std::shared_ptr<const model::Plant> make(ParameterValues values) {
  ParameterReader reader(std::move(values));
  auto plant = model::plant_types().find("urdf")->make(reader);
  reader.reject_unused();
  return plant;
}

/// The ParameterError of building a urdf plant from `file` up to `tip`.
ParameterError refusal(const std::string& file, const std::string& tip) {
  try {
    make({{"file", text(data(file))}, {"tip", text(tip)}});
  } catch (const ParameterError& e) {
    return e;
  }
  FAIL("accepted " << file);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("a URDF chain keeps its actuated joints in order, their limits and damping", "[model][urdf]") {
  const auto plant = make({{"file", text(data("spatial_3dof.urdf"))}, {"tip", text("tool")}});
  CHECK(plant->joint_names() == std::vector<std::string>{"yaw", "pitch", "oblique"});  // the fixed tool joint folded
  const auto& d = dynamic_cast<const model::UrdfPlant&>(*plant).description();
  CHECK(d.lower[0] == -2.9);
  CHECK(d.upper[1] == 2.0);
  CHECK(std::isinf(d.upper[2]));  // continuous
  CHECK(d.effort[0] == 80.0);
  CHECK(d.effort[2] == 20.0);  // a continuous joint may still give an effort limit
  CHECK(plant->effort_limits() == std::optional<Vector>(Vector{{80.0, 60.0, 20.0}}));
  CHECK(d.damping[2] == 0.05);
  CHECK(d.folded.empty());  // nothing with mass hangs off this chain (the tool frame is massless)
}

TEST_CASE("a URDF that is not a serial chain, or not physical, is refused naming the joint or link", "[model][urdf]") {
  struct Case {
    const char* file;
    const char* key;
    const char* says;
  };
  for (const Case& c : {Case{"bad_floating.urdf", "tip", "joint 'pitch' between base and tip is floating"},
                        Case{"bad_mimic.urdf", "tip", "joint 'oblique' between base and tip mimics 'pitch'"},
                        Case{"bad_inertia.urdf", "file", "link 'link2': its principal moments 0.01, 0.01, 0.04 kg·m² "
                                                         "break the triangle inequality"},
                        Case{"bad_two_parents.urdf", "file", "link 'link2' is the child of two joints"},
                        Case{"bad_zero_axis.urdf", "tip", "joint 'pitch' between base and tip has no axis"},
                        Case{"bad_massless_tail.urdf", "file", "M(q) is not positive definite"}}) {
    INFO(c.file);
    const ParameterError e = refusal(c.file, "tool");
    CHECK(e.key() == c.key);
    CHECK_THAT(e.what(), Catch::Matchers::Contains(c.says));
  }
  CHECK(refusal("spatial_3dof.urdf", "no_such_link").key() == "tip");
  CHECK_THAT(refusal("missing.urdf", "tool").what(), Catch::Matchers::Contains("no URDF file"));
  try {  // not a regular file: urdfdom would read /dev/zero for ever
    make({{"file", text("/dev/zero")}, {"tip", text("tool")}});
    FAIL("accepted /dev/zero");
  } catch (const ParameterError& e) {
    CHECK(e.key() == "file");
  }
  CHECK_THAT(refusal("../sweep_small.yaml", "tool").what(), Catch::Matchers::Contains("cannot parse URDF"));
  // A tip that is not below the base.
  try {
    make({{"file", text(data("spatial_3dof.urdf"))}, {"base", text("link2")}, {"tip", text("link1")}});
    FAIL("accepted a tip above the base");
  } catch (const ParameterError& e) {
    CHECK(e.key() == "tip");
    CHECK_THAT(e.what(), Catch::Matchers::Contains("is not below the base 'link2'"));
  }
}

TEST_CASE("a payload on an inner link at an offset is the same payload at the tip", "[model][urdf]") {
  // The tool frame is link 3's frame moved by (0.3, 0, 0): 1.5 kg there, and
  // 1.5 kg on link 3 at that offset, are one point mass in two descriptions
  // (different KDL segments). Their M, G and V agree to rounding.
  const auto at_tip = make({{"file", text(data("spatial_3dof.urdf"))}, {"tip", text("tool")}});
  const auto inner = make({{"file", text(data("spatial_3dof.urdf"))}, {"tip", text("tool")},
                           {"payload_link", text("link3")}, {"payload_offset", test::numbers({0.3, 0.0, 0.0})}});
  const Vector q = Vector{{0.4, -0.9, 1.3}}, zero = Vector::Zero(3);
  CHECK((test::mass_matrix(*at_tip, q, 1.5) - test::mass_matrix(*inner, q, 1.5)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((test::gravity(*at_tip, q, 1.5) - test::gravity(*inner, q, 1.5)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(at_tip->potential_energy(q, 1.5) == Approx(inner->potential_energy(q, 1.5)).margin(1e-12));
  // ... and it is not nothing: 1.5 kg moves G by ≳ 1 N·m.
  CHECK((test::gravity(*at_tip, q, 1.5) - test::gravity(*at_tip, q, 0.0)).cwiseAbs().maxCoeff() > 1.0);
}

TEST_CASE("a payload with radii of gyration adds its rotational inertia about the joints' axis", "[model][urdf]") {
  // The paper's arm turns both joints about the base's y axis, which every
  // link frame keeps: the payload's body turns with the last link about y
  // only, so its rotational inertia adds m k_y² to every entry of M (each
  // joint's rate is part of that rotation), and nothing to G or V.
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/models/two_link.urdf";
  // At an offset along the link: the radii are about the payload's centre,
  // so the offset adds the same point-mass terms to both.
  const auto point = make({{"file", text(file)}, {"tip", text("tool")}, {"payload_offset", test::numbers({0.1, 0.0, 0.02})}});
  const auto body = make({{"file", text(file)}, {"tip", text("tool")}, {"payload_offset", test::numbers({0.1, 0.0, 0.02})},
                          {"payload_gyration", test::numbers({0.04, 0.06, 0.05})}});
  const double m = 1.5, ky = 0.06;
  for (const Vector& q : {Vector{{0.3, -1.1}}, Vector{{-2.0, 0.4}}}) {
    const Matrix extra = test::mass_matrix(*body, q, m) - test::mass_matrix(*point, q, m);
    CHECK((extra - Matrix::Constant(2, 2, m * ky * ky)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((test::gravity(*body, q, m) - test::gravity(*point, q, m)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(body->potential_energy(q, m) == Approx(point->potential_energy(q, m)).margin(1e-12));
  }
  // No body has k_z² above k_x² + k_y².
  CHECK_THROWS_WITH(make({{"file", text(file)}, {"tip", text("tool")}, {"payload_gyration", test::numbers({0.01, 0.01, 0.1})}}),
                    Catch::Matchers::Contains("no body has these radii"));
}

TEST_CASE("a URDF's position limits reach the scenario: its reference must stay inside them", "[scenario][urdf]") {
  const std::string seven = std::string(ELBENCH_SOURCE_DIR) + "/test/data/synthetic_7dof.yaml";
  const auto s = scenario::load_scenario(seven);
  const auto limits = s.plant->position_limits();
  REQUIRE(limits);
  CHECK(limits->upper[1] == Approx(120.0 / kDegPerRad));
  CHECK(limits->lower[6] == Approx(-175.0 / kDegPerRad));
  // Exactly at the limit is inside; just past it, the key is named.
  CHECK_NOTHROW(scenario::load_scenario(seven, {"reference.start_deg.1=120", "initial.q_deg.1=120"}));
  // Joint 7's limit is written 3.0543261909900767 rad; 175 deg in radians is
  // an ulp away from it, and is the limit.
  CHECK_NOTHROW(scenario::load_scenario(seven, {"reference.moves.0.to_deg.6=175"}));
  try {
    scenario::load_scenario(seven, {"initial.q_deg.1=120.001"});
    FAIL("accepted an initial pose past joint 1's limit");
  } catch (const scenario::ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("initial.q_deg: outside the joint limits of the plant's description: "
                                                   "'joint2' at 120.001 deg, its range [-120, 120] deg"));
  }
  // Every joint outside at once, not one per try.
  try {
    scenario::load_scenario(seven, {"reference.start_deg=[0, 130, 0, -60, 0, 30, 180]"});
    FAIL("accepted a start past two joints' limits");
  } catch (const scenario::ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("reference.start_deg: outside the joint limits of the plant's description: "
                                                   "'joint2' at 130 deg, its range [-120, 120] deg; 'joint7' at 180 deg"));
  }
  // The paper's arm has continuous joints: no limits, nothing to check.
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/models/two_link.urdf";
  CHECK_FALSE(make({{"file", text(file)}, {"tip", text("tool")}})->position_limits());
}

TEST_CASE("a scenario of a plant and controllers only starts inside the arm's limits", "[scenario][urdf]") {
  // The FR3's zero pose is outside joints 4 and 6's ranges ([-174.3, -8.7]
  // and [31.2, 258.8] deg): they start at their ranges' middles, the others at 0.
  const std::string fr3 = std::string(ELBENCH_SOURCE_DIR) + "/models/fr3.urdf";
  const auto s = scenario::parse_scenario("plant: {model: urdf, file: " + fr3 +
                                              ", tip: tool, armature: 0.1}\nsimulation: {duration: 0.5}\n"
                                              "controllers: [{type: computed_torque}]\n",
                                          "own_arm.yaml");
  const auto limits = s.plant->position_limits();
  REQUIRE(limits);
  const Vector& q0 = s.problem.initial.q;
  for (int i = 0; i < 7; ++i) {
    const bool zero_inside = limits->lower[i] <= 0.0 && 0.0 <= limits->upper[i];
    CHECK(q0[i] == (zero_inside ? 0.0 : 0.5 * (limits->lower[i] + limits->upper[i])));
    CHECK(q0[i] >= limits->lower[i]);
    CHECK(q0[i] <= limits->upper[i]);
  }
  CHECK(q0[3] != 0.0);
  CHECK(q0[5] != 0.0);
  CHECK(s.problem.reference.start() == q0);  // at rest on its reference
  test::Recorder none;
  const auto r = sim::simulate(*s.plant, *s.controllers[0].law, s.problem, s.simulation, none);
  CHECK(r.end.reason == sim::EndReason::completed);
  CHECK(r.constraint.kept);
  // A scenario that gives a pose keeps it (and is checked against the limits, above).
  const auto given = scenario::parse_scenario("plant: {model: urdf, file: " + fr3 +
                                                  ", tip: tool}\ninitial: {q_deg: [0, 0, 0, -90, 0, 90, 0]}\n"
                                                  "controllers: [{type: pd_gravity}]\n",
                                              "given.yaml");
  CHECK(given.problem.initial.q[3] == Approx(-90.0 / kDegPerRad));
  CHECK(given.problem.reference.start() == scenario::default_pose(*given.plant));  // the start it does not give
}

TEST_CASE("a placeholder mass below a milligram is a massless frame, said, not a refused file", "[model][urdf]") {
  const auto plant = make({{"file", text(data("near_zero_mass.urdf"))}, {"tip", text("tool")}});
  const auto& d = dynamic_cast<const model::UrdfPlant&>(*plant).description();
  REQUIRE(d.warnings.size() == 1);
  CHECK_THAT(d.warnings[0], Catch::Matchers::Contains("link 'tool': mass 1e-09 kg is below 1e-06 kg; taken as a massless frame"));
  // The same arm without the tool's placeholder: M and G alike (the 1e-9 kg is gone, not rounded in).
  const auto reference =
      make({{"file", text(std::string(ELBENCH_SOURCE_DIR) + "/models/two_link.urdf")}, {"tip", text("tool")}});
  const Vector q = (Vector(2) << 0.4, -1.1).finished();
  Matrix a(2, 2), b(2, 2);
  Vector ga(2), gb(2);
  plant->mass_matrix(q, 0.0, a);
  reference->mass_matrix(q, 0.0, b);
  plant->gravity(q, 0.0, ga);
  reference->gravity(q, 0.0, gb);
  CHECK(a == b);
  CHECK(ga == gb);
}

TEST_CASE("an inertia no link of the arm's size has is taken as given, with a warning naming it", "[model][urdf]") {
  const auto plant = make({{"file", text(data("placeholder_inertia.urdf"))}, {"tip", text("tool")}});
  const auto& d = dynamic_cast<const model::UrdfPlant&>(*plant).description();
  REQUIRE(d.warnings.size() == 1);
  CHECK_THAT(d.warnings[0], Catch::Matchers::Contains("link 'link2': a placeholder inertia? 1 kg·m² on 0.1 kg: its radius of gyration √(I_max/m) = 3.16228 m "
                                             "exceeds the arm's reach (2 m)"));
  // The files the project ships or tests with have none (the PUMA's published
  // link 3 breaks the triangle inequality, a warning of its own).
  for (const auto& [file, tip] : std::vector<std::pair<std::string, std::string>>{
           {"/models/two_link.urdf", "tool"}, {"/models/puma560.urdf", "tool"}, {"/models/fr3.urdf", "tool"},
           {"/test/data/urdf/synthetic_7dof.urdf", "link7"}, {"/test/data/urdf/spatial_3dof.urdf", "tool"},
           {"/test/data/urdf/gripper_arm.urdf", "tool"}}) {
    const auto shipped = make({{"file", text(std::string(ELBENCH_SOURCE_DIR) + file)}, {"tip", text(tip)},
                               {"allow_inconsistent_inertia", text("true")}});
    for (const auto& w : dynamic_cast<const model::UrdfPlant&>(*shipped).description().warnings) {
      CHECK_THAT(w, !Catch::Matchers::Contains("placeholder"));
    }
  }
}

TEST_CASE("an inconsistent inertia is accepted only when the scenario says so", "[model][urdf]") {
  const auto plant = make({{"file", text(data("bad_inertia.urdf"))}, {"tip", text("tool")},
                           {"allow_inconsistent_inertia", text("true")}});
  const auto& d = dynamic_cast<const model::UrdfPlant&>(*plant).description();
  REQUIRE(d.warnings.size() == 1);
  CHECK_THAT(d.warnings[0], Catch::Matchers::Contains("link 'link2'"));
}

TEST_CASE("balance_inertia mends a triangle-inequality violation as MuJoCo's balanceinertia does", "[model][urdf]") {
  // link2's principal moments 0.01, 0.01, 0.04 break A + B >= C: balanced, all three become their mean
  // 0.02 kg·m² about the centre of mass, and the link is a body that exists (M positive definite).
  const auto plant = make({{"file", text(data("bad_inertia.urdf"))}, {"tip", text("tool")},
                           {"balance_inertia", text("true")}});
  const auto& urdf = dynamic_cast<const model::UrdfPlant&>(*plant);
  REQUIRE(urdf.description().warnings.size() == 1);
  CHECK_THAT(urdf.description().warnings[0], Catch::Matchers::Contains("link 'link2'") &&
                                                 Catch::Matchers::Contains("balanced") &&
                                                 Catch::Matchers::Contains("0.02 kg·m²"));
  KDL::RigidBodyInertia link2 = urdf.description().chain.getSegment(1).getInertia();
  const KDL::RotationalInertia about_com = link2.RefPoint(link2.getCOG()).getRotationalInertia();
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) CHECK(about_com.data[3 * a + b] == Approx(a == b ? 0.02 : 0.0).margin(1e-12));
  }
  // The same file accepted as given is another arm: its M differs.
  const auto as_given = make({{"file", text(data("bad_inertia.urdf"))}, {"tip", text("tool")},
                              {"allow_inconsistent_inertia", text("true")}});
  const Vector q = (Vector(3) << 0.3, -0.4, 0.5).finished();
  CHECK((test::mass_matrix(*plant, q, 0.0) - test::mass_matrix(*as_given, q, 0.0)).norm() > 1e-3);
  const Eigen::LLT<Matrix> llt(test::mass_matrix(*plant, q, 0.0));
  CHECK(llt.info() == Eigen::Success);
}

TEST_CASE("torque_limit: effort saturates at the URDF's effort limits, where the file gives them", "[scenario][urdf]") {
  const std::string sweep_like = std::string(ELBENCH_SOURCE_DIR) + "/test/data/synthetic_7dof.yaml";
  const auto with = scenario::load_scenario(
      sweep_like, {"plant={model: urdf, file: urdf/spatial_3dof.urdf, tip: tool, torque_limit: effort}",
                   "initial.q_deg=[0,0,0]", "reference.start_deg=[0,0,0]", "reference.moves=[]", "payloads=[]",
                   "disturbance.amplitude=[0,0,0]", "bounds={rho0_deg: [10,10,10], rho_ss_deg: [1,1,1], omega: [1,1,1]}"});
  REQUIRE(with.problem.torque_limit);
  CHECK(*with.problem.torque_limit == Vector{{80.0, 60.0, 20.0}});
  try {  // the synthetic arm's file gives none
    scenario::load_scenario(sweep_like, {"plant.torque_limit=effort"});
    FAIL("accepted effort limits the file does not give");
  } catch (const scenario::ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("plant.torque_limit: the plant's description gives no effort limit"));
  }
}

TEST_CASE("a scenario's URDF path is relative to the scenario, and errors carry FILE:LINE:COL", "[scenario][urdf]") {
  const std::string pick_place = std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml";
  const auto s = scenario::load_scenario(pick_place, {"plant={model: urdf, file: ../models/two_link.urdf, tip: tool}"});
  CHECK(s.plant->type() == "urdf");
  CHECK(s.plant->joint_names() == std::vector<std::string>{"shoulder", "elbow"});
  try {
    scenario::load_scenario(pick_place, {"plant={model: urdf, file: ../models/two_link.urdf, tip: elbow_link}"});
    FAIL("accepted an unknown tip");
  } catch (const scenario::ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::StartsWith("--set plant="));
    CHECK_THAT(e.what(), Catch::Matchers::Contains("plant.tip: no link 'elbow_link'"));
  }
}

TEST_CASE("the PUMA 560 from its DH table matches robotics-toolbox's published M and G", "[model][urdf]") {
  // An independent check of scripts/urdf-from-dh and of KDL on a spatial arm:
  // robotics-toolbox-python's own tests (tests/test_SerialLink.py, Puma560 of
  // the same parameters, armature included) give, at qn = (0, π/4, π, 0, π/4, 0),
  // the gravity load and the inertia matrix to four decimals.
  const auto plant = make({{"file", text(std::string(ELBENCH_SOURCE_DIR) + "/models/puma560.urdf")},
                           {"tip", text("tool")},
                           {"allow_inconsistent_inertia", text("true")},  // link 1: inertia without mass; link 3: triangle
                           {"armature", test::numbers({0.78403, 2.32481, 0.576873, 0.190791, 0.170706, 0.194065})}});
  REQUIRE(plant->dofs() == 6);
  Vector qn(6);
  qn << 0, M_PI / 4, M_PI, 0, M_PI / 4, 0;
  Vector g(6);
  plant->gravity(qn, 0.0, g);
  Vector g_published(6);
  g_published << 0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0;
  Matrix m(6, 6);
  plant->mass_matrix(qn, 0.0, m);
  Matrix m_published(6, 6);
  m_published << 3.6594, -0.4044, 0.1006, -0.0025, 0.0000, -0.0000,  //
      -0.4044, 4.4137, 0.3509, 0.0000, 0.0024, 0.0000,                //
      0.1006, 0.3509, 0.9378, 0.0000, 0.0015, 0.0000,                 //
      -0.0025, 0.0000, 0.0000, 0.1925, 0.0000, 0.0000,                //
      0.0000, 0.0024, 0.0015, 0.0000, 0.1713, 0.0000,                 //
      -0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.1941;
  // Four published decimals: half a unit of the last is 5e-5; the armature
  // values carry six significant digits (≤ 5e-6 kg·m² each).
  CHECK((g - g_published).cwiseAbs().maxCoeff() < 5e-5 + 1e-9);
  CHECK((m - m_published).cwiseAbs().maxCoeff() < 5e-5 + 5e-6);
}

TEST_CASE("a payload link off the chain is refused at payload_link, and a chain past 32 joints at tip", "[model][urdf]") {
  try {
    make({{"file", text(data("spatial_3dof.urdf"))}, {"tip", text("tool")}, {"payload_link", text("nowhere")}});
    FAIL("accepted a payload link that is not in the chain");
  } catch (const ParameterError& e) {
    CHECK(e.key() == "payload_link");
    CHECK_THAT(e.what(), Catch::Matchers::Contains("'nowhere' is not a link of the chain"));
  }
  // 33 revolute joints in a row: more than the stack scratch holds.
  const std::string file = (std::filesystem::temp_directory_path() / "elbench_chain_33.urdf").string();
  {
    std::ofstream out(file);
    out << "<robot name='long'><link name='l0'/>";
    for (int i = 1; i <= 33; ++i) {
      out << "<joint name='j" << i << "' type='revolute'><parent link='l" << i - 1 << "'/><child link='l" << i
          << "'/><origin xyz='0 0 0.1'/><axis xyz='0 1 0'/><limit lower='-3' upper='3' effort='10' velocity='1'/>"
          << "</joint><link name='l" << i << "'><inertial><mass value='1'/>"
          << "<inertia ixx='0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' izz='0.01'/></inertial></link>";
    }
    out << "</robot>";
  }
  try {
    make({{"file", text(file)}, {"tip", text("l33")}});
    FAIL("accepted a 33-joint chain");
  } catch (const ParameterError& e) {
    CHECK(e.key() == "tip");
    CHECK_THAT(e.what(), Catch::Matchers::Contains("has 33 joints; elbench simulates at most 32"));
  }
}
