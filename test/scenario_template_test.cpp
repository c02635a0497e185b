// A scenario parsed once and varied by overrides (sweeps, breaking points)
// must build what a fresh parse of the file with the same overrides builds,
// fail with the same FILE:LINE:COL, and share its plant where the plant's
// section is unchanged.
#include <catch2/catch.hpp>

#include <thread>

#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/marked_tree.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/scenario/scenario_template.hpp"
#include "elbench/scenario/scenario_tree.hpp"
#include "elbench/sweep/sweep_plan.hpp"

using namespace elbench;

namespace {

const std::string kSmall = std::string(ELBENCH_SOURCE_DIR) + "/test/data/sweep_small.yaml";
const std::string kPuma = std::string(ELBENCH_SOURCE_DIR) + "/configs/puma560_pick_place.yaml";

Matrix mass_matrix_at_zero(const model::Plant& p) {
  const Vector q = Vector::Zero(p.dofs());
  Matrix m(p.dofs(), p.dofs());
  p.mass_matrix(q, 0.0, m);
  return m;
}

/// The error a scenario build throws, as the user reads it.
template <class Build>
std::string error_of(Build&& build) {
  try {
    build();
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a variant is what a fresh parse with the same overrides builds", "[scenario][sweep]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  const scenario::ScenarioTemplate base(text, kSmall, {"simulation.duration=2.5"});
  const std::vector<std::string> sets{"plant.mass=[1.7, 0.4]", "payloads.0.mass=2.5", "initial.q_deg=[3, -4]"};
  const scenario::Scenario v = base.variant({{"sweep draw", sets}});
  std::vector<std::string> all{"simulation.duration=2.5"};
  all.insert(all.end(), sets.begin(), sets.end());
  const scenario::Scenario fresh = scenario::parse_scenario(text, kSmall, all);
  CHECK(v.simulation.duration == fresh.simulation.duration);
  CHECK(v.problem.payloads[0].mass == fresh.problem.payloads[0].mass);
  CHECK(v.problem.initial.q == fresh.problem.initial.q);
  // The plant built from the drawn masses, not the file's: M(0) exactly.
  CHECK(mass_matrix_at_zero(*v.plant) == mass_matrix_at_zero(*fresh.plant));
  CHECK(mass_matrix_at_zero(*v.plant) != mass_matrix_at_zero(*base.variant().plant));
}

TEST_CASE("a variant's errors point where a fresh parse's do", "[scenario][sweep]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  const scenario::ScenarioTemplate base(text, kSmall, {});
  // Each is refused at a node the override did not write (a bound, a gain
  // of the file), or at the override itself; the messages must be equal.
  for (const std::vector<std::string>& sets : {std::vector<std::string>{"initial.q_deg.1=45"},
                                              std::vector<std::string>{"bounds.rho_ss_deg=[50, 50]"},
                                              std::vector<std::string>{"controllers.asmc.k=-1"},
                                              std::vector<std::string>{"simulation.integrator=rk4", "simulation.dt=1.0e-6"},
                                              std::vector<std::string>{"payloads.0={attach: 1, detach: 0.5, mass: 1}"}}) {
    CAPTURE(sets);
    const std::string fresh = error_of([&] { scenario::parse_scenario(text, kSmall, sets); });
    REQUIRE(!fresh.empty());
    CHECK(error_of([&] { base.variant({{"--set", sets}}); }) == fresh);
  }
  // A node the override did not write is found at its line in the file.
  CHECK_THAT(error_of([&] { base.variant({{"sweep draw", {"initial.q_deg.1=45"}}}); }),
             Catch::Contains("sweep_small.yaml:9:25: bounds.rho0_deg.1: must exceed"));
}

TEST_CASE("a marked tree finds a node's mark by its key path", "[scenario]") {
  const std::string text = "a: 1\nlist:\n  - {name: first, k: 2}\n  - {type: second, k: [3, 4]}\n";
  const scenario::MarkedTree tree(scenario::parse_yaml_document(text, "t.yaml"));
  const auto at = [&](const std::string& path) {
    const YAML::Mark m = tree.mark_at(path);
    return std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  };
  CHECK(at("a") == "1:4");
  CHECK(at("list.0.k") == "3:22");
  CHECK(at("list.first.k") == "3:22");       // an entry by its name
  CHECK(at("list.second.k.1") == "4:27");    // by its type, then an index
  CHECK(at("list.1.missing.deeper") == "4:5");  // the deepest node that exists
  CHECK(at("") == at("nothing"));            // the root
}

TEST_CASE("a sweep reads its URDF once and shares the plant across units", "[scenario][sweep][urdf]") {
  // The PUMA's own sweep block draws its payloads.
  const auto plan = sweep::SweepPlan::parse(scenario::read_scenario_file(kPuma), kPuma, {"sweep.runs=4"});
  const auto first = plan.scenario(0, 0);
  CHECK(plan.scenario(3, 0).plant == first.plant);  // one object: a URDF plant is constant
  CHECK(plan.scenario(3, 0).problem.payloads[0].mass != first.problem.payloads[0].mass);
}

TEST_CASE("units built at once on two threads are those built one by one", "[scenario][sweep]") {
  // A plant drawn per run, past the cache's bound, and payloads: every
  // path of the template, raced (the sanitizer build checks the memory).
  const std::string text = scenario::read_scenario_file(kSmall) +
                           "\n" "sweep: {runs: 40, seed: 3, draws: {plant.mass.0: {uniform: [0.5, 2]}, "
                           "payloads.*.mass: {uniform: [0.25, 3.0]}}}\n";
  std::string sweep_text = text;
  // The file has a sweep block already: replace it by the one above.
  const auto own = sweep_text.find("\nsweep:");
  const auto added = sweep_text.rfind("\nsweep:");
  sweep_text = sweep_text.substr(0, own) + sweep_text.substr(added);
  const auto plan = sweep::SweepPlan::parse(sweep_text, kSmall, {"plant.mass=[1, 1]"});
  const auto key = [&](long run) {
    const auto s = plan.scenario(run, 0);
    return std::make_pair(mass_matrix_at_zero(*s.plant)(0, 0), s.problem.payloads[0].mass);
  };
  std::vector<std::pair<double, double>> serial, parallel(40);
  for (long r = 0; r < 40; ++r) serial.push_back(key(r));
  std::thread other([&] {
    for (long r = 0; r < 40; r += 2) parallel[r] = key(r);
  });
  for (long r = 1; r < 40; r += 2) parallel[r] = key(r);
  other.join();
  CHECK(parallel == serial);
  CHECK(serial[0] != serial[1]);
}
