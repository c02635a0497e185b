// A scenario file read once, from which its variants are built: a sweep's
// units and a breaking-point search's probes. The text is parsed once and a
// variant starts from a copy of the tree (a sixth of a parse, measured in
// bench/sweep_bench.cpp); each distinct plant section is built once, so a
// URDF is read and checked once. A variant is validated whole, with the same
// FILE:LINE:COL errors as the file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "elbench/scenario/scenario.hpp"

namespace elbench::scenario {

/// One group of "key.path=value" overrides and who set them ("sweep grid").
struct OverrideSet {
  std::string origin;
  std::vector<std::string> sets;
};

class ScenarioTemplate {
 public:
  /// Parses `text` (the file `file`) and applies the user's `overrides`.
  /// Throws ScenarioError for a syntax error or a bad override; the
  /// scenario itself is validated by variant().
  ScenarioTemplate(const std::string& text, const std::string& file, const std::vector<std::string>& overrides);
  ~ScenarioTemplate();
  ScenarioTemplate(ScenarioTemplate&&) noexcept;

  /// The scenario with `sets` applied in order. Throws ScenarioError when the
  /// result is invalid. Thread-safe.
  Scenario variant(const std::vector<OverrideSet>& sets = {}) const;

  struct State;  ///< the tree, its source and the plants; scenario/ reads it

  const State& state() const { return *state_; }

 private:
  std::unique_ptr<State> state_;
};

}  // namespace elbench::scenario
