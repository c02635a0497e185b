#include "elbench/sim/constraint_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "elbench/sim/metrics_window.hpp"

namespace elbench::sim {
namespace {
constexpr double kLocate = 1e-10;  // s: a crossing's bracket, inside the 1e-9 s the verdict promises
// max over s in [0, 1] of the cubic Hermite basis |s(1 − s)²| (at s = 1/3):
// what a slope at one end can add to a cubic between the ends, per unit of h·slope.
constexpr double kHermiteBulge = 4.0 / 27.0;
// Below 1 − this, a step's interior is taken to be inside: the cubic from
// the ends and the solver's dense output agree to the solver's own error,
// orders of magnitude below 1 % of the bound.
constexpr double kScreenMargin = 0.01;
}  // namespace

ConstraintMonitor::ConstraintMonitor(ConstrainedCoordinates& coordinates, double window_start, double window_end)
    : coordinates_(coordinates), n_(coordinates.size()), window_start_(window_start), window_end_(window_end),
      ratio_(n_), now_{Vector(n_), Vector(n_), Vector(n_), Vector(n_)}, start_(now_), end_(now_) {
  verdict_.space = coordinates.space();
  verdict_.max_ratio_window = Vector::Zero(n_);
  verdict_.max_ratio_run = Vector::Zero(n_);
}

bool ConstraintMonitor::in_window(double t) const {
  return in_metrics_window(t, window_start_, window_end_);
}

double ConstraintMonitor::ratio_at(double t, const OdeSystem::State& x, int& joint) {
  coordinates_.at(t, x, now_.e, now_.ed, now_.b, now_.bd);
  double worst = -1.0;
  for (int i = 0; i < n_; ++i) {
    ratio_[i] = std::abs(now_.e[i]) / now_.b[i];
    if (ratio_[i] > worst) worst = ratio_[i], joint = i;
  }
  return worst;
}

void ConstraintMonitor::start(const OdeSystem::State& x0) {
  x_.resize(x0.size());
  int joint = 0;
  if (ratio_at(0.0, x0, joint) >= 1.0) {
    verdict_.kept = false;
    verdict_.violated_at = 0.0;
    verdict_.joint = joint;
  }
  keep_ends(start_);
}

double ConstraintMonitor::visit(double t, const OdeSystem::State& x, int& joint) {
  // ratio_at leaves each joint's ratio at t in ratio_: the figures take them.
  const double worst = ratio_at(t, x, joint);
  const bool window = in_window(t);
  verdict_.window_points += window;
  for (int i = 0; i < n_; ++i) {
    verdict_.max_ratio_run[i] = std::max(verdict_.max_ratio_run[i], ratio_[i]);
    if (window) verdict_.max_ratio_window[i] = std::max(verdict_.max_ratio_window[i], ratio_[i]);
  }
  return worst;
}

bool ConstraintMonitor::interior_is_below(double t0, double t1) const {
  // The cubic Hermite of e through both ends' e and ė stays within
  // max(|e0|, |e1|) + 4/27 h (|ė0| + |ė1|), and b's above the same bound
  // from below: if their ratio is below 1 − kScreenMargin and below the
  // figure already recorded, no interior point can cross or raise it.
  if (!coordinates_.error_follows_state_cubic()) return false;  // the tip's: every interior point checked
  const double h = t1 - t0;
  const bool window = in_window(t0) || in_window(t1) || (t0 < window_start_ && t1 > window_end_);
  const Vector& recorded = window ? verdict_.max_ratio_window : verdict_.max_ratio_run;
  for (int i = 0; i < n_; ++i) {
    const double e = std::max(std::abs(start_.e[i]), std::abs(end_.e[i])) +
                     kHermiteBulge * h * (std::abs(start_.ed[i]) + std::abs(end_.ed[i]));
    const double b = std::min(start_.b[i], end_.b[i]) - kHermiteBulge * h * (std::abs(start_.bd[i]) + std::abs(end_.bd[i]));
    if (b <= 0.0 || e >= (1.0 - kScreenMargin) * b || e > recorded[i] * b) return false;
  }
  return true;
}

void ConstraintMonitor::check(double t0, double t1, const StepInterpolant& x) {
  int joint = 0;
  const double at_end = visit(t1, x.end(), joint);
  keep_ends(end_);
  double previous = t0;  // the last point checked inside the bound
  if (!interior_is_below(t0, t1)) {
    const int points = x.interior_points();
    for (int k = 1; k <= points; ++k) {
      const double t = t0 + (t1 - t0) * k / (points + 1);
      x.at(t, x_);
      if (visit(t, x_, joint) >= 1.0 && verdict_.kept) locate(previous, t, x);
      if (verdict_.kept) previous = t;
    }
  }
  if (at_end >= 1.0 && verdict_.kept) locate(previous, t1, x);
  std::swap(start_, end_);
}

void ConstraintMonitor::locate(double lo, double hi, const StepInterpolant& x) {
  int joint = 0;
  while (hi - lo > kLocate) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // adjacent doubles: late in a very long run, ulp(t) > kLocate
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
