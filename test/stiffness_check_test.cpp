// The stiff-arm warning said before a run (scenario/stiffness_check.hpp):
// on the FR3 without its motors' armature it names joint 7; an armature on
// that joint alone lifts the effective inertia it reports by exactly that
// armature (the last joint's Schur complement, c − bᵀA⁻¹b, moves with c
// only); and no shipped scenario warns. A law's loop linearised on the
// reference has the rate its closed loop has in closed form: computed
// torque makes ë = −Kd ė − Kp e whatever the arm, so its fastest |λ| is the
// larger root's of λ² + Kd λ + Kp.
#include <catch2/catch.hpp>
#include <filesystem>
#include <regex>

#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/loop_stiffness.hpp"
#include "elbench/scenario/stiffness_check.hpp"

using namespace elbench;

namespace {

const std::string kConfigs = std::string(ELBENCH_SOURCE_DIR) + "/configs/";

/// The effective inertia the warning reports for `joint` (kg·m²).
double reported(const std::string& warning, const std::string& joint) {
  std::smatch m;
  REQUIRE(std::regex_search(warning, m, std::regex(joint + ": ([0-9.e+-]+) kg·m²")));
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("a stiff arm is named before its run, with the armature that would lift it", "[scenario][stiffness]") {
  const auto bare = scenario::load_scenario(kConfigs + "fr3_pick_place.yaml", {"plant.armature=[0, 0, 0, 0, 0, 0, 0]"});
  const std::string warning = scenario::stiffness_warning(bare);
  CHECK_THAT(warning, Catch::Matchers::StartsWith("warning: fr3_pick_place: a stiff arm"));
  CHECK_THAT(warning, Catch::Matchers::Contains("joint7: "));
  CHECK_THAT(warning, !Catch::Matchers::Contains("joint1: "));  // 87 N·m joints move kilograms
  const double m7 = reported(warning, "joint7");
  CHECK(m7 < scenario::kStiffInertia);
  // Half the armature that would lift it: the report moves by exactly that (to its 3 digits).
  const double a = 0.5 * (scenario::kStiffInertia - m7);
  const auto half = scenario::load_scenario(kConfigs + "fr3_pick_place.yaml",
                                            {"plant.armature=[0, 0, 0, 0, 0, 0, " + std::to_string(a) + "]"});
  CHECK(reported(scenario::stiffness_warning(half), "joint7") == Approx(m7 + a).epsilon(5e-3));
}

TEST_CASE("no shipped scenario is a stiff arm", "[scenario][stiffness]") {
  for (const auto& entry : std::filesystem::directory_iterator(kConfigs)) {
    const std::string file = entry.path().string();
    if (entry.path().extension() != ".yaml" || entry.path().filename() == "suite.yaml") continue;
    INFO(file);
    CHECK(scenario::stiffness_warning(scenario::load_scenario(file)).empty());
  }
}

TEST_CASE("a law's loop rate on the reference is its closed loop's, computed torque's in closed form",
          "[scenario][stiffness]") {
  // Complex roots (Kd² < 4 Kp): |λ| = √Kp; real ones: (Kd + √(Kd² − 4 Kp))/2. On both arms.
  for (const std::string& plant : std::vector<std::string>{
           "{model: two_link}", "{model: urdf, file: " + std::string(ELBENCH_SOURCE_DIR) + "/models/fr3.urdf, tip: tool}"}) {
    for (const auto& [kp, kd, rate] : std::vector<std::tuple<double, double, double>>{
             {400, 10, 20}, {100, 50, (50 + std::sqrt(2500 - 400)) / 2}}) {
      const auto s = scenario::parse_scenario("plant: " + plant + "\ncontrollers: [{type: computed_torque, Kp: " +
                                                  std::to_string(kp) + ", Kd: " + std::to_string(kd) + "}]\n",
                                              "ct.yaml");
      const auto loops = scenario::loop_stiffness(s);
      REQUIRE(loops.size() == 1);
      REQUIRE(loops[0].evaluated);
      INFO(plant << " Kp " << kp << " Kd " << kd);
      // Central differences at h = 1e-7 of a smooth q̈: truncation ~h², rounding ~1e-16/h relative.
      CHECK(loops[0].rate == Approx(rate).epsilon(1e-6));
      CHECK(loops[0].explicit_step() == Approx(3.3 / rate).epsilon(1e-6));
      CHECK(loops[0].rhs_cost > 0.0);
    }
  }
}
