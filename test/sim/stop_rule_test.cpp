// The stop rule (SimulationOptions::stop_at_violation): a run ends on the
// step where the true constraint is first left, with the verdict the whole
// run gives, and nothing after it is simulated or logged.
#include <algorithm>
#include <catch2/catch.hpp>

#include "../sim_support.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/simulate.hpp"

using namespace elbench;

TEST_CASE("stop rule: the run ends where the bound is left, with the whole run's verdict", "[sim][stop_rule]") {
  // pd_gravity with a weak PD leaves pick_place's bound early (and asmc at 0.66 s).
  for (const char* law : {"pd_gravity", "asmc"}) {
    DYNAMIC_SECTION(law) {
      const auto s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml",
                                             {"simulation.duration=20", "metrics.window=[0,20]",
                                              "controllers.pd_gravity.Kp=[5, 5]"});
      const auto& spec = *std::find_if(s.controllers.begin(), s.controllers.end(), [&](const auto& c) { return c.name == law; });
      test::Recorder whole, stopped;
      const sim::RunResult a = sim::simulate(*s.plant, *spec.law, s.problem, s.simulation, whole);
      REQUIRE_FALSE(a.constraint.kept);  // else the test would say nothing
      sim::SimulationOptions rule = s.simulation;
      rule.stop_at_violation = true;
      const sim::RunResult b = sim::simulate(*s.plant, *spec.law, s.problem, rule, stopped);
      CHECK(b.end.reason == sim::EndReason::stopped_at_violation);
      CHECK(b.end.t == a.constraint.violated_at);
      CHECK(b.constraint.violated_at == a.constraint.violated_at);  // the same run up to that step: bit for bit
      CHECK(b.constraint.joint == a.constraint.joint);
      CHECK(b.rhs_evaluations < a.rhs_evaluations);
      REQUIRE(!stopped.samples.empty());
      CHECK(stopped.samples.back().t <= b.end.t);
      CHECK(stopped.samples.size() < whole.samples.size());
      for (std::size_t k = 0; k < stopped.samples.size(); ++k) CHECK(stopped.samples[k].q == whole.samples[k].q);
    }
  }
}

TEST_CASE("stop rule: a run that keeps its bound runs to its end", "[sim][stop_rule]") {
  const auto s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml",
                                         {"simulation.duration=10", "metrics.window=[0,10]"});
  const auto& spec = *std::find_if(s.controllers.begin(), s.controllers.end(), [](const auto& c) { return c.name == "ablf"; });
  sim::SimulationOptions rule = s.simulation;
  rule.stop_at_violation = true;
  test::Recorder rec;
  const sim::RunResult r = sim::simulate(*s.plant, *spec.law, s.problem, rule, rec);
  REQUIRE(r.constraint.kept);
  CHECK(r.end.reason == sim::EndReason::completed);
  CHECK(r.end.t == 10.0);
}
