// Scenario files: the shipped ones load, degrees become radians once, and
// --set overrides reach the value they name.
#include <catch2/catch.hpp>
#include <cmath>

#include "elbench/base/units.hpp"
#include "elbench/base/utf8.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/study/run_study.hpp"

using namespace elbench;
using namespace elbench::scenario;

namespace {
std::string path(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name; }
constexpr double kDeg = 1 / kDegPerRad;

/// τ and ż of `law` on the reference (e = 0) at velocity error `ed`, bound
/// 1 rad, adaptive state `z`: a window onto the gains it was built with.
std::pair<Vector, Vector> respond(const control::Controller& law, const Vector& ed, const Vector& z) {
  const auto n = ed.size();
  const Vector zero = Vector::Zero(n), one = Vector::Ones(n);
  Vector tau(n), z_rate(law.adaptive_size());
  const control::ControlInput in{0.0, zero, ed, zero, zero, zero, one, zero, zero};
  REQUIRE(law.evaluate(in, z, tau, z_rate) == control::ControlStatus::ok);
  return {tau, z_rate};
}
/// The shipped studies' rows: the paper's three, the two references, the
/// constraint baselines, then the peers a reviewer names (so the table's
/// first rows stay the paper's).
const std::vector<std::string> kShippedControllers = {
    "proposed", "ablf", "asmc", "pd_gravity", "computed_torque", "ppc", "funnel", "blf_model", "cbf",
    "cbf_qp",   "slotine_li", "mpc"};

std::vector<std::string> controller_names(const Scenario& s) {
  std::vector<std::string> names;
  for (const auto& c : s.controllers) names.push_back(c.name);
  return names;
}
}  // namespace

TEST_CASE("the shipped scenarios load with the paper's values", "[scenario]") {
  for (const char* f : {"pick_place.yaml", "pick_place_as_printed.yaml", "pick_place_sampled_1khz.yaml"}) {
    CHECK_NOTHROW(load_scenario(path(f)));
  }
  const Scenario s = load_scenario(path("pick_place.yaml"));
  CHECK(s.name == "pick_place");
  CHECK(controller_names(s) == kShippedControllers);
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
                                    "controllers.1.k2=[5,6]", "simulation.control=sampled"});
  // proposed on the reference at rest: s = 0, χ0 = 1, so K̂̇_j = −η K̂_j.
  CHECK(respond(*s.controllers[0].law, Vector::Zero(2), Vector::Ones(5)).second == -0.5 * Vector::Ones(5));
  // ablf with e = 0, K̂ = 0: z = ė, τ = −k2 ⊙ ė.
  CHECK(respond(*s.controllers[1].law, Vector::Ones(2), Vector::Zero(1)).first == Vector{{-5.0, -6.0}});
  CHECK(s.problem.payloads[2].mass == 3.0);
  CHECK(s.problem.bound.rho_ss[0] == Approx(2 * kDeg));
  CHECK(s.plant_label == "two_link, variant as_printed");
  CHECK(s.window_end == 69.0);
  REQUIRE(s.problem.torque_limit);
  CHECK((*s.problem.torque_limit)[1] == 60.0);
  CHECK(s.simulation.control == sim::ControlMode::sampled);
}

TEST_CASE("an error in an overridden value points at the --set", "[scenario]") {
  try {
    load_scenario(path("pick_place.yaml"), {"payloads.1.mass=-2"});
    FAIL("accepted a negative payload");
  } catch (const ScenarioError& e) {
    CHECK(std::string(e.what()) == "--set payloads.1.mass=-2: payloads.1.mass: must be >= 0, got -2");
  }
}

TEST_CASE("an override at '+' or one past a list's end appends, and further is refused", "[scenario]") {
  const std::size_t shipped = load_scenario(path("pick_place.yaml")).controllers.size();
  const std::string past_end = std::to_string(shipped);
  const Scenario s = load_scenario(path("pick_place.yaml"), {"controllers.+={type: pd_gravity, name: pd_soft, Kp: [10, 10]}",
                                                              "controllers." + std::to_string(shipped + 1) +
                                                                  "={type: pd_gravity, name: pd_hard}",
                                                              "payloads.3={attach: 140, detach: 145, mass: 2}",
                                                              "payloads.+={attach: 146, detach: 148, mass: 3}"});
  REQUIRE(s.controllers.size() == shipped + 2);
  CHECK(s.controllers[shipped].name == "pd_soft");
  CHECK(s.controllers[shipped + 1].name == "pd_hard");
  REQUIRE(s.problem.payloads.size() == 5);
  CHECK(s.problem.payloads[3].mass == 2.0);
  CHECK(s.problem.payloads[4].mass == 3.0);
  // An appended controller's bad gain is located at its --set, by its name.
  try {
    load_scenario(path("pick_place.yaml"), {"controllers.+={type: pd_gravity, name: pd_soft, Kp: [-1, 10]}"});
    FAIL("accepted a negative gain");
  } catch (const ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::StartsWith("--set controllers.+={type: pd_gravity, name: pd_soft, Kp: [-1, 10]}: "
                                                     "controllers.pd_soft.Kp.0: must be > 0"));
  }
  const std::string gap = std::to_string(shipped + 1);  // one past the end is `shipped`
  try {
    load_scenario(path("pick_place.yaml"), {"controllers." + gap + "={type: pd_gravity}"});
    FAIL("accepted a gap in the list");
  } catch (const ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("no element '" + gap + "' in controllers (" + past_end +
                                                   " elements, indices from 0; '+' or index " + past_end + " appends)"));
  }
  // '+' is a position to append at, not an element to walk into.
  CHECK_THROWS_WITH(load_scenario(path("pick_place.yaml"), {"controllers.+.eta=1"}),
                    Catch::Matchers::Contains("no element '+' in controllers"));
}

TEST_CASE("named controllers: one type twice with other gains", "[scenario]") {
  const Scenario s = parse_scenario(
      "controllers:\n  - {type: proposed}\n  - {type: proposed, name: proposed_fast, eta: 0.5}\n", "two.yaml",
      {"controllers.proposed_fast.Lambda=[8,8]"});
  REQUIRE(s.controllers.size() == 2);
  CHECK(s.controllers[1].name == "proposed_fast");
  // On the reference with ė = 1 and K̂ = 0: s = ė, τ = −Λ s.
  CHECK(respond(*s.controllers[1].law, Vector::Ones(2), Vector::Zero(5)).first == Vector{{-8.0, -8.0}});
  CHECK(respond(*s.controllers[0].law, Vector::Ones(2), Vector::Zero(5)).first == Vector{{-4.0, -4.0}});
}

TEST_CASE("a controller may name its own integrator", "[scenario]") {
  const Scenario s = load_scenario(path("pick_place.yaml"), {"simulation.duration=1", "metrics.window=[0,1]",
                                                             "simulation.integrator=dopri5",
                                                             "controllers.ablf.integrator=rk4"});
  const auto pick = [&](const std::string& name) { return study::select_controllers(s, {name}).front(); };
  CHECK(pick("ablf").integrator == "rk4");
  CHECK(pick("asmc").integrator.empty());  // the scenario's
  const auto own = study::run_controller(s, pick("ablf"));
  const auto shared = study::run_controller(s, pick("asmc"));
  CHECK(own.integrator == "rk4");
  CHECK(own.result.accepted_steps == 10000);  // 1 s in rk4 steps of dt = 1e-4 s
  CHECK(own.result.rejected_steps == 0);
  CHECK(shared.integrator == "dopri5");
  CHECK(shared.result.accepted_steps < 1000);  // adaptive: at most max_step = 0.01 s only where smooth
}

TEST_CASE("the three-link scenario: every per-joint key has three entries", "[scenario]") {
  const Scenario s = load_scenario(path("three_link_pick_place.yaml"));
  CHECK(s.dofs() == 3);
  CHECK(s.plant->type() == "three_link");
  CHECK(s.problem.bound.rho0.size() == 3);
  CHECK(controller_names(s) == kShippedControllers);
  for (const auto& c : s.controllers) CHECK(c.law->dofs() == 3);
}

TEST_CASE("what a model-based controller knows of the payload is said in the scenario", "[scenario]") {
  const Scenario s = load_scenario(path("pick_place.yaml"), {"controllers.pd_gravity.model_payload=1.5"});
  CHECK(s.controllers[3].model_payload == "nominal");
  CHECK(s.controllers[4].model_payload == "true");  // computed_torque's default: the oracle
  try {
    load_scenario(path("pick_place.yaml"), {"controllers.asmc.model_payload=true"});
    FAIL("a model-free law accepted a model_payload");
  } catch (const ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Contains("asmc is model-free"));
  }
}

TEST_CASE("UTF-8 validation: the first byte that starts no well-formed sequence", "[scenario]") {
  using elbench::first_invalid_utf8;
  CHECK_FALSE(first_invalid_utf8("plain ASCII"));
  CHECK_FALSE(first_invalid_utf8("caf\xC3\xA9 \xCE\xBB \xE2\x82\xAC \xF0\x9F\x98\x80"));  // é λ € 😀
  CHECK(first_invalid_utf8("caf\xE9!") == 3u);          // Latin-1 é
  CHECK(first_invalid_utf8("ab\xC0\xAF") == 2u);        // overlong '/'
  CHECK(first_invalid_utf8("\xED\xA0\x80") == 0u);     // a UTF-16 surrogate
  CHECK(first_invalid_utf8("x\xF4\x90\x80\x80") == 1u);  // past U+10FFFF
  CHECK(first_invalid_utf8("\xE2\x82") == 0u);          // cut short
  CHECK(first_invalid_utf8("\x80") == 0u);               // a lone continuation byte
}

TEST_CASE("metrics.bursts: the rule's keys, in the units they name, and what they refuse", "[scenario][bursts]") {
  const Scenario s = load_scenario(path("pick_place.yaml"), {"metrics.bursts={threshold: 2, min_velocity_step_deg_s2: 180}"});
  CHECK(s.bursts.threshold == 2.0);
  CHECK(s.bursts.min_velocity_step == Approx(M_PI));  // 180 deg/s² in rad/s²
  CHECK(s.bursts.half_window == 0.025);               // the default, untouched
  for (const auto& [set, rule] : {std::pair<std::string, std::string>{"metrics.bursts.threshold=0", "must be > 0"},
                                  {"metrics.bursts.gap=-1", "must be >= 0"},
                                  {"metrics.bursts.width=3", "unknown key"}}) {
    INFO(set);
    try {
      load_scenario(path("pick_place.yaml"), {set});
      FAIL("accepted " + set);
    } catch (const ScenarioError& e) {
      CHECK_THAT(e.what(), Catch::Matchers::Contains(rule));
    }
  }
}
