// Said before a run, not after it: an arm whose joint moves almost no
// inertia makes every law's loop stiff there (one FR3 study took 217 s
// without its motors' armature and 2.6 s with it, silently).
#pragma once

#include <string>
#include <vector>

#include "elbench/scenario/scenario.hpp"

namespace elbench::scenario {

/// Below this effective inertia (kg·m², or kg for a prismatic joint) a
/// joint is said to be stiff: a law with a unit gain (1 N·m per rad/s) gives
/// its loop a rate of 1/m_eff = 1e3 1/s there, which explicit solvers must
/// resolve with steps under 3.3 ms (dopri5's real stability bound 3.3/rate).
inline constexpr double kStiffInertia = 1e-3;

/// One joint's smallest effective inertia along the reference, and what it
/// means for a loop there.
struct JointStiffness {
  std::string joint;
  double inertia = 0.0;       ///< m_eff = 1/(M⁻¹)_ii, its smallest (kg·m², or kg)
  double time = 0.0;          ///< where on the reference (s)
  double acceleration = 0.0;  ///< the disturbance's amplitude over m_eff (rad/s², or m/s²); 0 without one
  bool stiff() const { return inertia < kStiffInertia; }
  /// A unit gain's (1 N·m per rad/s) loop rate there (1/s).
  double rate() const { return 1.0 / inertia; }
  /// The explicit step that rate allows (dopri5's real stability bound 3.3/rate, s).
  double explicit_step() const { return 3.3 / rate(); }
  /// The armature that lifts it to kStiffInertia (0 when not stiff).
  double armature_to_lift() const { return stiff() ? kStiffInertia - inertia : 0.0; }
};

/// Every joint's, over 101 poses of the reference over the run, without
/// payload.
std::vector<JointStiffness> joint_stiffness(const Scenario& s);

/// One warning line naming each joint whose smallest effective inertia
/// m_eff,i = 1/(M⁻¹)_ii along the reference (101 poses over the run,
/// without payload) is under kStiffInertia, the loop rate and step that
/// makes, and the armature that would lift it to kStiffInertia; "" when
/// none is.
std::string stiffness_warning(const Scenario& s);

/// Says stiffness_warning(s) on stderr, once per process, where there is one:
/// for a scenario as its file gives it, before its run (parse_scenario, a
/// template's base), not for each draw a sweep or a tune varies it into.
void warn_if_stiff(const Scenario& s);

}  // namespace elbench::scenario
