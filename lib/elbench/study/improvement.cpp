#include "elbench/study/improvement.hpp"

#include <algorithm>
#include <cmath>

namespace elbench::study {
namespace {

const ControllerRun* first_ok(const std::vector<ControllerRun>& runs, const char* type) {
  for (const auto& r : runs) {
    if (r.type == type) {
      return r.result.outcome == sim::Outcome::ok && r.metrics.window_samples > 0 ? &r : nullptr;
    }
  }
  return nullptr;
}

}  // namespace

std::array<double, 4> rms_columns_deg(const ControllerRun& run) {
  constexpr double kDeg = 180.0 / M_PI;
  const auto& m = run.metrics;
  return {m.rms_e[0] * kDeg, m.rms_e[1] * kDeg, m.rms_ed[0] * kDeg, m.rms_ed[1] * kDeg};
}

std::array<std::optional<double>, 4> improvement_pct(const std::vector<ControllerRun>& runs) {
  std::array<std::optional<double>, 4> out{};
  const ControllerRun* proposed = first_ok(runs, "proposed");
  if (!proposed) return out;
  const auto ours = rms_columns_deg(*proposed);
  for (const char* other_type : {"ablf", "asmc"}) {
    const ControllerRun* other = first_ok(runs, other_type);
    if (!other) continue;
    const auto theirs = rms_columns_deg(*other);
    for (int c = 0; c < 4; ++c) {
      if (theirs[c] <= 0.0) continue;
      const double pct = 100.0 * (1.0 - ours[c] / theirs[c]);
      // The smaller RMS of the two gives the smaller improvement.
      out[c] = out[c] ? std::min(*out[c], pct) : pct;
    }
  }
  return out;
}

}  // namespace elbench::study
