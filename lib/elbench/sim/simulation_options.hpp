// How a scenario is integrated (docs/scenario.md).
#pragma once

#include <limits>
#include <string>

namespace elbench::sim {

/// When the controller acts: inside every integration stage, or as a
/// digital controller sampled at control_rate with a zero-order hold.
enum class ControlMode { continuous, sampled };

/// The scenario names of ControlMode, in its order: written once.
inline constexpr const char* kControlModeNames[] = {"continuous", "sampled"};

struct SimulationOptions {
  double duration = 150.0;             ///< s
  std::string integrator = "dopri5";   ///< an integration scheme's registry name
  ControlMode control = ControlMode::continuous;
  double rtol = 1e-7;        ///< adaptive schemes' relative tolerance
  double atol = 1e-9;        ///< adaptive schemes' absolute tolerance
  double max_step = 0.01;    ///< adaptive schemes' largest step (s)
  double first_step = 1e-4;  ///< adaptive schemes' first trial step (s)
  double min_step = 1e-12;   ///< a failing step shorter than this ends the run (s)
  double dt = 1e-4;          ///< fixed-step schemes' step (s)
  double control_rate = 1000.0;  ///< sampled: controller rate (Hz)
  double log_rate = 1000.0;      ///< metrics and trace sampling rate (Hz)
  /// Right-hand-side evaluations a run may use per simulated second: a
  /// stiff or runaway loop ends `budget_exhausted` instead of running for
  /// minutes. The shipped scenarios use at most 1.3e5 per second.
  double work_budget = 1e6;
  /// End the run at the first accepted step on which the true constraint
  /// is left (EndReason::stopped_at_violation): for designs whose use of a
  /// run is decided then (tune: an infeasible candidate costs by how long
  /// it held). Off: every run goes to its end, as a table's must.
  bool stop_at_violation = false;
  /// The metrics window [window_start, window_end] (s): the true
  /// constraint's margin figures are taken over it (the scenario's window).
  double window_start = 0.0;
  double window_end = std::numeric_limits<double>::infinity();
};

}  // namespace elbench::sim
