#include "elbench/scenario/yaml_tree_check.hpp"

#include <map>

#include "elbench/scenario/scenario_error.hpp"

namespace elbench::scenario {
namespace {

constexpr long kMaxNodes = 100000;

void check(const YAML::Node& node, const MarkLocation& where, const std::string& path, int depth, long& visited) {
  if (++visited > kMaxNodes) {
    throw ScenarioError(where(node.Mark()), path,
                        "the scenario has more than " + std::to_string(kMaxNodes) +
                            " values with its aliases expanded (nested '*' references?)");
  }
  if (depth > kMaxYamlDepth) {
    throw ScenarioError(where(node.Mark()), "", "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep");
  }
  const auto inside = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) check(node[i], where, inside(std::to_string(i)), depth + 1, visited);
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Mark> seen;
  for (const auto& pair : node) {
    const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : "?";
    if (pair.first.IsScalar()) {
      const auto [first, fresh] = seen.emplace(key, pair.first.Mark());
      if (!fresh) {
        throw ScenarioError(where(pair.first.Mark()), inside(key),
                            "duplicate key (first at line " + std::to_string(first->second.line + 1) + ")");
      }
    }
    check(pair.second, where, inside(key), depth + 1, visited);
  }
}

}  // namespace

void check_yaml_tree(const YAML::Node& node, const MarkLocation& where, const std::string& path) {
  long visited = 0;
  check(node, where, path, 0, visited);
}

std::optional<std::size_t> too_deep_flow_line(const std::string& text) {
  for (std::size_t i = 0, depth = 0, line = 1; i < text.size(); ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] == '[' || text[i] == '{') ++depth;
    if ((text[i] == ']' || text[i] == '}') && depth > 0) --depth;
    if (depth > static_cast<std::size_t>(kMaxYamlDepth)) return line;
  }
  return std::nullopt;
}

}  // namespace elbench::scenario
