// A scenario's YAML tree parsed once, from which its variants (a sweep's
// units, a breaking-point search's probes) start as copies. yaml-cpp's copy
// (YAML::Clone) drops the marks, so a copy's errors find FILE:LINE:COL here,
// by key path, when they are raised; and yaml-cpp promises nothing for
// concurrent reads of one tree, so every read here holds a lock.
#pragma once

#include <mutex>
#include <string>
#include <yaml-cpp/yaml.h>

namespace elbench::scenario {

class MarkedTree {
 public:
  explicit MarkedTree(YAML::Node root) : root_(std::move(root)) {}

  /// A deep copy of the tree, without marks; safe from any thread.
  YAML::Node copy() const;

  /// The mark of the deepest node on a key path ("controllers.NAME.k1",
  /// "payloads.0.mass"; a controller is named by its name, else its type),
  /// the root's mark for "". Safe from any thread.
  YAML::Mark mark_at(const std::string& path) const;

  /// The tree itself, for the single-threaded reading of a plan; not to be
  /// used while copies are made.
  const YAML::Node& root() const { return root_; }

 private:
  YAML::Node root_;
  mutable std::mutex mutex_;
};

}  // namespace elbench::scenario
