// slotine_li and the regressors it needs, against facts that do not come
// from the regressor: Y θ equals M a + C(q, q̇) v + G + F_v v built from the
// plant's own functions; the law's Lyapunov function decreases at the rate
// its proof gives, −sᵀ(Kd + F_v)s, with Ṁ by central differences.
#include <catch2/catch.hpp>
#include <random>

#include "../test_support.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/model/regressor.hpp"
#include "elbench/model/three_link_arm.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/simulate.hpp"

using namespace elbench;

namespace {

/// M a + C(q, q̇) v + G + F_v v from the plant's kernel (no Coulomb friction
/// on these plants: F(v) = F_v v).
Vector dynamics_of(const model::Plant& p, const Vector& q, const Vector& qd, const Vector& v, const Vector& a,
                   double payload) {
  return test::mass_matrix(p, q, payload) * a + test::coriolis_matrix(p, q, qd, payload) * v +
         test::gravity(p, q, payload) + test::friction(p, v);
}

/// Every shipped arm (the closed forms, an asymmetric two-link arm, and the
/// URDF ones with their scenarios' armature and damping), none with Coulomb
/// friction, so F(v) = F_v v.
std::vector<std::shared_ptr<const model::Plant>> arms() {
  model::TwoLinkParameters asymmetric = test::asymmetric();
  std::vector<std::shared_ptr<const model::Plant>> out{std::make_shared<model::TwoLinkArm>(),
                                                       std::make_shared<model::TwoLinkArm>(asymmetric),
                                                       std::make_shared<model::ThreeLinkArm>()};
  const std::string src = ELBENCH_SOURCE_DIR;
  for (const std::string& file : {src + "/configs/puma560_pick_place.yaml", src + "/configs/fr3_pick_place.yaml",
                                  src + "/configs/pick_place.yaml", src + "/test/data/synthetic_7dof.yaml"}) {
    const std::vector<std::string> sets = file.find("/pick_place.yaml") != std::string::npos
                                              ? std::vector<std::string>{"plant={model: urdf, file: ../models/two_link.urdf, tip: tool}"}
                                              : std::vector<std::string>{};
    out.push_back(scenario::load_scenario(file, sets).plant);
  }
  return out;
}

}  // namespace

TEST_CASE("regressor: Y(q, q̇, v, a) θ = M a + C(q, q̇) v + G + F_v v on every shipped arm", "[model][regressor]") {
  std::mt19937 rng(17);
  for (const auto& plant : arms()) {
    INFO(plant->type() << ", " << plant->dofs() << " joints");
    const model::Regressor* r = plant->regressor();
    REQUIRE(r);
    const int n = plant->dofs(), p = r->parameters();
    CHECK(static_cast<int>(r->parameter_names().size()) == p);
    for (const double payload : {0.0, 1.3}) {
      const Vector theta = r->parameters_at(payload);
      for (int k = 0; k < 100; ++k) {
        const Vector q = test::uniform(rng, n, -3.1, 3.1), qd = test::uniform(rng, n, -4, 4);
        const Vector v = test::uniform(rng, n, -4, 4), a = test::uniform(rng, n, -20, 20);
        Matrix y(n, p);
        r->regressor(q, qd, v, a, y);
        const Vector expected = dynamics_of(*plant, q, qd, v, a, payload);
        // Rounding of the recursive passes (the polarisation subtracts two
        // biases of ~|q̇ ± v|² size): 1e-10 relative to the largest term.
        CHECK((y * theta - expected).cwiseAbs().maxCoeff() <= 1e-10 * (1.0 + expected.cwiseAbs().maxCoeff()));
      }
    }
  }
}

TEST_CASE("regressor: the as_printed two-link arm gets the consistent equations' regressor and θ", "[model][regressor]") {
  model::TwoLinkParameters printed;
  printed.variant = model::Variant::as_printed;
  const model::TwoLinkArm a, b(printed);
  CHECK(a.regressor()->parameters_at(0.0) == b.regressor()->parameters_at(0.0));
  CHECK(a.regressor()->parameters_at(1.5) == b.regressor()->parameters_at(1.5));
}

TEST_CASE("slotine_li: V = ½sᵀMs + ½θ̃ᵀΓ⁻¹θ̃ decreases at −sᵀ(Kd + F_v)s on the exact structure", "[control][slotine_li]") {
  std::mt19937 rng(23);
  for (const auto& plant : arms()) {
    INFO(plant->type() << ", " << plant->dofs() << " joints");
    const int n = plant->dofs();
    control::ControllerContext ctx;
    ctx.dofs = n;
    ctx.model = plant;
    const double payload = 0.7;  // unknown to the law: θ̂(0) is the payload-free θ
    ParameterValues gains;
    gains["gamma"] = test::numbers({2.0});
    const auto law = control::make_controller("slotine_li", gains, ctx);
    const Vector theta_true = plant->regressor()->parameters_at(payload);
    const Vector lambda = Vector::Constant(n, 5.0), kd = Vector::Constant(n, 20.0);
    const Vector ones = Vector::Ones(n);
    const Vector viscous = test::friction(*plant, ones);
    for (int k = 0; k < 50; ++k) {
      test::ControlData in;
      in.t = 1.0;
      in.q = test::uniform(rng, n, -2, 2), in.qd = test::uniform(rng, n, -2, 2);
      in.q_ref = test::uniform(rng, n, -2, 2), in.qd_ref = test::uniform(rng, n, -2, 2);
      in.qdd_ref = test::uniform(rng, n, -5, 5);
      in.b = in.bd = in.bdd = Vector::Ones(n);
      const Vector theta_hat = law->z0() + test::uniform(rng, law->adaptive_size(), -0.3, 0.3);
      const auto r = test::evaluate(*law, in, theta_hat);
      REQUIRE(r.status == control::ControlStatus::ok);
      // The arm under τ, d = 0: q̈ from the plant; ṡ = ë + Λė.
      const Vector qdd = test::forward_dynamics(*plant, in.q, in.qd, r.tau, payload);
      const Vector e = in.q - in.q_ref, ed = in.qd - in.qd_ref;
      const Vector s = ed + lambda.cwiseProduct(e);
      const Vector s_rate = qdd - in.qdd_ref + lambda.cwiseProduct(ed);
      // Ṁ = dM/dt along q̇ by central differences (step 1e-6 s: error ~1e-12 against terms of ~1).
      const double h = 1e-6;
      const Vector ahead = in.q + h * in.qd, behind = in.q - h * in.qd;
      const Matrix m_dot =
          (test::mass_matrix(*plant, ahead, payload) - test::mass_matrix(*plant, behind, payload)) / (2.0 * h);
      const Matrix m = test::mass_matrix(*plant, in.q, payload);
      const Vector theta_error = theta_hat - theta_true;
      const double v_dot = s.dot(m * s_rate) + 0.5 * s.dot(m_dot * s) + theta_error.dot(r.z_rate / 2.0);
      const double expected = -s.dot((kd + viscous).cwiseProduct(s));
      // Terms of ~1e2–1e3; the difference quotient's error ~1e-8 of them.
      CHECK(v_dot == Approx(expected).epsilon(1e-6).margin(1e-6));
    }
  }
}

TEST_CASE("slotine_li runs on the shipped scenarios, θ̂ in its adaptive state", "[control][slotine_li]") {
  const std::string configs = std::string(ELBENCH_SOURCE_DIR) + "/configs/";
  for (const char* file : {"pick_place.yaml", "three_link_pick_place.yaml", "puma560_pick_place.yaml", "fr3_pick_place.yaml"}) {
    DYNAMIC_SECTION(file) {
      const auto s = scenario::load_scenario(configs + file, {"controllers=[{type: slotine_li}]", "simulation.duration=2",
                                                              "metrics.window=[0,2]"});
      const auto& law = *s.controllers.front().law;
      CHECK(law.adaptive_size() == s.plant->regressor()->parameters());
      CHECK(law.z0() == s.plant->regressor()->parameters_at(0.0));  // payload-free by default
      struct Last final : sim::SampleObserver {
        Vector z;
        void on_sample(const sim::Sample& x) override { z = x.z; }
      } last;
      const auto r = sim::simulate(*s.plant, law, s.problem, s.simulation, last);
      CHECK(r.end.reason == sim::EndReason::completed);
      REQUIRE(last.z.size() == law.adaptive_size());
      CHECK(last.z != law.z0());  // it adapted
      CHECK(last.z.allFinite());
    }
  }
}
