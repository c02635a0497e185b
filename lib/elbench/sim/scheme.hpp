// Integration schemes: how the simulator advances the closed loop between
// two events. An open registry: dopri5 and rk4 are the library's own.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "elbench/base/registry.hpp"
#include "elbench/sim/ode_system.hpp"
#include "elbench/sim/run_result.hpp"
#include "elbench/sim/simulation_options.hpp"

namespace elbench::sim {

/// Why a scheme stopped early, and where: the last accepted time.
struct Stop {
  /// The stage failure that stopped it; none: the error test still failed
  /// at the step floor (simulation.min_step).
  StageFailure failure;
  double t;  ///< s
};

/// The state anywhere on the step just accepted: the scheme's dense output
/// (dopri5, CVODE) or its interpolant (rk4, linear).
class StepInterpolant {
 public:
  /// x(t) for t in the step, into `x` (sized as the state; no allocation).
  virtual void at(double t, OdeSystem::State& x) const = 0;
  /// Interior points worth checking besides the step's end: a dense output
  /// can bulge between the ends; a linear interpolant cannot.
  virtual int interior_points() const = 0;
  /// The state at the step's end, as accepted (no interpolation needed).
  virtual const OdeSystem::State& end() const = 0;

 protected:
  ~StepInterpolant() = default;
};

/// What the simulator does with every accepted step: checks the true
/// constraint on it and logs the grid's samples inside it.
class StepSink {
 public:
  virtual void accepted(double t0, double t1, const StepInterpolant& x) = 0;

 protected:
  ~StepSink() = default;
};

/// Advances an OdeSystem over segments with no event inside. One object per
/// run: it may carry a step size or derivative from one segment to the next.
class Scheme {
 public:
  virtual ~Scheme() = default;
  /// From (t, x) to t_end: on success t == t_end and x is the state there;
  /// every accepted step is sent to `sink` on the way. Counts steps into
  /// `counters`. A failure is a Stop, never an exception.
  virtual std::optional<Stop> advance(OdeSystem& sys, double& t, OdeSystem::State& x, double t_end, StepSink& sink,
                                      RunResult& counters) = 0;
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

}  // namespace elbench::sim
