// One closed-loop run: a plant, a controller, a problem and the options.
#pragma once

#include "elbench/sim/run_continuous.hpp"
#include "elbench/sim/run_sampled.hpp"

namespace elbench::sim {

/// Simulates `c` on `plant` (whose payload the run sets at each event) and
/// sends every log sample to `observer`. Never throws for numerical trouble:
/// that is the result's outcome and failure time.
template <class Plant>
RunResult simulate(Plant& plant, const Problem<Plant::dofs>& problem, const control::Controller<Plant::dofs>& c,
                   const SimulationOptions& opt, SampleObserver<Plant::dofs>& observer) {
  switch (opt.integrator) {
    case Integrator::dopri5: return run_dopri5(plant, problem, c, opt, observer);
    case Integrator::rk4: return run_rk4(plant, problem, c, opt, observer);
    case Integrator::sampled: return run_sampled(plant, problem, c, opt, observer);
  }
  return {};
}

}  // namespace elbench::sim
