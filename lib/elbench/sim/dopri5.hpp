// The adaptive Dormand–Prince 5(4) scheme with the spec's step control.
#pragma once

#include <memory>

#include "elbench/sim/scheme.hpp"

namespace elbench::sim {

/// The registry entry "dopri5".
SchemeType dopri5_type();

/// When a loop counts as stiff for dopri5: more than `steps_per_second`
/// accepted steps per simulated second in `windows` consecutive windows of
/// `window` s each. Its step is then held by stability, not accuracy, and
/// an implicit scheme takes far fewer.
struct StiffnessRule {
  double steps_per_second = 2000.0;
  double window = 0.05;  ///< s
  int windows = 3;
};

/// dopri5 that stops early once `rule` finds the loop stiff: advance()
/// then returns no Stop with t < t_end (the last accepted step's end) and
/// sets `stiff`, for the caller to go on with another scheme.
std::unique_ptr<Scheme> dopri5_until_stiff(const SimulationOptions& options, StiffnessRule rule, bool& stiff);

}  // namespace elbench::sim
