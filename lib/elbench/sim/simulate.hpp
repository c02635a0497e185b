// One closed-loop run: a plant, a controller, a problem and the options.
#pragma once

#include "elbench/control/controller.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/sim/problem.hpp"
#include "elbench/sim/run_result.hpp"
#include "elbench/sim/sample.hpp"
#include "elbench/sim/simulation_options.hpp"

namespace elbench::sim {

/// Simulates `controller` on `plant` under `problem` and sends every log
/// sample to `observer`. Events cut the run into segments that the scheme
/// `options.integrator` integrates: payload attach/detach (the plant's
/// payload changes there) and, for sampled control, every control period
/// (the law is sampled there and its torque held). Never throws for
/// numerical trouble: that is the result's outcome and failure time. Throws
/// std::invalid_argument when sizes disagree or the scheme is unknown.
RunResult simulate(const model::Plant& plant, const control::Controller& controller, const Problem& problem,
                   const SimulationOptions& options, SampleObserver& observer);

}  // namespace elbench::sim
