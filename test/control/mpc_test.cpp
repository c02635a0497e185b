// mpc against facts that do not come from its QP: with a bound and a box it
// never meets, its torque is the unconstrained plan's, solved here from the
// formulation's own definitions by Eigen; with a box that binds no torque
// leaves it; in a continuous scenario it holds its torque over its period.
#include <Eigen/QR>
#include <catch2/catch.hpp>
#include <random>

#include "../sim_support.hpp"
#include "arm_cases.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/simulate.hpp"

using namespace elbench;

using test::config;

namespace {

/// The plan without constraints, built from docs/controllers.md's
/// definitions: per joint, e_k = e0 + kΔ ė0 + Σ_{j<k} (k − j − ½)Δ² w_j,
/// ė_k = ė0 + Δ Σ_{j<k} w_j, cost Σ_k Q e_k² + Qd ė_k² + R w_{k−1}²: a
/// least-squares problem in w, solved by QR. Returns w_0 per joint.
Vector unconstrained_first_step(const Vector& e0, const Vector& ed0, int horizon, double step, double q, double qd,
                                double r) {
  const int n = static_cast<int>(e0.size());
  Vector first(n);
  for (int i = 0; i < n; ++i) {
    // Stacked residuals: √Q e_k, √Qd ė_k (k = 1…N), √R w_j.
    Matrix a = Matrix::Zero(3 * horizon, horizon);
    Vector y = Vector::Zero(3 * horizon);
    for (int k = 1; k <= horizon; ++k) {
      for (int j = 0; j < k; ++j) {
        a(k - 1, j) = std::sqrt(q) * (k - j - 0.5) * step * step;
        a(horizon + k - 1, j) = std::sqrt(qd) * step;
      }
      y[k - 1] = -std::sqrt(q) * (e0[i] + k * step * ed0[i]);
      y[horizon + k - 1] = -std::sqrt(qd) * ed0[i];
    }
    a.bottomRows(horizon) = std::sqrt(r) * Matrix::Identity(horizon, horizon);
    first[i] = a.colPivHouseholderQr().solve(y)[0];
  }
  return first;
}

}  // namespace

TEST_CASE("mpc without active constraints applies the unconstrained plan's first step", "[control][mpc]") {
  std::mt19937 rng(31);
  for (const char* file : {"pick_place.yaml", "three_link_pick_place.yaml", "fr3_pick_place.yaml"}) {
    DYNAMIC_SECTION(file) {
      const auto s = scenario::load_scenario(
          config(file), {"controllers=[{type: mpc, tau_max: 1e6, N: 8, step: 0.015, Q: 2e4, Qd: 300, R: 2}]"});
      const auto& law = *s.controllers.front().law;
      const int n = s.dofs();
      for (int k = 0; k < 50; ++k) {
        test::ControlData in;
        in.t = 5.0;
        in.q_ref = test::uniform(rng, n, -1, 1), in.qd_ref = test::uniform(rng, n, -1, 1);
        in.qdd_ref = test::uniform(rng, n, -2, 2);
        in.q = in.q_ref + test::uniform(rng, n, -0.05, 0.05), in.qd = in.qd_ref + test::uniform(rng, n, -0.2, 0.2);
        in.b = Vector::Constant(n, 10.0), in.bd = in.bdd = Vector::Zero(n);  // a bound no plan meets
        const auto r = test::evaluate(law, in, law.z0());
        REQUIRE(r.status == control::ControlStatus::ok);
        const Vector w0 = unconstrained_first_step(in.q - in.q_ref, in.qd - in.qd_ref, 8, 0.015, 2e4, 300, 2);
        const Vector accel = in.qdd_ref + w0;
        const Vector expected = test::inverse_dynamics(*s.plant, in.q, in.qd, accel, 0.0);  // its model: payload-free
        // Two solutions of one strictly convex QP (condition ~1e6): 1e-8 relative.
        CHECK((r.tau - expected).cwiseAbs().maxCoeff() <= 1e-8 * (1.0 + expected.cwiseAbs().maxCoeff()));
      }
    }
  }
}

TEST_CASE("mpc never commands a torque outside its box, and the bound rows act", "[control][mpc]") {
  for (const auto& [file, box] : test::kBindingBoxes) {
    DYNAMIC_SECTION(file) {
      const auto s = scenario::load_scenario(config(file), {"controllers=[{type: mpc, tau_max: " + box + "}]"});
      const auto limit = scenario::load_scenario(config(file), {"plant.torque_limit=" + box}).problem.torque_limit;
      const auto& law = *s.controllers.front().law;
      int at_box = 0;
      for (const auto& in : test::states_around_reference(s, 200, 37, 3.0)) {
        const auto r = test::evaluate(law, in, law.z0());
        REQUIRE(r.status == control::ControlStatus::ok);
        CHECK((r.tau.cwiseAbs() - *limit).maxCoeff() <= 1e-9);
        if ((r.tau.cwiseAbs() - *limit).maxCoeff() > -1e-6) ++at_box;
      }
      CHECK(at_box > 20);  // the box binds: not a test of a box never met
    }
  }
}

TEST_CASE("mpc holds its torque over its own period in a continuous scenario", "[control][mpc][sim]") {
  const auto s = scenario::load_scenario(config("pick_place.yaml"),
                                         {"controllers=[{type: mpc, tau_max: [40, 30], period: 0.01}]",
                                          "simulation.duration=2", "metrics.window=[0,2]",
                                          "disturbance.amplitude=[0,0]"});  // the applied torque is then the command
  REQUIRE(s.simulation.control == sim::ControlMode::continuous);
  test::Recorder rec;
  const auto r = sim::simulate(*s.plant, *s.controllers.front().law, s.problem, s.simulation, rec);
  CHECK(r.end.reason == sim::EndReason::completed);
  REQUIRE(rec.samples.size() > 1000);  // 1 kHz log, ten samples per period
  int changes = 0;
  for (std::size_t k = 1; k < rec.samples.size(); ++k) {
    const auto& a = rec.samples[k - 1];
    const auto& b = rec.samples[k];
    // A tick's sample is logged before that tick's new torque: periods are (k T, (k+1) T].
    const bool same_period = std::ceil(a.t / 0.01 - 1e-9) == std::ceil(b.t / 0.01 - 1e-9) || a.t == 0.0;
    if (same_period) {
      CHECK(a.tau == b.tau);
    } else if (a.tau != b.tau) {
      ++changes;
    }
  }
  CHECK(changes > 150);  // and it does change at the ticks (200 of them)
}

TEST_CASE("mpc's gains are checked", "[control][mpc]") {
  const auto refused = [](const std::string& entry) {
    try {
      (void)scenario::load_scenario(config("pick_place.yaml"), {"controllers=[" + entry + "]"});
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused("{type: mpc, tau_max: 40, N: 2.5}"), Catch::Contains("N: must be a whole number of steps"));
  CHECK_THAT(refused("{type: mpc, tau_max: 40, N: 80}"), Catch::Contains("from 1 to 50"));
  CHECK_THAT(refused("{type: mpc}"), Catch::Contains("tau_max: has no default on this plant"));
  CHECK_THAT(refused("{type: mpc, tau_max: 40, step: -1}"), Catch::Contains("step"));
}
