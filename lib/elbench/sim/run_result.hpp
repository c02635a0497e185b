// How a simulated run ended, what the true arm did against its bound, and
// what the run cost. Two verdicts, never one: the constraint is a property
// of the arm's true state; the end says what the software could do.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "elbench/model/joint_types.hpp"

namespace elbench::sim {

/// Why a run stopped.
enum class EndReason {
  completed,        ///< ran to the end
  law_domain_exit,  ///< the law's input, as the law measured it, left its domain (a bound or a funnel)
  step_floor,       ///< the solver's step fell below its floor: the loop is unresolved at this tolerance
  budget_exhausted, ///< the run used its work budget (simulation.work_budget) before its end
  diverged,         ///< a non-finite (or runaway) state or torque
  infeasible,       ///< the initial state breaks a precondition of the law's guarantee: not run
  /// Stopped where the true constraint was first left, under the stop rule
  /// (SimulationOptions::stop_at_violation): the run's use was decided
  /// then; its figures cover [0, t] only.
  stopped_at_violation,
  /// Stopped at the log sample where a torque budget of the design was
  /// broken for good (the completed run's p99 or RMS |τ| could no longer
  /// be within it): infeasible then; its figures cover [0, t] only.
  stopped_over_budget,
  /// Stopped at the log sample where the design's race decided it: the
  /// run's cost could no longer beat the design's threshold (a tuning
  /// candidate that cannot become the incumbent); its figures cover [0, t].
  stopped_by_race,
};

/// Every end reason, in enum order.
inline constexpr EndReason kEndReasons[] = {EndReason::completed,        EndReason::law_domain_exit,
                                            EndReason::step_floor,       EndReason::budget_exhausted,
                                            EndReason::diverged,         EndReason::infeasible,
                                            EndReason::stopped_at_violation, EndReason::stopped_over_budget,
                                            EndReason::stopped_by_race};

inline const char* to_string(EndReason r) {
  switch (r) {
    case EndReason::completed: return "completed";
    case EndReason::law_domain_exit: return "law_domain_exit";
    case EndReason::step_floor: return "step_floor";
    case EndReason::budget_exhausted: return "budget_exhausted";
    case EndReason::diverged: return "diverged";
    case EndReason::infeasible: return "infeasible";
    case EndReason::stopped_at_violation: return "stopped_at_violation";
    case EndReason::stopped_over_budget: return "stopped_over_budget";
    case EndReason::stopped_by_race: return "stopped_by_race";
  }
  return "?";
}

/// The run's end: why, when, and in words.
struct RunEnd {
  EndReason reason = EndReason::completed;
  double t = 0.0;  ///< s: the run's end time (the duration when completed, 0 when infeasible)
  /// For law_domain_exit the constraint left and where the true state was;
  /// for step_floor what could not be resolved; for infeasible the joint
  /// (1-based) and the broken condition; empty otherwise.
  std::string detail;
  /// law_domain_exit only: whether the true state was still inside the bound.
  std::optional<bool> true_state_inside;
  /// step_floor only: the error test, not a stage, failed at the floor
  /// (earlier outputs called that `diverged`).
  bool error_test_floor = false;
};

/// What a constraint bounds: each joint's angle, or the tip's position on the base axes x, y, z.
enum class ConstraintSpace { joint, task };

/// Did the true arm keep |e_k(t)| < b_k(t), up to the run's end? Checked on
/// the integrator's continuous solution (each accepted step's dense output),
/// on the plant's state whatever the law measured.
struct ConstraintVerdict {
  bool kept = true;
  double violated_at = std::numeric_limits<double>::quiet_NaN();  ///< s, the first crossing (±1e-9 s); NaN when kept
  /// 0-based coordinate that crossed (the joint, or the axis 0, 1, 2 for x, y, z); −1 when kept.
  int joint = -1;
  /// Largest |e_k|/b_k per coordinate over the metrics window, and over the
  /// whole run with t = 0 excluded; zero where no point was checked.
  Vector max_ratio_window, max_ratio_run;
  long window_points = 0;  ///< points checked inside the window (0: the run ended before it)
  ConstraintSpace space = ConstraintSpace::joint;
};

struct RunResult {
  RunEnd end;
  /// The scenario's true constraint: the task-space box where the problem
  /// has one, else the joints' bound.
  ConstraintVerdict constraint;
  /// The joints' bound, always (the per-joint bound metrics are its); the
  /// same as `constraint` without a task-space box.
  ConstraintVerdict joint_constraint;
  long accepted_steps = 0;
  long rejected_steps = 0;   ///< error-control and domain rejections (dopri5)
  long rhs_evaluations = 0;  ///< closed-loop (or plant, in sampled mode) evaluations
  /// s: where `integrator: auto` found the loop stiff and handed it to BDF
  /// (dopri5's steps under 1/2000 s, sim/dopri5.hpp's StiffnessRule); NaN:
  /// it never did, or another scheme ran.
  double stiff_at = std::numeric_limits<double>::quiet_NaN();

  bool completed() const { return end.reason == EndReason::completed; }
};

/// The single status that outputs carried before the two verdicts, derived
/// for one more release: "ok" (completed), "violated" (law_domain_exit, or
/// step_floor on a stage outside the law's domain, which it lumped
/// together), "diverged" (step_floor of the error test, as it said), or the
/// end reason's own name.
inline const char* legacy_status(const RunEnd& end) {
  switch (end.reason) {
    case EndReason::completed: return "ok";
    case EndReason::law_domain_exit: return "violated";
    case EndReason::step_floor: return end.error_test_floor ? "diverged" : "violated";
    default: return to_string(end.reason);
  }
}

}  // namespace elbench::sim
