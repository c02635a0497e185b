#include "elbench/scenario/overrides.hpp"

#include <sstream>

#include "elbench/base/utf8.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/scenario/yaml_tree_check.hpp"

namespace elbench::scenario {
namespace {

/// What follows a flow collection's closing bracket (`[2,2] junk` → "junk"),
/// which yaml-cpp drops without a word; "" when nothing does, or the value is
/// no flow collection (a plain scalar keeps its spaces: `a b` is one value).
std::string trailing_text(const std::string& value) {
  const auto start = value.find_first_not_of(" \t");
  if (start == std::string::npos || (value[start] != '[' && value[start] != '{')) return "";
  int depth = 0;
  char quote = 0, previous = 0;  // previous: the last character outside quotes that is not a space
  for (std::size_t i = start; i < value.size(); ++i) {
    const char c = value[i];
    if (quote) {
      if (c == '\\' && quote == '"') ++i;  // an escaped character inside "…"
      else if (c == quote) quote = 0;
      continue;
    }
    // A quote opens a scalar only where one starts: [o'brien] is plain.
    const bool scalar_start = previous == '[' || previous == '{' || previous == ',' || previous == ':';
    if (c != ' ' && c != '\t') previous = c;
    if ((c == '"' || c == '\'') && scalar_start) quote = c;
    else if (c == '[' || c == '{') ++depth;
    else if ((c == ']' || c == '}') && --depth == 0) {
      const std::string rest = value.substr(i + 1);
      const auto next = rest.find_first_not_of(" \t");
      if (next == std::string::npos || rest[next] == '#') return "";
      return rest.substr(next);
    }
  }
  return "";  // unbalanced: yaml-cpp reports it
}

/// The text as one line for messages: a line break would split the message.
std::string one_line(std::string text) {
  for (std::size_t i = 0; (i = text.find_first_of("\r\n", i)) != std::string::npos;) {
    text.replace(i, 1, text[i] == '\n' ? "\\n" : "\\r");
  }
  return text;
}

/// `node` and every node inside it.
void collect_nodes(const YAML::Node& node, std::vector<YAML::Node>& out) {
  out.push_back(node);
  if (node.IsSequence()) {
    for (const auto& e : node) collect_nodes(e, out);
  } else if (node.IsMap()) {
    for (const auto& kv : node) {
      collect_nodes(kv.first, out);
      collect_nodes(kv.second, out);
    }
  }
}

}  // namespace

bool is_index(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

std::optional<std::size_t> list_index(const std::string& part) {
  if (!is_index(part) || part.size() > 9) return std::nullopt;
  return static_cast<std::size_t>(std::stoul(part));
}

std::string entry_name(const YAML::Node& entry) {
  if (!entry.IsMap()) return "";
  for (const char* key : {"name", "type"}) {
    const YAML::Node n = entry[key];
    if (n && n.IsScalar()) return n.Scalar();
  }
  return "";
}

void apply_overrides(YAML::Node& root, const std::vector<std::string>& sets, Source& source,
                     const std::string& origin) {
  for (const std::string& text : sets) {
    const std::string where = origin + " " + one_line(text);
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) throw ScenarioError(where, "", "expected key.path=value");
    const std::string path = text.substr(0, eq);
    // A --set is one line: tune writes its sets one a line (tuned_sets.txt),
    // and a line break there would smuggle in another set.
    if (text.find_first_of("\n\r") != std::string::npos) {
      throw ScenarioError(where, path.substr(0, path.find_first_of("\n\r")),
                          "a line break: a --set is one line (a list or map in flow style: [1, 2], {a: 1})");
    }
    if (first_invalid_utf8(text)) throw ScenarioError(where, "", "not valid UTF-8 text");
    if (too_deep_flow_line(text.substr(eq + 1))) {
      throw ScenarioError(where, path, "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep");
    }
    YAML::Node value;
    try {
      value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ScenarioError(where, path, "value is not valid YAML: " + e.msg);
    }
    if (const std::string junk = trailing_text(text.substr(eq + 1)); !junk.empty()) {
      throw ScenarioError(where, path, "text after the value: '" + junk + "'");
    }
    // The same rules as the file's tree: a key twice in a flow map
    // (`plant={radius: 0.05, radius: -1}`) would keep the first unchecked.
    check_yaml_tree(value, [&](const YAML::Mark&) { return where; }, path);
    std::vector<std::string> parts;
    std::istringstream is(path);
    for (std::string p; std::getline(is, p, '.');) parts.push_back(p);
    // Each missing key of the path becomes a mapping: bound the path as the
    // value is bounded, so the merged tree stays walkable.
    if (parts.size() > static_cast<std::size_t>(kMaxYamlDepth)) {
      throw ScenarioError(where, path, "a path of more than " + std::to_string(kMaxYamlDepth) + " keys");
    }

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
          // Beyond 9 digits no list is that long: "no element" below, not stoul's overflow.
          if (part.size() <= 9) index = std::stoul(part);
        } else {
          for (std::size_t k = 0; k < cur.size(); ++k) {
            if (entry_name(cur[k]) == part) index = k;
          }
        }
        // `+` (or the index one past the end) appends, so a run can add a
        // controller (or a payload, a move) to a scenario without counting
        // its list: --set 'controllers.+={type: mine}'.
        const bool append = part == "+" || (is_index(part) && part.size() <= 9 && index == cur.size());
        if (last && append) {
          cur.push_back(value);
          const std::string name = entry_name(value);
          canonical += (canonical.empty() ? "" : ".") +
                       (here == "controllers" && !name.empty() ? name : std::to_string(index));
          continue;
        }
        if (index >= cur.size()) {
          throw ScenarioError(where, path, "no element '" + part + "' in " + here + " (" + std::to_string(cur.size()) +
                                               " elements, indices from 0; '+' or index " +
                                               std::to_string(cur.size()) + " appends)");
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
    Source::Override o{canonical, one_line(text), origin, {}};
    collect_nodes(value, o.nodes);
    source.overrides.push_back(std::move(o));
  }
}

}  // namespace elbench::scenario
