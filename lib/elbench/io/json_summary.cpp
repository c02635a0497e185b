#include "elbench/io/json_summary.hpp"

#include <cmath>
#include <sstream>
#include <nlohmann/json.hpp>
#include <openssl/evp.h>

#include "elbench/base/units.hpp"
#include "elbench/io/stats_json.hpp"
#include "elbench/model/tip_kinematics.hpp"
#include "elbench/study/improvement.hpp"
#include "elbench/io/build_json.hpp"

namespace elbench::io {
namespace {


/// A per-joint metric in the file's unit, null when it has no samples.
Json joints(const metrics::TrackingMetrics& m, metrics::Metric id) {
  if (!m.available(id)) return nullptr;
  Json out = Json::array();
  const double scale = metrics::file_scale(metrics::kMetrics[id].unit);
  for (const double v : m[id]) out.push_back(v * scale);
  return out;
}

Json steps(const sim::RunResult& r) {
  return {{"accepted", r.accepted_steps}, {"rejected", r.rejected_steps}, {"rhs_evaluations", r.rhs_evaluations}};
}

/// The run's end: reason, time, detail (and, for a domain exit, where the true state was).
Json end_json(const sim::RunEnd& e) {
  return {{"reason", sim::to_string(e.reason)},
          {"t", e.t},
          {"detail", e.detail.empty() ? Json(nullptr) : Json(e.detail)},
          {"true_state_inside", e.true_state_inside ? Json(*e.true_state_inside) : Json(nullptr)}};
}

/// The joints' bound: the verdict, and per joint the window's largest |e|/b
/// and margin (null before the window opened).
Json joint_constraint_json(const sim::ConstraintVerdict& c, const sim::RunResult& r,
                           const metrics::TrackingMetrics& m) {
  return {{"space", "joint"},
          {"kept", c.kept},
          {"violated_at", maybe(c.violated_at)},
          {"joint", c.kept ? Json(nullptr) : Json(c.joint + 1)},
          {"checked_until", r.end.t},
          {"max_ratio", joints(m, metrics::max_bound_ratio)},
          {"margin", joints(m, metrics::bound_margin)}};
}

/// The tip's box: the verdict, the axis that crossed, and per axis x, y, z
/// the window's largest |e|/b and margin (null before the window opened).
Json task_constraint_json(const sim::ConstraintVerdict& c, const sim::RunResult& r) {
  Json ratio = nullptr, margin = nullptr;
  if (c.window_points > 0) {
    ratio = Json::array(), margin = Json::array();
    for (const double v : c.max_ratio_window) ratio.push_back(v), margin.push_back(1.0 - v);
  }
  static const char* const axes[] = {"x", "y", "z"};
  return {{"space", "task"},
          {"kept", c.kept},
          {"violated_at", maybe(c.violated_at)},
          {"axis", c.kept ? Json(nullptr) : Json(axes[c.joint])},
          {"checked_until", r.end.t},
          {"max_ratio", ratio},
          {"margin", margin}};
}

/// The run's true constraint (docs/verdicts.md): the joints' bound, or the tip's box.
Json constraint_json(const sim::RunResult& r, const metrics::TrackingMetrics& m) {
  return r.constraint.space == sim::ConstraintSpace::task ? task_constraint_json(r.constraint, r)
                                                          : joint_constraint_json(r.constraint, r, m);
}

/// The tip's tracking error over the window, per base axis (mm); null before the window opened.
Json tip_json(const metrics::TipMetrics& t) {
  if (t.window_samples == 0) return {{"rms_e_mm", nullptr}, {"peak_e_mm", nullptr}, {"peak_distance_mm", nullptr}};
  const auto mm = [](const Eigen::Vector3d& v) { return Json{1e3 * v.x(), 1e3 * v.y(), 1e3 * v.z()}; };
  return {{"rms_e_mm", mm(t.rms)}, {"peak_e_mm", mm(t.peak)}, {"peak_distance_mm", 1e3 * t.peak_distance}};
}

/// The single status and failure time of earlier outputs, kept one more release.
/// The arm as a stick figure at each kept frame, flat (x, y, z of the base,
/// each joint, the tip, in the base frame, m, to 1 mm), and the
/// reference's tip: what the report draws moving. Null without frames or a
/// plant without a tip.
Json motion_json(const study::ControllerRun& r, const model::Plant& plant) {
  const model::TipKinematics* tip = plant.tip();
  if (!tip || r.motion.t.empty()) return nullptr;
  const auto mm = [](double v) { return std::round(v * 1e3) / 1e3; };
  Json frames = Json::array(), reference = Json::array();
  for (std::size_t k = 0; k < r.motion.t.size(); ++k) {
    Json points = Json::array();
    for (const Eigen::Vector3d& p : tip->skeleton(r.motion.q[k])) {
      for (const double v : {p.x(), p.y(), p.z()}) points.push_back(mm(v));
    }
    frames.push_back(std::move(points));
    const Eigen::Vector3d d = tip->position(r.motion.q_ref[k]);
    reference.push_back({mm(d.x()), mm(d.y()), mm(d.z())});
  }
  return {{"t", r.motion.t}, {"skeleton_m", frames}, {"reference_tip_m", reference}};
}

Json legacy_t_fail(const sim::RunEnd& e) { return e.reason == sim::EndReason::completed ? Json(nullptr) : Json(e.t); }

Json cross_check_json(const std::vector<study::ControllerRun>& runs, const std::vector<study::CrossCheck>& checks) {
  Json rows = Json::array();
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const study::CrossCheck& c = checks[i];
    Json change = Json::object();
    for (int id = 0; id < metrics::kMetricCount; ++id) {
      const auto& v = c.change[static_cast<std::size_t>(id)];
      change[metrics::kMetrics[id].json_key] = v ? Json(*v) : Json(nullptr);
    }
    Json dependent = Json::array();
    if (c.outcome_differs) dependent.push_back("verdicts");
    for (const auto m : c.dependent) dependent.push_back(metrics::kMetrics[m].json_key);
    rows.push_back({{"name", runs[i].name},
                    {"integrator", runs[i].integrator},
                    {"check_integrator", c.check.integrator},
                    {"check_finer", c.finer},
                    {"end", end_json(runs[i].result.end)},
                    {"check_end", end_json(c.check.result.end)},
                    {"constraint_kept", runs[i].result.constraint.kept},
                    {"check_constraint_kept", c.check.result.constraint.kept},
                    {"check_violated_at", maybe(c.check.result.constraint.violated_at)},
                    {"verdicts_differ", c.outcome_differs},
                    {"max_relative_change", change},
                    {"solver_dependent", dependent},
                    {"check_steps", steps(c.check.result)},
                    {"check_wall_s", c.check.wall_s}});
  }
  Json own = Json::object();  // the metrics whose tolerance is not the default
  for (int id = 0; id < metrics::kMetricCount; ++id) {
    const double t = study::cross_check_tolerance(static_cast<metrics::Metric>(id));
    if (t != study::kCrossCheckTolerance) own[metrics::kMetrics[static_cast<std::size_t>(id)].json_key] = t;
  }
  return {{"tolerance", study::kCrossCheckTolerance}, {"tolerance_by_metric", own}, {"controllers", rows}};
}

/// Every metric of a run, per joint in file units (null where it has no samples).
Json metrics_json(const metrics::TrackingMetrics& m) {
  Json out = Json::object();
  for (int id = 0; id < metrics::kMetricCount; ++id) {
    out[metrics::kMetrics[id].json_key] = joints(m, static_cast<metrics::Metric>(id));
  }
  return out;
}

Json ensemble_json(const EnsembleReport& e) {
  Json controllers = Json::array();
  for (std::size_t c = 0; c < e.summary.controllers.size(); ++c) {
    const study::ControllerEnsemble& ce = e.summary.controllers[c];
    Json medians = Json::object(), against = Json::object();
    for (int id = 0; id < metrics::kMetricCount; ++id) {
      Json m = Json::array(), a = Json::array();
      for (const auto& i : ce.metrics[static_cast<std::size_t>(id)]) m.push_back(interval_json(i));
      for (const auto& p : ce.against[static_cast<std::size_t>(id)]) a.push_back(paired_json(p));
      medians[metrics::kMetrics[id].json_key] = m;
      if (!a.empty()) against[metrics::kMetrics[id].json_key] = a;
    }
    Json replicas = Json::array();
    for (const auto& replica : e.runs) {
      const study::ControllerRun& r = replica[c];
      replicas.push_back({{"constraint", constraint_json(r.result, r.metrics)},
                          {"end", end_json(r.result.end)},
                          {"metrics", metrics_json(r.metrics)}});
    }
    Json row = {{"name", ce.name}, {"kept", share_json(ce.kept)}, {"completed", share_json(ce.completed)},
                {"replicas_identical", ce.identical}, {"metrics", medians}};
    if (!against.empty()) row["against_reference"] = against;
    row["replicas"] = replicas;
    controllers.push_back(row);
  }
  return {{"replicas", e.summary.replicas},
          {"perturbation_deg", e.repeat.perturbation * kDegPerRad},
          {"level", stats::kLevel},
          {"median_interval",
           {{"method", "order statistics"}, {"coverage", stats::median_coverage(e.summary.replicas)}}},
          {"reference", e.summary.reference},
          {"controllers", controllers}};
}

/// `text` (nlohmann's dump with an indent) with every list of numbers on one
/// line: a per-joint figure reads [0.1, 0.2], and a drawing's thousands of
/// coordinates take kilobytes, not a line each.
std::string compact_number_lists(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const auto is_number = [](const std::string& line) {
    const std::size_t a = line.find_first_not_of(' ');
    if (a == std::string::npos) return false;
    std::string v = line.substr(a);
    if (!v.empty() && v.back() == ',') v.pop_back();
    if (v.empty() || v == "null") return v == "null";
    return v.find_first_not_of("0123456789+-.eE") == std::string::npos;
  };
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    std::size_t k = i + 1;
    if (!line.empty() && line.back() == '[') {
      while (k < lines.size() && is_number(lines[k])) ++k;
      const std::size_t b = k < lines.size() ? lines[k].find_first_not_of(' ') : std::string::npos;
      if (k > i + 1 && b != std::string::npos && lines[k][b] == ']') {
        out += line;
        for (std::size_t m = i + 1; m < k; ++m) {
          out += lines[m].substr(lines[m].find_first_not_of(' '));
          if (m + 1 < k) out += " ";
        }
        out += lines[k].substr(b) + "\n";
        i = k;
        continue;
      }
    }
    out += line + "\n";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

std::string json_summary(const scenario::Scenario& s, const std::vector<study::ControllerRun>& runs,
                         const Provenance& provenance, const std::vector<study::CrossCheck>* checks,
                         const EnsembleReport* ensemble) {
  Json controllers = Json::array();
  for (const auto& r : runs) {
    Json row = {
        {"name", r.name},
        {"type", r.type},
        {"model_payload", r.model_payload.empty() ? Json(nullptr) : Json(r.model_payload)},
        {"integrator", r.integrator},
        {"constraint", constraint_json(r.result, r.metrics)},
        {"end", end_json(r.result.end)},
        {"status", sim::legacy_status(r.result.end)},
        {"t_fail", legacy_t_fail(r.result.end)},
        {"metrics", metrics_json(r.metrics)},
        {"steps", steps(r.result)},
        {"wall_s", r.wall_s},
    };
    if (!r.relaxation_unit.empty()) {  // a law that may relax its constraints: how often it did, how far
      const long window = r.metrics.window_samples;
      row["relaxation"] = {
          {"unit", r.relaxation_unit},
          {"share", window ? Json(static_cast<double>(r.metrics.relaxed_samples) / static_cast<double>(window))
                           : Json(nullptr)},
          {"peak", window ? Json(r.metrics.peak_relaxation) : Json(nullptr)}};
    }
    if (Json motion = motion_json(r, *s.plant); !motion.is_null()) row["motion"] = std::move(motion);
    if (r.tip) {  // a task-space box is the true constraint: the joints' bound and the tip's figures beside it
      row["joint_constraint"] = joint_constraint_json(r.result.joint_constraint, r.result, r.metrics);
      row["tip"] = tip_json(*r.tip);
    }
    controllers.push_back(std::move(row));
  }
  Json improvement = Json::array();
  for (const auto& v : study::improvement_pct(runs, s.dofs())) improvement.push_back(v ? Json(*v) : Json(nullptr));
  Json payloads = Json::array();
  for (const auto& p : s.problem.payloads) payloads.push_back({{"attach", p.attach}, {"detach", p.detach}, {"mass", p.mass}});
  Json doc = {
      {"scenario", s.name},
      {"plant", s.plant_label},
      {"joints", s.plant->joint_names()},
      {"window_s", {s.window_start, s.window_end}},
      {"duration_s", s.simulation.duration},
      {"payloads", payloads},
      {"controllers", controllers},
      {"improvement_pct", improvement},
      {"provenance", build_json()},
  };
  doc["provenance"]["scenario_sha256"] = provenance.scenario_sha256;
  doc["provenance"]["overrides"] = provenance.overrides;
  if (!provenance.scenario_text.empty()) doc["provenance"]["scenario_text"] = provenance.scenario_text;
  if (!provenance.command.empty()) doc["provenance"]["command"] = provenance.command;
  if (s.published) {
    Json rows = Json::object();
    for (const auto& r : s.published->rows) rows[r.controller] = r.metrics;
    doc["published"] = {{"source", s.published->source}, {"note", s.published->note}, {"controllers", rows},
                        {"improvement_pct", s.published->improvement_pct}};
  }
  if (checks) doc["cross_check"] = cross_check_json(runs, *checks);
  if (ensemble) doc["ensemble"] = ensemble_json(*ensemble);
  return compact_number_lists(doc.dump(2)) + "\n";
}

}  // namespace elbench::io
