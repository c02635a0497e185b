#include "elbench/sweep/sweep_plan.hpp"

#include <charconv>
#include <cmath>
#include <random>
#include <sstream>

#include "elbench/base/exact_text.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/scenario/overrides.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/scenario/scenario_template_state.hpp"
#include "elbench/scenario/yaml_node.hpp"

namespace elbench::sweep {

// The plan reads the scenario file's own `sweep:` block with the scenario's reader.
using namespace elbench::scenario;

namespace {

/// Concrete paths of a pattern whose `*` segments stand for every list
/// element; an empty result with `why` set when the pattern does not fit.
std::vector<std::string> expand(const YAML::Node& root, const std::string& pattern, std::string& why) {
  std::vector<std::pair<YAML::Node, std::string>> here{{root, ""}}, next;
  std::istringstream parts(pattern);
  for (std::string part; std::getline(parts, part, '.');) {
    next.clear();
    for (const auto& [node, path] : here) {
      const std::string prefix = path.empty() ? "" : path + ".";
      if (part == "*") {
        if (!node.IsSequence()) {
          why = "'" + path + "' is not a list: '*' stands for the elements of a list";
          return {};
        }
        for (std::size_t k = 0; k < node.size(); ++k) next.emplace_back(node[k], prefix + std::to_string(k));
      } else if (node.IsMap() && node[part]) {
        next.emplace_back(node[part], prefix + part);
      } else if (const auto index = list_index(part); node.IsSequence() && index && *index < node.size()) {
        next.emplace_back(node[*index], prefix + part);
      } else {
        why = "path does not exist in the scenario (no '" + prefix + part + "')";
        return {};
      }
    }
    here.swap(next);  // swap, never assign: assigning a YAML::Node writes into the tree
  }
  std::vector<std::string> out;
  for (const auto& item : here) out.push_back(item.second);
  return out;
}

DrawKind distribution(const YamlNode& spec, std::string& name) {
  const auto keys = spec.keys();
  if (keys.size() != 1) spec.fail("must name one distribution: uniform, normal, loguniform or choice");
  name = keys[0];
  if (name == "uniform") return DrawKind::uniform;
  if (name == "normal") return DrawKind::normal;
  if (name == "loguniform") return DrawKind::loguniform;
  if (name == "choice") return DrawKind::choice;
  spec.get(name).fail("unknown distribution '" + name + "'; valid distributions: uniform, normal, loguniform, choice");
}

std::vector<std::string> scalar_texts(const YamlNode& list) {
  std::vector<std::string> out;
  for (const auto& e : list.elements()) {
    out.push_back(e.text());
    // Values are runs.csv fields, one row a line: a line break would split it.
    if (out.back().find_first_of("\r\n") != std::string::npos) e.fail("a grid or choice value must be one line");
  }
  if (out.empty()) list.fail("must list at least one value");
  return out;
}

double unit_uniform(std::mt19937_64& gen) { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }  // [0, 1)

}  // namespace

SweepPlan::SweepPlan(ScenarioTemplate base) : base_(std::move(base)) {}
SweepPlan::~SweepPlan() = default;
SweepPlan::SweepPlan(SweepPlan&&) noexcept = default;

SweepPlan SweepPlan::parse(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  SweepPlan plan(ScenarioTemplate(text, file, overrides));
  const Scenario base = plan.base_.variant();  // the base must be valid
  plan.name_ = base.name;
  plan.dofs_ = base.dofs();
  for (const auto& c : base.controllers) plan.controllers_.push_back(c.name);

  const YAML::Node& root = plan.base_.state().tree->root();  // read here, before any thread copies it
  const YamlNode top(root, "", plan.base_.state().source, root.Mark());
  const auto block = top.find("sweep");
  if (!block || block->is_null()) top.fail("no 'sweep:' block: elbench sweep needs one (see docs/sweeps.md)");
  block->expect_keys({"runs", "seed", "repeat", "draws", "grid"});
  if (auto n = block->find("runs")) {
    const double r = n->number();
    if (r < 1 || r > 1e6 || r != std::floor(r)) n->fail("must be a whole number from 1 to 1000000, got " + describe(r));
    plan.runs_ = static_cast<long>(r);
  }
  if (auto n = block->find("repeat")) {
    const double r = n->number();
    if (r < 1 || r > 1000 || r != std::floor(r)) n->fail("must be a whole number from 1 to 1000, got " + describe(r));
    plan.replicas_ = static_cast<long>(r);
    if (static_cast<double>(plan.runs_ * plan.replicas_) > kMaxUnits) {
      n->fail("the sweep would be " + describe(static_cast<double>(plan.runs_)) + " runs × " + describe(r) +
              " replicas; at most " + describe(kMaxUnits) + " simulations per controller");
    }
  }
  if (auto n = block->find("seed")) {
    const double s = n->number();
    if (s < 0 || s > 9007199254740992.0 || s != std::floor(s)) n->fail("must be a whole number >= 0, got " + describe(s));
    plan.seed_ = static_cast<std::uint64_t>(s);
  }
  const auto resolve = [&](const YamlNode& key_node, const std::string& pattern) {
    std::string why;
    auto paths = expand(root, pattern, why);
    if (paths.empty()) key_node.fail(why.empty() ? "matches no element (an empty list?)" : why);
    return paths;
  };
  if (auto draws = block->find("draws")) {
    for (const std::string& pattern : draws->keys()) {
      const YamlNode spec = draws->get(pattern);
      std::string name;
      Draw d;
      d.kind = distribution(spec, name);
      const YamlNode args = spec.get(name);
      if (d.kind == DrawKind::choice) {
        d.choices = scalar_texts(args);
      } else {
        d.params = args.numbers(2);
        const double a = d.params[0], b = d.params[1];
        if (d.kind == DrawKind::normal && b < 0) args.fail("standard deviation must be >= 0, got " + describe(b));
        if (d.kind != DrawKind::normal && a > b) args.fail("low must be <= high, got [" + describe(a) + ", " + describe(b) + "]");
        if (d.kind == DrawKind::loguniform && a <= 0) args.fail("loguniform bounds must be > 0, got " + describe(a));
      }
      for (const std::string& path : resolve(spec, pattern)) {
        d.path = path;
        plan.draws_.push_back(d);
      }
    }
  }
  if (auto grid = block->find("grid")) {
    double points = 1.0;
    for (const std::string& pattern : grid->keys()) {
      const YamlNode values = grid->get(pattern);
      const auto texts = scalar_texts(values);
      for (const std::string& path : resolve(values, pattern)) {
        plan.grid_.push_back({path, texts});
        points *= static_cast<double>(texts.size());
        // Checked as the grid grows, so the count never overflows.
        if (points * static_cast<double>(plan.runs_ * plan.replicas_) > kMaxUnits) {
          values.fail("the sweep would be " + describe(static_cast<double>(plan.runs_)) + " runs × " +
                      describe(static_cast<double>(plan.replicas_)) + " replicas × " + describe(points) +
                      " grid points so far; at most " + describe(kMaxUnits) + " simulations per controller");
        }
      }
    }
  }
  return plan;
}

std::size_t SweepPlan::grid_points() const {
  // Bounded when read (at most kMaxUnits): the product cannot overflow.
  std::size_t n = 1;
  for (const auto& axis : grid_) n *= axis.values.size();
  return n;
}

std::vector<std::string> SweepPlan::grid_values(std::size_t g) const {
  std::vector<std::string> out(grid_.size());
  for (std::size_t a = grid_.size(); a-- > 0;) {
    out[a] = grid_[a].values[g % grid_[a].values.size()];
    g /= grid_[a].values.size();
  }
  return out;
}

std::vector<std::string> SweepPlan::drawn_values(long run) const {
  // The generator of run i depends on (seed, i) alone: results do not
  // depend on threads, shards or order. seed_seq's mixing is specified by
  // the standard, and the transforms below are ours, so the draws are the
  // same with any standard library.
  const auto u = static_cast<std::uint64_t>(run);
  std::seed_seq seq{static_cast<std::uint32_t>(seed_), static_cast<std::uint32_t>(seed_ >> 32),
                    static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(u >> 32)};
  std::mt19937_64 gen(seq);
  std::vector<std::string> out;
  for (const Draw& d : draws_) {
    switch (d.kind) {
      case DrawKind::uniform:
        out.push_back(exact_text(d.params[0] + (d.params[1] - d.params[0]) * unit_uniform(gen)));
        break;
      case DrawKind::loguniform: {
        const double la = std::log(d.params[0]), lb = std::log(d.params[1]);
        out.push_back(exact_text(std::exp(la + (lb - la) * unit_uniform(gen))));
        break;
      }
      case DrawKind::normal: {  // Box–Muller
        const double u1 = 1.0 - unit_uniform(gen), u2 = unit_uniform(gen);
        out.push_back(exact_text(d.params[0] + d.params[1] * std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2)));
        break;
      }
      case DrawKind::choice: {
        const auto k = static_cast<std::size_t>(unit_uniform(gen) * static_cast<double>(d.choices.size()));
        out.push_back(d.choices[std::min(k, d.choices.size() - 1)]);
        break;
      }
    }
  }
  return out;
}

Scenario SweepPlan::scenario(long run, std::size_t g, const std::vector<std::string>& extra,
                             const std::string& extra_origin) const {
  std::vector<std::string> grid_sets, draw_sets;
  const auto values = grid_values(g);
  for (std::size_t a = 0; a < grid_.size(); ++a) grid_sets.push_back(grid_[a].path + "=" + values[a]);
  const auto drawn = drawn_values(run);
  for (std::size_t k = 0; k < draws_.size(); ++k) draw_sets.push_back(draws_[k].path + "=" + drawn[k]);
  Scenario s = base_.variant({{"sweep grid", grid_sets}, {"sweep draw", draw_sets}, {extra_origin, extra}});
  // Run i's sensor noise is its own, the same at every grid point and for
  // every controller: comparisons across σ or delay are paired.
  s.problem.sensing.stream = static_cast<std::uint64_t>(run);
  return s;
}

}  // namespace elbench::sweep
