// The integration schemes on ODEs with known solutions, through the Scheme
// interface alone: a stiff linear problem against its exact solution, and a
// domain boundary the solution runs into.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "elbench/sim/log_grid.hpp"
#include "elbench/sim/scheme.hpp"
#include "library_parts.hpp"

using namespace elbench;
using sim::OdeSystem;
using sim::StageFailure;

namespace {

/// Prothero–Robinson, y1' = −λ(y1 − cos t) − sin t, with y1 = cos t for any
/// λ, beside y2' = −y2, y2 = e^(−t). λ = 1e5 makes it stiff: an explicit
/// scheme's steps stay below ~3/λ wherever the solution is smooth.
class StiffLinear final : public OdeSystem {
 public:
  static constexpr double kLambda = 1e5;
  int dimension() const override { return 2; }
  void derivative(const State& x, State& dxdt, double t) override {
    ++evaluations_;
    dxdt[0] = -kLambda * (x[0] - std::cos(t)) - std::sin(t);
    dxdt[1] = -x[1];
  }
  static State exact(double t) { return {std::cos(t), std::exp(-t)}; }
};

/// x' = 1 from 0, with a law whose domain is x < 1: the run must stop there.
class RunsIntoBoundary final : public OdeSystem {
 public:
  explicit RunsIntoBoundary(sim::StageFailure kind) : kind_(kind) {}
  int dimension() const override { return 1; }
  void derivative(const State& x, State& dxdt, double) override {
    ++evaluations_;
    dxdt[0] = 1.0;
    if (x[0] >= 1.0) {
      dxdt[0] = 0.0;
      record(kind_);
    }
  }

 private:
  sim::StageFailure kind_;
};

/// x' = 1/(1 − x) from 0: x = 1 − √(1 − 2t) reaches the domain's edge x = 1
/// at t = 0.5 with an unbounded rate, as a barrier law's loop does; every
/// stage inside the domain still evaluates.
class BarrierApproach final : public OdeSystem {
 public:
  int dimension() const override { return 1; }
  void derivative(const State& x, State& dxdt, double) override {
    ++evaluations_;
    dxdt[0] = x[0] < 1.0 ? 1.0 / (1.0 - x[0]) : 0.0;
    if (x[0] >= 1.0) record(StageFailure::outside_domain);
  }
};

/// y' = cos(t) y, y(0) = 1: y = exp(sin t), smooth and non-autonomous.
class Growth final : public OdeSystem {
 public:
  int dimension() const override { return 1; }
  void derivative(const State& x, State& dxdt, double t) override {
    ++evaluations_;
    dxdt[0] = std::cos(t) * x[0];
  }
};

/// Constant state: dopri5's error estimate is exactly zero.
class AtRest final : public OdeSystem {
 public:
  int dimension() const override { return 1; }
  void derivative(const State&, State& dxdt, double) override {
    ++evaluations_;
    dxdt[0] = 0.0;
  }
};

/// Fails at every stage after t = 0 (never at the start).
class FailsAfterStart final : public OdeSystem {
 public:
  int dimension() const override { return 1; }
  void derivative(const State&, State& dxdt, double t) override {
    ++evaluations_;
    dxdt[0] = 0.0;
    if (t > 0.0) record(StageFailure::outside_domain);
  }
};

struct Trace {
  std::vector<double> t;
  std::vector<OdeSystem::State> x;
};

/// Logs the grid's times inside each accepted step from the step's
/// interpolant, as the simulator does.
class GridSink final : public sim::StepSink {
 public:
  GridSink(double rate, double t_end, std::size_t dim, Trace& trace) : grid_(rate, t_end), x_(dim), trace_(trace) {}
  void accepted(double, double t1, const sim::StepInterpolant& x) override {
    grid_.emit_until(t1, [&](double tl) {
      x.at(tl, x_);
      trace_.t.push_back(tl);
      trace_.x.push_back(x_);
      return true;
    });
  }

 private:
  sim::LogGrid grid_;
  OdeSystem::State x_;
  Trace& trace_;
};

/// Ignores every step.
struct NoSink final : sim::StepSink {
  void accepted(double, double, const sim::StepInterpolant&) override {}
};

/// Integrates `sys` from (0, x0) to t_end in segments of `segment` s (as the
/// simulator's events would split it), logging at 100 Hz.
std::optional<sim::Stop> integrate(const std::string& scheme, OdeSystem& sys, OdeSystem::State x, double t_end,
                                   double segment, Trace& trace, sim::RunResult& counters) {
  sim::SimulationOptions o;
  o.duration = t_end;
  const auto stepper = sim::scheme_types().find(scheme)->make(o);
  GridSink sink(100.0, t_end, x.size(), trace);
  double t = 0.0;
  while (t < t_end) {
    if (auto stop = stepper->advance(sys, t, x, std::min(t + segment, t_end), sink, counters)) return stop;
    stepper->restart();
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("cvode_bdf solves a stiff linear problem to its tolerance in few steps", "[sim][scheme]") {
  StiffLinear sys;
  Trace trace;
  sim::RunResult bdf;
  REQUIRE_FALSE(integrate("cvode_bdf", sys, StiffLinear::exact(0.0), 10.0, 2.5, trace, bdf));
  REQUIRE(trace.t.size() == 1001);  // [0, 10] at 100 Hz
  // rtol 1e-7 and atol 1e-9 bound each step's local error; the problem
  // contracts, so the global error stays a small multiple of that (seen:
  // 3.9e-7, dense output included). 20 × rtol flags a scheme that ignores
  // its tolerance or interpolates at the wrong time, not BDF's own error.
  double worst = 0.0;
  for (std::size_t k = 0; k < trace.t.size(); ++k) {
    const auto exact = StiffLinear::exact(trace.t[k]);
    for (int i = 0; i < 2; ++i) worst = std::max(worst, std::abs(trace.x[k][i] - exact[i]));
  }
  CHECK(worst < 2e-6);
  CHECK(trace.t.back() == Approx(10.0));

  // What makes it the stiff solver: dopri5 is held to |h| ≲ 3.3/λ by
  // stability alone (seen: 302 k steps over 10 s); BDF steps by accuracy
  // (seen: 1 040 steps, 1 107 evaluations).
  StiffLinear again;
  Trace dopri_trace;
  sim::RunResult dopri;
  REQUIRE_FALSE(integrate("dopri5", again, StiffLinear::exact(0.0), 10.0, 2.5, dopri_trace, dopri));
  CHECK(bdf.accepted_steps < 5000);
  CHECK(dopri.accepted_steps > 100000);
  CHECK(sys.evaluations() * 20 < again.evaluations());
}

TEST_CASE("every scheme stops where the law's domain ends", "[sim][scheme]") {
  for (const std::string& scheme : test::kLibrarySchemes) {
    for (const auto failure : {sim::StageFailure::outside_domain, sim::StageFailure::non_finite}) {
      INFO(scheme << (failure == sim::StageFailure::outside_domain ? ", outside the domain" : ", non-finite"));
      RunsIntoBoundary sys(failure);
      Trace trace;
      sim::RunResult counters;
      const auto stop = integrate(scheme, sys, {0.0}, 3.0, 3.0, trace, counters);
      REQUIRE(stop);
      CHECK(stop->failure == failure);
      // rk4 stops at the start of the 1e-4 s step that crosses; the
      // adaptive schemes close in on the boundary by shrinking the step.
      CHECK(stop->t <= 1.0);
      CHECK(stop->t > 1.0 - 2e-4);
      CHECK(trace.t.back() <= stop->t + 1e-9);
    }
  }
}

TEST_CASE("every scheme stops a loop that runs into a barrier at the barrier", "[sim][scheme]") {
  for (const std::string& scheme : test::kLibrarySchemes) {
    INFO(scheme);
    BarrierApproach sys;
    Trace trace;
    sim::RunResult counters;
    const auto stop = integrate(scheme, sys, {0.0}, 1.0, 1.0, trace, counters);
    REQUIRE(stop);
    CHECK(stop->failure == StageFailure::outside_domain);
    // Near t = 0.5 the rate is 1/√(1 − 2t): no scheme resolves the last
    // ~1e-3 s with finite steps, and the numerical x may lag the exact one.
    CHECK(stop->t == Approx(0.5).margin(1e-3));
  }
}

TEST_CASE("cvode_bdf stops at once when the initial state is outside the domain", "[sim][scheme]") {
  RunsIntoBoundary sys(sim::StageFailure::outside_domain);
  Trace trace;
  sim::RunResult counters;
  const auto stop = integrate("cvode_bdf", sys, {2.0}, 1.0, 1.0, trace, counters);
  REQUIRE(stop);
  CHECK(stop->failure == StageFailure::outside_domain);
  CHECK(stop->t == 0.0);
  CHECK(trace.t.empty());
}

TEST_CASE("rk4 converges at order 4", "[sim][scheme]") {
  // Halving dt divides the error at t = 1 by 2^4 (for dt small enough that
  // the next term, O(dt^5), is negligible: seen ratios 16.09 and 16.06).
  std::vector<double> errors;
  for (const double dt : {0.1, 0.05, 0.025}) {
    sim::SimulationOptions o;
    o.duration = 1.0;
    o.dt = dt;
    const auto stepper = sim::scheme_types().find("rk4")->make(o);
    Growth sys;
    NoSink sink;
    OdeSystem::State x{1.0};
    double t = 0.0;
    sim::RunResult counters;
    REQUIRE_FALSE(stepper->advance(sys, t, x, 1.0, sink, counters));
    CHECK(counters.accepted_steps == std::lround(1.0 / dt));
    errors.push_back(std::abs(x[0] - std::exp(std::sin(1.0))));
  }
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
    const double order = std::log2(errors[k] / errors[k + 1]);
    CHECK(order > 3.9);
    CHECK(order < 4.1);
  }
}

TEST_CASE("dopri5's step law: ×5 growth where the error is zero, capped at max_step", "[sim][scheme]") {
  // first_step 1e-4 s grows by the clamp's 5: 1e-4, 5e-4, 2.5e-3 (3.1e-3 s
  // in all), then max_step 0.01 s: 99 full steps and the last 0.0069 s.
  AtRest sys;
  Trace trace;
  sim::RunResult counters;
  REQUIRE_FALSE(integrate("dopri5", sys, {0.0}, 1.0, 1.0, trace, counters));
  CHECK(counters.accepted_steps == 3 + 100);
  CHECK(counters.rejected_steps == 0);
}

TEST_CASE("dopri5 quarters a failing step down to the minimum step, then stops", "[sim][scheme]") {
  // Every trial step fails: 1e-4, 2.5e-5, … is tried until the step is
  // below min_step = 1e-12 s; each try is a rejection, the run stops at t = 0.
  long tries = 0;
  for (double h = 1e-4; ; h /= 4) {
    ++tries;
    if (h < 1e-12) break;
  }
  FailsAfterStart sys;
  Trace trace;
  sim::RunResult counters;
  const auto stop = integrate("dopri5", sys, {0.0}, 1.0, 1.0, trace, counters);
  REQUIRE(stop);
  CHECK(stop->failure == StageFailure::outside_domain);
  CHECK(stop->t == 0.0);
  CHECK(counters.rejected_steps == tries);  // 15
  CHECK(counters.accepted_steps == 0);
}
