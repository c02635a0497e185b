// --cross-check's comparison: it names what depends on the solver, and only that.
#include <catch2/catch.hpp>

#include "elbench/scenario/load_scenario.hpp"
#include "elbench/study/cross_check.hpp"

using namespace elbench;

namespace {

scenario::Scenario pick_place(std::vector<std::string> sets) {
  sets.insert(sets.end(), {"simulation.duration=25", "metrics.window=[20,25]"});
  return scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml", sets);
}

}  // namespace

TEST_CASE("the second integrator: dopri5 and cvode_bdf check each other, others themselves finer", "[study]") {
  CHECK(study::default_check_integrator("dopri5") == "cvode_bdf");
  CHECK(study::default_check_integrator("cvode_bdf") == "dopri5");
  CHECK(study::default_check_integrator("rk4") == "rk4");
}

TEST_CASE("smooth laws give the same figures by dopri5 and cvode_bdf", "[study]") {
  const auto s = pick_place({});
  const auto runs = study::run_study(s, {{"pd_gravity", "computed_torque"}, "", 1});
  const auto checks = study::cross_check(s, runs, "");
  REQUIRE(checks.size() == 2);
  for (const auto& c : checks) {
    INFO(c.check.name);
    CHECK(c.check.integrator == "cvode_bdf");
    CHECK_FALSE(c.finer);
    CHECK_FALSE(c.solver_dependent());
    // Both solve to rtol 1e-7: the figures agree far inside the 1 % flag.
    for (const auto& v : c.change) {
      REQUIRE(v);
      CHECK(*v < 1e-4);
    }
  }
}

TEST_CASE("a run that only one step size gets through is named solver-dependent", "[study]") {
  // rk4 at 0.02 s is outside the stability region of pd_gravity's loop
  // (it diverges); at 0.002 s (the finer check) it tracks.
  const auto s = pick_place({"simulation.integrator=rk4", "simulation.dt=0.02"});
  const auto runs = study::run_study(s, {{"pd_gravity"}, "", 1});
  REQUIRE(runs[0].result.end.reason == sim::EndReason::diverged);
  const auto checks = study::cross_check(s, runs, "");
  const auto& c = checks.at(0);
  CHECK(c.finer);
  CHECK(c.check.integrator == "rk4");
  CHECK(c.check.result.end.reason == sim::EndReason::completed);
  CHECK(c.outcome_differs);
  CHECK(c.solver_dependent());
  CHECK_FALSE(c.change[metrics::rms_e]);  // the diverged run has no window figures to compare
}
