#include "elbench/scenario/yaml_node.hpp"

#include <cmath>
#include <sstream>

#include "elbench/scenario/marked_tree.hpp"
#include "elbench/scenario/overrides.hpp"
#include "elbench/scenario/scenario_error.hpp"

namespace elbench::scenario {
namespace {

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string kind(const YAML::Node& n) {
  if (n.IsMap()) return "mapping";
  if (n.IsSequence()) return "list";
  if (n.IsNull()) return "null";
  return "'" + n.Scalar() + "'";
}

}  // namespace

std::string YamlNode::location() const {
  // A node an override put in the tree is that override's, whatever path it
  // has now (an entry renamed by its new type, say); the last one wins.
  const auto& overrides = source_->overrides;
  for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {
    for (const auto& n : o->nodes) {
      if (node_ && node_.is(n)) return o->origin + " " + o->text;
    }
  }
  for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {
    if (path_ == o->path || path_.rfind(o->path + ".", 0) == 0) return o->origin + " " + o->text;
  }
  // A copy's nodes all read line 0, column 0: its marks are the original's.
  YAML::Mark m = source_->marked ? source_->marked->mark_at(path_)
                                 : (node_ && !node_.Mark().is_null()) ? node_.Mark() : fallback_;
  if (m.is_null()) m = YAML::Mark();  // line 0, column 0
  std::ostringstream os;
  os << source_->file << ":" << m.line + 1 << ":" << m.column + 1;
  return os.str();
}

void YamlNode::fail(const std::string& message) const { throw ScenarioError(location(), path_, message); }

YamlNode YamlNode::child(YAML::Node n, const std::string& key) const {
  const YAML::Mark here = (node_ && !node_.Mark().is_null()) ? node_.Mark() : fallback_;
  return YamlNode(std::move(n), join(path_, key), *source_, here);
}

std::string YamlNode::key_text(const YAML::Node& key) const {
  if (!key.IsScalar()) YamlNode(key, path_, *source_, fallback_).fail("a key must be a name, got a " + kind(key));
  return key.Scalar();
}

std::vector<std::string> YamlNode::keys() const {
  if (!is_map()) fail("must be a mapping, got " + kind(node_));
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(key_text(kv.first));
  return out;
}

void YamlNode::expect_keys(std::initializer_list<const char*> allowed) const {
  if (!is_map()) fail("must be a mapping, got " + kind(node_));
  for (const auto& kv : node_) {
    const std::string key = key_text(kv.first);
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (known) continue;
    std::string valid;
    for (const char* a : allowed) valid += (valid.empty() ? "" : ", ") + std::string(a);
    YamlNode(kv.first, join(path_, key), *source_, fallback_).fail("unknown key; valid keys: " + valid);
  }
}

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  if (!is_map()) fail("must be a mapping, got " + kind(node_));
  const YAML::Node& self = node_;
  YAML::Node n = self[key];
  if (!n.IsDefined()) return std::nullopt;
  return child(n, key);
}

YamlNode YamlNode::get(const std::string& key) const {
  auto n = find(key);
  if (!n) throw ScenarioError(location(), join(path_, key), "missing required key");
  return *n;
}

std::vector<YamlNode> YamlNode::elements() const {
  if (!is_sequence()) fail("must be a list, got " + kind(node_));
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(child(node_[i], std::to_string(i)));
  return out;
}

std::optional<double> YamlNode::finite_number() const {
  if (!node_.IsScalar()) return std::nullopt;
  double v = 0.0;
  if (!YAML::convert<double>::decode(node_, v) || !std::isfinite(v)) return std::nullopt;
  return v;
}

double YamlNode::number() const {
  if (!node_.IsScalar()) fail("must be a number, got " + kind(node_));
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("must be a finite number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail("must be a finite number, got '" + node_.Scalar() + "'");
  return v;
}

std::vector<double> YamlNode::numbers(std::size_t n) const {
  if (!is_sequence()) fail("must be a list of " + (n ? std::to_string(n) + " numbers" : "numbers") + ", got " + kind(node_));
  if (n ? node_.size() != n : node_.size() == 0) {
    fail("must be a list of " + (n ? std::to_string(n) : std::string("at least 1")) + " numbers, got " +
         std::to_string(node_.size()));
  }
  std::vector<double> out;
  for (const auto& e : elements()) out.push_back(e.number());
  return out;
}

std::vector<double> YamlNode::number_or_list() const { return is_sequence() ? numbers() : std::vector<double>{number()}; }

std::string YamlNode::text() const {
  if (!node_.IsScalar()) fail("must be a text, got " + kind(node_));
  return node_.Scalar();
}

YamlNode YamlNode::locate(const std::string& relative) const {
  // Recursive on purpose: assigning a YAML::Node writes into the tree
  // instead of rebinding the handle, so a loop variable cannot be reused.
  if (relative.empty()) return *this;
  const auto dot = relative.find('.');
  const std::string part = relative.substr(0, dot);
  const std::string rest = dot == std::string::npos ? "" : relative.substr(dot + 1);
  if (is_map()) {
    const auto next = find(part);
    return next ? next->locate(rest) : *this;
  }
  const auto index = list_index(part);
  if (is_sequence() && index && *index < node_.size()) return child(node_[*index], part).locate(rest);
  return *this;
}

YamlNode YamlNode::locate_key(const std::string& relative) const {
  const auto dot = relative.rfind('.');
  const YamlNode parent = dot == std::string::npos ? *this : locate(relative.substr(0, dot));
  const std::string key = dot == std::string::npos ? relative : relative.substr(dot + 1);
  if (parent.is_map()) {
    for (const auto& kv : parent.node_) {
      if (kv.first.IsScalar() && kv.first.Scalar() == key) return YamlNode(kv.first, join(parent.path_, key), *source_, fallback_);
    }
  }
  return locate(relative);
}

}  // namespace elbench::scenario
