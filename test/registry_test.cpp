// Code outside the library extends it through the registries alone: a test
// plant, a test controller and a test integration scheme are registered
// here, and a scenario that names them runs through the unchanged loader,
// study and simulator.
#include <catch2/catch.hpp>

#include "elbench/control/controller_types.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/sim/scheme.hpp"
#include "elbench/study/run_study.hpp"
#include "planar_chain_plant.hpp"

using namespace elbench;

namespace {

/// "planar_chain": n links of equal cylinders, n = `links`.
model::PlantType planar_chain_type() {
  return {"planar_chain", "test: a planar n-link chain by Jacobians", [](ParameterReader& r) {
            const int n = static_cast<int>(r.scalar("links", 4, Rule::positive));
            const auto each = [&](const char* key, double v) {
              return r.list(key, std::vector<double>(static_cast<std::size_t>(n), v), Rule::positive);
            };
            const std::vector<double> length = each("length", 0.5);
            std::vector<double> com(length.size());
            for (std::size_t i = 0; i < com.size(); ++i) com[i] = length[i] / 2;
            return std::make_shared<test::PlanarChain>(each("mass", 1.0), length, com, 0.03, 9.81,
                                                       std::vector<double>(static_cast<std::size_t>(n), 0.1));
          }};
}

/// "pd_test": τ = −Kp e − Kd ė, a user's law written for any n.
class PdTest final : public control::Controller {
 public:
  PdTest(int n, double kp, double kd) : n_(n), kp_(kp), kd_(kd) {}
  std::string type() const override { return "pd_test"; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    return std::nullopt;
  }
  control::ControlStatus evaluate(const control::ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    for (int i = 0; i < n_; ++i) tau[i] = -kp_ * (in.q[i] - in.q_ref[i]) - kd_ * (in.qd[i] - in.qd_ref[i]);
    return control::ControlStatus::ok;
  }

 private:
  int n_;
  double kp_, kd_;
};

/// "euler_test": explicit Euler at dt, its steps' states joined by lines.
class EulerTest final : public sim::Scheme {
 public:
  explicit EulerTest(double dt) : dt_(dt) {}
  std::optional<sim::Stop> advance(sim::OdeSystem& sys, double& t, sim::OdeSystem::State& x, double t_end,
                                   sim::StepSink& sink, sim::RunResult& counters) override {
    dxdt_.resize(x.size());
    x_new_.resize(x.size());
    while (t < t_end) {
      const double h = std::min(dt_, t_end - t);
      sys.clear_failure();
      sys(x, dxdt_, t);
      if (sys.failure() != sim::StageFailure::none) return sim::Stop{sys.failure(), t};
      for (std::size_t i = 0; i < x.size(); ++i) x_new_[i] = x[i] + h * dxdt_[i];
      const double t_new = t_end - t <= dt_ ? t_end : t + h;
      ++counters.accepted_steps;
      sink.accepted(t, t_new, Line{x, t, x_new_, t_new});
      x.swap(x_new_);
      t = t_new;
    }
    return std::nullopt;
  }

 private:
  class Line final : public sim::StepInterpolant {
   public:
    Line(const sim::OdeSystem::State& a, double ta, const sim::OdeSystem::State& b, double tb)
        : a_(a), b_(b), ta_(ta), tb_(tb) {}
    void at(double t, sim::OdeSystem::State& x) const override {
      const double w = (t - ta_) / (tb_ - ta_);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = (1 - w) * a_[i] + w * b_[i];
    }
    int interior_points() const override { return 0; }
    const sim::OdeSystem::State& end() const override { return b_; }

   private:
    const sim::OdeSystem::State &a_, &b_;
    double ta_, tb_;
  };

  double dt_;
  sim::OdeSystem::State dxdt_, x_new_;
};

void register_test_parts() {
  static const bool once = [] {
    model::plant_types().add(planar_chain_type());
    control::controller_types().add({"pd_test", "test: PD for any n", false, control::PayloadKnowledge::Kind::none,
                                     [](ParameterReader& g, const control::ControllerContext& ctx) {
                                       const double kp = g.scalar("Kp", 50, Rule::positive);
                                       return std::make_unique<PdTest>(ctx.dofs, kp, g.scalar("Kd", 10, Rule::positive));
                                     }});
    sim::scheme_types().add({"euler_test", "test: explicit Euler", [](const sim::SimulationOptions& o) {
                               return std::unique_ptr<sim::Scheme>(std::make_unique<EulerTest>(o.dt));
                             }, nullptr});
    return true;
  }();
  (void)once;
}

const char* const kScenario = R"(
name: outside
plant: {model: planar_chain, links: 4}
initial: {q_deg: [10, 0, 0, 0]}
reference: {start_deg: [0, 0, 0, 0], moves: [{at: 0.5, duration: 1, to_deg: [20, -10, 5, 5]}]}
payloads: [{attach: 1, detach: 2, mass: 0.3}]
bounds: {rho0_deg: 45, rho_ss_deg: 10, omega: 0.5}
simulation: {duration: 2, integrator: euler_test, dt: 1.0e-3}
controllers:
  - {type: pd_test, Kp: 80}
  - {type: proposed}
  - {type: computed_torque, model_payload: 0.3}
)";

}  // namespace

TEST_CASE("a plant, a controller and a scheme registered from outside run a study", "[registry]") {
  register_test_parts();
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "outside.yaml");
  REQUIRE(s.dofs() == 4);
  const auto runs = study::run_study(s, {});
  REQUIRE(runs.size() == 3);
  for (const auto& r : runs) CHECK(r.metrics[metrics::rms_e].size() == 4);
  // The user's PD (no gravity model) and the library's computed torque both
  // finish on the user's plant with the user's scheme; the log grid is
  // complete (0..2 s at 1 kHz).
  for (const std::size_t i : {0u, 2u}) {
    INFO(runs[i].name);
    CHECK(runs[i].result.end.reason == sim::EndReason::completed);
    CHECK(runs[i].metrics.window_samples == 2001);
  }
  // Computed torque, told a nominal 0.3 kg (present on [1, 2) s only),
  // tracks far better than PD without gravity.
  CHECK(runs[2].metrics[metrics::rms_e].maxCoeff() < 0.5 * runs[0].metrics[metrics::rms_e].maxCoeff());
  // The barrier law is stiff: explicit Euler at 1e-3 s lets it leave its
  // domain, a result (its end and time), not a crash: the Euler step lands
  // the true state outside, where the law is undefined; with dopri5 on the
  // same user plant it keeps every joint inside the bound.
  CHECK(runs[1].result.end.reason == sim::EndReason::law_domain_exit);
  CHECK_FALSE(runs[1].result.constraint.kept);
  CHECK(runs[1].result.constraint.violated_at <= runs[1].result.end.t);
  const scenario::Scenario adaptive = scenario::parse_scenario(kScenario, "outside.yaml", {"simulation.integrator=dopri5"});
  const auto proposed = study::run_controller(adaptive, adaptive.controllers[1]);
  CHECK(proposed.result.end.reason == sim::EndReason::completed);
  CHECK(proposed.metrics[metrics::max_bound_ratio].maxCoeff() < 1.0);
}

TEST_CASE("registered names are checked like the library's own", "[registry]") {
  register_test_parts();
  CHECK_THROWS_AS(model::plant_types().add(planar_chain_type()), std::invalid_argument);  // taken
  try {
    scenario::parse_scenario("plant: {model: planar_chain, links: 2, mas: [1, 1]}\ncontrollers: [{type: pd_test}]\n",
                             "typo.yaml");
    FAIL("accepted an unknown plant key");
  } catch (const scenario::ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("typo.yaml:1:40: plant.mas: unknown key; valid keys: length, links"));
  }
}
