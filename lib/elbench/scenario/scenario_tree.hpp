// The scenario as a YAML tree, for code inside scenario/ that edits the tree
// before it is validated (sweeps). Sees yaml-cpp; not for use outside scenario/.
#pragma once

#include <string>
#include <yaml-cpp/yaml.h>

#include "elbench/scenario/plant_cache.hpp"
#include "elbench/scenario/scenario.hpp"
#include "elbench/scenario/yaml_node.hpp"

namespace elbench::scenario {

/// The YAML document of a scenario file: a mapping (ScenarioError otherwise,
/// with FILE:LINE:COL for syntax errors, NUL bytes, an empty file).
YAML::Node parse_yaml_document(const std::string& text, const std::string& file);

/// A tree as one line of flow YAML, numbers to 17 digits: the same values
/// give the same text, whichever way their file or --set wrote them.
std::string emitted(const YAML::Node& n);

/// Validates a (possibly overridden) tree into a Scenario; its plants come
/// from `plants`, so the simulated plant and every law's model are one object.
Scenario build_scenario(const YAML::Node& root, const Source& source, PlantCache& plants);

}  // namespace elbench::scenario
