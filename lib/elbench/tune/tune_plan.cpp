#include "elbench/tune/tune_plan.hpp"

#include "elbench/sim/scheme.hpp"

#include <stdexcept>

#include <cmath>

#include "elbench/base/exact_text.hpp"
#include "elbench/scenario/node_rules.hpp"
#include "elbench/scenario/scenario_template_state.hpp"

namespace elbench::tune {
namespace {
// The block is read with the scenario reader's own rules and nodes.
using namespace elbench::scenario;

/// A whole number of draws, 1 to 10000.
long draw_count(const YamlNode& n) {
  const double r = n.number();
  if (r < 1 || r > 10000 || r != std::floor(r)) n.fail("must be a whole number from 1 to 10000, got " + describe(r));
  return static_cast<long>(r);
}

/// A seed, as sweep.seed takes it.
std::uint64_t seed_of(const YamlNode& n) {
  const double s = n.number();
  if (s < 0 || s > 9007199254740992.0 || s != std::floor(s)) n.fail("must be a whole number >= 0, got " + describe(s));
  return static_cast<std::uint64_t>(s);
}

struct DrawSet {
  long runs;
  std::uint64_t seed;
};

DrawSet draw_set(const std::optional<YamlNode>& n, DrawSet fallback) {
  if (!n) return fallback;
  n->expect_keys({"runs", "seed"});
  if (const auto r = n->find("runs")) fallback.runs = draw_count(*r);
  if (const auto s = n->find("seed")) fallback.seed = seed_of(*s);
  return fallback;
}

/// A torque budget: N·m per joint (a number or a list), `effort` (the
/// plant's limits) or `none`.
std::optional<Vector> torque_budget(const YamlNode& t, const Scenario& scenario) {
  if (t.is_null() || (!t.is_sequence() && !t.finite_number() && t.text() == "none")) return std::nullopt;
  if (!t.is_sequence() && !t.finite_number() && t.text() == "effort") {
    auto limits = scenario.plant->effort_limits();
    if (!limits) t.fail("the plant's description gives no effort limit for every joint");
    return limits;
  }
  return per_joint(t, scenario.dofs(), 1.0, positive, true);
}

/// The choice a node names, of two; fails with both names otherwise.
template <class Choice>
Choice named(const YamlNode& node, const std::pair<const char*, Choice> (&choices)[2]) {
  const std::string name = node.text();
  for (const auto& [text, choice] : choices) {
    if (name == text) return choice;
  }
  node.fail(std::string("must be ") + choices[0].first + " or " + choices[1].first + ", got '" + name + "'");
}

}  // namespace

TorqueBudgets torque_budgets(const std::string& text, const std::string& file, const Scenario& scenario) {
  TorqueBudgets out;
  out.p99 = scenario.problem.torque_limit;
  const ScenarioTemplate base(text, file, {});
  const YAML::Node& root = base.state().tree->root();
  const YamlNode top(root, "", base.state().source, root.Mark());
  if (const auto block = top.find("tune"); block && !block->is_null()) {
    if (const auto t = block->find("torque_p99")) out.p99 = torque_budget(*t, scenario);
    if (const auto t = block->find("torque_rms")) out.rms = torque_budget(*t, scenario);
    if (block->find("torque_p99") || block->find("torque_rms")) out.source = "tune block";
  }
  if (out.source.empty()) out.source = out.p99 ? "torque limit" : "none";
  if (!out.p99 && !out.rms) out.source = "none";
  return out;
}

namespace {

/// tune.conditions as overrides of the scenario's own settings: each key of
/// its simulation, sensing and actuation mappings ("simulation.control=sampled").
std::vector<std::string> condition_sets(const YamlNode& conditions, const YAML::Node& raw) {
  conditions.expect_keys({"simulation", "sensing", "actuation"});
  std::vector<std::string> sets;
  for (const std::string& part : conditions.keys()) {
    const YamlNode block = conditions.get(part);
    if (!block.is_map()) block.fail("must be a mapping of the scenario's " + part + " keys");
    for (const std::string& key : block.keys()) {
      YAML::Emitter value;
      value << YAML::Flow << raw[part][key];
      sets.push_back(part + "." + key + "=" + value.c_str());
    }
  }
  if (sets.empty()) conditions.fail("names no condition: give keys of simulation, sensing or actuation");
  return sets;
}

}  // namespace

TunePlan TunePlan::parse(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  const ScenarioTemplate base(text, file, overrides);
  const Scenario scenario = base.variant();  // the base must be valid
  const YAML::Node& root = base.state().tree->root();
  const YamlNode top(root, "", base.state().source, root.Mark());
  const auto block = top.find("tune");
  if (!block || block->is_null()) top.fail("no 'tune:' block: elbench tune needs one (see docs/fairness.md)");
  block->expect_keys({"train", "test", "seeds", "objective", "cvar", "torque_p99", "torque_rms", "global", "prune",
                      "work_budget", "integrator", "conditions"});
  const auto sweep = top.find("sweep");
  if (!sweep || sweep->is_null() || !sweep->find("draws")) {
    block->fail("tuning draws its training and test scenarios from the 'sweep:' block's draws: it has none");
  }
  if (sweep->find("grid")) sweep->get("grid").fail("a tuned scenario has no grid: tune at one grid point (--set)");
  if (const auto r = sweep->find("repeat"); r && r->number() != 1.0) {
    r->fail("tuning draws runs, not replicas: leave repeat at 1");
  }
  const DrawSet train = draw_set(block->find("train"), {8, 1});
  const DrawSet test = draw_set(block->find("test"), {32, 2});
  if (train.seed == test.seed) {
    (block->find("test") ? block->get("test") : *block)
        .fail("the test draws' seed must differ from the training draws' (" + std::to_string(train.seed) +
              "): gains are scored on draws they were not chosen on");
  }
  // A cap on each tuning run's solver work: gains that make the loop so
  // stiff that a run needs more end it budget_exhausted (infeasible), and an
  // evaluation cannot take minutes.
  std::vector<std::string> work;
  if (const auto w = block->find("work_budget")) {
    const double v = w->number();
    if (!(v > 0.0)) w->fail("must be > 0 (right-hand-side evaluations per simulated second), got " + describe(v));
    work.push_back("simulation.work_budget=" + exact_text(v));
  }
  // The scheme of every tuning run whose law names none of its own: a
  // tuned loop turns stiff where the defaults are not (`auto`).
  if (const auto i = block->find("integrator")) {
    const std::string name = i->text();
    if (!sim::scheme_types().find(name)) {
      i->fail("unknown integrator '" + name + "'; valid integrators: " + sim::scheme_types().names());
    }
    work.push_back("simulation.integrator=" + name);
  }
  // The conditions every training and test run meets, over the scenario's own.
  std::vector<std::string> conditions;
  if (const auto c = block->find("conditions"); c && !c->is_null()) {
    conditions = condition_sets(*c, root["tune"]["conditions"]);
  }
  const auto plan_for = [&](const DrawSet& d, bool under_conditions) {
    std::vector<std::string> sets = overrides;
    sets.insert(sets.end(), work.begin(), work.end());
    if (under_conditions) sets.insert(sets.end(), conditions.begin(), conditions.end());
    sets.push_back("sweep.runs=" + std::to_string(d.runs));
    sets.push_back("sweep.seed=" + std::to_string(d.seed));
    return sweep::SweepPlan::parse(text, file, sets);
  };
  TunePlan plan(plan_for(train, true), plan_for(test, true));
  plan.conditions_ = conditions;
  if (!conditions.empty()) plan.test_as_written_.emplace(plan_for(test, false));
  if (const auto k = block->find("seeds")) {
    const double v = k->number();
    if (!(v >= 1 && v <= 100 && v == std::floor(v))) k->fail("must be a whole number from 1 to 100, got " + describe(v));
    plan.seeds_ = static_cast<long>(v);
  }
  if (const auto o = block->find("objective")) {
    try {
      plan.objective_ = experiment::objective_named(o->text());
    } catch (const std::invalid_argument& e) {
      o->fail(e.what());
    }
  }
  if (const auto c = block->find("cvar")) {
    const double a = c->number();
    if (!(a >= 0.0 && a < 1.0)) c->fail("must be from 0 (the mean) to below 1, got " + describe(a));
    plan.cvar_level_ = a;
  }
  plan.torque_p99_ = scenario.problem.torque_limit;
  if (const auto t = block->find("torque_p99")) plan.torque_p99_ = torque_budget(*t, scenario);
  if (const auto t = block->find("torque_rms")) plan.torque_rms_ = torque_budget(*t, scenario);
  if (const auto g = block->find("global")) {
    plan.global_search_ = named<GlobalSearch>(*g, {{"crs2", GlobalSearch::crs2}, {"esch", GlobalSearch::esch}});
    plan.global_search_named_ = true;
  }
  if (const auto p = block->find("prune")) plan.prune_ = named<Prune>(*p, {{"race", Prune::race}, {"none", Prune::none}});
  return plan;
}

}  // namespace elbench::tune
