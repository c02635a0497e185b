// What every YAML tree of a scenario must meet before the loader walks it,
// whether it comes from the file or from a --set value: no key given twice,
// and a bounded size and depth.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <yaml-cpp/yaml.h>

namespace elbench::scenario {

/// A node's place for a message: "FILE:LINE:COL", or the --set it came from.
using MarkLocation = std::function<std::string(const YAML::Mark&)>;

/// Deeper nesting than this is refused: every walk of the tree recurses.
constexpr int kMaxYamlDepth = 64;

/// Throws ScenarioError, located by `where` and named by its key path under
/// `path`, at a key given twice in one mapping (yaml-cpp keeps the first
/// and drops the second unvalidated), at more than 100 000 values once
/// aliases are expanded (nested aliases multiply: "billion laughs"), or at
/// nesting deeper than kMaxYamlDepth.
void check_yaml_tree(const YAML::Node& node, const MarkLocation& where, const std::string& path = "");

/// The line (from 1) where flow brackets nest deeper than kMaxYamlDepth, if
/// any: yaml-cpp parses flow collections recursively, so this is checked on
/// the text before it does (a quoted bracket may count; no real file nests
/// 64 levels).
std::optional<std::size_t> too_deep_flow_line(const std::string& text);

}  // namespace elbench::scenario
