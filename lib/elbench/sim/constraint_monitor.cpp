#include "elbench/sim/constraint_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace elbench::sim {
namespace {
constexpr double kSlack = 1e-9;   // s: window ends carry round-off, as the log grid's
constexpr double kLocate = 1e-10; // s: a crossing's bracket, inside the 1e-9 s the verdict promises
}  // namespace

ConstraintMonitor::ConstraintMonitor(const Problem& problem, int n, double window_start, double window_end)
    : problem_(problem), n_(n), window_start_(window_start), window_end_(window_end), q_ref_(n), qd_ref_(n),
      qdd_ref_(n), b_(n), bd_(n), bdd_(n) {
  verdict_.max_ratio_window = Vector::Zero(n);
  verdict_.max_ratio_run = Vector::Zero(n);
}

double ConstraintMonitor::ratio_at(double t, const OdeSystem::State& x, int& joint) {
  problem_.reference.at(t, q_ref_, qd_ref_, qdd_ref_);
  problem_.bound.at(t, b_, bd_, bdd_);
  double worst = -1.0;
  for (int i = 0; i < n_; ++i) {
    const double r = std::abs(x[static_cast<std::size_t>(i)] - q_ref_[i]) / b_[i];
    if (r > worst) worst = r, joint = i;
  }
  return worst;
}

void ConstraintMonitor::start(const OdeSystem::State& x0) {
  x_.resize(x0.size());
  int joint = 0;
  if (ratio_at(0.0, x0, joint) >= 1.0) verdict_ = {false, 0.0, joint, verdict_.max_ratio_window, verdict_.max_ratio_run, 0};
}

double ConstraintMonitor::visit(double t, int& joint) {
  // ratio_at leaves b_ and q_ref_ at t: the per-joint figures reuse them.
  const double worst = ratio_at(t, x_, joint);
  const bool in_window = t >= window_start_ - kSlack && t <= window_end_ + kSlack;
  verdict_.window_points += in_window;
  for (int i = 0; i < n_; ++i) {
    const double r = std::abs(x_[static_cast<std::size_t>(i)] - q_ref_[i]) / b_[i];
    verdict_.max_ratio_run[i] = std::max(verdict_.max_ratio_run[i], r);
    if (in_window) verdict_.max_ratio_window[i] = std::max(verdict_.max_ratio_window[i], r);
  }
  return worst;
}

void ConstraintMonitor::check(double t0, double t1, const StepInterpolant& x) {
  const int points = x.interior_points() + 1;
  double previous = t0;
  for (int k = 1; k <= points; ++k) {
    const double t = k == points ? t1 : t0 + (t1 - t0) * k / points;
    x.at(t, x_);
    int joint = 0;
    if (visit(t, joint) >= 1.0 && verdict_.kept) locate(previous, t, x);
    previous = t;
  }
}

void ConstraintMonitor::locate(double lo, double hi, const StepInterpolant& x) {
  int joint = 0;
  while (hi - lo > kLocate) {
    const double mid = 0.5 * (lo + hi);
    x.at(mid, x_);
    (ratio_at(mid, x_, joint) >= 1.0 ? hi : lo) = mid;
  }
  x.at(hi, x_);
  ratio_at(hi, x_, joint);
  verdict_.kept = false;
  verdict_.violated_at = hi;
  verdict_.joint = joint;
}

}  // namespace elbench::sim
