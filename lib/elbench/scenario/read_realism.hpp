// The `sensing:` and `actuation:` sections: what a digital controller
// measures and what its commands go through (docs/realism.md).
#pragma once

#include "elbench/scenario/scenario.hpp"
#include "elbench/scenario/yaml_node.hpp"

namespace elbench::scenario {

/// Reads `sensing:` into s.problem.sensing; `simulation:` must be read
/// first (the effects act at its control rate, sampled control only).
void read_sensing(const YamlNode& n, Scenario& s);

/// Reads `actuation:` into s.problem.actuation, after `simulation:`.
void read_actuation(const YamlNode& n, Scenario& s);

}  // namespace elbench::scenario
