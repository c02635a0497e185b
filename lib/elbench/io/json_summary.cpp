#include "elbench/io/json_summary.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <openssl/evp.h>

#include "elbench/study/improvement.hpp"
#include "elbench/version.hpp"

namespace elbench::io {
namespace {

using Json = nlohmann::ordered_json;
constexpr double kDeg = 180.0 / M_PI;

Json pair(const Vec<2>& v, double scale, bool present) {
  if (!present) return nullptr;
  return Json::array({v[0] * scale, v[1] * scale});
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
                         const Provenance& provenance) {
  Json controllers = Json::array();
  for (const auto& r : runs) {
    const auto& m = r.metrics;
    const bool win = m.window_samples > 0, all = m.run_samples > 0;
    Json metrics = {
        {"rms_e_deg", pair(m.rms_e, kDeg, win)},       {"rms_ed_deg", pair(m.rms_ed, kDeg, win)},
        {"peak_e_deg", pair(m.peak_e, kDeg, win)},     {"peak_ed_deg", pair(m.peak_ed, kDeg, win)},
        {"max_bound_ratio", pair(m.max_bound_ratio, 1, all)}, {"outside_share", pair(m.outside_share, 1, all)},
        {"rms_tau", pair(m.rms_tau, 1, win)},          {"peak_tau", pair(m.peak_tau, 1, win)},
        {"tv_tau", pair(m.tv_tau, 1, win)},
    };
    controllers.push_back({
        {"name", r.name},
        {"type", r.type},
        {"status", sim::to_string(r.result.outcome)},
        {"t_fail", r.result.outcome == sim::Outcome::ok ? Json(nullptr) : Json(r.result.t_fail)},
        {"metrics", metrics},
        {"steps",
         {{"accepted", r.result.accepted_steps},
          {"rejected", r.result.rejected_steps},
          {"rhs_evaluations", r.result.rhs_evaluations}}},
        {"wall_s", r.wall_s},
    });
  }
  Json improvement = Json::array();
  for (const auto& v : study::improvement_pct(runs)) improvement.push_back(v ? Json(*v) : Json(nullptr));
  Json payloads = Json::array();
  for (const auto& p : s.problem.payloads) payloads.push_back({{"attach", p.attach}, {"detach", p.detach}, {"mass", p.mass}});
  const Json doc = {
      {"scenario", s.name},
      {"window_s", {s.window_start, s.window_end}},
      {"duration_s", s.simulation.duration},
      {"payloads", payloads},
      {"controllers", controllers},
      {"improvement_pct", improvement},
      {"provenance",
       {{"version", kVersion},
        {"git", kGitCommit},
        {"compiler", kCompiler},
        {"build_type", kBuildType},
        {"scenario_sha256", provenance.scenario_sha256},
        {"overrides", provenance.overrides}}},
  };
  return doc.dump(2) + "\n";
}

}  // namespace elbench::io
