#include "elbench/scenario/overrides.hpp"

#include <sstream>

#include "elbench/scenario/scenario_error.hpp"

namespace elbench::scenario {
namespace {

bool is_index(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

/// The name a controller entry answers to: its `name`, else its `type`.
std::string entry_name(const YAML::Node& entry) {
  if (!entry.IsMap()) return "";
  for (const char* key : {"name", "type"}) {
    const YAML::Node n = entry[key];
    if (n && n.IsScalar()) return n.Scalar();
  }
  return "";
}

}  // namespace

void apply_overrides(YAML::Node& root, const std::vector<std::string>& sets, Source& source,
                     const std::string& origin) {
  for (const std::string& text : sets) {
    const std::string where = origin + " " + text;
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) throw ScenarioError(where, "", "expected key.path=value");
    const std::string path = text.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ScenarioError(where, path, "value is not valid YAML: " + e.msg);
    }
    std::vector<std::string> parts;
    std::istringstream is(path);
    for (std::string p; std::getline(is, p, '.');) parts.push_back(p);

    if (!root.IsMap()) throw ScenarioError(where, path, "the scenario is not a mapping");
    YAML::Node cur = root;
    std::string canonical;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string& part = parts[i];
      if (part.empty()) throw ScenarioError(where, path, "empty key in path");
      const bool last = i + 1 == parts.size();
      const std::string here = canonical;  // the path so far, for messages
      if (cur.IsSequence()) {
        std::size_t index = cur.size();
        if (is_index(part)) {
          index = std::stoul(part);
        } else {
          for (std::size_t k = 0; k < cur.size(); ++k) {
            if (entry_name(cur[k]) == part) index = k;
          }
        }
        if (index >= cur.size()) {
          throw ScenarioError(where, path, "no element '" + part + "' in " + here + " (" + std::to_string(cur.size()) +
                                               " elements, indices from 0)");
        }
        // Controllers are addressed by name in key paths, other lists by index.
        const std::string name = entry_name(cur[index]);
        canonical += (canonical.empty() ? "" : ".") + (here == "controllers" && !name.empty() ? name : std::to_string(index));
        if (last) {
          cur[index] = value;
        } else {
          YAML::Node next = cur[index];
          cur.reset(next);
        }
        continue;
      }
      // A null section (e.g. `torque_limit:` left empty) becomes a mapping:
      // assigning through `cur` writes into the tree, which is what is meant here.
      if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);
      if (!cur.IsMap()) throw ScenarioError(where, path, "'" + here + "' is not a mapping, cannot set '" + part + "'");
      canonical += (canonical.empty() ? "" : ".") + part;
      if (last) {
        cur[part] = value;
      } else {
        if (!cur[part]) cur[part] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = cur[part];
        cur.reset(next);
      }
    }
    source.overrides.push_back({canonical, text, origin});
  }
}

}  // namespace elbench::scenario
