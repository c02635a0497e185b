// Each controller's law at a hand-checked state, its adaptive rates, what a
// model-based law's payload knowledge makes it assume, and gain errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "elbench/control/controller_types.hpp"
#include "elbench/control/error_bound.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "test_support.hpp"

using namespace elbench::control;
using elbench::ParameterError;
using elbench::ParameterValues;
using elbench::Vector;
using elbench::model::PayloadEvent;
using elbench::model::TwoLinkArm;
using elbench::test::ControlData;
using elbench::test::ControlResult;
using elbench::test::numbers;
using elbench::test::V2;

namespace {

/// e = (0.1, −0.2) rad, ė = (0.3, 0.1) rad/s, b = (0.5, 0.5) rad,
/// ḃ = (−0.05, −0.1) rad/s, b̈ = (0.005, 0.01) rad/s² (ω = 0.1), with q = 0 and
/// q̇ = 0 so model terms are simple.
ControlData hand_state() {
  ControlData in;
  in.t = 1.0;
  in.q = V2(0.0, 0.0);
  in.qd = V2(0.0, 0.0);
  in.q_ref = V2(-0.1, 0.2);
  in.qd_ref = V2(-0.3, -0.1);
  in.qdd_ref = V2(1.0, 0.0);
  in.b = V2(0.5, 0.5);
  in.bd = V2(-0.05, -0.1);
  in.bdd = V2(0.005, 0.01);
  return in;
}

Vector adaptive(std::initializer_list<double> v) {
  Vector z(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) z[i++] = x;
  return z;
}

/// A model-free law for the two-link arm: it is never given the plant.
ControllerContext model_free() {
  ControllerContext ctx;
  ctx.dofs = 2;
  return ctx;
}

/// A model-based law whose own model is the paper's arm, told `payload`.
ControllerContext with_model(PayloadKnowledge payload) {
  ControllerContext ctx;
  ctx.dofs = 2;
  ctx.model = std::make_shared<TwoLinkArm>();
  ctx.payload = std::move(payload);
  return ctx;
}

ControlResult evaluate(const std::string& type, const Vector& z, const ControllerContext& ctx = model_free()) {
  const auto c = make_controller(type, {}, ctx);
  const ControlResult out = elbench::test::evaluate(*c, hand_state(), z);
  REQUIRE(out.status == ControlStatus::ok);
  REQUIRE_FALSE(out.wrote_past_end);
  return out;
}

// The hand values below carry 9+ significant digits; 1e-9 relative is far
// above double round-off and far below any formula slip.
constexpr double kRel = 1e-9;

}  // namespace

TEST_CASE("proposed: the paper's eqs. 3-12 at a hand-checked state", "[control]") {
  // ζ = (1/(0.25−0.01), 1/(0.25−0.04)) = (4.1666667, 4.7619048)
  // s = ė + Φ ζ e = (0.3 + 1.2·4.1666667·0.1, 0.1 − 1.2·4.7619048·0.2) = (0.8, −1.0428571)
  // ‖s‖ = 1.3143634, ‖ξ‖ = sqrt(0.01+0.04+0.09+0.01) = 0.38729833, ‖ζ‖ = 4.7619048
  // χ = (1, 0.38729833, 1.8442778, 8.7822752, 1.3173413)
  // Σ K̂χ with K̂ = (0.1..0.5) = 4.9023237
  // τ = −4 s − 4.9023237 s/‖s‖ = (−6.1838469, 8.0610861)
  // K̂̇_j = ‖s‖ χ_j − 0.1 K̂_j = (1.3043634, 0.48905074, 2.3940511, 11.503101, 1.6814651)
  const auto out = evaluate("proposed", adaptive({0.1, 0.2, 0.3, 0.4, 0.5}));
  CHECK(out.tau[0] == Approx(-6.183846862308543).epsilon(kRel));
  CHECK(out.tau[1] == Approx(8.061086088366494).epsilon(kRel));
  const double rates[] = {1.304363351744168, 0.4890507372170524, 2.3940511296050113, 11.503100617166721,
                          1.6814650925750079};
  REQUIRE(out.z_rate.size() == 5);
  for (int j = 0; j < 5; ++j) CHECK(out.z_rate[j] == Approx(rates[j]).epsilon(kRel));
}

TEST_CASE("asmc: leakage-type adaptive sliding mode at a hand-checked state", "[control]") {
  // s = ė + 1.2 e = (0.42, −0.14), ‖s‖ = 0.44271887, K̂ = 0.7
  // τ = −4 s − 0.7 s/‖s‖ = (−2.3440783, 0.78135944); K̂̇ = 5·0.44271887 − 0.07 = 2.1435944
  const auto out = evaluate("asmc", adaptive({0.7}));
  CHECK(out.tau[0] == Approx(-2.3440783086353596).epsilon(kRel));
  CHECK(out.tau[1] == Approx(0.7813594362117865).epsilon(kRel));
  CHECK(out.z_rate[0] == Approx(2.1435943621178657).epsilon(kRel));
}

TEST_CASE("ablf: log-BLF backstepping at a hand-checked state", "[control]") {
  // k̄ = sqrt((ḃ/b)² + 1e−3) = (sqrt(0.01+0.001), sqrt(0.04+0.001)) = (0.10488088, 0.20248457)
  // z = ė + (1.2 + k̄) e = (0.43048809, −0.18049691), ‖z‖ = 0.46679667, K̂ = 0.7
  // τ = −4 z − e/(b² − e²) − 0.7 z/‖z‖ = (−2.7841713, 1.9450386); K̂̇ = 5‖z‖ − 0.07 = 2.2639833
  const auto out = evaluate("ablf", adaptive({0.7}));
  CHECK(out.tau[0] == Approx(-2.784171317803863).epsilon(kRel));
  CHECK(out.tau[1] == Approx(1.9450385742116576).epsilon(kRel));
  CHECK(out.z_rate[0] == Approx(2.2639833444894513).epsilon(kRel));
}

TEST_CASE("pd_gravity: PD plus payload-free gravity", "[control]") {
  // Told nothing (its default), its model carries no payload, whatever the
  // run's: at q = 0, G₀ = g (m1 r1 + m2 l1 + m2 r2, m2 r2) = (19.62, 4.905).
  // τ = −100 e − 20 ė + G₀ = (−10 − 6 + 19.62, 20 − 2 + 4.905) = (3.62, 22.905)
  const auto out = evaluate("pd_gravity", Vector(0), with_model(PayloadKnowledge::none()));
  CHECK(out.tau[0] == Approx(3.62).epsilon(kRel));
  CHECK(out.tau[1] == Approx(22.905).epsilon(kRel));
  CHECK(out.z_rate.size() == 0);
}

TEST_CASE("computed_torque: its model with the payload it is told", "[control]") {
  // v = q̈_d − 20 ė − 100 e = (1 − 6 − 10, 0 − 2 + 20) = (−15, 18); q = 0, q̇ = 0, m_p = 0.5:
  // M = [[4.6679167, 1.8339583], [1.8339583, 0.8339583]], G = g (1.5 + 1.5, 1.0) = (29.43, 9.81)
  // τ = M v + G = (−7.5775, −2.688125)
  // Told 0.5 kg either way: the true schedule, which attaches it after t = 0
  // (so the law reads the payload at in.t = 1 s), or a nominal mass.
  const std::vector<PayloadEvent> schedule{{0.5, 2.0, 0.5}};
  for (const PayloadKnowledge& knows : {PayloadKnowledge::exact(schedule), PayloadKnowledge::nominal(0.5)}) {
    const auto out = evaluate("computed_torque", Vector(0), with_model(knows));
    CHECK(out.tau[0] == Approx(-7.5775).epsilon(kRel));
    CHECK(out.tau[1] == Approx(-2.688125).epsilon(kRel));
  }
}

TEST_CASE("asmc inside its boundary layer: the robust term is linear in s", "[control]") {
  // e = (0.01, −0.02), ė = (0.002, 0.01): s = ė + 1.2 e = (0.014, −0.014),
  // ‖s‖ = 0.014·√2 = 0.019798990 < ϖ = 0.05, so s/max(‖s‖, ϖ) = s/0.05.
  // τ = −4 s − 0.7 s/0.05 = −18 s = (−0.252, 0.252); K̂̇ = 5·0.019798990 − 0.07 = 0.028994949
  ControlData in = hand_state();
  in.q = V2(0.01, -0.02);
  in.qd = V2(0.002, 0.01);
  in.q_ref = V2(0.0, 0.0);
  in.qd_ref = V2(0.0, 0.0);
  const auto c = make_controller("asmc", {}, model_free());
  const auto out = elbench::test::evaluate(*c, in, adaptive({0.7}));
  REQUIRE(out.status == ControlStatus::ok);
  CHECK(out.tau[0] == Approx(-0.252).epsilon(kRel));
  CHECK(out.tau[1] == Approx(0.252).epsilon(kRel));
  CHECK(out.z_rate[0] == Approx(5 * 0.014 * std::sqrt(2.0) - 0.07).epsilon(kRel));
}

TEST_CASE("computed_torque with q̇ ≠ 0: Coriolis and friction in its model", "[control]") {
  // q = (0, π/2), q̇ = (1, 0.5), on the reference (e = ė = 0), q̈_d = (1, 0),
  // told 0.5 kg. With the paper's arm (m = l = 1, r = 0.5, cylinder links of
  // radius 0.05: I = (3·0.05² + 1)/12 = 0.083958333) and a = m2 r2 + m_p l2 = 1:
  // M11 = 2 I + 2.5 + 2 l1 a cos q2 = 2.6679167, M21 = I + 0.75 + l1 a cos q2 = 0.83395833;
  // h = −l1 a sin q2 = −1: C q̇ = (h q̇2 q̇1 + h (q̇1 + q̇2) q̇2, −h q̇1²) = (−1.25, 1);
  // G = g ((m1 r1 + (m2 + m_p) l1) cos q1 + a cos(q1+q2), a cos(q1+q2)) = (19.62, 0);
  // friction 0.1 q̇ = (0.1, 0.05). τ = M q̈_d + C q̇ + G + F = (21.137917, 1.8839583)
  ControlData in = hand_state();
  in.q = V2(0.0, M_PI / 2);
  in.qd = V2(1.0, 0.5);
  in.q_ref = in.q;
  in.qd_ref = in.qd;
  in.qdd_ref = V2(1.0, 0.0);
  in.b = V2(0.5, 0.5);
  const double inertia = (3 * 0.05 * 0.05 + 1.0) / 12;
  const auto c = make_controller("computed_torque", {}, with_model(PayloadKnowledge::nominal(0.5)));
  const auto out = elbench::test::evaluate(*c, in, Vector(0));
  REQUIRE(out.status == ControlStatus::ok);
  CHECK(out.tau[0] == Approx(2 * inertia + 2.5 - 1.25 + 19.62 + 0.1).epsilon(kRel));
  CHECK(out.tau[1] == Approx(inertia + 0.75 + 1.0 + 0.05).epsilon(kRel));
}

TEST_CASE("model-based laws assume the payload their knowledge says", "[control]") {
  // Two overlapping payloads: 0.5 kg on [2, 6) s and 1.0 kg on [4, 8) s.
  const std::vector<PayloadEvent> schedule{{2.0, 6.0, 0.5}, {4.0, 8.0, 1.0}};
  struct Case {
    const char* name;
    PayloadKnowledge knows;
    double (*payload)(double t);  // what the law's model must assume at t (kg)
  };
  const Case cases[] = {
      {"none", PayloadKnowledge::none(), [](double) { return 0.0; }},
      {"nominal 1.5 kg", PayloadKnowledge::nominal(1.5), [](double) { return 1.5; }},
      // The schedule by hand: attach times are inside, detach times outside.
      {"exact schedule", PayloadKnowledge::exact(schedule),
       [](double t) { return (2.0 <= t && t < 6.0 ? 0.5 : 0.0) + (4.0 <= t && t < 8.0 ? 1.0 : 0.0); }},
  };
  const TwoLinkArm plant;  // the same arm the laws' model is
  for (const Case& c : cases) {
    const ControllerContext ctx = with_model(c.knows);
    const auto pd = make_controller("pd_gravity", {}, ctx);
    const auto ct = make_controller("computed_torque", {}, ctx);
    for (double t : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 100.0}) {
      INFO(c.name << " at t = " << t << " s");
      ControlData in = hand_state();
      in.t = t;
      in.q = V2(0.4, -0.7);  // away from q = 0, so G and M depend on both angles
      in.qd = V2(0.2, -0.3);
      const double mp = c.payload(t);
      const Vector e = in.q - in.q_ref, ed = in.qd - in.qd_ref;
      // Defaults Kp = 100, Kd = 20.
      const Vector pd_expected = -100.0 * e - 20.0 * ed + elbench::test::gravity(plant, in.q, mp);
      const Vector v = in.qdd_ref - 20.0 * ed - 100.0 * e;
      const Vector ct_expected = elbench::test::inverse_dynamics(plant, in.q, in.qd, v, mp);
      // The same terms (of order 1e2 N·m) summed in another order: a few
      // ulps, ≈ 1e-13 N·m. 1e-12 N·m is far below what 0.1 kg more or less
      // changes (g·0.1 kg·l ≈ 1 N·m).
      CHECK((elbench::test::evaluate(*pd, in, Vector(0)).tau - pd_expected).cwiseAbs().maxCoeff() < 1e-12);
      CHECK((elbench::test::evaluate(*ct, in, Vector(0)).tau - ct_expected).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}

TEST_CASE("barrier laws report leaving their domain, never NaN", "[control]") {
  for (const char* type : {"proposed", "ablf"}) {
    const auto c = make_controller(type, {}, model_free());
    ControlData in = hand_state();
    const Vector z = c->z0();
    in.q_ref = V2(-0.5, 0.2);  // e1 = 0.5 = b1: on the boundary, ζ1 = 1/0
    CHECK(elbench::test::evaluate(*c, in, z).status == ControlStatus::outside_position_bound);
    in.q_ref = V2(-0.1, -0.7);  // e2 = 0.7 > b2
    CHECK(elbench::test::evaluate(*c, in, z).status == ControlStatus::outside_position_bound);
    in.q_ref = V2(-0.1, 0.499);  // just inside: finite, however large
    const ControlResult out = elbench::test::evaluate(*c, in, z);
    CHECK(out.status == ControlStatus::ok);
    CHECK(out.tau.allFinite());
  }
}

TEST_CASE("error bound follows paper eq. 2", "[control]") {
  const ErrorBound bound{V2(2.0, 3.0), V2(0.05, 0.05), V2(0.1, 0.5)};
  struct Values {
    Vector b = Vector(2), bd = Vector(2), bdd = Vector(2);  // rad, rad/s, rad/s²
  };
  const auto at = [&](double t) {
    Values out;
    bound.at(t, out.b, out.bd, out.bdd);
    return out;
  };
  const Values at0 = at(0.0);
  CHECK(at0.b[0] == Approx(2.0));
  CHECK(at0.b[1] == Approx(3.0));
  const Values at10 = at(10.0);
  // b1(10) = 1.95 e^{−1} + 0.05 = 0.71736491 + 0.05 = 0.76736491; ḃ1 = −0.1 · 1.95 e^{−1} = −0.071736491
  CHECK(at10.b[0] == Approx(0.7673649103).epsilon(1e-9));
  CHECK(at10.bd[0] == Approx(-0.07173649103).epsilon(1e-9));
  // ḃ is the derivative of b: central difference, truncation ≈ 1e-10 at h = 1e-4.
  const double h = 1e-4;
  CHECK((at(10 + h).b[1] - at(10 - h).b[1]) / (2 * h) == Approx(at10.bd[1]).epsilon(1e-7));
  // b̈ is the derivative of ḃ, the same way; b̈1(10) = 0.01 · 1.95 e^{−1} = 0.0071736491.
  CHECK(at10.bdd[0] == Approx(0.007173649103).epsilon(1e-9));
  CHECK((at(10 + h).bd[1] - at(10 - h).bd[1]) / (2 * h) == Approx(at10.bdd[1]).epsilon(1e-7));
}

TEST_CASE("gains: defaults, rules and unknown keys", "[control]") {
  CHECK_NOTHROW(make_controller("proposed", {{"eta", numbers({0.5})}}, model_free()));
  CHECK_NOTHROW(make_controller("proposed", {{"eta", numbers({0.1, 0.2, 0.3, 0.4, 0.5})}}, model_free()));
  const auto key_of = [&](const std::string& type, const ParameterValues& g) {
    try {
      make_controller(type, g, model_free());
    } catch (const ParameterError& e) {
      return e.key() + ": " + e.what();
    }
    return std::string("accepted");
  };
  CHECK(key_of("proposed", {{"eta", numbers({-1})}}) == "eta: must be > 0, got -1");
  CHECK(key_of("proposed", {{"eta", numbers({0.1, 0.2})}}) ==
        "eta: must be a list of 5 numbers or one number, got 2");
  CHECK(key_of("proposed", {{"Phi", numbers({1, -2})}}) == "Phi.1: must be > 0, got -2");
  CHECK(key_of("asmc", {{"Lambda", numbers({4, 4})}}).rfind("Lambda: unknown key; valid keys: K, K0,", 0) == 0);
  // The registry is open: the message lists the library's five, in the
  // study's order, then whatever else this binary registered.
  const std::string names = controller_types().names();
  CHECK(names.rfind("proposed, ablf, asmc, pd_gravity, computed_torque", 0) == 0);
  CHECK(key_of("lqr", {}) == "type: unknown controller type 'lqr'; valid types: " + names);
}

TEST_CASE("a single number for a per-joint gain is that number on every joint, and the reader records its defaults",
          "[controller]") {
  elbench::ParameterReader one({{"Kp", elbench::test::numbers({250.0})}});
  CHECK(one.per_joint("Kp", 3, 100.0, elbench::Rule::positive) == elbench::Vector::Constant(3, 250.0));
  elbench::ParameterReader list({{"Kp", elbench::test::numbers({1.0, 2.0, 3.0})}});
  CHECK(list.per_joint("Kp", 3, 100.0, elbench::Rule::positive) == elbench::Vector{{1.0, 2.0, 3.0}});
  elbench::ParameterReader wrong({{"Kp", elbench::test::numbers({1.0, 2.0})}});
  CHECK_THROWS_WITH(wrong.per_joint("Kp", 3, 100.0, elbench::Rule::positive),
                    "must be a list of 3 numbers or one number, got 2");
  // What `elbench gains` lists: every key pd_gravity reads, with its default.
  elbench::ParameterReader none;
  ControllerContext ctx;
  ctx.dofs = 2;
  ctx.model = std::make_shared<elbench::model::TwoLinkArm>();
  (void)controller_types().find("pd_gravity")->make(none, ctx);
  REQUIRE(none.asked().size() == 2);
  CHECK(none.asked()[0].key == "Kp");
  CHECK(none.asked()[0].fallback == "100 per joint");
  CHECK(none.asked()[1].key == "Kd");
}
