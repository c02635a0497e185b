// The true constraint |e_i(t)| < b_i(t), watched on the integrator's
// continuous solution: every accepted step, at its end and at interior
// points of its dense output, on the plant's state (never on what a law
// measured). The first crossing is located by bisection on the step's
// interpolant.
#pragma once

#include "elbench/sim/problem.hpp"
#include "elbench/sim/run_result.hpp"
#include "elbench/sim/scheme.hpp"

namespace elbench::sim {

class ConstraintMonitor {
 public:
  /// Margin figures are taken over the metrics window [window_start, window_end] (s).
  ConstraintMonitor(const Problem& problem, int dofs, double window_start, double window_end);

  /// At t = 0: a start on or outside the bound is a violation at 0. The
  /// figures exclude t = 0 (the initial pose is the scenario's, not the law's).
  void start(const OdeSystem::State& x0);

  /// The step (t0, t1], after the scheme accepted it.
  void check(double t0, double t1, const StepInterpolant& x);

  /// max_i |e_i|/b_i at (t, x), and the joint where it is reached; each
  /// joint's ratio is left in ratio_.
  double ratio_at(double t, const OdeSystem::State& x, int& joint);

  const ConstraintVerdict& verdict() const { return verdict_; }

 private:
  /// e, ė, b, ḃ per joint at a step's end.
  struct Ends {
    Vector e, ed, b, bd;
  };

  /// Records the figures of the point (t, x) and returns its largest ratio.
  double visit(double t, const OdeSystem::State& x, int& joint);
  /// Whether the step cannot cross the bound nor raise a recorded figure
  /// between its ends, so its interior need not be evaluated.
  bool interior_is_below(double t0, double t1) const;
  /// Keeps e, ė, b, ḃ at (t, x) in `ends` (the reference and bound loaded at t).
  void keep_ends(const OdeSystem::State& x, Ends& ends) const;
  /// The first crossing in (lo, hi], where lo is inside and hi is not.
  void locate(double lo, double hi, const StepInterpolant& x);
  bool in_window(double t) const;

  const Problem& problem_;
  int n_;
  double window_start_, window_end_;
  ConstraintVerdict verdict_;
  OdeSystem::State x_;  // the interpolant's state at a checked point
  Vector q_ref_, qd_ref_, qdd_ref_, b_, bd_, bdd_, ratio_;
  Ends start_, end_;  // of the step being checked
};

}  // namespace elbench::sim
