// The constraint-control baselines (ppc, funnel, blf_model, cbf): each law at
// a hand-checked state with q̇ ≠ 0 and a payload, inside and outside its
// domain, its preconditions as the `infeasible` outcome, the reason of a
// `violated` run, and the CBF's safety property.
#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <cmath>
#include <memory>
#include <string>

#include "elbench/control/controller_types.hpp"
#include "elbench/control/error_bound.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/study/run_study.hpp"
#include "test_support.hpp"

using namespace elbench;
using control::ControllerContext;
using control::ControlStatus;
using control::make_controller;
using control::PayloadKnowledge;
using model::TwoLinkArm;
using test::ControlData;
using test::numbers;
using test::V2;

namespace {

std::string scenario_path(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name; }

/// t = 1 s; e = q − q_d = (0.1, −0.2) rad, ė = (0.1, −0.2) rad/s with
/// q̇ = (0.2, −0.3) ≠ 0; q̈_d = (1, 0) rad/s²; b = (0.5, 0.5) rad,
/// ḃ = (−0.05, −0.1) rad/s, b̈ = (0.006, 0.01) rad/s² (not eq. 2's
/// b̈ = −ω ḃ, so that d/dt(ḃ/b) is not zero on joint 1).
ControlData hand_state() {
  ControlData in;
  in.t = 1.0;
  in.q = V2(0.4, -0.7);
  in.qd = V2(0.2, -0.3);
  in.q_ref = V2(0.3, -0.5);
  in.qd_ref = V2(0.1, -0.1);
  in.qdd_ref = V2(1.0, 0.0);
  in.b = V2(0.5, 0.5);
  in.bd = V2(-0.05, -0.1);
  in.bdd = V2(0.006, 0.01);
  return in;
}

ControllerContext model_free() {
  ControllerContext ctx;
  ctx.dofs = 2;
  return ctx;
}

/// The paper's arm as the law's model, assuming a 0.5 kg payload.
ControllerContext with_model() {
  ControllerContext ctx = model_free();
  ctx.model = std::make_shared<TwoLinkArm>();
  ctx.payload = PayloadKnowledge::nominal(0.5);
  return ctx;
}

constexpr double kPayload = 0.5;  // kg, what with_model() assumes

/// A seeded state strictly inside eq. 2's bound for the two-link arm, with
/// velocity errors up to `rate_spread` rad/s.
ControlData in_bound_state(std::mt19937& rng, double rate_spread) {
  const control::ErrorBound bound{V2(2.09, 3.23), V2(0.052, 0.052), V2(0.1, 0.1)};
  ControlData in;
  in.t = std::uniform_real_distribution<double>(0, 150)(rng);
  in.b = in.bd = in.bdd = Vector(2);
  bound.at(in.t, in.b, in.bd, in.bdd);
  in.q_ref = test::uniform(rng, 2, -M_PI, M_PI);
  in.qd_ref = test::uniform(rng, 2, -2, 2);
  in.qdd_ref = test::uniform(rng, 2, -5, 5);
  in.q = in.q_ref + (test::uniform(rng, 2, -0.99, 0.99).array() * in.b.array()).matrix();
  in.qd = in.qd_ref + test::uniform(rng, 2, -rate_spread, rate_spread);
  return in;
}

control::ControlStatus status_at(const control::Controller& c, const ControlData& in) {
  return test::evaluate(c, in, Vector(0)).status;
}

}  // namespace

TEST_CASE("ppc at a hand-checked state", "[control][baselines]") {
  // Defaults k1 = 1, k2 = 100, ρv0 = 20, ρv∞ = 1, lv = 0.5.
  // ξ1 = e/b = (0.2, −0.4); ε1 = ln(1.2/0.8) = 0.4054651081, ln(0.6/1.4) = −0.8472978604;
  // α = q̇_d − ε1 = (−0.3054651081, 0.7472978604);
  // ρv(1) = 19 e^−0.5 + 1 = 12.52408253; ξ2 = (q̇ − α)/ρv = (0.5054651081, −1.0472978604)/12.52408253
  //   = (0.04035945202, −0.08362272107);
  // τ = −100 ln((1 + ξ2)/(1 − ξ2)) = (−8.076277420, 16.76369217) N·m.
  const auto c = make_controller("ppc", {}, model_free());
  const auto out = test::evaluate(*c, hand_state(), Vector(0));
  REQUIRE(out.status == ControlStatus::ok);
  // The hand value carries 10 digits; the law's atanh and the comment's ln
  // agree to a few ulps.
  CHECK(out.tau[0] == Approx(-8.076277420).epsilon(1e-9));
  CHECK(out.tau[1] == Approx(16.76369217).epsilon(1e-9));
}

TEST_CASE("funnel at a hand-checked state", "[control][baselines]") {
  // Defaults g = 1, ψ0 = 100, ψ∞ = 1, λ = 1. r = (0.2, −0.4);
  // w = ė + e/(1 − r²) = (0.1 + 0.1/0.96, −0.2 − 0.2/0.84) = (0.2041666667, −0.4380952381);
  // ψ(1) = 99 e^−1 + 1 = 37.42006468; s = w/ψ = (0.005456074660, −0.01170749548);
  // τ = −g w/(1 − s²) = (−0.2041727446, 0.4381552940) N·m.
  const auto c = make_controller("funnel", {}, model_free());
  const auto out = test::evaluate(*c, hand_state(), Vector(0));
  REQUIRE(out.status == ControlStatus::ok);
  CHECK(out.tau[0] == Approx(-0.2041727446).epsilon(1e-9));
  CHECK(out.tau[1] == Approx(0.4381552940).epsilon(1e-9));
}

TEST_CASE("blf_model at a hand-checked state, payload known", "[control][baselines]") {
  // Defaults κ = 1.2, K2 = 20, β = 1e−3. ḃ/b = (−0.1, −0.2);
  // κ̄ = sqrt(0.01 + 0.001), sqrt(0.04 + 0.001) = (0.1048808848, 0.2024845673);
  // d/dt(ḃ/b) = (b̈ b − ḃ²)/b² = (0.003 − 0.0025, 0.005 − 0.01)/0.25 = (0.002, −0.02);
  // κ̄̇ = (−0.1 · 0.002/0.1048808848, −0.2 · −0.02/0.2024845673) = (−0.001906925178, 0.01975459193);
  // α = q̇_d − (κ + κ̄) e = (−0.03048808848, 0.1804969135);
  // α̇ = q̈_d − (κ + κ̄) ė − κ̄̇ e = (0.8697026040, 0.2844478318);
  // z2 = q̇ − α = (0.2304880885, −0.4804969135); Γe = e/(b² − e²) = (0.1/0.24, −0.2/0.21)
  //    = (0.4166666667, −0.9523809524).
  // τ = M̂ α̇ + Ĉ α + Ĝ + F̂ − K2 z2 − Γe, the model's terms from the arm's
  // own matrices at q, q̇ with 0.5 kg (a second formulation of the law's
  // inverse-dynamics-minus-Ĉ z2).
  const auto c = make_controller("blf_model", {}, with_model());
  const ControlData in = hand_state();
  const auto out = test::evaluate(*c, in, Vector(0));
  REQUIRE(out.status == ControlStatus::ok);
  const TwoLinkArm arm;
  const V2 alpha(-0.03048808848, 0.1804969135), alpha_rate(0.8697026040, 0.2844478318);
  const V2 z2(0.2304880885, -0.4804969135), gamma_e(0.4166666667, -0.9523809524);
  const Vector expected = test::mass_matrix(arm, in.q, kPayload) * alpha_rate +
                          test::coriolis_matrix(arm, in.q, in.qd, kPayload) * alpha + test::gravity(arm, in.q, kPayload) +
                          test::friction(arm, in.qd) - 20.0 * z2 - gamma_e;
  // The hand values carry 10 digits and M, C are O(1–10): 1e-8 N·m.
  CHECK((out.tau - expected).cwiseAbs().maxCoeff() < 1e-8);
  // The payload matters at this scale: 0.5 kg at the tip is ≈ 5 N·m of gravity.
  const auto none = make_controller("blf_model", {}, [] {
    ControllerContext ctx = with_model();
    ctx.payload = PayloadKnowledge::none();
    return ctx;
  }());
  CHECK((test::evaluate(*none, in, Vector(0)).tau - out.tau).cwiseAbs().maxCoeff() > 1.0);
}

TEST_CASE("cbf at a hand-checked state: clipped and not", "[control][baselines]") {
  // k1 = 20, k0 = 100, Kd = 20. The acceptable accelerations:
  // r = q̈_d + b̈ + k1(ḃ − ė) + k0(b − e) = (1.006 − 3 + 40, 0.01 + 2 + 70) = (38.006, 72.01);
  // l = q̈_d − b̈ − k1(ḃ + ė) − k0(b + e) = (0.994 − 1 − 60, −0.01 + 6 − 30) = (−60.006, −24.01).
  // Kp = 100: u_nom = q̈_d − Kd ė − Kp e = (1 − 2 − 10, 4 + 20) = (−11, 24), inside [l, r].
  // Kp = 1000: u_nom = (−101, 204), clipped to u = (l1, r2) = (−60.006, 72.01).
  const TwoLinkArm arm;
  const ControlData in = hand_state();
  struct Case {
    double kp;
    V2 u;
  };
  for (const Case& k : {Case{100.0, V2(-11.0, 24.0)}, Case{1000.0, V2(-60.006, 72.01)}}) {
    INFO("Kp = " << k.kp);
    ParameterValues gains;
    gains["Kp"] = numbers({k.kp, k.kp});
    gains["Kd"] = numbers({20.0, 20.0});  // the hand figures' (the shipped default is 10)
    const auto c = make_controller("cbf", gains, with_model());
    const auto out = test::evaluate(*c, in, Vector(0));
    REQUIRE(out.status == ControlStatus::ok);
    // τ = M̂ u + Ĉ q̇ + Ĝ + F̂ from the arm's matrices (0.5 kg): exact inputs, so
    // only rounding separates the two formulations (≈ 1e-13 N·m).
    const Vector expected = test::mass_matrix(arm, in.q, kPayload) * k.u +
                            test::coriolis_matrix(arm, in.q, in.qd, kPayload) * in.qd +
                            test::gravity(arm, in.q, kPayload) + test::friction(arm, in.qd);
    CHECK((out.tau - expected).cwiseAbs().maxCoeff() < 1e-11);
  }
}

TEST_CASE("cbf_issf at the hand-checked state: the margin ‖(M̂⁻¹)ᵢ‖²/ε narrows [l, r]", "[control][baselines]") {
  // The hand state's r = (38.006, 72.01), l = (−60.006, −24.01) (above);
  // Kp = 1000 clips u_nom = (−101, 204) to (l1 + δ1, r2 − δ2), δ from the
  // arm's own M (0.5 kg), inverted here.
  const TwoLinkArm arm;
  const ControlData in = hand_state();
  const Eigen::Matrix2d m = test::mass_matrix(arm, in.q, kPayload);
  const Eigen::Matrix2d inverse = m.inverse();
  for (const double epsilon : {1.0, 2.0}) {
    INFO("epsilon = " << epsilon);
    const V2 margin(inverse.row(0).squaredNorm() / epsilon, inverse.row(1).squaredNorm() / epsilon);
    ParameterValues gains;
    gains["Kp"] = numbers({1000.0, 1000.0});
    gains["Kd"] = numbers({20.0, 20.0});
    gains["epsilon"] = numbers({epsilon});
    const auto c = make_controller("cbf_issf", gains, with_model());
    const auto out = test::evaluate(*c, in, Vector(0));
    const V2 u(-60.006 + margin[0], 72.01 - margin[1]);
    // Room left on both joints at these ε (the clip, not the fallback below).
    REQUIRE(-60.006 + margin[0] < 38.006 - margin[0]);
    REQUIRE(-24.01 + margin[1] < 72.01 - margin[1]);
    const Vector expected = m * u + test::coriolis_matrix(arm, in.q, in.qd, kPayload) * in.qd +
                            test::gravity(arm, in.q, kPayload) + test::friction(arm, in.qd);
    CHECK((out.tau - expected).cwiseAbs().maxCoeff() < 1e-10);
  }
  // Margins past the room (l > r): u is the middle, q̈_d − k1 ė − k0 e, the
  // barrier's own PD: computed torque with Kp = k0 and Kd = k1.
  ParameterValues tiny;
  tiny["epsilon"] = numbers({1e-9});
  const ParameterValues barrier_pd = {{"Kp", {{100, 100}, "", false}}, {"Kd", {{20, 20}, "", false}}};
  const auto squeezed = make_controller("cbf_issf", tiny, with_model());
  const auto pd = make_controller("computed_torque", barrier_pd, with_model());
  const Vector a = test::evaluate(*squeezed, in, Vector(0)).tau, b = test::evaluate(*pd, in, Vector(0)).tau;
  CHECK((a - b).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("cbf_issf: an unmodelled torque moves the kept set less than without the margin", "[sim][baselines]") {
  // Kolathaya & Ames 2019: with the margin the set kept under a bounded d is
  // enlarged by γ(‖d‖∞), γ shrinking with ε. Exact model (payload known), the
  // scenario's 2 N·m disturbance unmodelled, a weak nominal that leans on the
  // filter. Measured: max |e|/b (1.38, 2.20) without the margin, (1.19, 1.24)
  // at ε = 1 and (1.04, 1.24) at ε = 0.3.
  const std::vector<std::string> sets = {
      "controllers.cbf.model_payload=true", "controllers.cbf.Kp=[0.01,0.01]", "controllers.cbf.Kd=[0.1,0.1]",
      "controllers.+={type: cbf_issf, name: issf_1, epsilon: 1, Kp: [0.01, 0.01], Kd: [0.1, 0.1], model_payload: true}",
      "controllers.10={type: cbf_issf, name: issf_03, epsilon: 0.3, Kp: [0.01, 0.01], Kd: [0.1, 0.1], model_payload: true}"};
  const auto s = scenario::load_scenario(scenario_path("pick_place.yaml"), sets);
  const auto ratio = [&](const char* name) {
    const auto run = study::run_controller(s, study::select_controllers(s, {name}).front());
    REQUIRE(run.result.completed());
    return Vector(run.metrics[metrics::max_bound_ratio]);
  };
  const Vector plain = ratio("cbf"), one = ratio("issf_1"), third = ratio("issf_03");
  for (int j = 0; j < 2; ++j) CHECK(one[j] < plain[j]);
  CHECK(third[0] < one[0]);
  // Joint 2's peak falls where the margins leave no room at either ε, so
  // both take the middle of [l, r] there: equal to the solver's tolerance.
  CHECK(third[1] <= one[1] * (1 + 1e-6));
}

TEST_CASE("cbf with Kp = k0 and Kd = k1 is computed torque: the filter never acts", "[control][baselines]") {
  // With Kp = k0 and Kd = k1 the nominal gives ë + k1 ė + k0 e = 0, so
  // ḧ± + k1 ḣ± + k0 h± = b̈ + k1 ḃ + k0 b > 0: u_nom is always inside
  // [l, r] (for eq. 2's bound, b̈ + 20 ḃ + 100 b = A e^−ωt (ω² − 20ω + 100) + 100 ρss > 0).
  // Those were the spec's first defaults; the shipped ones differ (below).
  const ParameterValues same = {{"Kp", {{100, 100}, "", false}}, {"Kd", {{20, 20}, "", false}}};
  const auto cbf = make_controller("cbf", same, with_model());
  const auto ct = make_controller("computed_torque", same, with_model());
  std::mt19937 rng{7};
  for (int k = 0; k < 200; ++k) {
    const ControlData in = in_bound_state(rng, 3.0);
    // The same inverse dynamics of the same u, up to the clip's exact no-op.
    CHECK(test::evaluate(*cbf, in, Vector(0)).tau == test::evaluate(*ct, in, Vector(0)).tau);
  }
}

TEST_CASE("cbf's shipped defaults: the filter acts, where and as often as the clip says", "[control][baselines]") {
  // Kp 25, Kd 10: the nominal is slower than the barrier, so near the bound
  // it asks for more than the barrier allows and the clip binds. Counted on
  // seeded in-bound states: τ differs from the nominal's computed torque
  // exactly where u_nom, computed here from its formula, is outside [l, r].
  const auto cbf = make_controller("cbf", {}, with_model());
  const ParameterValues nominal_gains = {{"Kp", {{25, 25}, "", false}}, {"Kd", {{10, 10}, "", false}}};
  const auto nominal = make_controller("computed_torque", nominal_gains, with_model());
  std::mt19937 rng{11};
  int clipped = 0;
  const int samples = 2000;
  for (int k = 0; k < samples; ++k) {
    const ControlData in = in_bound_state(rng, 0.5);
    bool outside = false;
    for (int i = 0; i < 2; ++i) {
      const double e = in.q[i] - in.q_ref[i], ed = in.qd[i] - in.qd_ref[i];
      const double u = in.qdd_ref[i] - 10 * ed - 25 * e;
      const double r = in.qdd_ref[i] + in.bdd[i] + 20 * (in.bd[i] - ed) + 100 * (in.b[i] - e);
      const double l = in.qdd_ref[i] - in.bdd[i] - 20 * (in.bd[i] + ed) - 100 * (in.b[i] + e);
      outside = outside || u > r || u < l;
    }
    const bool differs = test::evaluate(*cbf, in, Vector(0)).tau != test::evaluate(*nominal, in, Vector(0)).tau;
    CHECK(differs == outside);
    clipped += outside;
  }
  // Near the bound the clip binds: a sizeable share of states inside it.
  CHECK(clipped > samples / 10);
  CHECK(clipped < samples);
}

TEST_CASE("cbf's shipped filter acts on pick_place: it is not its nominal alone", "[sim][baselines]") {
  // The nominal alone: computed torque with cbf's nominal gains and its
  // payload-free model. Were the filter idle, the two runs would be equal.
  const auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                         {"controllers.computed_torque.Kp=[25,25]", "controllers.computed_torque.Kd=[10,10]",
                                          "controllers.computed_torque.model_payload=none"});
  const auto cbf = study::run_controller(s, study::select_controllers(s, {"cbf"}).front());
  const auto alone = study::run_controller(s, study::select_controllers(s, {"computed_torque"}).front());
  // Measured: RMS e (5.6°, 10.1°) filtered against (13.3°, 17.2°) alone.
  for (int j = 0; j < 2; ++j) CHECK(cbf.metrics[metrics::rms_e][j] < 0.7 * alone.metrics[metrics::rms_e][j]);
}

TEST_CASE("the baselines leave their domain by the constraint they name", "[control][baselines]") {
  struct Case {
    const char* type;
    ControllerContext ctx;
  };
  ControlData in = hand_state();
  for (const Case& c : {Case{"ppc", model_free()}, Case{"funnel", model_free()}, Case{"blf_model", with_model()}}) {
    INFO(c.type);
    const auto law = make_controller(c.type, {}, c.ctx);
    ControlData out = in;
    out.q_ref = V2(-0.1, -0.5);  // e1 = 0.5 = b1: on the position bound
    CHECK(status_at(*law, out) == ControlStatus::outside_position_bound);
    out.q_ref = V2(0.3, 0.1);  // e2 = −0.8 < −b2
    CHECK(status_at(*law, out) == ControlStatus::outside_position_bound);
  }
  // ppc's velocity funnel: q̇1 − α1 = 0.5054651081 + Δ; ρv(1) = 12.52408253 rad/s.
  const auto ppc = make_controller("ppc", {}, model_free());
  ControlData fast = in;
  fast.qd = V2(0.2 + 12.52408253 - 0.5054651081 - 1e-6, -0.3);  // just inside
  CHECK(status_at(*ppc, fast) == ControlStatus::ok);
  fast.qd[0] += 2e-6;  // just outside
  CHECK(status_at(*ppc, fast) == ControlStatus::outside_velocity_funnel);
  // funnel's derivative funnel: w1 = ė1 + 0.1041666667; ψ(1) = 37.42006468 rad/s.
  const auto funnel = make_controller("funnel", {}, model_free());
  fast = in;
  fast.qd = V2(0.1 + 37.42006468 - 0.1041666667 - 1e-6, -0.3);  // q̇1 = q̇_d1 + ė1
  CHECK(status_at(*funnel, fast) == ControlStatus::ok);
  fast.qd[0] += 2e-6;
  CHECK(status_at(*funnel, fast) == ControlStatus::outside_derivative_funnel);
  // cbf has no domain: far outside the bound it still gives a finite torque.
  const auto cbf = make_controller("cbf", {}, with_model());
  ControlData far = in;
  far.q_ref = V2(3.0, -3.0);
  const auto out = test::evaluate(*cbf, far, Vector(0));
  CHECK(out.status == ControlStatus::ok);
  CHECK(out.tau.allFinite());
}

TEST_CASE("cbf refuses complex poles at load, naming k0", "[control][baselines]") {
  ParameterValues gains;
  gains["k0"] = numbers({101.0});  // k1²/4 = 100
  try {
    make_controller("cbf", gains, with_model());
    FAIL("accepted k0 > k1²/4");
  } catch (const ParameterError& e) {
    CHECK(e.key() == "k0");
    CHECK_THAT(e.what(), Catch::Matchers::Contains("real poles"));
  }
}

TEST_CASE("a broken precondition is the outcome 'infeasible' at t = 0, naming joint and condition", "[sim][baselines]") {
  // At the paper's start w2(0) = e2/(1 − r2²) = π/(1 − (180/185)²) = 58.92 rad/s, and
  // q̇2(0) − α2(0) = k1 ln((1 + r2)/(1 − r2)) = ln(365/5) = 4.290 rad/s.
  const auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                         {"controllers.funnel.psi0=[100,50]", "controllers.ppc.rho_v0=[20,4]",
                                          "simulation.duration=25", "metrics.window=[20,25]"});
  struct Case {
    const char* name;
    const char* reason;
  };
  for (const Case& c : {Case{"funnel", "joint 2: |w(0)| = 58.92 rad/s ≥ psi0 = 50 rad/s (derivative funnel)"},
                        Case{"ppc", "joint 2: |q̇(0) − α(0)| = 4.29 rad/s ≥ rho_v0 = 4 rad/s (velocity funnel)"}}) {
    INFO(c.name);
    const auto run = study::run_controller(s, study::select_controllers(s, {c.name}).front());
    CHECK(run.result.end.reason == sim::EndReason::infeasible);
    CHECK(run.result.end.t == 0.0);
    CHECK(run.result.end.detail == c.reason);
    CHECK(run.result.rhs_evaluations == 0);  // not run at all
    CHECK(run.metrics.run_samples == 0);
  }
  // Just above the precondition, the same law runs.
  const auto ok = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                          {"controllers.funnel.psi0=[100,59]", "simulation.duration=25",
                                           "metrics.window=[20,25]"});
  CHECK(study::run_controller(ok, study::select_controllers(ok, {"funnel"}).front()).result.end.reason !=
        sim::EndReason::infeasible);
}

TEST_CASE("cbf's preconditions: the barriers' rates at t = 0 and room between l and r", "[sim][baselines]") {
  // A start moving out of the bound: ė2(0) = 60°/s. With b2(0) = 185°, e2 = 180°,
  // ḃ2(0) = −0.1 · 182°/s and p = 10 1/s (k1 = 20, k0 = 100: a double root),
  // ḣ+(0) + p h+(0) = −0.3176 − 1.0472 + 10 · 0.08727 = −0.4922 rad/s.
  const auto moving = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                              {"initial.qd_deg_s=[0,60]", "simulation.duration=25", "metrics.window=[20,25]"});
  const auto a = study::run_controller(moving, study::select_controllers(moving, {"cbf"}).front());
  CHECK(a.result.end.reason == sim::EndReason::infeasible);
  CHECK(a.result.end.detail == "joint 2: ḣ(0) + p h(0) = -0.4922 rad/s < 0 for h = b − e, p = 10 1/s (position bound)");
  // k0 = 10 (poles real) with ω = 1: b̈ + k1 ḃ + k0 b at 0 on joint 1 is
  // ω²A − k1 ω A + k0 (A + ρss) = 2.0420 − 40.840 + 20.944 = −17.854 (A = 117°, ρss = 3°, in rad): l > r.
  const auto crossed = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                               {"controllers.cbf.k0=10", "bounds.omega=[1,1]", "simulation.duration=25",
                                                "metrics.window=[20,25]"});
  const auto b = study::run_controller(crossed, study::select_controllers(crossed, {"cbf"}).front());
  CHECK(b.result.end.reason == sim::EndReason::infeasible);
  CHECK(b.result.end.detail ==
        "joint 1: b̈(0) + k1 ḃ(0) + k0 b(0) = -17.85 rad/s² < 0: no acceleration keeps both barriers (position bound)");
}

TEST_CASE("blf_model states |e(0)| < b(0), the barrier laws' precondition", "[control][baselines]") {
  const auto c = make_controller("blf_model", {}, with_model());
  ControlData in = hand_state();
  CHECK_FALSE(c->check_initial(in.view()));
  in.q_ref = V2(0.3, 0.1);  // e2 = −0.8 rad against b2 = 0.5 rad
  const auto broken = c->check_initial(in.view());
  REQUIRE(broken);
  CHECK(broken->joint == 1);
  CHECK(broken->condition == "|e(0)| = 0.8 rad ≥ b(0) = 0.5 rad (position bound)");
}

TEST_CASE("a run that stops on a law's domain says which constraint, and whether the arm left it", "[sim][baselines]") {
  // ppc with a velocity funnel shrinking to 1 mrad/s and a weak k2 runs
  // into it within half a second: in continuous control every step's
  // stages leave the funnel down to dopri5's step floor while the accepted
  // state stays inside, so the solver gave up and the arm kept its bound.
  // proposed at 1 kHz measures its error outside the position bound at a
  // tick; the true arm crossed between the ticks before (e2(0) = 180°
  // against b2(0) = 185°).
  const auto s = scenario::load_scenario(scenario_path("pick_place.yaml"),
                                         {"controllers.ppc.rho_vinf=[0.001,0.001]", "controllers.ppc.k2=[1,1]",
                                          "simulation.duration=25", "metrics.window=[20,25]"});
  const auto ppc = study::run_controller(s, study::select_controllers(s, {"ppc"}).front());
  CHECK(ppc.result.end.reason == sim::EndReason::step_floor);
  CHECK(ppc.result.end.t < 1.0);
  CHECK(ppc.result.end.detail ==
        "every step's stages left the law's velocity funnel at the solver's smallest step; the accepted state is inside it");
  CHECK(ppc.result.constraint.kept);
  const auto sampled = scenario::load_scenario(scenario_path("pick_place_sampled_1khz.yaml"));
  const auto proposed = study::run_controller(sampled, study::select_controllers(sampled, {"proposed"}).front());
  CHECK(proposed.result.end.reason == sim::EndReason::law_domain_exit);
  CHECK(proposed.result.end.detail.rfind("position bound left as measured; true state outside (max |e|/b ", 0) == 0);
  CHECK(proposed.result.end.true_state_inside == false);
  CHECK_FALSE(proposed.result.constraint.kept);
  CHECK(proposed.result.constraint.joint == 1);
  CHECK(proposed.result.constraint.violated_at > proposed.result.end.t - 1e-3);  // inside the last period
  CHECK(proposed.result.constraint.violated_at < proposed.result.end.t);
  const auto fine = study::run_controller(s, study::select_controllers(s, {"ablf"}).front());
  CHECK(fine.result.end.detail.empty());
}

TEST_CASE("cbf keeps the bound with the exact model and no disturbance, where its nominal alone does not",
          "[sim][baselines]") {
  // The method's guarantee (Ames et al. 2017): h± ≥ 0 for all t when the
  // model is exact. A weak nominal PD (Kp = 0.01, Kd = 0.1) makes the filter
  // work: computed torque with the same gains leaves the bound (max |e|/b =
  // 2.7, 4.4), the filtered law rides it at max |e|/b = 0.99994 on 1 kHz
  // samples. That margin, 6e-5 b ≈ 3e-6 rad at b = ρss, is thirty times
  // dopri5's error at rtol 1e-7 on angles of order 1 rad.
  const std::vector<std::string> exact = {
      "disturbance.amplitude=[0,0]",           "controllers.cbf.model_payload=true",
      "controllers.cbf.Kp=[0.01,0.01]",        "controllers.cbf.Kd=[0.1,0.1]",
      "controllers.computed_torque.Kp=[0.01,0.01]", "controllers.computed_torque.Kd=[0.1,0.1]"};
  const auto s = scenario::load_scenario(scenario_path("pick_place.yaml"), exact);
  const auto cbf = study::run_controller(s, study::select_controllers(s, {"cbf"}).front());
  const auto nominal = study::run_controller(s, study::select_controllers(s, {"computed_torque"}).front());
  REQUIRE(cbf.result.end.reason == sim::EndReason::completed);
  REQUIRE(nominal.result.end.reason == sim::EndReason::completed);
  for (int j = 0; j < 2; ++j) {
    CHECK(cbf.metrics[metrics::max_bound_ratio][j] < 1.0);
    CHECK(cbf.metrics[metrics::outside_share][j] == 0.0);
  }
  CHECK(nominal.metrics[metrics::max_bound_ratio].maxCoeff() > 1.0);
  // With the payload unknown (the default) and the disturbance back, the
  // guarantee is gone; report the violation, do not assert it.
  const auto real = scenario::load_scenario(scenario_path("pick_place.yaml"));
  const auto blind = study::run_controller(real, study::select_controllers(real, {"cbf"}).front());
  WARN("cbf, payload unknown, d(t) on: max |e|/b = " << blind.metrics[metrics::max_bound_ratio].transpose()
                                                      << ", time outside = "
                                                      << 100 * blind.metrics[metrics::outside_share].transpose() << " %");
}
