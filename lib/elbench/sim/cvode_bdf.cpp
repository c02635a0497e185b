// CVODE's variable-order BDF (SUNDIALS 6.4): serial vectors, a dense Newton
// solve, the Jacobian by CVODE's own finite differences. The barrier laws'
// closed loops are stiff near the bound, where dopri5 crawls at its
// stability limit; BDF takes steps sized by accuracy there.
//
// Mapping onto the scheme contract:
// - a stage outside a law's domain (or non-finite) is CVODE's recoverable
//   right-hand-side error: CVODE retries with a smaller step, and reports a
//   failure only after repeated ones; the run then stops `violated` (or
//   `diverged`) at the last accepted time, as with dopri5;
// - CVODE's error test uses the weighted RMS norm of rtol, atol as dopri5;
// - log samples come from CVODE's own interpolating polynomial (CVodeGetDky);
// - an event (restart()) re-initialises CVODE at the current state: order 1,
//   history forgotten, as the system changed there.
#include "elbench/sim/cvode_bdf.hpp"
#include "elbench/sim/dopri5.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

namespace elbench::sim {
namespace {

/// SUNDIALS' handles, freed in reverse order of creation.
struct CvodeHandles {
  SUNContext context = nullptr;
  N_Vector y = nullptr, y_log = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver solver = nullptr;
  void* mem = nullptr;

  CvodeHandles() = default;
  CvodeHandles(const CvodeHandles&) = delete;
  CvodeHandles& operator=(const CvodeHandles&) = delete;
  ~CvodeHandles() {
    if (mem) CVodeFree(&mem);
    if (solver) SUNLinSolFree(solver);
    if (jacobian) SUNMatDestroy(jacobian);
    if (y_log) N_VDestroy(y_log);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

/// A SUNDIALS set-up call that fails is a bug or an exhausted machine, not an outcome.
void check(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(std::string("cvode_bdf: ") + call + " failed (flag " + std::to_string(flag) + ")");
}
template <class T>
T* check(T* p, const char* call) {
  if (!p) throw std::runtime_error(std::string("cvode_bdf: ") + call + " failed");
  return p;
}

/// CVODE prints its failures to stderr by default; here they are outcomes.
void silent(int, const char*, const char*, char*, void*) {}

/// CVODE's own interpolating polynomial on the step it just took.
class Interpolant final : public StepInterpolant {
 public:
  Interpolant(const CvodeHandles& h, const OdeSystem::State& x1, double t0, double t1)
      : h_(h), x1_(x1), t0_(t0), t1_(t1) {}
  void at(double t, OdeSystem::State& x) const override {
    // A caller's round-off may put t a hair outside the step.
    check(CVodeGetDky(h_.mem, std::clamp(t, t0_, t1_), 0, h_.y_log), "CVodeGetDky");
    const double* y = N_VGetArrayPointer(h_.y_log);
    std::copy(y, y + x.size(), x.begin());
  }
  int interior_points() const override { return 3; }
  const OdeSystem::State& end() const override { return x1_; }

 private:
  const CvodeHandles& h_;
  const OdeSystem::State& x1_;
  double t0_, t1_;
};

class CvodeBdf final : public Scheme {
 public:
  explicit CvodeBdf(const SimulationOptions& o) : opt_(o) {}

  std::optional<Stop> advance(OdeSystem& sys, double& t, OdeSystem::State& x, double t_end, StepSink& sink,
                              RunResult& counters) override {
    sys_ = &sys;
    if (!h_.mem) create(sys.dimension(), t, x);
    if (!fresh_) {
      std::copy(x.begin(), x.end(), N_VGetArrayPointer(h_.y));
      check(CVodeReInit(h_.mem, t, h_.y), "CVodeReInit");
      counted_rejections_ = 0;  // CVodeReInit zeroes CVODE's counters
      fresh_ = true;
    }
    check(CVodeSetStopTime(h_.mem, t_end), "CVodeSetStopTime");
    double* y = N_VGetArrayPointer(h_.y);
    while (t < t_end) {
      last_failure_ = StageFailure::none;
      double t_new = t;
      const int flag = CVode(h_.mem, t_end, h_.y, &t_new, CV_ONE_STEP);
      if (thrown_) std::rethrow_exception(std::exchange(thrown_, nullptr));
      if (flag < 0) {
        count_rejections(counters);
        // Repeated recoverable right-hand-side failures: the law's domain
        // (or a non-finite stage) stopped it, as a dopri5 stage would.
        const bool stage_failed = flag == CV_REPTD_RHSFUNC_ERR || flag == CV_FIRST_RHSFUNC_ERR;
        if (stage_failed && last_failure_ != StageFailure::none) return Stop{last_failure_, t};
        // Any other breakdown (error test or Newton failing at the minimum
        // step): the state is at a singularity, typically a barrier law's
        // boundary, whose stages still evaluate. dopri5 takes over the rest
        // of the segment from the last accepted state, so the outcome
        // follows the same rules as a dopri5 run.
        if (auto stop = fall_back(sys, t, x, t_end, sink, counters)) return stop;
        continue;
      }
      x.assign(y, y + x.size());
      if (!sane(x)) {
        count_rejections(counters);
        return Stop{StageFailure::non_finite, t};
      }
      ++counters.accepted_steps;
      sink.accepted(t, t_new, Interpolant{h_, x, t, t_new});
      t = t_new;
    }
    count_rejections(counters);
    t = t_end;
    return std::nullopt;
  }

  void restart() override { fresh_ = false; }

 private:
  // Failed error tests or Newton iterations allowed within one step before
  // CVODE gives up: its defaults (7, 10) stop while the step is still ~1e-6
  // of its size; 30 lets it shrink to min_step, as dopri5's quartering does.
  static constexpr int kMaxFailures = 30;

  std::optional<Stop> fall_back(OdeSystem& sys, double& t, OdeSystem::State& x, double t_end, StepSink& sink,
                                RunResult& counters) {
    if (!fallback_) fallback_ = dopri5_type().make(opt_);
    fallback_->restart();
    auto stop = fallback_->advance(sys, t, x, t_end, sink, counters);
    fresh_ = false;  // CVODE resumes from dopri5's state at the next segment
    return stop;
  }

  void create(int dim, double t, const OdeSystem::State& x) {
    check(SUNContext_Create(nullptr, &h_.context), "SUNContext_Create");
    h_.y = check(N_VNew_Serial(dim, h_.context), "N_VNew_Serial");
    h_.y_log = check(N_VNew_Serial(dim, h_.context), "N_VNew_Serial");
    std::copy(x.begin(), x.end(), N_VGetArrayPointer(h_.y));
    h_.mem = check(CVodeCreate(CV_BDF, h_.context), "CVodeCreate");
    check(CVodeSetErrHandlerFn(h_.mem, silent, nullptr), "CVodeSetErrHandlerFn");
    check(CVodeInit(h_.mem, rhs, t, h_.y), "CVodeInit");
    check(CVodeSStolerances(h_.mem, opt_.rtol, opt_.atol), "CVodeSStolerances");
    check(CVodeSetUserData(h_.mem, this), "CVodeSetUserData");
    check(CVodeSetMaxStep(h_.mem, opt_.max_step), "CVodeSetMaxStep");
    check(CVodeSetInitStep(h_.mem, opt_.first_step), "CVodeSetInitStep");
    check(CVodeSetMinStep(h_.mem, opt_.min_step), "CVodeSetMinStep");
    check(CVodeSetMaxErrTestFails(h_.mem, kMaxFailures), "CVodeSetMaxErrTestFails");
    check(CVodeSetMaxConvFails(h_.mem, kMaxFailures), "CVodeSetMaxConvFails");
    h_.jacobian = check(SUNDenseMatrix(dim, dim, h_.context), "SUNDenseMatrix");
    h_.solver = check(SUNLinSol_Dense(h_.y, h_.jacobian, h_.context), "SUNLinSol_Dense");
    check(CVodeSetLinearSolver(h_.mem, h_.solver, h_.jacobian), "CVodeSetLinearSolver");
    x_.resize(x.size());
    dxdt_.resize(x.size());
    fresh_ = true;
  }

  /// f(t, y) for CVODE: 0 on success, 1 (recoverable: retry smaller) on a
  /// failed stage, −1 when the system threw (rethrown once CVODE returns:
  /// an exception must not unwind through CVODE's C frames).
  static int rhs(double t, N_Vector y, N_Vector ydot, void* self_ptr) {
    auto& self = *static_cast<CvodeBdf*>(self_ptr);
    const double* in = N_VGetArrayPointer(y);
    self.x_.assign(in, in + self.x_.size());
    self.sys_->clear_failure();
    try {
      self.sys_->derivative(self.x_, self.dxdt_, t);
    } catch (...) {
      self.thrown_ = std::current_exception();
      return -1;
    }
    StageFailure failure = self.sys_->failure();
    const bool finite = std::all_of(self.dxdt_.begin(), self.dxdt_.end(), [](double v) { return std::isfinite(v); });
    if (failure == StageFailure::none && !finite) failure = StageFailure::non_finite;
    if (failure != StageFailure::none) {
      self.last_failure_ = failure;
      return 1;
    }
    std::copy(self.dxdt_.begin(), self.dxdt_.end(), N_VGetArrayPointer(ydot));
    return 0;
  }

  /// Adds CVODE's rejected step attempts since the last count: failed error
  /// tests and failed Newton solves (not the Newton failures CVODE recovers
  /// from by refreshing its Jacobian within the same attempt).
  void count_rejections(RunResult& counters) {
    long error_tests = 0, newton = 0;
    CVodeGetNumErrTestFails(h_.mem, &error_tests);
    CVodeGetNumStepSolveFails(h_.mem, &newton);
    counters.rejected_steps += error_tests + newton - counted_rejections_;
    counted_rejections_ = error_tests + newton;
  }

  SimulationOptions opt_;
  CvodeHandles h_;
  std::unique_ptr<Scheme> fallback_;  // dopri5, made on CVODE's first breakdown
  OdeSystem* sys_ = nullptr;
  OdeSystem::State x_, dxdt_;
  StageFailure last_failure_ = StageFailure::none;
  std::exception_ptr thrown_;  // from the system, inside CVODE's call
  long counted_rejections_ = 0;
  bool fresh_ = false;  // CVODE's state is the caller's (t, x)
};

}  // namespace

SchemeType cvode_bdf_type() {
  return {"cvode_bdf", "SUNDIALS CVODE, variable-order BDF, dense Newton, stiff (rtol, atol, max_step, first_step)",
          [](const SimulationOptions& o) -> std::unique_ptr<Scheme> { return std::make_unique<CvodeBdf>(o); },
          adaptive_settings};
}

}  // namespace elbench::sim
