#include "elbench/study/improvement.hpp"

#include <algorithm>

#include "elbench/base/units.hpp"

namespace elbench::study {
namespace {

const ControllerRun* first_ok(const std::vector<ControllerRun>& runs, const char* type) {
  for (const auto& r : runs) {
    if (r.type == type) {
      return r.result.completed() && r.metrics.window_samples > 0 ? &r : nullptr;
    }
  }
  return nullptr;
}

}  // namespace

std::vector<double> rms_columns_deg(const ControllerRun& run) {
  std::vector<double> out;
  for (const auto metric : {metrics::rms_e, metrics::rms_ed}) {
    for (const double v : run.metrics[metric]) out.push_back(v * kDegPerRad);
  }
  return out;
}

std::vector<std::optional<double>> improvement_pct(const std::vector<ControllerRun>& runs, int dofs) {
  std::vector<std::optional<double>> out(static_cast<std::size_t>(2 * dofs));
  const ControllerRun* proposed = first_ok(runs, "proposed");
  if (!proposed) return out;
  const auto ours = rms_columns_deg(*proposed);
  for (const char* other_type : {"ablf", "asmc"}) {
    const ControllerRun* other = first_ok(runs, other_type);
    if (!other) continue;
    const auto theirs = rms_columns_deg(*other);
    for (std::size_t c = 0; c < out.size(); ++c) {
      if (theirs[c] <= 0.0) continue;
      const double pct = 100.0 * (1.0 - ours[c] / theirs[c]);
      // The smaller RMS of the two gives the smaller improvement.
      out[c] = out[c] ? std::min(*out[c], pct) : pct;
    }
  }
  return out;
}

}  // namespace elbench::study
