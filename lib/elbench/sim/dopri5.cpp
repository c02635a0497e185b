// Dormand–Prince 5(4) with the spec's step control. Boost.Odeint supplies
// the stepper (its stages, error estimate and dense output); the step
// controller is written here because Odeint's controlled_runge_kutta uses a
// max-norm and its own step law, and cannot reject a step whose stages left
// a controller's domain: the spec asks for an RMS norm over all components,
// the factor 0.9 err^(−1/5) clamped to [0.2, 5], and a quarter step on a
// domain rejection.
#include "elbench/sim/dopri5.hpp"

#include <algorithm>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <cmath>
#include <functional>
#include <optional>

namespace elbench::sim {
namespace {

using Stepper = boost::numeric::odeint::runge_kutta_dopri5<OdeSystem::State>;

/// The stepper's dense output (Hermite, 4th order) on one accepted step.
class DenseOutput final : public StepInterpolant {
 public:
  DenseOutput(const Stepper& s, const OdeSystem::State& x0, const OdeSystem::State& d0, double t0,
              const OdeSystem::State& x1, const OdeSystem::State& d1, double t1)
      : stepper_(s), x0_(x0), d0_(d0), x1_(x1), d1_(d1), t0_(t0), t1_(t1) {}
  void at(double t, OdeSystem::State& x) const override { stepper_.calc_state(t, x, x0_, d0_, t0_, x1_, d1_, t1_); }
  int interior_points() const override { return 3; }
  const OdeSystem::State& end() const override { return x1_; }

 private:
  const Stepper& stepper_;
  const OdeSystem::State &x0_, &d0_, &x1_, &d1_;
  double t0_, t1_;
};

class Dopri5 final : public Scheme {
 public:
  explicit Dopri5(const SimulationOptions& o, std::optional<StiffnessRule> rule = std::nullopt, bool* stiff = nullptr)
      : opt_(o), h_(o.first_step), rule_(rule), stiff_(stiff) {}

  std::optional<Stop> advance(OdeSystem& sys, double& t, OdeSystem::State& x, double t_end, StepSink& sink,
                              RunResult& counters) override {
    const int dim = sys.dimension();
    if (x_new_.size() != x.size()) {
      for (auto* v : {&dxdt_, &x_new_, &dxdt_new_, &x_err_}) v->resize(x.size());
    }
    if (!fresh_) {
      sys.clear_failure();
      sys(x, dxdt_, t);
      if (sys.failure() != StageFailure::none) return Stop{sys.failure(), t};
      fresh_ = true;
    }
    while (t < t_end) {
      // Land exactly on the segment end; a sliver below min_step joins this step.
      double h_try = std::min({h_, opt_.max_step, t_end - t});
      if (t_end - (t + h_try) < opt_.min_step) h_try = t_end - t;
      sys.clear_failure();
      stepper_.do_step(std::ref(sys), x, dxdt_, t, x_new_, dxdt_new_, h_try, x_err_);
      StageFailure failure = sys.failure();
      if (failure == StageFailure::none && !sane(x_new_)) failure = StageFailure::non_finite;
      if (failure != StageFailure::none) {
        ++counters.rejected_steps;
        if (h_try < opt_.min_step) return Stop{failure, t};
        h_ = h_try / 4.0;
        continue;
      }
      double sum = 0.0;
      for (int i = 0; i < dim; ++i) {
        const double scale = opt_.atol + opt_.rtol * std::max(std::abs(x[i]), std::abs(x_new_[i]));
        const double r = x_err_[i] / scale;
        sum += r * r;
      }
      const double err = std::sqrt(sum / dim);
      const double factor = err > 0.0 ? std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0) : 5.0;
      if (err > 1.0) {
        ++counters.rejected_steps;
        if (h_try < opt_.min_step) return Stop{StageFailure::none, t};
        h_ = h_try * factor;
        continue;
      }
      ++counters.accepted_steps;
      const double t_new = t + h_try;
      sink.accepted(t, t_new, DenseOutput{stepper_, x, dxdt_, t, x_new_, dxdt_new_, t_new});
      t = t_new;
      x.swap(x_new_);
      dxdt_.swap(dxdt_new_);
      // A step cut short by the segment end does not shrink the next one.
      if (h_try == h_ || factor < 1.0) h_ = h_try * factor;
      if (rule_ && turned_stiff(t)) {
        *stiff_ = true;
        return std::nullopt;  // t < t_end: the caller goes on with another scheme
      }
    }
    t = t_end;
    return std::nullopt;
  }

  void restart() override { fresh_ = false; }

 private:
  /// Counts the step just accepted, ending at t, into the rule's windows.
  bool turned_stiff(double t) {
    ++window_steps_;
    const double span = t - window_start_;
    if (span < rule_->window) return false;
    stiff_windows_ = static_cast<double>(window_steps_) / span > rule_->steps_per_second ? stiff_windows_ + 1 : 0;
    window_start_ = t;
    window_steps_ = 0;
    return stiff_windows_ >= rule_->windows;
  }

  SimulationOptions opt_;
  Stepper stepper_;
  OdeSystem::State dxdt_, x_new_, dxdt_new_, x_err_;
  double h_;
  bool fresh_ = false;  // dxdt_ is f(t, x) of the current system
  std::optional<StiffnessRule> rule_;
  bool* stiff_;
  double window_start_ = 0.0;
  long window_steps_ = 0;
  int stiff_windows_ = 0;
};

}  // namespace

SchemeType dopri5_type() {
  return {"dopri5", "Dormand-Prince 5(4), RMS error control, dense output (rtol, atol, max_step, first_step)",
          [](const SimulationOptions& o) -> std::unique_ptr<Scheme> { return std::make_unique<Dopri5>(o); },
          adaptive_settings};
}

std::unique_ptr<Scheme> dopri5_until_stiff(const SimulationOptions& options, StiffnessRule rule, bool& stiff) {
  return std::make_unique<Dopri5>(options, rule, &stiff);
}

}  // namespace elbench::sim
