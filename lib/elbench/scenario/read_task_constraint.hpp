// The `constraint:` section: which constraint is the run's true one. The
// joints' bound (`bounds:`, the default) or a box on the tip's position
// around the reference's tip (docs/scenario.md, "Constraints in task space").
#pragma once

#include "elbench/scenario/scenario.hpp"
#include "elbench/scenario/yaml_node.hpp"

namespace elbench::scenario {

/// Reads `constraint:` into s.problem.task_bound (none for `space: joint`);
/// after the plant, `initial:` and `reference:`.
void read_constraint(const YamlNode& n, Scenario& s);

}  // namespace elbench::scenario
