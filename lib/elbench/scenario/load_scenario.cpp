#include "elbench/scenario/load_scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>

#include "elbench/base/say_once.hpp"
#include "elbench/base/units.hpp"
#include "elbench/base/utf8.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/model/physical_range.hpp"
#include "elbench/sim/scheme.hpp"
#include "elbench/scenario/joint_limits.hpp"
#include "elbench/scenario/node_rules.hpp"
#include "elbench/scenario/overrides.hpp"
#include "elbench/scenario/read_realism.hpp"
#include "elbench/scenario/read_task_constraint.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/scenario/stiffness_check.hpp"
#include "elbench/scenario/scenario_tree.hpp"
#include "elbench/scenario/yaml_node.hpp"
#include "elbench/scenario/yaml_tree_check.hpp"

namespace elbench::scenario {
namespace {

/// ParameterErrors from a plant or a controller name a key relative to the
/// node that was being built: report them at that key's mark.
template <class Build>
auto with_marks(const YamlNode& base, Build&& build) {
  try {
    return build();
  } catch (const UnknownKeyError& e) {
    base.locate_key(e.key()).renamed(base.path() + "." + e.key()).fail(e.what());
  } catch (const ParameterError& e) {
    const std::string path = base.path() + "." + e.key();
    base.locate(e.key()).renamed(path).fail(e.what());
  }
}

/// Every key of a mapping as a parameter, nested mappings flattened to
/// dotted keys ("disturbance.amplitude"); `skip` keys are the caller's.
void collect(const YamlNode& map, const std::string& prefix, const std::vector<std::string>& skip,
             ParameterValues& out) {
  for (const std::string& key : map.keys()) {
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const YamlNode v = map.get(key);
    if (v.is_null()) continue;
    if (v.is_map()) {
      collect(v, prefix + key + ".", {}, out);
      continue;
    }
    ParameterValue p;
    if (v.is_sequence()) {
      p.numbers = v.numbers();
    } else if (const auto x = v.finite_number()) {
      p.numbers = {*x};
      p.text = v.text();
    } else {
      p.text = v.text();
      p.is_text = true;
    }
    out[prefix + key] = std::move(p);
  }
}

const model::PlantType& plant_type(const YamlNode& plant) {
  const std::string name = plant.find("model") ? plant.get("model").text() : "two_link";
  const model::PlantType* t = model::plant_types().find(name);
  if (!t) plant.get("model").fail("unknown model '" + name + "'; valid models: " + model::plant_types().names());
  return *t;
}

/// What a plant's cache key holds: its type and every value, numbers exact.
std::string plant_key(const std::string& type, const ParameterValues& values) {
  std::string key = type;
  char buf[32];
  for (const auto& [name, v] : values) {
    key += '\x1e' + name + (v.is_text ? "\x1ft" : "\x1fn");
    if (v.numbers.empty()) key += v.text;
    for (const double x : v.numbers) {
      std::snprintf(buf, sizeof buf, "%.17g,", x);
      key += buf;
    }
  }
  return key;
}

/// Builds the plant a `plant:` section describes (the simulated one, or a
/// model-based controller's model), once per distinct section in `plants`.
std::shared_ptr<const model::Plant> build_plant(const YamlNode& n, PlantCache& plants) {
  const model::PlantType& type = plant_type(n);
  if (const auto d = n.find("disturbance")) {
    d->fail("the disturbance is an input of the run now, not of the plant: move it to a top-level "
            "'disturbance:' section (phase_deg: [0, 90] is the paper's sin/cos pair)");
  }
  ParameterValues values;
  collect(n, "", {"model", "torque_limit"}, values);
  // A plant's file (a URDF) is relative to the scenario that names it, so a
  // scenario runs from any working directory.
  if (auto file = values.find("file"); file != values.end() && !file->second.text.empty()) {
    const std::filesystem::path p(file->second.text);
    if (p.is_relative()) file->second.text = (std::filesystem::path(n.source().file).parent_path() / p).string();
  }
  return plants.get(plant_key(type.name, values), [&] {
    return with_marks(n, [&] {
      ParameterReader reader(values);
      auto plant = type.make(reader);
      reader.has("model");  // the scenario's own keys, listed with the plant's
      reader.has("torque_limit");
      reader.reject_unused();
      return std::shared_ptr<const model::Plant>(std::move(plant));
    });
  });
}

void read_plant(const YamlNode& n, Scenario& s, PlantCache& plants) {
  s.plant = build_plant(n, plants);
  s.plant_label = s.plant->type();
  if (const auto v = n.find("variant")) s.plant_label += ", variant " + v->text();
  if (const auto v = n.find("file")) {
    s.plant_label += " " + std::filesystem::path(v->text()).filename().string();
    const std::filesystem::path p(v->text());
    s.plant_file = (p.is_relative() ? std::filesystem::path(n.source().file).parent_path() / p : p).string();
  }
  if (n.find("coulomb_friction")) s.plant_label += ", Coulomb friction";
  optional(n, "torque_limit", [&](const YamlNode& v) {
    if (v.is_null()) return;
    // "none" says null where YAML's null cannot go: a sweep's grid value.
    if (!v.is_sequence() && !v.finite_number() && v.text() == "none") return;
    if (!v.is_sequence() && !v.finite_number() && v.text() == "effort") {
      s.problem.torque_limit = s.plant->effort_limits();
      if (!s.problem.torque_limit) v.fail("the plant's description gives no effort limit for every joint");
      return;
    }
    s.problem.torque_limit = per_joint(v, s.dofs(), 1.0, positive, true);
  });
}

void read_initial(const YamlNode& n, Scenario& s) {
  n.expect_keys({"q_deg", "qd_deg_s"});
  optional(n, "q_deg", [&](const YamlNode& v) { s.problem.initial.q = per_joint(v, s.dofs(), 1 / kDegPerRad); });
  optional(n, "qd_deg_s", [&](const YamlNode& v) { s.problem.initial.qd = per_joint(v, s.dofs(), 1 / kDegPerRad); });
}

void read_reference(const YamlNode& n, Scenario& s) {
  n.expect_keys({"start_deg", "moves"});
  Vector start = s.problem.reference.start();  // the default pose, unless the file gives one
  optional(n, "start_deg", [&](const YamlNode& v) { start = per_joint(v, s.dofs(), 1 / kDegPerRad); });
  std::vector<sim::Move> moves;
  optional(n, "moves", [&](const YamlNode& list) {
    if (list.is_null()) return;
    double previous_end = -INFINITY;
    for (const auto& m : list.elements()) {
      m.expect_keys({"at", "duration", "to_deg"});
      sim::Move move;
      move.at = nonnegative(m.get("at"));
      move.duration = positive(m.get("duration"));
      move.to = per_joint(m.get("to_deg"), s.dofs(), 1 / kDegPerRad);
      if (move.at < previous_end) {
        m.get("at").fail("overlaps the previous move, which ends at " + describe(previous_end) +
                         " s (moves are listed in time order and must not overlap)");
      }
      previous_end = move.at + move.duration;
      moves.push_back(move);
    }
  });
  s.problem.reference = sim::ReferenceTrajectory(start, std::move(moves));
}

void read_payloads(const YamlNode& n, Scenario& s) {
  if (n.is_null()) return;
  for (const auto& p : n.elements()) {
    p.expect_keys({"attach", "detach", "mass"});
    model::PayloadEvent e;
    e.attach = nonnegative(p.get("attach"));
    e.detach = p.get("detach").number();
    if (e.detach <= e.attach) {
      p.get("detach").fail("must be after attach (" + describe(e.attach) + " s), got " + describe(e.detach));
    }
    e.mass = nonnegative(p.get("mass"));
    with_marks(p, [&] { model::require_physical(e.mass, "mass", model::kPayloadMass); });
    s.problem.payloads.push_back(e);
  }
}

/// d_i = A_i sin(w t + φ_i); φ defaults to the paper's pattern, sin on odd
/// joints and cos on even ones (0°, 90°, 0°, …); no section: d = 0.
void read_disturbance(const YamlNode& n, Scenario& s) {
  n.expect_keys({"amplitude", "angular_frequency", "phase_deg"});
  const int dofs = s.dofs();
  Vector amplitude = Vector::Zero(dofs), phase(dofs);
  for (int i = 0; i < dofs; ++i) phase[i] = (i % 2) * M_PI / 2;
  double w = 0.0;
  optional(n, "amplitude", [&](const YamlNode& v) { amplitude = per_joint(v, dofs, 1.0); });
  optional(n, "angular_frequency", [&](const YamlNode& v) { w = nonnegative(v); });
  optional(n, "phase_deg", [&](const YamlNode& v) { phase = per_joint(v, dofs, 1 / kDegPerRad); });
  s.problem.disturbance = sim::Disturbance(amplitude, w, phase);
}

/// Bounds: one number for every joint, or one per joint.
void read_bounds(const YamlNode& n, Scenario& s) {
  n.expect_keys({"rho0_deg", "rho_ss_deg", "omega"});
  const int dofs = s.dofs();
  control::ErrorBound& b = s.problem.bound;
  b.rho0 = Vector::Constant(dofs, 120.0 / kDegPerRad);
  b.rho_ss = Vector::Constant(dofs, 3.0 / kDegPerRad);
  b.omega = Vector::Constant(dofs, 0.1);
  optional(n, "rho0_deg", [&](const YamlNode& v) { b.rho0 = per_joint(v, dofs, 1 / kDegPerRad, positive, true); });
  optional(n, "rho_ss_deg", [&](const YamlNode& v) { b.rho_ss = per_joint(v, dofs, 1 / kDegPerRad, positive, true); });
  optional(n, "omega", [&](const YamlNode& v) { b.omega = per_joint(v, dofs, 1.0, nonnegative, true); });
  Vector q_ref(dofs), qd_ref(dofs), qdd_ref(dofs);
  s.problem.reference.at(0.0, q_ref, qd_ref, qdd_ref);
  const Vector e0 = s.problem.initial.q - q_ref;
  for (int i = 0; i < dofs; ++i) {
    const std::string idx = std::to_string(i);
    if (b.rho_ss[i] > b.rho0[i]) {
      n.locate("rho_ss_deg." + idx).fail("must be <= rho0_deg." + idx + " (" + describe(b.rho0[i] * kDegPerRad) +
                                         "), got " + describe(b.rho_ss[i] * kDegPerRad));
    }
    if (std::abs(e0[i]) >= b.rho0[i]) {
      const YamlNode at = n.find("rho0_deg") ? n.locate("rho0_deg." + idx) : n;
      at.renamed(n.path() + ".rho0_deg." + idx)
          .fail("must exceed the initial error |e" + idx + "(0)| = |q0 - q_d(0)| = " +
                describe(std::abs(e0[i]) * kDegPerRad) + " deg, got " + describe(b.rho0[i] * kDegPerRad));
    }
  }
}

/// A registered integration scheme's name.
std::string integrator_name(const YamlNode& v) {
  const std::string name = v.text();
  if (name == "sampled") {
    v.fail("'sampled' is a control mode now: write control: sampled (the plant by integrator: rk4, as before)");
  }
  if (!sim::scheme_types().find(name)) {
    v.fail("unknown integrator '" + name + "'; valid integrators: " + sim::scheme_types().names());
  }
  return name;
}

void read_simulation(const YamlNode& n, Scenario& s) {
  n.expect_keys({"duration", "integrator", "control", "rtol", "atol", "max_step", "first_step", "dt", "control_rate",
                 "log_rate", "work_budget"});
  sim::SimulationOptions& o = s.simulation;
  optional(n, "duration", [&](const YamlNode& v) { o.duration = positive(v); });
  optional(n, "integrator", [&](const YamlNode& v) { o.integrator = integrator_name(v); });
  optional(n, "control", [&](const YamlNode& v) {
    const std::string t = v.text();
    std::string valid;
    for (int m = 0; m < static_cast<int>(std::size(sim::kControlModeNames)); ++m) {
      if (t == sim::kControlModeNames[m]) return void(o.control = static_cast<sim::ControlMode>(m));
      valid += (valid.empty() ? "" : ", ") + std::string(sim::kControlModeNames[m]);
    }
    v.fail("unknown control mode '" + t + "'; valid modes: " + valid);
  });
  optional(n, "rtol", [&](const YamlNode& v) { o.rtol = positive(v); });
  optional(n, "atol", [&](const YamlNode& v) { o.atol = positive(v); });
  optional(n, "max_step", [&](const YamlNode& v) { o.max_step = positive(v); });
  optional(n, "first_step", [&](const YamlNode& v) { o.first_step = positive(v); });
  optional(n, "dt", [&](const YamlNode& v) { o.dt = positive(v); });
  optional(n, "control_rate", [&](const YamlNode& v) { o.control_rate = positive(v); });
  optional(n, "log_rate", [&](const YamlNode& v) { o.log_rate = positive(v); });
  optional(n, "work_budget", [&](const YamlNode& v) { o.work_budget = positive(v); });
  // A step below the smallest one a scheme takes never advances the clock.
  const std::pair<const char*, double> steps[] = {{"max_step", o.max_step}, {"first_step", o.first_step}, {"dt", o.dt}};
  for (const auto& [key, value] : steps) {
    if (value < o.min_step) {
      n.locate(key).fail("must be >= " + describe(o.min_step) + " s (the smallest step a scheme takes), got " +
                         describe(value));
    }
  }
  // A run of more than ~1e9 steps or samples is a typo, not a study.
  const auto cap = [&](const char* key, double count) {
    if (count > 1e9) n.locate(key).fail("gives " + describe(count) + " steps or samples over the run; at most 1e9");
  };
  cap("dt", o.duration / o.dt);
  cap("control_rate", o.duration * o.control_rate);
  cap("log_rate", o.duration * o.log_rate);
}

/// `bursts: {threshold, half_window, gap, payload_guard, min_velocity_step_deg_s2}`.
void read_bursts(const YamlNode& n, metrics::BurstRule& r) {
  n.expect_keys({"threshold", "half_window", "gap", "payload_guard", "min_velocity_step_deg_s2"});
  optional(n, "threshold", [&](const YamlNode& v) { r.threshold = positive(v); });
  optional(n, "half_window", [&](const YamlNode& v) { r.half_window = positive(v); });
  optional(n, "gap", [&](const YamlNode& v) { r.gap = nonnegative(v); });
  optional(n, "payload_guard", [&](const YamlNode& v) { r.payload_guard = nonnegative(v); });
  optional(n, "min_velocity_step_deg_s2",
           [&](const YamlNode& v) { r.min_velocity_step = nonnegative(v) / kDegPerRad; });
}

void read_metrics(const YamlNode& n, Scenario& s) {
  n.expect_keys({"window", "bursts"});
  optional(n, "bursts", [&](const YamlNode& b) { read_bursts(b, s.bursts); });
  optional(n, "window", [&](const YamlNode& w) {
    const auto v = w.numbers(2);  // [t0, t1]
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

/// What a model-based controller's model knows of the payload:
/// `model_payload: none | true | KG` (its type's default when absent).
control::PayloadKnowledge payload_knowledge(const YamlNode& entry, const control::ControllerType& type,
                                            const Scenario& s) {
  using Knowledge = control::PayloadKnowledge;
  const auto v = entry.find("model_payload");
  if (v && !type.uses_model) {
    v->fail("only model-based controllers have a model to tell (" + type.name + " is model-free)");
  }
  const std::string text = v ? v->text() : Knowledge::name(type.default_payload);
  if (text == Knowledge::name(Knowledge::Kind::none)) return Knowledge::none();
  if (text == Knowledge::name(Knowledge::Kind::exact)) return Knowledge::exact(s.problem.payloads);
  if (v && v->finite_number()) return Knowledge::nominal(nonnegative(*v));
  (v ? *v : entry).fail("must be none, true or a mass in kg, got '" + text + "'");
}

void read_controllers(const YamlNode& n, const YamlNode& plant, Scenario& s, PlantCache& plants) {
  const auto entries = n.elements();
  if (entries.empty()) n.fail("must list at least one controller");
  std::set<std::string> names;
  for (const auto& raw : entries) {
    if (!raw.is_map()) raw.fail("must be a mapping with a 'type'");
    ControllerSpec c;
    c.type = raw.get("type").text();
    c.name = raw.find("name") ? raw.get("name").text() : c.type;
    // A name is a file name too (--csv DIR/NAME.csv) and a key of --set paths.
    // Not all digits: a --set path would read it as a list index.
    const bool file_name = !c.name.empty() && c.name.size() <= 64 &&
                           std::all_of(c.name.begin(), c.name.end(), [](unsigned char ch) {
                             return std::isalnum(ch) || ch == '_' || ch == '-';
                           }) &&
                           c.name.find_first_not_of("0123456789") != std::string::npos;
    if (!file_name) {
      (raw.find("name") ? raw.get("name") : raw.get("type"))
          .fail("a controller name is a file name and a --set key: 1 to 64 letters, digits, '_' or '-', "
                "not digits only");
    }
    const YamlNode entry = raw.renamed(n.path() + "." + c.name);
    if (!names.insert(c.name).second) {
      entry.fail("duplicate controller name '" + c.name + "'; give one of them a 'name:'");
    }
    const control::ControllerType* type = control::controller_types().find(c.type);
    if (!type) {
      entry.get("type").fail("unknown controller type '" + c.type + "'; valid types: " + control::controller_types().names());
    }
    control::ControllerContext ctx;
    ctx.dofs = s.dofs();
    ctx.payload = payload_knowledge(entry, *type, s);
    ctx.torque_limit = s.problem.torque_limit ? s.problem.torque_limit : s.plant->effort_limits();
    ctx.task_bound = s.problem.task_bound;
    if (type->uses_model) {
      ctx.model = build_plant(plant, plants);  // the simulated plant's object: a plant is constant
      c.model_payload = control::PayloadKnowledge::name(ctx.payload.kind());
    }
    if (const auto v = entry.find("integrator")) c.integrator = integrator_name(*v);
    ParameterValues gains;
    collect(entry, "", {"type", "name", "model_payload", "integrator"}, gains);
    c.law = with_marks(entry, [&] { return control::make_controller(c.type, gains, ctx); });
    s.controllers.push_back(std::move(c));
  }
}

void read_published(const YamlNode& n, Scenario& s) {
  n.expect_keys({"source", "note", "controllers", "improvement_pct"});
  const auto dofs = static_cast<std::size_t>(s.dofs());
  Published p;
  optional(n, "source", [&](const YamlNode& v) { p.source = v.text(); });
  optional(n, "note", [&](const YamlNode& v) { p.note = v.text(); });
  optional(n, "improvement_pct", [&](const YamlNode& v) { p.improvement_pct = v.numbers(2 * dofs); });
  const YamlNode rows = n.get("controllers");
  for (const std::string& name : rows.keys()) {
    const YamlNode row = rows.get(name);
    row.expect_keys({"rms_e_deg", "rms_ed_deg", "peak_e_deg", "peak_ed_deg"});
    PublishedRow r;
    r.controller = name;
    for (const std::string& key : row.keys()) r.metrics[key] = row.get(key).numbers(dofs);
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

/// "FILE:LINE:COL" of a YAML mark.
std::string at_mark(const std::string& file, const YAML::Mark& m) {
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

/// The line (from 1) of a document marker that starts a second document, if
/// any: '---' after content, or content after '...'. Textual, as YAML forbids
/// markers at column 0 inside any content; YAML::LoadAll is not an option,
/// it loops forever on some malformed input (yaml-cpp 0.7: "," alone,
/// jbeder/yaml-cpp#1040, fixed upstream in #1319), found by fuzz/scenario_fuzz.
std::optional<std::size_t> second_document_line(const std::string& text) {
  bool content = false, ended = false;
  std::size_t marker_line = 0, number = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    ++number;
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a byte-order mark
    const auto marker = [&](const char* m) {
      return line.rfind(m, 0) == 0 && (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    };
    if (marker("---")) {
      if (content || ended) return number;
      // "--- {a: 1}": the document's content starts on the marker's line.
      const auto rest = line.find_first_not_of(" \t\r", 3);
      content = rest != std::string::npos && line[rest] != '#';
      continue;
    }
    if (marker("...")) {
      ended = content, marker_line = number;
      continue;
    }
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || (line[0] == '%' && !content)) continue;
    if (ended) return marker_line;
    content = true;
  }
  return std::nullopt;
}

}  // namespace

YAML::Node parse_yaml_document(const std::string& text, const std::string& file) {
  const std::string whole_file = file + ":1:1";
  if (text.find('\0') != std::string::npos) throw ScenarioError(whole_file, "", "not a text file (it contains NUL bytes)");
  // Names and labels reach the JSON summary, which must be UTF-8: a bad
  // byte is refused here, at its place, not by the JSON writer after the run.
  if (const auto bad = first_invalid_utf8(text)) {
    const auto offset = static_cast<std::ptrdiff_t>(*bad);
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
    const std::size_t newline = *bad == 0 ? std::string::npos : text.rfind('\n', *bad - 1);
    const std::size_t column = newline == std::string::npos ? *bad + 1 : *bad - newline;
    throw ScenarioError(file + ":" + std::to_string(line) + ":" + std::to_string(column), "",
                        "not valid UTF-8 text (save the file as UTF-8)");
  }
  // A lone CR (old Mac line ends) is no line break to yaml-cpp: the file
  // would read as one comment line, an "empty scenario".
  for (std::size_t i = 0, line = 1, column = 1; i < text.size(); ++i, ++column) {
    if (text[i] == '\n') line += 1, column = 0;
    if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) {
      throw ScenarioError(file + ":" + std::to_string(line) + ":" + std::to_string(column), "",
                          "a line ends in a lone CR (old Mac line ends): save the file with LF or CRLF line ends");
    }
  }
  if (const auto line = too_deep_flow_line(text)) {
    throw ScenarioError(file + ":" + std::to_string(*line) + ":1", "",
                        "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep");
  }
  if (const auto line = second_document_line(text)) {
    throw ScenarioError(file + ":" + std::to_string(*line) + ":1", "",
                        "a second YAML document ('---' or '...'): a scenario is one document");
  }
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
  check_yaml_tree(root, [&](const YAML::Mark& m) { return at_mark(file, m); });
  return root;
}

Scenario build_scenario(const YAML::Node& root, const Source& source, PlantCache& plants) {
  const YamlNode top(root, "", source, root.Mark());
  top.expect_keys({"name", "plant", "initial", "reference", "payloads", "disturbance", "bounds", "constraint",
                   "simulation", "sensing", "actuation", "metrics", "controllers", "published", "sweep", "tune"});
  const auto section = [&](const char* key) {
    return top.find(key).value_or(YamlNode(YAML::Node(YAML::NodeType::Map), key, source, root.Mark()));
  };
  Scenario s;
  s.name = top.find("name") ? top.get("name").text() : default_name(source.file);
  const YamlNode plant = section("plant");
  read_plant(plant, s, plants);
  // At rest in the arm's own default pose (zero, or inside its limits where zero is not).
  const Vector pose = default_pose(*s.plant);
  s.problem.initial = {pose, Vector::Zero(s.dofs())};
  s.problem.reference = sim::ReferenceTrajectory(pose, {});
  const auto gives = [&](const char* name, const char* key) {
    const auto n = top.find(name);
    return n && n->is_map() && n->find(key);
  };
  const bool gives_pose = gives("initial", "q_deg") || gives("reference", "start_deg");
  if (!gives_pose) {
    if (const std::string note = default_pose_note(*s.plant); !note.empty()) say_once(note);
  }
  s.problem.disturbance = sim::Disturbance(Vector::Zero(s.dofs()), 0.0, Vector::Zero(s.dofs()));
  optional(top, "initial", [&](const YamlNode& n) { read_initial(n, s); });
  optional(top, "reference", [&](const YamlNode& n) { read_reference(n, s); });
  check_position_limits(top, s);
  optional(top, "payloads", [&](const YamlNode& n) { read_payloads(n, s); });
  optional(top, "disturbance", [&](const YamlNode& n) { read_disturbance(n, s); });
  read_bounds(section("bounds"), s);
  optional(top, "constraint", [&](const YamlNode& n) { read_constraint(n, s); });
  optional(top, "simulation", [&](const YamlNode& n) { read_simulation(n, s); });
  optional(top, "sensing", [&](const YamlNode& n) { read_sensing(n, s); });
  optional(top, "actuation", [&](const YamlNode& n) { read_actuation(n, s); });
  read_metrics(section("metrics"), s);
  read_controllers(top.get("controllers"), plant, s, plants);
  // rk4 spends 4/dt evaluations per simulated second whatever the loop does:
  // past the budget every such run would end budget_exhausted.
  const bool rk4 = s.simulation.integrator == "rk4" ||
                   std::any_of(s.controllers.begin(), s.controllers.end(), [](const auto& c) { return c.integrator == "rk4"; });
  // A law's own integrator counts too (a scenario on dopri5 with one law on
  // rk4 slipped past when the check read simulation.integrator alone).
  if (const std::string why = rk4_lag_problem(s, rk4 ? "rk4" : ""); !why.empty()) {
    section("actuation").locate("time_constant").fail(why);
  }
  if (rk4 && 4.0 / s.simulation.dt > s.simulation.work_budget) {
    section("simulation").locate("dt").fail("rk4 at this step needs " + describe(4.0 / s.simulation.dt) +
                                            " evaluations per simulated second, more than simulation.work_budget (" +
                                            describe(s.simulation.work_budget) + ")");
  }
  optional(top, "published", [&](const YamlNode& n) { read_published(n, s); });
  return s;
}

std::string rk4_lag_problem(const Scenario& s, const std::string& integrator) {
  const double tau = s.problem.actuation.time_constant;
  // A fixed step longer than ~2.8 T_a makes rk4 unstable on the lag itself:
  // the run would "diverge" for the integrator's sake.
  if (integrator != "rk4" || !(tau > 0) || !(tau < s.simulation.dt)) return "";
  return "is shorter than rk4's step simulation.dt = " + describe(s.simulation.dt) +
         " s, which cannot integrate it stably: lower the step or use an adaptive scheme";
}

Scenario parse_scenario(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  YAML::Node root = parse_yaml_document(text, file);
  Source source;
  source.file = file;
  apply_overrides(root, overrides, source);
  PlantCache plants;
  Scenario s = build_scenario(root, source, plants);
  warn_if_stiff(s);
  return s;
}

std::string emitted(const YAML::Node& n) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out.SetDoublePrecision(17);
  out << n;
  return out.c_str();
}

std::string effective_text(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  YAML::Node root = parse_yaml_document(text, file);
  Source source;
  source.file = file;
  apply_overrides(root, overrides, source);
  return emitted(root);
}

std::string read_scenario_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw ScenarioError(file, "", "is a directory, not a scenario file");
  // A FIFO or a device would be read for ever; a scenario is kilobytes (the
  // shipped ones are under 6 kB), and yaml-cpp takes ~90 bytes of memory
  // per byte of text (a 22 MB file took 1.9 GB).
  if (std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec)) {
    throw ScenarioError(file, "", "is not a regular file (a FIFO or a device?), not a scenario file");
  }
  constexpr std::uintmax_t kMostBytes = std::uintmax_t{1} << 20;
  if (std::filesystem::is_regular_file(file, ec) && std::filesystem::file_size(file, ec) > kMostBytes) {
    throw ScenarioError(file, "", "is larger than 1 MiB: a scenario is a few kilobytes of YAML");
  }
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
