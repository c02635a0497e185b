// cbf_qp against facts that do not come from its QP: with a box it never
// meets it is cbf (whose clip solves the separable QP exactly); with a box
// that binds, no torque it commands leaves the box, on every shipped arm and
// over a whole run; where the box leaves the barriers room, the slack stays 0;
// the slack it reports is how far its u is outside the barriers' window.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include "../sim_support.hpp"
#include "arm_cases.hpp"
#include "elbench/control/cbf.hpp"
#include "elbench/metrics/tracking_metrics.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/simulate.hpp"

using namespace elbench;

using test::config;
using test::states_around_reference;

TEST_CASE("cbf_qp with a box it never meets is cbf", "[control][cbf_qp]") {
  for (const char* file : {"pick_place.yaml", "three_link_pick_place.yaml", "puma560_pick_place.yaml", "fr3_pick_place.yaml"}) {
    DYNAMIC_SECTION(file) {
      const auto s = scenario::load_scenario(config(file), {"controllers=[{type: cbf}, {type: cbf_qp, tau_max: 1e6}]"});
      const auto& cbf = *s.controllers[0].law;
      const auto& qp = *s.controllers[1].law;
      for (const auto& in : states_around_reference(s, 200, 1)) {
        const auto a = test::evaluate(cbf, in, cbf.z0()), b = test::evaluate(qp, in, qp.z0());
        REQUIRE(b.status == control::ControlStatus::ok);
        // Both are M̂ u + ĥ with the same u to rounding: the dual method's
        // u is exact when no torque row is active (1e-9 N·m on torques of
        // up to ~1e3 N·m at these states).
        CHECK((a.tau - b.tau).cwiseAbs().maxCoeff() < 1e-9 * (1.0 + a.tau.cwiseAbs().maxCoeff()));
      }
    }
  }
}

TEST_CASE("cbf_qp never commands a torque outside its box, on every shipped arm", "[control][cbf_qp]") {
  // Boxes well under what cbf commands at these states, so they bind.
  for (const auto& [file, box] : test::kBindingBoxes) {
    DYNAMIC_SECTION(file) {
      const auto s = scenario::load_scenario(config(file), {"controllers=[{type: cbf}, {type: cbf_qp, tau_max: " + box + "}]"});
      const auto& cbf = *s.controllers[0].law;
      const auto& qp = *s.controllers[1].law;
      const auto limit = scenario::load_scenario(config(file), {"plant.torque_limit=" + box}).problem.torque_limit;
      REQUIRE(limit);
      int binding = 0;
      for (const auto& in : states_around_reference(s, 300, 2)) {
        const auto free = test::evaluate(cbf, in, cbf.z0());
        const auto r = test::evaluate(qp, in, qp.z0());
        REQUIRE(r.status == control::ControlStatus::ok);
        CHECK((r.tau.cwiseAbs() - *limit).maxCoeff() <= 1e-9);
        if ((free.tau.cwiseAbs() - *limit).maxCoeff() > 0.0) ++binding;
      }
      CHECK(binding > 30);  // the box mattered: cbf leaves it at a tenth of these states at least
    }
  }
}

TEST_CASE("cbf_qp holds its box over a run, and meets it", "[control][cbf_qp][sim]") {
  // pick_place has no actuator limit, so the applied torque is the command.
  const auto s = scenario::load_scenario(config("pick_place.yaml"),
                                         {"controllers=[{type: cbf_qp, tau_max: [15, 8]}]", "simulation.duration=40",
                                          "metrics.window=[0,40]"});
  test::Recorder rec;
  const auto r = sim::simulate(*s.plant, *s.controllers.front().law, s.problem, s.simulation, rec);
  CHECK(r.end.reason == sim::EndReason::completed);
  double peak1 = 0.0, peak2 = 0.0;
  for (const auto& sample : rec.samples) {
    peak1 = std::max(peak1, std::abs(sample.tau[0]));
    peak2 = std::max(peak2, std::abs(sample.tau[1]));
  }
  CHECK(peak1 <= 15.0 + 1e-9);
  CHECK(peak2 <= 8.0 + 1e-9);
  CHECK(peak2 > 8.0 - 1e-6);  // and it binds: the test is not one of a box never met
}

TEST_CASE("cbf_qp without a box of its own takes the plant's, and refuses a plant with none", "[control][cbf_qp]") {
  // The FR3's scenario takes its URDF's effort limits (87 N·m, 12 N·m at the wrist).
  const auto fr3 = scenario::load_scenario(
      config("fr3_pick_place.yaml"),
      {"controllers=[{type: cbf_qp}, {type: cbf_qp, name: given, tau_max: [87, 87, 87, 87, 12, 12, 12]}]"});
  const auto& by_default = *fr3.controllers[0].law;
  const auto& given = *fr3.controllers[1].law;
  for (const auto& in : states_around_reference(fr3, 50, 3)) {
    CHECK(test::evaluate(by_default, in, by_default.z0()).tau == test::evaluate(given, in, given.z0()).tau);
  }
  try {
    (void)scenario::load_scenario(config("three_link_pick_place.yaml"), {"controllers=[{type: cbf_qp}]"});
    FAIL("a plant without limits was accepted");
  } catch (const std::exception& e) {
    CHECK_THAT(e.what(), Catch::Contains("tau_max: has no default on this plant"));
  }
}

TEST_CASE("cbf_qp's reported slack is how far its u lies outside the barriers' window", "[control][cbf_qp]") {
  // The relaxed QP's optimal δᵢ is max(0, lᵢ − uᵢ, uᵢ − rᵢ): recomputed here
  // from the torque (u = M̂⁻¹(τ − ĥ), the payload-free model) and cbf's window.
  for (const auto& [file, box] : test::kBindingBoxes) {
    DYNAMIC_SECTION(file) {
      const auto s = scenario::load_scenario(config(file), {"controllers=[{type: cbf_qp, tau_max: " + box + "}]"});
      const auto& law = *s.controllers[0].law;
      CHECK(law.relaxation_unit() == "rad/s²");
      const int n = s.dofs();
      ParameterReader reader;  // cbf's defaults, which cbf_qp's entry keeps
      const control::CbfGains gains(reader, n);
      const Vector kp = gains.kp, kd = gains.kd;
      int relaxed = 0;
      for (const auto& in : states_around_reference(s, 300, 5)) {
        Vector tau(n), z_rate(0);
        double slack = -1.0;
        REQUIRE(law.evaluate_relaxed(in.view(), law.z0(), tau, z_rate, slack) == control::ControlStatus::ok);
        Matrix m(n, n);
        s.plant->mass_matrix(in.q, 0.0, m);
        Vector bias(n);
        const Vector rest = Vector::Zero(n);
        s.plant->inverse_dynamics(in.q, in.qd, rest, 0.0, bias);
        const Vector u = m.llt().solve(tau - bias);
        LocalVec<Eigen::Dynamic> nominal(n), lower(n), upper(n);
        control::cbf_window<Eigen::Dynamic>(gains, kp, kd, in.view(), nominal, lower, upper);
        double outside = 0.0;
        for (int i = 0; i < n; ++i) outside = std::max({outside, lower[i] - u[i], u[i] - upper[i]});
        // u back from τ carries M̂'s conditioning: 1e-6 of the window's size.
        CHECK(std::abs(slack - outside) <= 1e-6 * (1.0 + lower.cwiseAbs().maxCoeff() + upper.cwiseAbs().maxCoeff()));
        if (slack > metrics::kRelaxed) ++relaxed;
      }
      CHECK(relaxed > 0);  // the boxes leave the barriers no room somewhere: the check is not vacuous
    }
  }
}
