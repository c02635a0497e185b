// Branches off a URDF chain folded into the link they hang from: the lumped
// inertia against the parallel-axis theorem worked by hand, the held joints'
// positions, and the refusals of positions no fold can take. (MuJoCo checks
// the folded arm's dynamics against the same arm welded, in
// mujoco_cross_check_test.cpp.)
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "elbench/model/urdf_plant.hpp"
#include "test_support.hpp"

using namespace elbench;

namespace {

std::string data(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/test/data/urdf/" + name; }

/// A body's mass, first moment and rotational inertia about a frame's
/// origin, summed body by body: each of mass m, centre c and principal
/// moments `principal` along axes `axes` (in that frame) adds
/// axes diag(principal) axesᵀ + m (|c|² 1 − c cᵀ), the parallel-axis theorem.
struct Lumped {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d about_origin = Eigen::Matrix3d::Zero();

  void add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& axes, const Eigen::Vector3d& principal) {
    mass += m;
    first_moment += m * c;
    about_origin += axes * principal.asDiagonal() * axes.transpose() +
                    m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
};

/// URDF's rpy: fixed-axis roll about x, then pitch about y, then yaw about z.
Eigen::Matrix3d rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// The inertia KDL's chain carries for segment `link`, as a Lumped.
Lumped segment_inertia(const model::UrdfChain& chain, const std::string& link) {
  for (const auto& s : chain.chain.segments) {
    if (s.getName() != link) continue;
    const KDL::RigidBodyInertia& i = s.getInertia();
    Lumped out;
    out.mass = i.getMass();
    const KDL::Vector c = i.getCOG();
    out.first_moment = out.mass * Eigen::Vector3d(c.x(), c.y(), c.z());
    out.about_origin = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(i.getRotationalInertia().data);
    return out;
  }
  FAIL("no segment " << link);
  return {};
}

model::UrdfChain gripper(std::map<std::string, double> locked) {
  model::UrdfChainRequest r{data("gripper_arm.urdf"), "", "tool"};
  r.locked_joints = std::move(locked);
  return model::read_urdf_chain(r);
}

/// gripper_arm.urdf with `from` replaced by `to`, written to a file of this
/// test process (ctest runs the cases in parallel); its path.
std::string variant(const std::string& from, const std::string& to) {
  std::ifstream in(data("gripper_arm.urdf"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find(from), from.size(), to);
  const auto file = std::filesystem::temp_directory_path() / ("elbench_gripper_" + std::to_string(::getpid()) + ".urdf");
  std::ofstream(file) << text;
  return file.string();
}

/// The ParameterError of reading `file` from `base` (default the root) to
/// the tool with `locked` positions.
ParameterError refusal(const std::string& file, std::map<std::string, double> locked, const std::string& base = "") {
  model::UrdfChainRequest r{file, base, "tool"};
  r.locked_joints = std::move(locked);
  try {
    model::read_urdf_chain(r);
  } catch (const ParameterError& e) {
    return e;
  }
  FAIL("accepted " << file);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("a gripper's branches join the links they hang from, by the parallel-axis theorem", "[model][urdf]") {
  const model::UrdfChain chain = gripper({{"left_finger_joint", 0.03}});
  CHECK(chain.joint_names == std::vector<std::string>{"yaw", "pitch", "oblique"});
  // The numbers of test/data/urdf/gripper_arm.urdf, in each link's frame.
  Lumped link2, link3;
  link2.add(1.5, {0.2, 0.01, -0.02}, rpy(0, 0.2, 0.1), {0.01, 0.04, 0.035});  // its own
  // The camera, held at its lower limit 0.2 rad about z (zero is outside its limits).
  const Eigen::Matrix3d pan = rpy(0, 0, 0.2);
  link2.add(0.2, Eigen::Vector3d(0.1, 0, 0.05) + pan * Eigen::Vector3d(0.02, 0, 0), pan, {1e-4, 2e-4, 2e-4});
  link3.add(0.8, {0.12, 0, 0.01}, rpy(0.4, 0, 0), {0.004, 0.006, 0.007});  // its own
  link3.add(0.6, {0.05 + 0.03, 0, 0}, Eigen::Matrix3d::Identity(), {0.001, 0.002, 0.002});  // the hand
  // Each finger 0.03 m along its axis: the left one as given, the right one as its mimic.
  link3.add(0.05, {0.05 + 0.08 + 0.01, 0.03, 0}, Eigen::Matrix3d::Identity(), {1e-5, 1e-5, 1e-5});
  link3.add(0.05, {0.05 + 0.08 + 0.01, -0.03, 0}, Eigen::Matrix3d::Identity(), {1e-5, 1e-5, 1e-5});
  for (const auto& [name, expected] : {std::pair{"link2", link2}, std::pair{"link3", link3}}) {
    INFO(name);
    const Lumped got = segment_inertia(chain, name);
    // Sums of a few products of numbers of order 1: rounding, 1e-15.
    CHECK(got.mass == Approx(expected.mass).epsilon(1e-14));
    CHECK((got.first_moment - expected.first_moment).cwiseAbs().maxCoeff() < 1e-15);
    CHECK((got.about_origin - expected.about_origin).cwiseAbs().maxCoeff() < 1e-15);
  }
  CHECK(chain.folded ==
        "folded into 'link2': camera (0.2 kg); into 'link3': hand, left_finger, right_finger (0.7 kg); held "
        "camera_pan at 0.2 rad (its lower limit, the nearest to zero), left_finger_joint at 0.03 m (given), "
        "right_finger_joint at 0.03 m (mimics left_finger_joint) (plant.locked_joints sets them)");
}

TEST_CASE("a held finger moves the arm's inertia, and a branch off the tip folds into the tip", "[model][urdf]") {
  model::UrdfPlantOptions o;
  o.payload_link = "tool";
  const model::UrdfPlant closed(gripper({}), o), open(gripper({{"left_finger_joint", 0.04}}), o);
  const Vector q{{0.3, -0.7, 1.1}};
  const Matrix difference = test::mass_matrix(open, q, 0.0) - test::mass_matrix(closed, q, 0.0);
  // Two 50 g fingers 4 cm apart each way: m d² ≈ 1.6e-4 kg·m² about the axes they move across.
  CHECK(difference.cwiseAbs().maxCoeff() > 1e-5);
  CHECK(difference.cwiseAbs().maxCoeff() < 1e-3);
  // A chain ending at link 2 folds link 3, its hand and fingers into link 2.
  const auto short_chain = model::read_urdf_chain({data("spatial_3dof.urdf"), "", "link2"});
  CHECK(short_chain.joint_names == std::vector<std::string>{"yaw", "pitch"});
  CHECK(short_chain.folded == "folded into 'link2': link3 (0.8 kg); held oblique at 0 rad (its zero) "
                              "(plant.locked_joints sets them)");
}

TEST_CASE("a position no fold can take is refused at locked_joints.NAME", "[model][urdf]") {
  struct Case {
    const char* joint;
    double value;
    const char* says;
  };
  for (const Case& c : {Case{"pitch", 0.0, "is on the chain from base to tip: it is simulated, not held"},
                        Case{"no_such_joint", 0.0, "no joint 'no_such_joint' in the file"},
                        Case{"hand_mount", 0.0, "is fixed: there is nothing to hold"},
                        Case{"left_finger_joint", 0.05, "would be held at 0.05 m (given), outside its limits [0, 0.04] m"},
                        Case{"camera_pan", 0.1, "would be held at 0.1 rad (given), outside its limits [0.2, 1] rad"}}) {
    INFO(c.joint);
    const ParameterError e = refusal(data("gripper_arm.urdf"), {{c.joint, c.value}});
    CHECK(e.key() == std::string("locked_joints.") + c.joint);
    CHECK_THAT(e.what(), Catch::Matchers::Contains(c.says));
  }
  // Above the base nothing moves, so a position there is a mistake, not a fold.
  const ParameterError above = refusal(data("gripper_arm.urdf"), {{"yaw", 0.1}}, "link1");
  CHECK(above.key() == "locked_joints.yaw");
  CHECK_THAT(above.what(), Catch::Matchers::Contains("hangs off no moving link of the chain (it is above the base link"));
  // A mimic's own limits hold too: a multiplier of 2 takes the right finger past 0.04 m.
  const ParameterError doubled =
      refusal(variant("multiplier=\"1\"", "multiplier=\"2\""), {{"left_finger_joint", 0.03}});
  CHECK(doubled.key() == "locked_joints.right_finger_joint");
  CHECK_THAT(doubled.what(), Catch::Matchers::Contains("0.06 m (mimics left_finger_joint), outside its limits"));
  // A finger that follows an arm joint moves with the arm: no rigid fold keeps that.
  const ParameterError coupled =
      refusal(variant("mimic joint=\"left_finger_joint\"", "mimic joint=\"pitch\""), {});
  CHECK(coupled.key() == "locked_joints.right_finger_joint");
  CHECK_THAT(coupled.what(), Catch::Matchers::Contains("off the chain mimics 'pitch' on it"));
}

TEST_CASE("what does not move with the chain cannot refuse it", "[model][urdf]") {
  // A massless frame on a joint that mimics an arm joint, with limits that
  // exclude zero: it moves no mass, so where it would be held is not asked.
  const std::string frame = variant("</robot>", R"(<joint name="tcp_joint" type="revolute">
    <parent link="hand"/><child link="tcp"/><axis xyz="0 0 1"/>
    <limit lower="0.5" upper="1" effort="1" velocity="1"/><mimic joint="pitch"/></joint>
  <link name="tcp"/></robot>)");
  CHECK(model::read_urdf_chain({frame, "", "tool"}).joint_names.size() == 3);
  // A 10 µg tag on the base, and inverted limits on a joint beside the
  // chain off the base: the base never moves, so neither is this chain's.
  const std::string base = variant("</robot>", R"(<joint name="tag_joint" type="revolute">
    <parent link="base"/><child link="tag"/><axis xyz="0 0 1"/>
    <limit lower="1" upper="-1" effort="1" velocity="1"/></joint>
  <link name="tag"><inertial><mass value="1e-8"/><inertia ixx="1e-12" ixy="0" ixz="0" iyy="1e-12" iyz="0" izz="1e-12"/></inertial></link></robot>)");
  CHECK(model::read_urdf_chain({base, "", "tool"}).joint_names.size() == 3);
  // The same tag on link 3, which moves, is a placeholder mass: taken as a
  // massless frame, with a warning (issue 36; it used to refuse the file).
  const model::UrdfChain moving = model::read_urdf_chain({variant("</robot>", R"(<joint name="tag_joint" type="fixed">
    <parent link="link3"/><child link="tag"/></joint>
  <link name="tag"><inertial><mass value="1e-8"/><inertia ixx="1e-12" ixy="0" ixz="0" iyy="1e-12" iyz="0" izz="1e-12"/></inertial></link></robot>)"), "", "tool"});
  REQUIRE(moving.warnings.size() == 1);
  CHECK_THAT(moving.warnings[0], Catch::Matchers::Contains("link 'tag': mass 1e-08 kg is below 1e-06 kg; taken as a massless frame"));
}
