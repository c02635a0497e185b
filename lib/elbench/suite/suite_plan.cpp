#include "elbench/suite/suite_plan.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "elbench/base/exact_text.hpp"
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

/// The default family's key of a scenario: its arm (the plant model and
/// its file, not the model's variant) and its reference's start and moves.
std::string task_of(const Scenario& s) {
  std::string key = s.plant->type() + std::string("\0", 1) + s.plant_file;
  const auto add = [&](const Vector& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) key += std::string("\0", 1) + exact_text(v[i]);
  };
  add(s.problem.reference.start());
  for (const auto& m : s.problem.reference.moves()) {
    key += std::string("\0move\0", 6) + exact_text(m.at) + "," + exact_text(m.duration);
    add(m.to);
  }
  return key;
}

/// Names each scenario's family that its entry does not: after its arm
/// (the plant model, and its file's name), "(task 2)" and on where one arm
/// does several tasks.
void name_families(SuitePlan& plan, const std::vector<std::string>& tasks) {
  std::map<std::string, int> tasks_of_arm;
  std::map<std::string, std::string> name_of;
  for (std::size_t i = 0; i < plan.scenarios.size(); ++i) {
    SuiteScenario& sc = plan.scenarios[i];
    if (!sc.family.empty()) continue;
    if (const auto known = name_of.find(tasks[i]); known != name_of.end()) {
      sc.family = known->second;
      continue;
    }
    std::string arm = sc.scenario.plant->type();
    if (!sc.scenario.plant_file.empty()) arm += " " + std::filesystem::path(sc.scenario.plant_file).filename().string();
    const int k = ++tasks_of_arm[arm];
    sc.family = k == 1 ? arm : arm + " (task " + std::to_string(k) + ")";
    name_of[tasks[i]] = sc.family;
  }
}

}  // namespace
std::vector<std::string> SuitePlan::families() const {
  std::vector<std::string> out;
  for (const auto& s : scenarios) {
    if (std::find(out.begin(), out.end(), s.family) == out.end()) out.push_back(s.family);
  }
  return out;
}

std::vector<std::size_t> SuitePlan::family_index() const {
  const auto names = families();
  std::vector<std::size_t> out;
  for (const auto& s : scenarios) {
    out.push_back(static_cast<std::size_t>(std::find(names.begin(), names.end(), s.family) - names.begin()));
  }
  return out;
}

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
  std::vector<std::string> tasks;    // per scenario: the arm and the reference's moves, the default family's key
  std::vector<std::string> written;  // per scenario: its file as the suite writes it
  for (const YamlNode& item : list.elements()) {
    // An entry is a file, or {file: F, family: NAME}.
    if (item.is_map()) item.expect_keys({"file", "family"});
    const YamlNode s = item.is_map() ? item.get("file") : item;
    const auto named = item.is_map() ? item.find("family") : std::nullopt;
    std::filesystem::path p(s.text());
    written.push_back(s.text());
    if (p.is_relative()) p = here / p;
    SuiteScenario entry{p.string(), named ? named->text() : "", "", {}, {}};
    try {
      entry.text = read_scenario_file(entry.file);
      entry.scenario = parse_scenario(entry.text, entry.file);
      entry.budgets = tune::torque_budgets(entry.text, entry.file, entry.scenario);
      tasks.push_back(task_of(entry.scenario));
      std::string content = effective_text(entry.text, entry.file, {}) + plant_bytes(entry.scenario.plant_file);
      for (std::size_t k = 0; k < contents.size(); ++k) {
        if (contents[k] == content) {
          s.fail("'" + s.text() + "' is the scenario of entry " + std::to_string(k) + " ('" +
                 written[k] + "') again (the same content): a suite ranks each scenario once");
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
  name_families(plan, tasks);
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
