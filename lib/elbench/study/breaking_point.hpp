// Breaking points: along one axis of a scenario (payload, noise σ, delay,
// torque limit, disturbance, control rate), the value where a law stops
// keeping its bound in at least a stated share of replicas, bracketed by
// bisection. The robustness score a constraint benchmark publishes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "elbench/stats/intervals.hpp"
#include "elbench/study/ensemble.hpp"

namespace elbench::study {

/// What to search, and how hard.
struct AxisSearch {
  double from = 0.0;   ///< the easy end, where a law is expected to keep its bound
  double to = 1.0;     ///< the hard end, where it is expected not to
  bool log = false;    ///< bisect in log space (both ends > 0, same sign)
  int steps = 6;       ///< bisection steps after the two ends
  double share = 0.5;  ///< a law holds at a value when at least this share of replicas kept its bound to the end
  RepeatOptions repeat{6, kDefaultPerturbation};
};

/// One evaluated value: how many replicas kept the bound over the whole run.
struct AxisPoint {
  double value;
  long kept;       ///< replicas that completed with the true constraint kept
  long replicas;
  bool holds;      ///< kept ≥ share · replicas
  stats::Interval kept_share;  ///< with its 95 % Clopper–Pearson interval
};

enum class BreakVerdict {
  bracketed,         ///< holds at `holds_at`, not at `breaks_at`: the breaking point lies between
  holds_throughout,  ///< holds at the hard end already
  fails_at_from,     ///< does not hold at the easy end
};

inline const char* to_string(BreakVerdict v) {
  switch (v) {
    case BreakVerdict::bracketed: return "bracketed";
    case BreakVerdict::holds_throughout: return "holds_throughout";
    case BreakVerdict::fails_at_from: return "fails_at_from";
  }
  return "?";
}

struct BreakingPoint {
  std::string controller;
  BreakVerdict verdict = BreakVerdict::bracketed;
  double holds_at = 0.0, breaks_at = 0.0;  ///< the bracket (bracketed only; NaN otherwise)
  std::vector<AxisPoint> points;           ///< every evaluated value, in evaluation order
  /// Why the bisection stopped before its steps: the scenario refused a
  /// midpoint (a key that takes whole periods or counts), with its message.
  std::string stopped_early;
};

/// Searches every controller of `controllers` (names of the scenario's)
/// along the axis: both ends first, then `steps` bisections of the bracket.
/// `scenario_at(v)` is the scenario with the axis at v; it throws
/// ScenarioError for a value the scenario refuses: at an end that is the
/// caller's error (rethrown), at a midpoint it ends the bisection with the
/// bracket so far (`stopped_early`). Each value runs R replicas of the law
/// (RepeatOptions), in parallel on `threads`.
std::vector<BreakingPoint> find_breaking_points(const std::function<scenario::Scenario(double)>& scenario_at,
                                                const std::vector<std::string>& controllers, const AxisSearch& search,
                                                unsigned threads = 0);

}  // namespace elbench::study
