// Scenario files: the shipped ones load, degrees become radians once, and
// --set overrides reach the value they name.
#include <catch2/catch.hpp>
#include <cmath>

#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"

using namespace elbench::scenario;

namespace {
std::string path(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name; }
constexpr double kDeg = M_PI / 180.0;
}  // namespace

TEST_CASE("the shipped scenarios load with the paper's values", "[scenario]") {
  for (const char* f : {"pick_place.yaml", "pick_place_as_printed.yaml", "pick_place_sampled_1khz.yaml"}) {
    CHECK_NOTHROW(load_scenario(path(f)));
  }
  const Scenario s = load_scenario(path("pick_place.yaml"));
  CHECK(s.name == "pick_place");
  CHECK(s.controllers.size() == 5);
  CHECK(s.problem.reference.moves().size() == 13);
  CHECK(s.problem.reference.moves()[12].at == 142.0);
  CHECK(s.problem.reference.start()[1] == Approx(-180 * kDeg));
  CHECK(s.problem.bound.rho0[1] == Approx(185 * kDeg));
  CHECK(s.problem.payloads.size() == 3);
  CHECK(s.problem.payloads[2].mass == 1.5);
  CHECK(s.window_start == 20.0);
  CHECK(s.published);
  CHECK(s.published->rows.size() == 3);
}

TEST_CASE("overrides (--set) reach any value by its path", "[scenario]") {
  const Scenario s = load_scenario(path("pick_place.yaml"),
                                   {"controllers.proposed.eta=0.5", "payloads.2.mass=3", "bounds.rho_ss_deg=[2,2]",
                                    "plant.variant=as_printed", "metrics.window=[20,69]", "plant.torque_limit=[50,60]",
                                    "controllers.1.k2=[5,6]", "simulation.integrator=sampled"});
  CHECK(s.controllers[0].gains.at("eta") == std::vector<double>{0.5});
  CHECK(s.controllers[1].gains.at("k2") == std::vector<double>{5, 6});
  CHECK(s.problem.payloads[2].mass == 3.0);
  CHECK(s.problem.bound.rho_ss[0] == Approx(2 * kDeg));
  CHECK(s.plant.variant == elbench::model::Variant::as_printed);
  CHECK(s.window_end == 69.0);
  REQUIRE(s.problem.torque_limit);
  CHECK((*s.problem.torque_limit)[1] == 60.0);
  CHECK(s.simulation.integrator == elbench::sim::Integrator::sampled);
}

TEST_CASE("an error in an overridden value points at the --set", "[scenario]") {
  try {
    load_scenario(path("pick_place.yaml"), {"payloads.1.mass=-2"});
    FAIL("accepted a negative payload");
  } catch (const ScenarioError& e) {
    CHECK(std::string(e.what()) == "--set payloads.1.mass=-2: payloads.1.mass: must be >= 0, got -2");
  }
}

TEST_CASE("named controllers: one type twice with other gains", "[scenario]") {
  const Scenario s = parse_scenario(
      "controllers:\n  - {type: proposed}\n  - {type: proposed, name: proposed_fast, eta: 0.5}\n", "two.yaml",
      {"controllers.proposed_fast.Lambda=[8,8]"});
  REQUIRE(s.controllers.size() == 2);
  CHECK(s.controllers[1].name == "proposed_fast");
  CHECK(s.controllers[1].gains.at("Lambda") == std::vector<double>{8, 8});
}
