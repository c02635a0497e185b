#include "elbench/scenario/scenario_template.hpp"

#include "elbench/scenario/marked_tree.hpp"
#include "elbench/scenario/overrides.hpp"
#include "elbench/scenario/scenario_template_state.hpp"
#include "elbench/scenario/scenario_tree.hpp"
#include "elbench/scenario/stiffness_check.hpp"

namespace elbench::scenario {

ScenarioTemplate::ScenarioTemplate(const std::string& text, const std::string& file,
                                   const std::vector<std::string>& overrides)
    : state_(std::make_unique<State>()) {
  YAML::Node root = parse_yaml_document(text, file);
  state_->source.file = file;
  apply_overrides(root, overrides, state_->source);
  state_->tree = std::make_shared<const MarkedTree>(root);
}

ScenarioTemplate::~ScenarioTemplate() = default;
ScenarioTemplate::ScenarioTemplate(ScenarioTemplate&&) noexcept = default;

Scenario ScenarioTemplate::variant(const std::vector<OverrideSet>& sets) const {
  YAML::Node root = state_->tree->copy();
  Source source = state_->source;
  // The user's --set are found by path in the copy: their nodes are the
  // original's, which other threads must not touch.
  for (auto& o : source.overrides) o.nodes.clear();
  source.marked = state_->tree;
  for (const OverrideSet& set : sets) apply_overrides(root, set.sets, source, set.origin);
  Scenario s = build_scenario(root, source, state_->plants);
  // The base as written, which every draw varies: a warning about the arm
  // is its (said once), not each draw's (a tune loads thousands).
  if (sets.empty()) warn_if_stiff(s);
  return s;
}

}  // namespace elbench::scenario
