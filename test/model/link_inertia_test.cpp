// The inertia remedies (model/link_inertia.hpp) against what each promises,
// checked independently of how it is done: boundinertia keeps the principal
// axes and lifts only the moments below its bound (each original
// eigenvector is still one, with max(λ, bound)); boundmass raises the mass
// alone; link_inertia replaces exactly the six entries; and through a
// plant, a replaced inertia moves M(q) by exactly its change about the
// joint's axis (a rigid link's M_ii is I_axis + m·d², the rest unchanged).
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "elbench/model/link_inertia.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/model/urdf_plant.hpp"

using namespace elbench;

namespace {

Eigen::Matrix3d matrix_of(const urdf::Inertial& in) {
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return i;
}

/// A link with mass m and inertia R diag(p) Rᵀ, R a fixed rotation off every axis.
urdf::Link link_with(double m, const Eigen::Vector3d& p) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Matrix3d i = r * p.asDiagonal() * r.transpose();
  urdf::Link link;
  link.name = "l";
  link.inertial = std::make_shared<urdf::Inertial>();
  link.inertial->mass = m;
  link.inertial->ixx = i(0, 0), link.inertial->iyy = i(1, 1), link.inertial->izz = i(2, 2);
  link.inertial->ixy = i(0, 1), link.inertial->ixz = i(0, 2), link.inertial->iyz = i(1, 2);
  return link;
}

ParameterValue text(const std::string& s) {
  ParameterValue v;
  v.text = s;
  v.is_text = true;
  return v;
}

ParameterValue numbers(std::vector<double> x) {
  ParameterValue v;
  v.numbers = std::move(x);
  return v;
}

}  // namespace

TEST_CASE("bound_inertia lifts only the principal moments below it and keeps the axes", "[model][urdf][inertia]") {
  urdf::Link link = link_with(1.0, {-0.02, 0.025, 0.03});
  const Eigen::Matrix3d before = matrix_of(*link.inertial);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> given(before);
  model::InertiaRemedies r;
  r.bound_inertia = 0.01;
  const auto found = model::treat_inertial(link, r, 10.0);
  REQUIRE(found.size() == 1);  // raised, and then nothing left to find (0.01 + 0.025 ≥ 0.03)
  CHECK_FALSE(found[0].refused);
  CHECK_THAT(found[0].problem, Catch::Matchers::Contains("below bound_inertia 0.01"));
  const Eigen::Matrix3d after = matrix_of(*link.inertial);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d v = given.eigenvectors().col(k);
    const double lifted = std::max(given.eigenvalues()[k], 0.01);
    CHECK((after * v - lifted * v).norm() < 1e-15);
  }
  // Without it the same link is refused, naming the remedy.
  urdf::Link bare = link_with(1.0, {-0.02, 0.025, 0.03});
  const auto refused = model::treat_inertial(bare, {}, 10.0);
  REQUIRE(refused.size() == 1);
  CHECK(refused[0].refused);
  CHECK_THAT(refused[0].remedy, Catch::Matchers::Contains("bound_inertia: X raises"));
}

TEST_CASE("bound_mass raises a small mass alone, a sub-milligram one included", "[model][urdf][inertia]") {
  for (const double m : {1e-9, 1e-4}) {
    urdf::Link link = link_with(m, {1e-6, 1e-6, 1e-6});
    const Eigen::Matrix3d before = matrix_of(*link.inertial);
    model::InertiaRemedies r;
    r.bound_mass = 0.01;
    model::treat_inertial(link, r, 1.0);
    REQUIRE(link.inertial);
    CHECK(link.inertial->mass == 0.01);
    CHECK(matrix_of(*link.inertial) == before);
  }
  // Without it, the sub-milligram mass is a massless frame and says how to keep it.
  urdf::Link frame = link_with(1e-9, {1e-12, 1e-12, 1e-12});
  const auto found = model::treat_inertial(frame, {}, 1.0);
  CHECK_FALSE(frame.inertial);
  REQUIRE(found.size() == 1);
  CHECK_THAT(found[0].remedy, Catch::Matchers::Contains("bound_mass: X keeps it"));
}

TEST_CASE("balance_inertia sets the principal moments to their mean", "[model][urdf][inertia]") {
  urdf::Link link = link_with(1.0, {0.01, 0.01, 0.04});
  model::InertiaRemedies r;
  r.balance_inertia = true;
  const auto found = model::treat_inertial(link, r, 10.0);
  REQUIRE(found.size() == 1);
  CHECK((matrix_of(*link.inertial) - 0.02 * Eigen::Matrix3d::Identity()).norm() < 1e-15);
}

TEST_CASE("a placeholder inertia is named with its radius of gyration and the remedy", "[model][urdf][inertia]") {
  urdf::Link link = link_with(0.1, {1.0, 1.0, 1.0});
  const auto found = model::treat_inertial(link, {}, 2.0);
  REQUIRE(found.size() == 1);
  CHECK_FALSE(found[0].refused);
  CHECK_THAT(found[0].problem, Catch::Matchers::Contains("= 3.16228 m exceeds the arm's reach (2 m)"));  // √(1/0.1)
  CHECK_THAT(found[0].remedy, Catch::Matchers::StartsWith("link_inertia: {l: [ixx, iyy, izz, ixy, ixz, iyz]}"));
  // At a reach beyond its k it is a plausible link.
  urdf::Link far = link_with(0.1, {1.0, 1.0, 1.0});
  CHECK(model::treat_inertial(far, {}, 3.2).empty());
}

TEST_CASE("link_inertia replaces a link's inertia in the plant by exactly its change", "[model][urdf][inertia]") {
  const std::string file = std::string(ELBENCH_SOURCE_DIR) + "/test/data/urdf/placeholder_inertia.urdf";
  const auto make = [&](ParameterValues values) {
    values["file"] = text(file);
    values["tip"] = text("tool");
    ParameterReader reader(std::move(values));
    auto plant = model::plant_types().find("urdf")->make(reader);
    reader.reject_unused();
    return plant;
  };
  const auto given = make({});
  // link2 (0.1 kg, 1 kg·m² about every axis) as a 1 m rod: 0.1/12 about y and z, nearly none along it.
  const auto mended = make({{"link_inertia.link2", numbers({1e-5, 0.1 / 12, 0.1 / 12, 0, 0, 0})}});
  CHECK(dynamic_cast<const model::UrdfPlant&>(*given).description().warnings.size() == 1);  // the placeholder
  CHECK(dynamic_cast<const model::UrdfPlant&>(*mended).description().warnings.size() == 1);  // the replacement
  CHECK_THAT(dynamic_cast<const model::UrdfPlant&>(*mended).description().warnings[0],
             Catch::Matchers::Contains("replaced by link_inertia's"));
  // The joints turn about y: every entry of M moves by the change of iyy, 1 − 0.1/12.
  const Vector q = (Vector(2) << 0.3, -0.8).finished();
  Matrix a(2, 2), b(2, 2);
  given->mass_matrix(q, 0.0, a);
  mended->mass_matrix(q, 0.0, b);
  const double change = 1.0 - 0.1 / 12;
  CHECK((a - b - Matrix::Constant(2, 2, change)).norm() < 1e-12);
  // A name no moving link has is the key's fault.
  try {
    make({{"link_inertia.nope", numbers({1, 1, 1, 0, 0, 0})}});
    FAIL("accepted link_inertia for a link that does not move");
  } catch (const ParameterError& e) {
    CHECK(e.key() == "link_inertia.nope");
  }
  try {
    make({{"link_inertia.link2", numbers({1, 1, 1})}});
    FAIL("accepted three entries");
  } catch (const ParameterError& e) {
    CHECK(e.key() == "link_inertia.link2");
  }
}
