// The breaking-point search against a threshold computed independently: a
// law that ignores its bound (pd_gravity) tracks the same way whatever the
// bound is, so the smallest steady-state bound ρ∞ it keeps follows from one
// run's errors in closed form, and the bisection's bracket must contain it.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "elbench/base/exact_text.hpp"
#include "elbench/base/units.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sweep/sweep_plan.hpp"
#include "elbench/sim/simulate.hpp"
#include "elbench/study/breaking_point.hpp"
#include "sim_support.hpp"

using namespace elbench;

namespace {

std::string scenario_path(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name; }

scenario::Scenario with_bound(double rho_ss_deg) {
  // The whole 150 s: pd_gravity's errors grow once the heavier payloads ride.
  return scenario::load_scenario(scenario_path("pick_place.yaml"), {"bounds.rho_ss_deg=" + exact_text(rho_ss_deg)});
}

}  // namespace

TEST_CASE("the breaking point of a bound-blind law brackets the bound its errors need", "[study][break]") {
  // b(t) = (ρ0 − ρ∞) e^(−ωt) + ρ∞ > |e(t)| for all t  ⇔  ρ∞ > (|e| − ρ0 e^(−ωt)) / (1 − e^(−ωt))
  // at every t > 0: the threshold is that expression's largest value over
  // the run's samples (the 1 kHz log; the continuous check can only find a
  // larger one, by the change of |e| within 1 ms).
  const scenario::Scenario s = with_bound(5.0);
  const auto& law = *study::select_controllers(s, {"pd_gravity"}).front().law;
  test::Recorder rec;
  REQUIRE(sim::simulate(*s.plant, law, s.problem, s.simulation, rec).completed());
  double threshold = 0.0;
  for (const auto& smp : rec.samples) {
    if (smp.t <= 0.0) continue;
    for (int i = 0; i < 2; ++i) {
      const double decay = std::exp(-s.problem.bound.omega[i] * smp.t);
      const double e = std::abs(smp.q[i] - smp.q_ref[i]);
      threshold = std::max(threshold, (e - s.problem.bound.rho0[i] * decay) / (1.0 - decay));
    }
  }
  const double threshold_deg = threshold * kDegPerRad;
  REQUIRE(threshold_deg > 0.5);
  REQUIRE(threshold_deg < 30.0);

  study::AxisSearch search;
  search.from = 30.0;  // deg: wide, pd_gravity keeps it
  search.to = 0.5;     // deg: tight, it does not
  search.steps = 14;   // a bracket of 29.5 / 2^14 = 0.0018 deg
  search.share = 1.0;
  search.repeat = {1, 0.0};  // one unperturbed replica: the threshold is deterministic
  const auto found = study::find_breaking_points(with_bound, {"pd_gravity"}, search);
  REQUIRE(found.size() == 1);
  const study::BreakingPoint& b = found[0];
  REQUIRE(b.verdict == study::BreakVerdict::bracketed);
  CHECK(b.points.size() == 2 + 14);
  CHECK(b.holds_at - b.breaks_at == Approx(29.5 / 16384.0));
  // The true threshold T lies in [breaks_at, holds_at); the sampled one is
  // at most T, and below it by what |e| changes in one log period at most.
  CHECK(threshold_deg < b.holds_at);
  CHECK(b.breaks_at <= threshold_deg + 0.01);
  for (const auto& p : b.points) CHECK(p.holds == (p.value > b.breaks_at));
}

TEST_CASE("a breaking-point search says when a law holds throughout or fails at once", "[study][break]") {
  study::AxisSearch search;
  search.steps = 2;
  search.repeat = {1, 0.0};
  search.from = 60.0;
  search.to = 30.0;  // both wide enough for pd_gravity
  auto found = study::find_breaking_points(with_bound, {"pd_gravity"}, search);
  CHECK(found[0].verdict == study::BreakVerdict::holds_throughout);
  CHECK(found[0].points.size() == 2);
  CHECK(std::isnan(found[0].holds_at));
  search.from = 1.0;
  search.to = 0.5;  // both too tight
  found = study::find_breaking_points(with_bound, {"pd_gravity"}, search);
  CHECK(found[0].verdict == study::BreakVerdict::fails_at_from);
  CHECK(found[0].points.size() == 1);
}
