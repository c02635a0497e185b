// What a run simulates, besides the plant and the controller: its inputs.
#pragma once

#include <optional>
#include <vector>

#include "elbench/control/error_bound.hpp"
#include "elbench/model/payload_schedule.hpp"
#include "elbench/sim/actuation.hpp"
#include "elbench/sim/disturbance.hpp"
#include "elbench/sim/reference_trajectory.hpp"
#include "elbench/sim/sensing.hpp"

namespace elbench::sim {

/// Initial state, reference, bound and the schedules the simulator applies
/// (payloads, disturbance, actuator saturation) and the sensing and
/// actuation effects between plant and controller; every vector of dim n.
struct Problem {
  JointState initial;
  ReferenceTrajectory reference;
  control::ErrorBound bound;
  /// A box on the tip's position around the reference's tip, |p_k − p_ref,k|
  /// < b_k(t) on the base axes x, y, z (m, the paper's eq. 2 in shape):
  /// where set, the run's true constraint (the joints' bound still reported).
  std::optional<control::ErrorBound> task_bound;
  std::vector<model::PayloadEvent> payloads;
  Disturbance disturbance;
  std::optional<Vector> torque_limit;  ///< |τ_i| ≤ limit_i (N·m), actuator saturation
  SensingOptions sensing;
  ActuationOptions actuation;
};

}  // namespace elbench::sim
