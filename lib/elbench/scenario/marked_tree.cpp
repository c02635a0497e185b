#include "elbench/scenario/marked_tree.hpp"

#include <sstream>

#include "elbench/scenario/overrides.hpp"

namespace elbench::scenario {
namespace {

/// The mark of the deepest node below `node` on `parts[i..]`. Recursive:
/// assigning a YAML::Node writes into the tree, so a loop cannot rebind one.
YAML::Mark deepest_mark(const YAML::Node& node, const std::vector<std::string>& parts, std::size_t i) {
  if (i == parts.size()) return node.Mark();
  const std::string& part = parts[i];
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (kv.first.IsScalar() && kv.first.Scalar() == part) return deepest_mark(kv.second, parts, i + 1);
    }
  } else if (node.IsSequence()) {
    if (const auto index = list_index(part); index && *index < node.size()) {
      return deepest_mark(node[*index], parts, i + 1);
    }
    for (const auto& entry : node) {
      if (entry_name(entry) == part) return deepest_mark(entry, parts, i + 1);
    }
  }
  return node.Mark();
}

}  // namespace

YAML::Node MarkedTree::copy() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return YAML::Clone(root_);
}

YAML::Mark MarkedTree::mark_at(const std::string& path) const {
  std::vector<std::string> parts;
  std::istringstream is(path);
  for (std::string p; std::getline(is, p, '.');) parts.push_back(p);
  const std::lock_guard<std::mutex> lock(mutex_);
  return deepest_mark(root_, parts, 0);
}

}  // namespace elbench::scenario
