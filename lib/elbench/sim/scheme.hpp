// Integration schemes: how the simulator advances the closed loop between
// two events. An open registry: dopri5 and rk4 are the library's own.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "elbench/base/registry.hpp"
#include "elbench/sim/log_grid.hpp"
#include "elbench/sim/ode_system.hpp"
#include "elbench/sim/run_result.hpp"
#include "elbench/sim/simulation_options.hpp"

namespace elbench::sim {

/// Where and why a run stopped early.
struct Stop {
  Outcome outcome;
  double t;  ///< s
};

/// Receives the state at a log time (dense output or interpolation).
using LogEmit = std::function<void(double t, const OdeSystem::State& x)>;

/// Advances an OdeSystem over segments with no event inside. One object per
/// run: it may carry a step size or derivative from one segment to the next.
class Scheme {
 public:
  virtual ~Scheme() = default;
  /// From (t, x) to t_end: on success t == t_end and x is the state there;
  /// every log time of `grid` up to t_end is sent to `emit` on the way.
  /// Counts steps into `counters`. A failure is a Stop, never an exception.
  virtual std::optional<Stop> advance(OdeSystem& sys, double& t, OdeSystem::State& x, double t_end, LogGrid& grid,
                                      const LogEmit& emit, RunResult& counters) = 0;
  /// The system changed at the current time (an event): forget what was
  /// carried over (a first-same-as-last derivative).
  virtual void restart() {}
};

/// A registered scheme: `simulation: {integrator: NAME}`.
struct SchemeType {
  std::string name;
  std::string summary;  ///< one line for --help
  std::function<std::unique_ptr<Scheme>(const SimulationOptions&)> make;
  /// The options it uses, for reports: "rtol 1e-07, atol 1e-09, max step 0.01 s".
  std::function<std::string(const SimulationOptions&)> settings;
};

/// "NAME (its settings)", e.g. "rk4 (dt 0.0001 s)", for reports.
std::string describe_scheme(const std::string& name, const SimulationOptions& options);

/// The settings an adaptive scheme reads: tolerances and the largest step.
std::string adaptive_settings(const SimulationOptions& options);

/// Every known scheme: the library's own, then whatever code outside it adds.
Registry<SchemeType>& scheme_types();

/// A state this large is a runaway even if still finite (rad, rad/s, gains).
inline constexpr double kRunaway = 1e10;

/// Whether every entry is finite and below kRunaway.
bool sane(const OdeSystem::State& x);

/// The outcome a stage failure means: violated (outside a law's domain),
/// budget_exhausted, or diverged.
inline Outcome outcome_of(StageFailure f) {
  if (f == StageFailure::outside_domain) return Outcome::violated;
  if (f == StageFailure::over_budget) return Outcome::budget_exhausted;
  return Outcome::diverged;
}

}  // namespace elbench::sim
