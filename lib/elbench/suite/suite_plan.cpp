#include "elbench/suite/suite_plan.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "elbench/model/description_bytes.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/node_rules.hpp"
#include "elbench/scenario/overrides.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/scenario/scenario_tree.hpp"

namespace elbench::suite {

// The plan reads the suite file with the scenario's reader.
using namespace elbench::scenario;
namespace {

/// What a scenario's results depend on of its plant's file: its bytes and
/// an MJCF model's included files' (model/description_bytes.hpp), tagged
/// (none for a closed-form plant). The tag is always there, so cell keys
/// are those of earlier builds' caches.
std::string plant_bytes(const std::string& plant_file) {
  return std::string("\0plant file\0", 12) + (plant_file.empty() ? "" : model::description_bytes(plant_file));
}

}  // namespace
SuitePlan SuitePlan::parse(const std::string& text, const std::string& file) {
  const YAML::Node root = parse_yaml_document(text, file);
  const Source source{file, {}, nullptr};
  const YamlNode top(root, "", source, root.Mark());
  top.expect_keys({"name", "scenarios", "controllers", "replicas", "perturbation_deg", "metric"});
  SuitePlan plan;
  plan.name = top.find("name") ? top.get("name").text() : std::filesystem::path(file).stem().string();
  const YamlNode list = top.get("scenarios");
  if (!list.is_sequence() || list.elements().empty()) list.fail("must be a list of one or more scenario files");
  const std::filesystem::path here = std::filesystem::path(file).parent_path();
  const YamlNode laws = top.get("controllers");
  if (!laws.is_sequence() || laws.elements().empty()) laws.fail("must be a list of one or more controller names");
  for (const YamlNode& l : laws.elements()) {
    const std::string name = l.text();
    for (const auto& seen : plan.controllers) {
      if (seen == name) l.fail("'" + name + "' is listed twice");
    }
    plan.controllers.push_back(name);
  }
  // A scenario is its content, not its path: x.yaml, ./x.yaml and ../D/x.yaml
  // (or a copy) are one scenario, which a ranking must count once.
  std::vector<std::string> contents;
  for (const YamlNode& s : list.elements()) {
    std::filesystem::path p(s.text());
    if (p.is_relative()) p = here / p;
    SuiteScenario entry{p.string(), "", {}};
    try {
      entry.text = read_scenario_file(entry.file);
      entry.scenario = parse_scenario(entry.text, entry.file);
      std::string content = effective_text(entry.text, entry.file, {}) + plant_bytes(entry.scenario.plant_file);
      for (std::size_t k = 0; k < contents.size(); ++k) {
        if (contents[k] == content) {
          s.fail("'" + s.text() + "' is the scenario of entry " + std::to_string(k) + " ('" +
                 list.elements()[k].text() + "') again (the same content): a suite ranks each scenario once");
        }
      }
      contents.push_back(std::move(content));
      for (const std::string& law : plan.controllers) {
        bool found = false;
        for (const auto& c : entry.scenario.controllers) found = found || c.name == law;
        if (!found) s.fail("has no controller '" + law + "' (the suite runs every listed law on every scenario)");
      }
    } catch (const ScenarioError& e) {
      if (std::string(e.what()).rfind(file + ":", 0) == 0) throw;  // this file's own message
      s.fail(std::string("cannot be loaded: ") + e.what());
    }
    plan.scenarios.push_back(std::move(entry));
  }
  if (const auto r = top.find("replicas")) {
    const double v = r->number();
    if (v < 1 || v > 1000 || v != std::floor(v)) r->fail("must be a whole number from 1 to 1000, got " + describe(v));
    plan.replicas = static_cast<int>(v);
  }
  if (const auto p = top.find("perturbation_deg")) {
    const double v = p->number();
    if (!(v > 0.0 && v <= 1.0)) p->fail("must be > 0 and at most 1 (deg), got " + describe(v));
    plan.perturbation_deg = v;
  }
  if (const auto m = top.find("metric")) {
    try {
      plan.metric = experiment::objective_named(m->text());
    } catch (const std::invalid_argument& e) {
      m->fail(e.what());
    }
  }
  return plan;
}

std::string cell_identity(const std::string& text, const std::string& file, const std::string& plant_file,
                          const std::string& name) {
  YAML::Node root = YAML::Clone(parse_yaml_document(text, file));
  // By index: a YAML::Node assigned to another writes into the tree.
  const YAML::Node list = root["controllers"];
  std::optional<std::size_t> at;
  for (std::size_t i = 0; list.IsSequence() && i < list.size() && !at; ++i) {
    if (entry_name(list[i]) == name) at = i;
  }
  if (!at) throw ScenarioError(file + ":1:1", "controllers", "has no controller '" + name + "'");
  const std::string law = emitted(list[*at]);
  for (const char* ignored : {"controllers", "sweep", "tune", "published"}) root.remove(ignored);
  return emitted(root) + std::string("\0controller\0", 12) + law + plant_bytes(plant_file);
}

}  // namespace elbench::suite
