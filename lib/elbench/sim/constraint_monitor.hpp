// A true constraint |e_k(t)| < b_k(t) on some coordinates of the plant's
// state (sim/constrained_coordinates.hpp: the joints, or the tip), watched
// on the integrator's continuous solution: every accepted step, at its end
// and at interior points of its dense output, on the plant's state (never
// on what a law measured). The first crossing is located by bisection on
// the step's interpolant.
#pragma once

#include "elbench/sim/constrained_coordinates.hpp"
#include "elbench/sim/run_result.hpp"
#include "elbench/sim/scheme.hpp"

namespace elbench::sim {

class ConstraintMonitor {
 public:
  /// Margin figures are taken over the metrics window [window_start, window_end] (s).
  /// `coordinates` outlives the monitor.
  ConstraintMonitor(ConstrainedCoordinates& coordinates, double window_start, double window_end);

  /// At t = 0: a start on or outside the bound is a violation at 0. The
  /// figures exclude t = 0 (the initial pose is the scenario's, not the law's).
  void start(const OdeSystem::State& x0);

  /// The step (t0, t1], after the scheme accepted it.
  void check(double t0, double t1, const StepInterpolant& x);

  /// max_k |e_k|/b_k at (t, x), and the coordinate where it is reached;
  /// each one's ratio is left in ratio_, its e, ė, b, ḃ in now_.
  double ratio_at(double t, const OdeSystem::State& x, int& joint);

  const ConstraintVerdict& verdict() const { return verdict_; }

 private:
  /// e, ė, b, ḃ per coordinate at a point.
  struct Ends {
    Vector e, ed, b, bd;
  };

  /// Records the figures of the point (t, x) and returns its largest ratio.
  double visit(double t, const OdeSystem::State& x, int& joint);
  /// Whether the step cannot cross the bound nor raise a recorded figure
  /// between its ends, so its interior need not be evaluated.
  bool interior_is_below(double t0, double t1) const;
  /// Keeps e, ė, b, ḃ of the last point ratio_at evaluated in `ends`.
  void keep_ends(Ends& ends) const { ends = now_; }
  /// The first crossing in (lo, hi], where lo is inside and hi is not.
  void locate(double lo, double hi, const StepInterpolant& x);
  bool in_window(double t) const;

  ConstrainedCoordinates& coordinates_;
  int n_;
  double window_start_, window_end_;
  ConstraintVerdict verdict_;
  OdeSystem::State x_;  // the interpolant's state at a checked point
  Vector ratio_;
  Ends now_, start_, end_;  // the last point evaluated; the ends of the step being checked
};

}  // namespace elbench::sim
