// A YAML node that knows its key path and where it came from, so every
// error can say FILE:LINE:COL (or the --set that put it there) and the key.
// The only part of elbench besides load_scenario.cpp that sees yaml-cpp.
#pragma once

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace elbench::scenario {

class MarkedTree;

/// The file being read and the --set overrides applied to it.
struct Source {
  std::string file;
  struct Override {
    std::string path;             ///< canonical key path it replaced
    std::string text;             ///< as typed, "path=value"
    std::string origin = "--set";  ///< who set it: "--set", "sweep draw", "sweep grid"
    std::vector<YAML::Node> nodes;  ///< the value it put in the tree and every node inside it
  };
  std::vector<Override> overrides;
  /// Set when the tree is a copy (which has no marks): the tree it was copied
  /// from, where a node's FILE:LINE:COL is found by its key path.
  std::shared_ptr<const MarkedTree> marked;
};

class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string path, const Source& source, YAML::Mark fallback_mark)
      : node_(std::move(node)), path_(std::move(path)), source_(&source), fallback_(fallback_mark) {}

  YamlNode(const YamlNode&) = default;
  /// Deleted: YAML::Node's assignment writes into the tree, it does not rebind.
  YamlNode& operator=(const YamlNode&) = delete;

  const std::string& path() const { return path_; }
  /// The file (and overrides) this node was read from.
  const Source& source() const { return *source_; }
  bool is_null() const { return !node_ || node_.IsNull(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_map() const { return node_.IsMap(); }

  /// Throws ScenarioError at this node: `LOCATION: path: message`.
  [[noreturn]] void fail(const std::string& message) const;

  /// Requires a mapping whose keys are all in `allowed`.
  void expect_keys(std::initializer_list<const char*> allowed) const;
  /// Requires a mapping; returns its keys in file order.
  std::vector<std::string> keys() const;
  /// A child of a mapping; nullopt when absent.
  std::optional<YamlNode> find(const std::string& key) const;
  /// A child that must exist (else an error at this mapping's mark).
  YamlNode get(const std::string& key) const;
  /// Elements of a sequence; `path_suffix(i)` names element i in key paths.
  std::vector<YamlNode> elements() const;

  /// A finite number.
  double number() const;
  /// The scalar as a finite number, or nullopt (text, a list, a mapping).
  std::optional<double> finite_number() const;
  /// A list of exactly n finite numbers (n = 0: any length ≥ 1).
  std::vector<double> numbers(std::size_t n = 0) const;
  /// A number or a list of numbers, as written.
  std::vector<double> number_or_list() const;
  /// A scalar string.
  std::string text() const;

  /// The node at a dotted path relative to this one ("mass.1"), for errors
  /// found after parsing; falls back to the deepest node that exists.
  YamlNode locate(const std::string& relative) const;

  /// The key (not the value) at a dotted path relative to this node, for
  /// errors about the key itself; falls back like locate().
  YamlNode locate_key(const std::string& relative) const;

  /// Renames this node in key paths (controllers are addressed by name).
  YamlNode renamed(const std::string& path) const { return YamlNode(node_, path, *source_, fallback_); }

 private:
  /// A mapping key as text; fails (at the key) when it is a list or mapping.
  std::string key_text(const YAML::Node& key) const;

  std::string location() const;
  YamlNode child(YAML::Node n, const std::string& key) const;

  YAML::Node node_;
  std::string path_;
  const Source* source_;
  YAML::Mark fallback_;  // the enclosing node's mark, for nodes without one
};

}  // namespace elbench::scenario
