// `--set key.path=value`: overrides applied to the YAML tree before validation.
#pragma once

#include <optional>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "elbench/scenario/yaml_node.hpp"

namespace elbench::scenario {

/// Whether a key path's part is a list index (digits only).
bool is_index(const std::string& part);

/// `part` as a list index when it is digits only and short enough to be one
/// (no list has a billion elements; std::stoul would throw past 20 digits).
std::optional<std::size_t> list_index(const std::string& part);

/// The name a list entry answers to in key paths (`controllers.NAME`): its
/// `name`, else its `type`; "" for an entry that is no mapping.
std::string entry_name(const YAML::Node& entry);

/// Applies each "key.path=value" (value in YAML flow syntax) to `root`.
/// List elements are addressed by index from 0; `controllers.NAME` by an
/// entry's name (or type, when it has no name). Records each override's
/// canonical path in `source` so later errors point at the --set.
/// Throws ScenarioError for a malformed override or a path that does not fit.
void apply_overrides(YAML::Node& root, const std::vector<std::string>& sets, Source& source,
                     const std::string& origin = "--set");

}  // namespace elbench::scenario
