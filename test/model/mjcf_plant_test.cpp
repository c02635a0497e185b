// The MJCF plant against MuJoCo's own dynamics of the same compiled file
// (mj_fullM, qfrc_bias, mj_inverse, the site's position and Jacobian), the
// same arm read from its URDF and from its MJCF, and the files it refuses.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <mujoco/mujoco.h>
#include <random>
#include <string>

#include "elbench/model/mjcf_chain.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/model/tip_kinematics.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/simulate.hpp"
#include "../sim_support.hpp"
#include "../test_support.hpp"

using namespace elbench;

namespace {

std::string source(const std::string& file) { return std::string(ELBENCH_SOURCE_DIR) + "/" + file; }

ParameterValue text(const std::string& s) {
  ParameterValue v;
  v.text = s;
  v.is_text = true;
  return v;
}

ParameterValue number(double x) {
  ParameterValue v;
  v.numbers = {x};
  v.text = std::to_string(x);
  return v;
}

std::shared_ptr<const model::Plant> make(const std::string& plant_type, ParameterValues values) {
  ParameterReader reader(std::move(values));
  auto plant = model::plant_types().find(plant_type)->make(reader);
  reader.reject_unused();
  return plant;
}

/// The file's arm up to `tip` with MuJoCo's friction loss off on both sides
/// (a constraint in MuJoCo, Coulomb friction in elbench: not the same force).
std::shared_ptr<const model::Plant> mjcf_plant(const std::string& file, const std::string& tip) {
  return make("mjcf", {{"file", text(source(file))}, {"tip", text(tip)}, {"coulomb_friction", number(0.0)}});
}

model::MjcfChainRequest request(const std::string& file, const std::string& tip) {
  model::MjcfChainRequest r;
  r.file = source(file);
  r.tip = tip;
  return r;
}

/// A text file written for one test, removed after it.
struct TempFile {
  TempFile(const std::string& name, const std::string& body) : path(std::filesystem::temp_directory_path() / name) {
    std::ofstream(path) << body;
  }
  ~TempFile() { std::filesystem::remove(path); }
  std::filesystem::path path;
};

std::string refusal(const std::string& file, const std::string& tip, const std::string& model = "mjcf") {
  try {
    make(model, {{"file", text(file)}, {"tip", text(tip)}});
  } catch (const ParameterError& e) {
    return e.what();
  }
  FAIL("accepted " << file);
  return "";
}

/// Each chain joint's dof in MuJoCo's model, by name.
std::vector<int> chain_dofs(const mjModel& m, const model::Plant& plant) {
  std::vector<int> dofs;
  for (const auto& name : plant.joint_names()) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, name.c_str());
    REQUIRE(j >= 0);
    dofs.push_back(m.jnt_dofadr[j]);
  }
  return dofs;
}

}  // namespace

TEST_CASE("an MJCF arm's M, bias, inverse dynamics and tip equal MuJoCo's own", "[model][mjcf][mujoco]") {
  // MuJoCo compiles the file once; its CRBA (mj_fullM, armature included),
  // its RNE (qfrc_bias) and mj_inverse (M q̈ + bias + damping q̇, with the
  // constraints off: joint limits and friction loss are constraints there)
  // are the reference. Joints off the chain (the Panda's fingers,
  // features.xml's finger, the free box) sit at their reference at rest: the chain's block of MuJoCo's M and
  // its entries of the bias are then the welded arm's. Two double-precision
  // recursions over at most eight bodies from the same compiled numbers
  // agree to ~1e-15 of their sizes; 1e-9 flags any modelling difference (a
  // joint's ref dropped moves M by ~1e-2, a misplaced anchor by ~1e-3).
  const auto [file, tip] = GENERATE(table<const char*, const char*>(
      {{"models/ur5e/ur5e.xml", "wrist_3_link"}, {"models/panda/panda.xml", "hand"},
       {"test/data/mjcf/features.xml", "tool"}, {"test/data/mjcf/two_link.xml", "tool"}}));
  INFO(file);
  const auto plant = mjcf_plant(file, tip);
  const std::shared_ptr<mjModel> m = model::compile_mjcf(source(file));
  m->opt.disableflags |= mjDSBL_CONSTRAINT;
  std::unique_ptr<mjData, decltype(&mj_deleteData)> d(mj_makeData(m.get()), mj_deleteData);
  const int n = plant->dofs();
  const std::vector<int> dof = chain_dofs(*m, *plant);
  const int site = mj_name2id(m.get(), mjOBJ_SITE, tip), body = mj_name2id(m.get(), mjOBJ_BODY, tip);
  std::mt19937 rng{5};
  double worst_m = 0, worst_bias = 0, worst_inverse = 0, worst_tip = 0, worst_jacobian = 0;
  for (int k = 0; k < 50; ++k) {
    const Vector q = test::uniform(rng, n, -2.5, 2.5), qd = test::uniform(rng, n, -2, 2),
                 qdd = test::uniform(rng, n, -5, 5);
    mju_copy(d->qpos, m->qpos0, m->nq);
    mju_zero(d->qvel, m->nv);
    for (int i = 0; i < n; ++i) {
      const int j = mj_name2id(m.get(), mjOBJ_JOINT, plant->joint_names()[static_cast<std::size_t>(i)].c_str());
      d->qpos[m->jnt_qposadr[j]] = q[i];
      d->qvel[dof[static_cast<std::size_t>(i)]] = qd[i];
    }
    mj_forward(m.get(), d.get());
    Matrix full(m->nv, m->nv), m_mj(n, n);
    mj_fullM(m.get(), full.data(), d->qM);  // row-major; M is symmetric
    Vector bias_mj(n);
    for (int a = 0; a < n; ++a) {
      bias_mj[a] = d->qfrc_bias[dof[static_cast<std::size_t>(a)]];
      for (int b = 0; b < n; ++b) m_mj(a, b) = full(dof[static_cast<std::size_t>(a)], dof[static_cast<std::size_t>(b)]);
    }
    mju_zero(d->qacc, m->nv);  // after mj_forward, which writes its own
    for (int i = 0; i < n; ++i) d->qacc[dof[static_cast<std::size_t>(i)]] = qdd[i];
    mj_inverse(m.get(), d.get());
    Vector inverse_mj(n);
    for (int a = 0; a < n; ++a) inverse_mj[a] = d->qfrc_inverse[dof[static_cast<std::size_t>(a)]];

    const Matrix mass = test::mass_matrix(*plant, q, 0.0);
    const Vector zero = Vector::Zero(n);
    const Vector bias = test::inverse_dynamics(*plant, q, qd, zero, 0.0) - test::friction(*plant, qd);
    const Vector inverse = test::inverse_dynamics(*plant, q, qd, qdd, 0.0);
    worst_m = std::max(worst_m, (mass - m_mj).cwiseAbs().maxCoeff() / m_mj.cwiseAbs().maxCoeff());
    worst_bias = std::max(worst_bias, (bias - bias_mj).cwiseAbs().maxCoeff() / bias_mj.cwiseAbs().maxCoeff());
    worst_inverse = std::max(worst_inverse, (inverse - inverse_mj).cwiseAbs().maxCoeff() / inverse_mj.cwiseAbs().maxCoeff());

    // The tip: a site's position and translational Jacobian, or a body's origin's.
    Matrix jac_mj(3, m->nv), j(3, n);
    Eigen::Vector3d p_mj;
    if (site >= 0) {
      p_mj = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
      mj_jacSite(m.get(), d.get(), nullptr, nullptr, site);
      Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> rows(3, m->nv);
      mj_jacSite(m.get(), d.get(), rows.data(), nullptr, site);
      jac_mj = rows;
    } else {
      p_mj = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
      Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> rows(3, m->nv);
      mj_jacBody(m.get(), d.get(), rows.data(), nullptr, body);
      jac_mj = rows;
    }
    plant->tip()->jacobian(q, j);
    worst_tip = std::max(worst_tip, (plant->tip()->position(q) - p_mj).norm());
    for (int a = 0; a < n; ++a) {
      worst_jacobian = std::max(worst_jacobian, (j.col(a) - jac_mj.col(dof[static_cast<std::size_t>(a)])).norm());
    }
  }
  CHECK(worst_m < 1e-9);
  CHECK(worst_bias < 1e-9);
  CHECK(worst_inverse < 1e-9);
  CHECK(worst_tip < 1e-12);  // metres, over arms of about a metre
  CHECK(worst_jacobian < 1e-12);
}

TEST_CASE("the same arm read from its URDF and from its MJCF has the same dynamics", "[model][mjcf][urdf]") {
  // test/data/mjcf/two_link.xml writes models/two_link.urdf's numbers as
  // MJCF: the two readers must compile the same chain (to rounding).
  const auto urdf = make("urdf", {{"file", text(source("models/two_link.urdf"))}, {"tip", text("tool")}});
  const auto mjcf = make("mjcf", {{"file", text(source("test/data/mjcf/two_link.xml"))}, {"tip", text("tool")}});
  REQUIRE(mjcf->joint_names() == urdf->joint_names());
  std::mt19937 rng{3};
  for (int k = 0; k < 20; ++k) {
    const Vector q = test::uniform(rng, 2, -3, 3), qd = test::uniform(rng, 2, -2, 2), qdd = test::uniform(rng, 2, -4, 4);
    for (const double payload : {0.0, 1.5}) {
      CHECK((test::mass_matrix(*mjcf, q, payload) - test::mass_matrix(*urdf, q, payload)).norm() < 1e-12);
      CHECK((test::inverse_dynamics(*mjcf, q, qd, qdd, payload) - test::inverse_dynamics(*urdf, q, qd, qdd, payload))
                .norm() < 1e-12);
    }
    CHECK((mjcf->tip()->position(q) - urdf->tip()->position(q)).norm() < 1e-14);
  }
}

TEST_CASE("an MJCF arm keeps the file's joints, limits, actuator efforts, damping, armature and home pose",
          "[model][mjcf]") {
  const auto chain = model::read_mjcf_chain(request("test/data/mjcf/features.xml", "tool"));
  CHECK(chain.joints.names == std::vector<std::string>{"j1", "j2a", "j2b", "j3", "j4"});
  CHECK(chain.joints.prismatic == std::vector<bool>{false, false, false, true, false});
  CHECK(chain.joints.lower[0] == Approx(-170 * M_PI / 180));  // degrees compiled to radians
  CHECK(std::isinf(chain.joints.upper[1]));
  CHECK(chain.joints.upper[3] == Approx(0.2));
  // Motors: gear × the control range; servos: the force range.
  CHECK(chain.joints.effort[0] == Approx(100));
  CHECK(chain.joints.effort[1] == Approx(40));
  CHECK(chain.joints.effort[2] == Approx(30));
  CHECK(chain.joints.effort[3] == Approx(30));
  CHECK(chain.joints.effort[4] == Approx(5));
  CHECK(chain.damping[4] == 0.1);  // the wrist class's
  CHECK(chain.armature[0] == 0.02);
  CHECK(chain.frictionloss[4] == 0.2);
  REQUIRE(chain.home);
  CHECK(chain.home->isApprox((Vector(5) << 0.3, 0.5, -0.2, 0.25, 0.4).finished()));  // the key named home
  CHECK(chain.gravity.isApprox(Eigen::Vector3d(0, 0, -9.81)));  // the world is the base
  // The pedestal is tilted 10° about x: gravity is the world's −z in its frame.
  auto on_pedestal = request("test/data/mjcf/features.xml", "tool");
  on_pedestal.base = "pedestal";
  const Eigen::Vector3d g = model::read_mjcf_chain(on_pedestal).gravity;
  CHECK(g.norm() == Approx(9.81));
  CHECK(g.z() == Approx(-9.81 * std::cos(10 * M_PI / 180)));
  std::string notes;
  for (const auto& note : chain.notes) notes += note + "\n";
  CHECK_THAT(notes, Catch::Contains("finger") && Catch::Contains("finger_joint") && Catch::Contains("box"));

  const auto plant = make("mjcf", {{"file", text(source("test/data/mjcf/features.xml"))}, {"tip", text("tool")}});
  Vector f(5);
  plant->friction((Vector(5) << 0, 0, 0, 0, 1.0).finished(), f);
  CHECK(f[4] == Approx(0.1 * 1.0 + 0.2 * std::tanh(1.0 / 0.01)));  // damping, then friction loss as Coulomb
}

TEST_CASE("the shipped UR5e reads without its meshes, saying so", "[model][mjcf]") {
  const auto chain = model::read_mjcf_chain(request("models/ur5e/ur5e.xml", "wrist_3_link"));
  CHECK(chain.joints.names.size() == 6);
  CHECK(chain.joints.effort.isApprox((Vector(6) << 150, 150, 150, 28, 28, 28).finished()));
  REQUIRE(chain.notes.size() >= 1);
  CHECK_THAT(chain.notes.front(), Catch::Contains("base_0.obj") && Catch::Contains("20 in all"));
}

TEST_CASE("MJCF files that are not what the plant reads are refused, naming why", "[model][mjcf]") {
  using Catch::Contains;
  // The other reader's files, each pointed to the right one.
  CHECK_THAT(refusal(source("models/two_link.urdf"), "tool"), Contains("a URDF, not an MJCF") && Contains("model: urdf"));
  CHECK_THAT(refusal(source("test/data/mjcf/two_link.xml"), "tool", "urdf"),
             Contains("an MJCF (MuJoCo) file, not a URDF") && Contains("model: mjcf"));
  const TempFile xacro("elbench_arm.urdf.xacro",
                       "<robot name=\"a\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><xacro:property name=\"l\" "
                       "value=\"1\"/></robot>");
  CHECK_THAT(refusal(xacro.path.string(), "tool", "urdf"), Contains("xacro file") && Contains("xacro "));

  const auto arm = [](const std::string& inside_body, const std::string& outside = "") {
    return "<mujoco>" + outside + "<worldbody><body name=\"a\"><joint name=\"j\"/>" +
           "<inertial pos=\"0.1 0 0\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>" + inside_body +
           "</body></worldbody></mujoco>";
  };
  const auto refused = [&](const std::string& name, const std::string& body, const std::string& tip = "a") {
    const TempFile f(name, body);
    return refusal(f.path.string(), tip);
  };
  CHECK_THAT(refused("elbench_no_tip.xml", arm(""), "hand"), Contains("no body or site 'hand'"));
  CHECK_THAT(refused("elbench_ball.xml", arm("<body name=\"b\"><joint type=\"ball\" name=\"wrist\"/>"
                                             "<inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/></body>"),
                     "b"),
             Contains("'wrist'") && Contains("ball joint"));
  CHECK_THAT(refused("elbench_spring.xml",
                     "<mujoco><worldbody><body name=\"a\"><joint name=\"j\" stiffness=\"5\"/><inertial pos=\"0.1 0 0\" "
                     "mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/></body></worldbody></mujoco>"),
             Contains("'j' on the chain has a spring"));
  const std::string two = arm("<body name=\"b\"><joint name=\"k\"/><inertial pos=\"0 0 0\" mass=\"1\" "
                              "diaginertia=\"1 1 1\"/></body>");
  CHECK_THAT(refused("elbench_coupled.xml", two.substr(0, two.size() - 9) + "<equality><joint joint1=\"j\" "
                                                                                  "joint2=\"k\"/></equality></mujoco>",
                     "b"),
             Contains("equality constraint") && Contains("couples joints of the chain"));
  // A body whose inertia MuJoCo would take from a mesh the folder lacks.
  CHECK_THAT(refused("elbench_mesh_mass.xml",
                     "<mujoco><asset><mesh file=\"gone.stl\"/></asset><worldbody><body name=\"a\"><joint name=\"j\"/>"
                     "<geom type=\"mesh\" mesh=\"gone\"/></body></worldbody></mujoco>"),
             Contains("body 'a'") && Contains("gone.stl") && Contains("<inertial>"));
  CHECK_THAT(refused("elbench_texture.xml", arm("", "<asset><texture name=\"t\" type=\"2d\" file=\"skin.png\"/></asset>")),
             Contains("texture file 'skin.png' is missing"));
  CHECK_THAT(refused("elbench_outside.xml", arm("", "<include file=\"../../etc/arm.xml\"/>")),
             Contains("outside the model's folder"));
  CHECK_THAT(refused("elbench_absolute.xml", arm("", "<asset><mesh file=\"/etc/passwd.stl\"/></asset>")),
             Contains("outside the model's folder"));
  {  // A link beside the model that leads out of its folder counts where it leads.
    const auto folder = std::filesystem::temp_directory_path() / "elbench_mjcf_link";
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    std::filesystem::create_directory_symlink("/etc", folder / "inside");
    std::ofstream(folder / "arm.xml") << arm("", "<include file=\"inside/hostname\"/>");
    CHECK_THAT(refusal((folder / "arm.xml").string(), "a"), Contains("outside the model's folder"));
    std::filesystem::remove_all(folder);
  }
  // An attribute MuJoCo 2.2 does not know (a later release's) names itself and the version.
  CHECK_THAT(refused("elbench_later.xml",
                     "<mujoco><worldbody><body name=\"a\"><joint name=\"j\" actuatorfrcrange=\"-1 1\"/><geom "
                     "size=\"0.1\"/></body></worldbody></mujoco>"),
             Contains("MuJoCo 2.2") && Contains("actuatorfrcrange") && Contains("later MuJoCo"));
  CHECK_THAT(refused("elbench_notmjcf.xml", "<sdf version=\"1.6\"/>"), Contains("root element is <sdf>"));
}

TEST_CASE("a scenario with a plant and controllers only starts an MJCF arm at its home keyframe, and runs",
          "[model][mjcf][scenario]") {
  const auto s = scenario::parse_scenario("plant: {model: mjcf, file: " + source("models/ur5e/ur5e.xml") +
                                              ", tip: wrist_3_link}\nsimulation: {duration: 0.5}\n"
                                              "controllers: [{type: computed_torque}]\n",
                                          "own_arm.yaml");
  const Vector home = (Vector(6) << -1.5708, -1.5708, 1.5708, -1.5708, -1.5708, 0).finished();  // the file's key "home"
  CHECK(s.problem.initial.q == home);
  CHECK(s.problem.reference.start() == home);
  test::Recorder none;
  const auto r = sim::simulate(*s.plant, *s.controllers[0].law, s.problem, s.simulation, none);
  CHECK(r.end.reason == sim::EndReason::completed);
  CHECK(r.constraint.kept);
  // A home outside the limits is not taken: features.xml's puts the slide j3 at 0.25 m, above its 0.2.
  const auto f = scenario::parse_scenario("plant: {model: mjcf, file: " + source("test/data/mjcf/features.xml") +
                                              ", tip: tool}\ncontrollers: [{type: pd_gravity}]\n",
                                          "features.yaml");
  CHECK(f.problem.initial.q == Vector::Zero(5));
}
