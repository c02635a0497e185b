// The stiff-arm warning said before a run (scenario/stiffness_check.hpp):
// on the FR3 without its motors' armature it names joint 7; an armature on
// that joint alone lifts the effective inertia it reports by exactly that
// armature (the last joint's Schur complement, c − bᵀA⁻¹b, moves with c
// only); and no shipped scenario warns.
#include <catch2/catch.hpp>
#include <filesystem>
#include <regex>

#include "elbench/scenario/load_scenario.hpp"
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
