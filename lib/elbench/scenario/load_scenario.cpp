#include "elbench/scenario/load_scenario.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "elbench/control/factory.hpp"
#include "elbench/scenario/overrides.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/scenario/scenario_tree.hpp"
#include "elbench/scenario/yaml_node.hpp"

namespace elbench::scenario {
namespace {

constexpr double kDeg = M_PI / 180.0;
using V2 = Vec<2>;

V2 vec2(const std::vector<double>& v, double scale = 1.0) { return V2(v[0], v[1]) * scale; }
std::array<double, 2> arr2(const std::vector<double>& v) { return {v[0], v[1]}; }

double positive(const YamlNode& n) {
  const double v = n.number();
  if (v <= 0) n.fail("must be > 0, got " + describe(v));
  return v;
}

double nonnegative(const YamlNode& n) {
  const double v = n.number();
  if (v < 0) n.fail("must be >= 0, got " + describe(v));
  return v;
}

/// Applies `read` to the child `key` when present.
template <class Read>
void optional(const YamlNode& map, const char* key, Read&& read) {
  if (auto n = map.find(key)) read(*n);
}

/// ParameterErrors from the model or a controller name a key relative to
/// the node that was being built: report them at that key's mark.
template <class Build>
auto with_marks(const YamlNode& base, Build&& build) {
  try {
    return build();
  } catch (const ParameterError& e) {
    const std::string path = base.path() + "." + e.key();
    base.locate(e.key()).renamed(path).fail(e.what());
  }
}

void read_plant(const YamlNode& n, Scenario& s) {
  n.expect_keys({"model", "variant", "mass", "length", "com", "radius", "gravity", "viscous_friction", "disturbance",
                 "torque_limit"});
  model::TwoLinkParameters& p = s.plant;
  optional(n, "model", [](const YamlNode& m) {
    if (m.text() != "two_link") m.fail("unknown model '" + m.text() + "'; valid models: two_link");
  });
  optional(n, "variant", [&](const YamlNode& v) {
    const std::string t = v.text();
    if (t == "consistent") p.variant = model::Variant::consistent;
    else if (t == "as_printed") p.variant = model::Variant::as_printed;
    else v.fail("unknown variant '" + t + "'; valid variants: consistent, as_printed");
  });
  optional(n, "mass", [&](const YamlNode& v) { p.mass = arr2(v.numbers(2)); });
  optional(n, "length", [&](const YamlNode& v) { p.length = arr2(v.numbers(2)); });
  optional(n, "com", [&](const YamlNode& v) { p.com = arr2(v.numbers(2)); });
  optional(n, "radius", [&](const YamlNode& v) { p.radius = v.number(); });
  optional(n, "gravity", [&](const YamlNode& v) { p.gravity = v.number(); });
  optional(n, "viscous_friction", [&](const YamlNode& v) { p.viscous_friction = arr2(v.numbers(2)); });
  optional(n, "disturbance", [&](const YamlNode& d) {
    d.expect_keys({"amplitude", "angular_frequency"});
    optional(d, "amplitude", [&](const YamlNode& v) { p.disturbance_amplitude = arr2(v.numbers(2)); });
    optional(d, "angular_frequency", [&](const YamlNode& v) { p.disturbance_frequency = v.number(); });
  });
  optional(n, "torque_limit", [&](const YamlNode& v) {
    if (v.is_null()) return;
    const std::vector<double> lim = v.numbers(2);
    for (const auto& e : v.elements()) positive(e);
    s.problem.torque_limit = vec2(lim);
  });
  with_marks(n, [&] { model::validate(p); return 0; });
}

void read_initial(const YamlNode& n, Scenario& s) {
  n.expect_keys({"q_deg", "qd_deg_s"});
  optional(n, "q_deg", [&](const YamlNode& v) { s.problem.initial.q = vec2(v.numbers(2), kDeg); });
  optional(n, "qd_deg_s", [&](const YamlNode& v) { s.problem.initial.qd = vec2(v.numbers(2), kDeg); });
}

void read_reference(const YamlNode& n, Scenario& s) {
  n.expect_keys({"start_deg", "moves"});
  V2 start = V2::Zero();
  optional(n, "start_deg", [&](const YamlNode& v) { start = vec2(v.numbers(2), kDeg); });
  std::vector<sim::Move<2>> moves;
  optional(n, "moves", [&](const YamlNode& list) {
    if (list.is_null()) return;
    double previous_end = -INFINITY;
    for (const auto& m : list.elements()) {
      m.expect_keys({"at", "duration", "to_deg"});
      sim::Move<2> move;
      move.at = nonnegative(m.get("at"));
      move.duration = positive(m.get("duration"));
      move.to = vec2(m.get("to_deg").numbers(2), kDeg);
      if (move.at < previous_end) {
        m.get("at").fail("overlaps the previous move, which ends at " + describe(previous_end) +
                         " s (moves are listed in time order and must not overlap)");
      }
      previous_end = move.at + move.duration;
      moves.push_back(move);
    }
  });
  s.problem.reference = sim::ReferenceTrajectory<2>(start, std::move(moves));
}

void read_payloads(const YamlNode& n, Scenario& s) {
  if (n.is_null()) return;
  for (const auto& p : n.elements()) {
    p.expect_keys({"attach", "detach", "mass"});
    sim::PayloadEvent e;
    e.attach = nonnegative(p.get("attach"));
    e.detach = p.get("detach").number();
    if (e.detach <= e.attach) {
      p.get("detach").fail("must be after attach (" + describe(e.attach) + " s), got " + describe(e.detach));
    }
    e.mass = nonnegative(p.get("mass"));
    s.problem.payloads.push_back(e);
  }
}

void read_bounds(const YamlNode& n, Scenario& s) {
  n.expect_keys({"rho0_deg", "rho_ss_deg", "omega"});
  control::ErrorBound<2>& b = s.problem.bound;
  b.rho0 = V2(120, 185) * kDeg;
  b.rho_ss = V2(3, 3) * kDeg;
  b.omega = V2(0.1, 0.1);
  const auto per_joint = [&](const char* key, V2& out, double scale, double (*rule)(const YamlNode&)) {
    optional(n, key, [&](const YamlNode& v) {
      v.numbers(2);
      const auto e = v.elements();
      out = V2(rule(e[0]), rule(e[1])) * scale;
    });
  };
  per_joint("rho0_deg", b.rho0, kDeg, positive);
  per_joint("rho_ss_deg", b.rho_ss, kDeg, positive);
  per_joint("omega", b.omega, 1.0, nonnegative);
  const V2 e0 = s.problem.initial.q - s.problem.reference.at(0.0).q;
  for (int i = 0; i < 2; ++i) {
    const std::string idx = std::to_string(i);
    if (b.rho_ss[i] > b.rho0[i]) {
      n.locate("rho_ss_deg." + idx).fail("must be <= rho0_deg." + idx + " (" + describe(b.rho0[i] / kDeg) +
                                         "), got " + describe(b.rho_ss[i] / kDeg));
    }
    if (std::abs(e0[i]) >= b.rho0[i]) {
      const YamlNode at = n.find("rho0_deg") ? n.locate("rho0_deg." + idx) : n;
      at.renamed(n.path() + ".rho0_deg." + idx)
          .fail("must exceed the initial error |e" + idx + "(0)| = |q0 - q_d(0)| = " + describe(std::abs(e0[i]) / kDeg) +
                " deg, got " + describe(b.rho0[i] / kDeg));
    }
  }
}

void read_simulation(const YamlNode& n, Scenario& s) {
  n.expect_keys({"duration", "integrator", "rtol", "atol", "max_step", "first_step", "dt", "control_rate", "log_rate"});
  sim::SimulationOptions& o = s.simulation;
  optional(n, "duration", [&](const YamlNode& v) { o.duration = positive(v); });
  optional(n, "integrator", [&](const YamlNode& v) {
    const std::string t = v.text();
    if (t == "dopri5") o.integrator = sim::Integrator::dopri5;
    else if (t == "rk4") o.integrator = sim::Integrator::rk4;
    else if (t == "sampled") o.integrator = sim::Integrator::sampled;
    else v.fail("unknown integrator '" + t + "'; valid integrators: dopri5, rk4, sampled");
  });
  optional(n, "rtol", [&](const YamlNode& v) { o.rtol = positive(v); });
  optional(n, "atol", [&](const YamlNode& v) { o.atol = positive(v); });
  optional(n, "max_step", [&](const YamlNode& v) { o.max_step = positive(v); });
  optional(n, "first_step", [&](const YamlNode& v) { o.first_step = positive(v); });
  optional(n, "dt", [&](const YamlNode& v) { o.dt = positive(v); });
  optional(n, "control_rate", [&](const YamlNode& v) { o.control_rate = positive(v); });
  optional(n, "log_rate", [&](const YamlNode& v) { o.log_rate = positive(v); });
  // A run of more than ~1e9 steps or samples is a typo, not a study.
  const auto cap = [&](const char* key, double count) {
    if (count > 1e9) n.locate(key).fail("gives " + describe(count) + " steps or samples over the run; at most 1e9");
  };
  cap("dt", o.duration / o.dt);
  cap("control_rate", o.duration * o.control_rate);
  cap("log_rate", o.duration * o.log_rate);
}

void read_metrics(const YamlNode& n, Scenario& s) {
  n.expect_keys({"window"});
  optional(n, "window", [&](const YamlNode& w) {
    const auto v = w.numbers(2);
    if (!(v[0] >= 0 && v[0] < v[1] && v[1] <= s.simulation.duration)) {
      w.fail("must be [t0, t1] with 0 <= t0 < t1 <= simulation.duration (" + describe(s.simulation.duration) +
             " s), got [" + describe(v[0]) + ", " + describe(v[1]) + "]");
    }
    s.window_start = v[0];
    s.window_end = v[1];
  });
  if (!n.find("window")) {
    // Default: the paper's "after t = 20 s", or the whole of a shorter run.
    s.window_start = s.simulation.duration > 20.0 ? 20.0 : 0.0;
    s.window_end = s.simulation.duration;
  }
}

void read_controllers(const YamlNode& n, Scenario& s) {
  const auto entries = n.elements();
  if (entries.empty()) n.fail("must list at least one controller");
  std::set<std::string> names;
  const model::TwoLinkArm plant(s.plant);
  for (const auto& raw : entries) {
    if (!raw.is_map()) raw.fail("must be a mapping with a 'type'");
    ControllerSpec c;
    c.type = raw.get("type").text();
    c.name = raw.find("name") ? raw.get("name").text() : c.type;
    const YamlNode entry = raw.renamed(n.path() + "." + c.name);
    if (!names.insert(c.name).second) {
      entry.fail("duplicate controller name '" + c.name + "'; give one of them a 'name:'");
    }
    for (const std::string& key : entry.keys()) {
      if (key == "type" || key == "name") continue;
      c.gains[key] = entry.get(key).number_or_list();
    }
    with_marks(entry, [&] { return control::make_controller(c.type, c.gains, plant); });
    s.controllers.push_back(std::move(c));
  }
}

void read_published(const YamlNode& n, Scenario& s) {
  n.expect_keys({"source", "note", "controllers", "improvement_pct"});
  Published p;
  optional(n, "source", [&](const YamlNode& v) { p.source = v.text(); });
  optional(n, "note", [&](const YamlNode& v) { p.note = v.text(); });
  optional(n, "improvement_pct", [&](const YamlNode& v) { p.improvement_pct = v.numbers(4); });
  const YamlNode rows = n.get("controllers");
  for (const std::string& name : rows.keys()) {
    const YamlNode row = rows.get(name);
    row.expect_keys({"rms_e_deg", "rms_ed_deg", "peak_e_deg", "peak_ed_deg"});
    PublishedRow r;
    r.controller = name;
    for (const std::string& key : row.keys()) r.metrics[key] = row.get(key).numbers(2);
    p.rows.push_back(std::move(r));
  }
  s.published = std::move(p);
}

std::string default_name(const std::string& file) {
  const auto slash = file.find_last_of('/');
  std::string base = slash == std::string::npos ? file : file.substr(slash + 1);
  const auto dot = base.find_last_of('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

}  // namespace

YAML::Node parse_yaml_document(const std::string& text, const std::string& file) {
  const std::string whole_file = file + ":1:1";
  if (text.find('\0') != std::string::npos) throw ScenarioError(whole_file, "", "not a text file (it contains NUL bytes)");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1), "",
                        "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(whole_file, "", "cannot read YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw ScenarioError(whole_file, "", "empty scenario (expected a YAML mapping)");
  if (!root.IsMap()) throw ScenarioError(whole_file, "", "a scenario must be a YAML mapping of sections");
  return root;
}

Scenario build_scenario(const YAML::Node& root, const Source& source) {
  const YamlNode top(root, "", source, root.Mark());
  top.expect_keys({"name", "plant", "initial", "reference", "payloads", "bounds", "simulation", "metrics",
                   "controllers", "published", "sweep"});
  Scenario s;
  s.name = top.find("name") ? top.get("name").text() : default_name(source.file);
  optional(top, "plant", [&](const YamlNode& n) { read_plant(n, s); });
  optional(top, "initial", [&](const YamlNode& n) { read_initial(n, s); });
  optional(top, "reference", [&](const YamlNode& n) { read_reference(n, s); });
  optional(top, "payloads", [&](const YamlNode& n) { read_payloads(n, s); });
  read_bounds(top.find("bounds").value_or(YamlNode(YAML::Node(YAML::NodeType::Map), "bounds", source, root.Mark())), s);
  optional(top, "simulation", [&](const YamlNode& n) { read_simulation(n, s); });
  read_metrics(top.find("metrics").value_or(YamlNode(YAML::Node(YAML::NodeType::Map), "metrics", source, root.Mark())), s);
  read_controllers(top.get("controllers"), s);
  optional(top, "published", [&](const YamlNode& n) { read_published(n, s); });
  return s;
}

Scenario parse_scenario(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  YAML::Node root = parse_yaml_document(text, file);
  Source source{file, {}};
  apply_overrides(root, overrides, source);
  return build_scenario(root, source);
}

std::string read_scenario_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw ScenarioError(file, "", "is a directory, not a scenario file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file, "", "cannot open the scenario file (" + std::string(std::strerror(errno)) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(file, "", "cannot read the scenario file");
  return text.str();
}

Scenario load_scenario(const std::string& file, const std::vector<std::string>& overrides) {
  return parse_scenario(read_scenario_file(file), file, overrides);
}

}  // namespace elbench::scenario
