// The two verdicts of a run on constructed cases whose answers are known in
// closed form: unit masses without gravity (q̈ = τ), pushed by a constant
// torque through a constant bound. Each end reason, and the true crossing
// located between two control ticks.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "elbench/sim/simulate.hpp"
#include "library_parts.hpp"
#include "sim_support.hpp"
#include "test_support.hpp"

using namespace elbench;
using test::Recorder;
using test::V2;

namespace {

/// n unit inertias, no gravity, no friction: q̈ = τ, so a constant torque
/// gives q(t) = q0 + v0 t + τ t²/2 exactly.
class UnitMasses final : public model::Plant {
 public:
  explicit UnitMasses(int n) : Plant(std::vector<std::string>(static_cast<std::size_t>(n), "unit")) {}
  std::string type() const override { return "unit_masses"; }
  void mass_matrix(ConstVecRef, double, MatRef m) const override { m.setIdentity(); }
  void coriolis_matrix(ConstVecRef, ConstVecRef, double, MatRef c) const override { c.setZero(); }
  void gravity(ConstVecRef, double, VecRef g) const override { g.setZero(); }
  void friction(ConstVecRef, VecRef f) const override { f.setZero(); }
  double potential_energy(ConstVecRef, double) const override { return 0.0; }
  void forward_dynamics(ConstVecRef, ConstVecRef, ConstVecRef tau, double, VecRef qdd) const override { qdd = tau; }
};

/// A constant torque whose law is defined only while every |e_i| < share·b_i
/// (share 1: a barrier law's domain; below 1: a law that gives up inside the
/// bound), and optionally infeasible at t = 0.
class PushLaw final : public control::Controller {
 public:
  PushLaw(Vector tau, double share, bool infeasible = false)
      : tau_(std::move(tau)), share_(share), infeasible_(infeasible) {}
  std::string type() const override { return "push"; }
  int dofs() const override { return static_cast<int>(tau_.size()); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    if (infeasible_) return control::Infeasibility{0, "constructed to refuse"};
    return std::nullopt;
  }
  control::ControlStatus evaluate(const control::ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    for (Eigen::Index i = 0; i < in.q.size(); ++i) {
      if (std::abs(in.q[i] - in.q_ref[i]) >= share_ * in.b[i]) return control::ControlStatus::outside_position_bound;
    }
    tau = tau_;
    return control::ControlStatus::ok;
  }

 private:
  Vector tau_;
  double share_;
  bool infeasible_;
};

/// Two joints at rest at 0 tracking 0 under a constant bound of 0.1 rad;
/// joint 2 starts at v0 rad/s.
sim::Problem moving(double v0) {
  sim::Problem p = test::wide_problem(Vector::Zero(2));
  p.initial.qd = V2(0.0, v0);
  p.bound = {Vector::Constant(2, 0.1), Vector::Constant(2, 0.1), Vector::Zero(2)};
  return p;
}

sim::SimulationOptions options(const std::string& integrator, sim::ControlMode control, double rate = 3.0) {
  sim::SimulationOptions o;
  o.duration = 1.0;
  o.integrator = integrator;
  o.control = control;
  o.control_rate = rate;  // ticks at 0, 1/3, 2/3 s: the crossings below fall between them
  o.log_rate = 3.0;  // the log grid on the ticks: neither sees a crossing at 0.5 s
  o.window_start = 0.0;
  o.window_end = 1.0;
  return o;
}

// The promise of the verdict: a crossing located to 1e-9 s (the monitor
// brackets it to 1e-10 s; the rest is round-off of t near 1).
constexpr double kCrossing = 1e-9;

}  // namespace

TEST_CASE("a crossing between control ticks is found at the true time, on the true state", "[sim][verdict]") {
  // q2 = 0.2 t crosses b = 0.1 at t = 0.5 s, halfway between the ticks at
  // 1/3 and 2/3 s. The law ignores its bound
  // (share 20), so the run goes on to the end: the log grid (3 Hz) and
  // the ticks never see the crossing instant; the continuous check does.
  // A linear motion is exact in every scheme's interpolant (rk4's is linear).
  const UnitMasses plant(2);
  const PushLaw law(Vector::Zero(2), 20.0);
  for (const std::string& integrator : test::kLibrarySchemes) {
    for (const auto control : {sim::ControlMode::sampled, sim::ControlMode::continuous}) {
      INFO(integrator << (control == sim::ControlMode::sampled ? " sampled" : " continuous"));
      Recorder rec;
      const auto r = sim::simulate(plant, law, moving(0.2), options(integrator, control), rec);
      CHECK(r.end.reason == sim::EndReason::completed);
      CHECK(r.end.t == 1.0);
      REQUIRE_FALSE(r.constraint.kept);
      CHECK(r.constraint.joint == 1);
      // CVODE's polynomial is exact for a line to its own round-off; its
      // steps on q̈ = 0 are large, so 1e-9 s is still the bound.
      CHECK(std::abs(r.constraint.violated_at - 0.5) < kCrossing);
      // |e2|/b over [0, 1] peaks at the end: 0.2 / 0.1; joint 1 never moves.
      CHECK(r.constraint.max_ratio_window[1] == Approx(2.0).epsilon(1e-9));
      CHECK(r.constraint.max_ratio_window[0] == 0.0);
    }
  }
}

TEST_CASE("a quadratic crossing is located on dopri5's dense output", "[sim][verdict]") {
  // q2 = 0.1 t + 0.2 t² (τ2 = 0.4): q2 = 0.1 at t = 0.5 s exactly. The dense
  // output is exact for a quadratic (order 4), so the bisection's bracket is
  // the only error.
  const UnitMasses plant(2);
  const PushLaw law(V2(0.0, 0.4), 20.0);
  Recorder rec;
  const auto r = sim::simulate(plant, law, moving(0.1), options("dopri5", sim::ControlMode::sampled), rec);
  REQUIRE_FALSE(r.constraint.kept);
  CHECK(std::abs(r.constraint.violated_at - 0.5) < kCrossing);
  // At t = 1: q2 = 0.3, so max |e2|/b = 3.
  CHECK(r.constraint.max_ratio_window[1] == Approx(3.0).epsilon(1e-9));
}

TEST_CASE("a crossing inside one step, both of whose ends are inside, is found", "[sim][verdict]") {
  // q2 = 0.5 t − 0.5 t² (τ2 = −1, v0 = 0.5) peaks at 0.125 rad at 0.5 s and
  // is above b = 0.124 on (0.4553, 0.5447). dopri5's error estimate is zero
  // on a quadratic, so its steps grow fivefold up to t = 0.3906 (|e2|/b =
  // 0.96) and the next one, max_step 1 s allowing, ends at 1 s (|e2| = 0):
  // both ends inside, the crossing in between. The screen of the step's
  // interior must not skip it, and the dense output (exact for a quadratic)
  // locates it.
  const UnitMasses plant(2);
  const PushLaw law(V2(0.0, -1.0), 20.0);
  sim::Problem p = moving(0.5);
  p.bound = {Vector::Constant(2, 0.124), Vector::Constant(2, 0.124), Vector::Zero(2)};
  auto o = options("dopri5", sim::ControlMode::continuous);
  o.max_step = 1.0;
  Recorder rec;
  const auto r = sim::simulate(plant, law, p, o, rec);
  REQUIRE(r.accepted_steps == 7);  // the step pattern the case is built on
  REQUIRE_FALSE(r.constraint.kept);
  CHECK(r.constraint.joint == 1);
  CHECK(std::abs(r.constraint.violated_at - (1.0 - std::sqrt(0.008)) / 2.0) < kCrossing);
}

TEST_CASE("each end reason on a constructed case", "[sim][verdict]") {
  const UnitMasses plant(2);
  Recorder rec;

  SECTION("law_domain_exit, the true arm outside: the tick after the crossing") {
    // A barrier law (share 1) sampled at 3 Hz: the crossing at 0.5 s is
    // first measured at the tick at 2/3 s.
    const PushLaw law(Vector::Zero(2), 1.0);
    const auto r = sim::simulate(plant, law, moving(0.2), options("dopri5", sim::ControlMode::sampled), rec);
    CHECK(r.end.reason == sim::EndReason::law_domain_exit);
    CHECK(r.end.t == Approx(2.0 / 3.0).epsilon(1e-15));
    CHECK(r.end.true_state_inside == false);
    CHECK(r.end.detail == "position bound left as measured; true state outside (max |e|/b 1.333, joint 2)");
    REQUIRE_FALSE(r.constraint.kept);
    CHECK(std::abs(r.constraint.violated_at - 0.5) < kCrossing);
  }
  SECTION("law_domain_exit, the true arm inside: a law that gives up within the bound") {
    // Defined only for |e| < 0.5 b: at the tick at 1/3 s, |e2| = 0.2/3 ≥ 0.05.
    const PushLaw law(Vector::Zero(2), 0.5);
    const auto r = sim::simulate(plant, law, moving(0.2), options("dopri5", sim::ControlMode::sampled), rec);
    CHECK(r.end.reason == sim::EndReason::law_domain_exit);
    CHECK(r.end.t == Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(r.end.true_state_inside == true);
    CHECK(r.constraint.kept);  // kept up to 1/3 s, the horizon it ran
    CHECK(r.constraint.max_ratio_run[1] == Approx(2.0 / 3.0).epsilon(1e-9));
  }
  SECTION("step_floor: continuous control, stages outside, the accepted state inside") {
    // dopri5 quarters its step at the barrier until it is below min_step:
    // the run stops a hair before 0.5 s with the arm still inside.
    const PushLaw law(Vector::Zero(2), 1.0);
    const auto r = sim::simulate(plant, law, moving(0.2), options("dopri5", sim::ControlMode::continuous), rec);
    CHECK(r.end.reason == sim::EndReason::step_floor);
    CHECK(r.end.t <= 0.5);
    CHECK(r.end.t > 0.5 - 1e-6);
    CHECK(r.constraint.kept);
    CHECK(r.end.detail ==
          "every step's stages left the law's position bound at the solver's smallest step; the accepted state is "
          "inside it");
  }
  SECTION("budget_exhausted") {
    const PushLaw law(Vector::Zero(2), 20.0);
    auto o = options("dopri5", sim::ControlMode::continuous);
    o.work_budget = 20;  // evaluations per simulated second: a few steps
    const auto r = sim::simulate(plant, law, moving(0.2), o, rec);
    CHECK(r.end.reason == sim::EndReason::budget_exhausted);
    CHECK(r.end.t < 1.0);
  }
  SECTION("diverged") {
    const PushLaw law(V2(std::numeric_limits<double>::quiet_NaN(), 0.0), 20.0);
    const auto r = sim::simulate(plant, law, moving(0.2), options("dopri5", sim::ControlMode::continuous), rec);
    CHECK(r.end.reason == sim::EndReason::diverged);
    CHECK(r.end.t == 0.0);
  }
  SECTION("infeasible: not run, the start inside the bound") {
    const PushLaw law(Vector::Zero(2), 1.0, true);
    const auto r = sim::simulate(plant, law, moving(0.2), options("dopri5", sim::ControlMode::continuous), rec);
    CHECK(r.end.reason == sim::EndReason::infeasible);
    CHECK(r.end.t == 0.0);
    CHECK(r.end.detail == "joint 1: constructed to refuse");
    CHECK(r.constraint.kept);
    CHECK(rec.samples.empty());
  }
  SECTION("a start on the bound is a violation at t = 0") {
    sim::Problem p = moving(0.0);
    p.initial.q = V2(0.0, 0.1);
    const PushLaw law(Vector::Zero(2), 20.0);
    const auto r = sim::simulate(plant, law, p, options("rk4", sim::ControlMode::continuous), rec);
    CHECK(r.end.reason == sim::EndReason::completed);
    REQUIRE_FALSE(r.constraint.kept);
    CHECK(r.constraint.violated_at == 0.0);
    CHECK(r.constraint.joint == 1);
  }
}

TEST_CASE("the margin figures exclude t = 0 and take the window only", "[sim][verdict]") {
  // q2 = 0.09 − 0.09 t (v0 = −0.09): |e2|/b falls from 0.9 at t = 0 to 0
  // at t = 1. Over the window [0.5, 1] the largest ratio is 0.45 (at 0.5 s).
  const UnitMasses plant(2);
  const PushLaw law(Vector::Zero(2), 1.0);
  sim::Problem p = moving(-0.09);
  p.initial.q = V2(0.0, 0.09);
  auto o = options("rk4", sim::ControlMode::continuous);
  o.window_start = 0.5;
  Recorder rec;
  const auto r = sim::simulate(plant, law, p, o, rec);
  REQUIRE(r.end.reason == sim::EndReason::completed);
  CHECK(r.constraint.kept);
  CHECK(r.constraint.max_ratio_window[1] == Approx(0.45).epsilon(1e-9));
  // Whole run, t > 0: the first step's end, 0.9 − 0.9·dt (rk4's dt 1e-4 s).
  CHECK(r.constraint.max_ratio_run[1] == Approx(0.9 * (1 - 1e-4)).epsilon(1e-12));
  CHECK(r.constraint.window_points > 0);
}

TEST_CASE("the derived status of earlier outputs keeps its old meaning", "[sim][verdict]") {
  // Before the two verdicts a stage outside the domain at the step floor
  // read 'violated', the error test failing there 'diverged'.
  const auto status = [](sim::EndReason r, bool error_test = false) {
    sim::RunEnd e;
    e.reason = r;
    e.error_test_floor = error_test;
    return std::string(sim::legacy_status(e));
  };
  CHECK(status(sim::EndReason::completed) == "ok");
  CHECK(status(sim::EndReason::law_domain_exit) == "violated");
  CHECK(status(sim::EndReason::step_floor) == "violated");
  CHECK(status(sim::EndReason::step_floor, true) == "diverged");
  CHECK(status(sim::EndReason::diverged) == "diverged");
  CHECK(status(sim::EndReason::budget_exhausted) == "budget_exhausted");
  CHECK(status(sim::EndReason::infeasible) == "infeasible");
}
