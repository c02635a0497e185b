// How stiff each law makes the closed loop, said before a run: the loop
// linearised where it should be (on the reference, e = 0, the law's z(0)),
// whose fastest eigenvalue bounds an explicit scheme's step. One FR3 study
// took 217 s without its motors' armature, and nothing said why before it.
#pragma once

#include <string>
#include <vector>

#include "elbench/scenario/scenario.hpp"

namespace elbench::scenario {

/// One law's loop: its largest rate over the run and what that costs.
struct LoopStiffness {
  std::string law;
  bool evaluated = false;  ///< false: the law could not be evaluated on the reference (its status, non-finite, it raised)
  double rate = 0.0;       ///< the largest |λ| of the linearised closed loop (1/s)
  double time = 0.0;       ///< where on the reference (s)
  double rhs_cost = 0.0;   ///< one right-hand side's measured time here: the law and the plant's dynamics (s)

  /// The explicit step that rate allows (dopri5's real stability bound, 3.3/rate, s).
  double explicit_step() const { return 3.3 / rate; }
};

/// Each law's, at 11 times over the run: the Jacobian of (q̇, q̈) over
/// (q, q̇) by central differences of the law's torque through the plant's
/// forward dynamics with the payload the schedule has then, the adaptive
/// state held at z(0), without disturbance or saturation. The cost is
/// measured on this machine.
std::vector<LoopStiffness> loop_stiffness(const Scenario& s, const std::vector<ControllerSpec>& laws);
inline std::vector<LoopStiffness> loop_stiffness(const Scenario& s) { return loop_stiffness(s, s.controllers); }

/// The least steps a run of `loop`'s law takes under dopri5: its length
/// over the step its rate allows (3.3/rate, at most simulation.max_step).
double least_steps(const Scenario& s, const LoopStiffness& loop);

/// The least time (s) that takes here: 6 right-hand sides a step at their
/// measured cost (the actual time is that and more: adaptive states,
/// rejected steps; an FR3 without armature: 2.7 s predicted, 34 s taken).
double least_run_time(const Scenario& s, const LoopStiffness& loop);

/// A run that needs this many explicit steps or more is said before it
/// starts: slow on any machine (seconds at the least), and a count of the
/// loop's own, not of this machine's speed, so what is said does not
/// depend on where it runs (a sanitizer build is ten times slower).
inline constexpr double kSlowSteps = 1e6;

/// One note naming each of `laws` integrated by dopri5 (the explicit
/// adaptive scheme; rk4's step is fixed, cvode_bdf is not held to the
/// rate) that needs kSlowSteps or more, with its rate and least time here;
/// "" when none does.
std::string slow_loop_note(const Scenario& s, const std::vector<ControllerSpec>& laws);

}  // namespace elbench::scenario
