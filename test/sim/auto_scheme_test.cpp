// integrator: auto (sim/auto_scheme.hpp): dopri5 bit for bit on a loop that
// is not stiff; on a stiff one BDF from where it turns stiff, with far
// fewer steps and the same figures to the tolerances.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "elbench/experiment/run_cell.hpp"
#include "elbench/scenario/load_scenario.hpp"

using namespace elbench;

namespace {

experiment::ControllerRun run_with(const std::string& integrator, const std::vector<std::string>& sets) {
  std::vector<std::string> all = sets;
  all.push_back("controllers.ablf.integrator=" + integrator);
  all.push_back("simulation.duration=40");
  all.push_back("metrics.window=[20,40]");
  const auto s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml", all);
  return experiment::run_controller(s, experiment::select_controllers(s, {"ablf"}).front());
}

}  // namespace

TEST_CASE("integrator auto is dopri5, bit for bit, on a loop that is not stiff", "[sim][scheme]") {
  const auto a = run_with("dopri5", {});
  const auto b = run_with("auto", {});
  CHECK(b.integrator == "auto");
  CHECK(a.result.accepted_steps == b.result.accepted_steps);
  CHECK(a.result.rhs_evaluations == b.result.rhs_evaluations);
  CHECK(std::isnan(b.result.stiff_at));
  for (int m = 0; m < metrics::kMetricCount; ++m) CHECK(a.metrics.values[m] == b.metrics.values[m]);
}

TEST_CASE("integrator auto hands a stiff loop to BDF: far fewer steps, the same figures", "[sim][scheme]") {
  // Gains a budget-160 tune found for ablf: its loop holds dopri5 at its stability limit.
  const std::vector<std::string> stiff{"controllers.ablf.k1=[119.6,119.6]", "controllers.ablf.k2=[4.36,4.36]",
                                       "controllers.ablf.gamma=410.6"};
  const auto explicit_run = run_with("dopri5", stiff);
  const auto bdf = run_with("cvode_bdf", stiff);
  const auto automatic = run_with("auto", stiff);
  REQUIRE(explicit_run.result.completed());
  REQUIRE(automatic.result.completed());
  CHECK(automatic.result.stiff_at > 0.0);  // where it handed over, recorded
  CHECK(std::isnan(explicit_run.result.stiff_at));
  // Measured: 3.8 M right-hand sides under dopri5 over these 40 s, 61 k under auto (0.37 s, 0.020 s).
  CHECK(automatic.result.rhs_evaluations * 10 < explicit_run.result.rhs_evaluations);
  // Each scheme meets rtol 1e-7 locally; the window's RMS error agrees to 1e-5 relative.
  for (Eigen::Index j = 0; j < 2; ++j) {
    const double e = explicit_run.metrics[metrics::rms_e][j];
    CHECK(automatic.metrics[metrics::rms_e][j] == Approx(e).epsilon(1e-5));
    CHECK(bdf.metrics[metrics::rms_e][j] == Approx(e).epsilon(1e-5));
    CHECK(automatic.metrics[metrics::peak_e][j] == Approx(explicit_run.metrics[metrics::peak_e][j]).epsilon(1e-5));
  }
}

TEST_CASE("integrator auto under sampled control is dopri5: every tick restarts the scheme", "[sim][scheme]") {
  const std::vector<std::string> sampled{"simulation.control=sampled", "simulation.control_rate=1000"};
  const auto a = run_with("dopri5", sampled);
  const auto b = run_with("auto", sampled);
  CHECK(a.result.accepted_steps == b.result.accepted_steps);
  for (int m = 0; m < metrics::kMetricCount; ++m) CHECK(a.metrics.values[m] == b.metrics.values[m]);
}
