// How a simulated run ended, and what it cost.
#pragma once

#include <limits>
#include <string>

namespace elbench::sim {

enum class Outcome {
  ok,        ///< ran to the end
  violated,  ///< a barrier law could not be evaluated: |e_i| reached b_i
  diverged,  ///< a non-finite (or runaway) state or torque
  budget_exhausted,  ///< the run used its work budget (simulation.work_budget) before its end
};

/// Every outcome, in enum order.
inline constexpr Outcome kOutcomes[] = {Outcome::ok, Outcome::violated, Outcome::diverged, Outcome::budget_exhausted};

inline const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::ok: return "ok";
    case Outcome::violated: return "violated";
    case Outcome::diverged: return "diverged";
    case Outcome::budget_exhausted: return "budget_exhausted";
  }
  return "?";
}

struct RunResult {
  Outcome outcome = Outcome::ok;
  double t_fail = std::numeric_limits<double>::quiet_NaN();  ///< s; NaN when ok
  long accepted_steps = 0;
  long rejected_steps = 0;   ///< error-control and domain rejections (dopri5)
  long rhs_evaluations = 0;  ///< closed-loop (or plant, in sampled mode) evaluations
};

}  // namespace elbench::sim
