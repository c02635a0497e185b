#include "elbench/experiment/objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace elbench::experiment {

double Objective::worst_of(const std::vector<double>& per_joint) {
  double worst = std::numeric_limits<double>::quiet_NaN();
  for (const double v : per_joint) {
    if (!std::isnan(v)) worst = std::isnan(worst) ? v : std::max(worst, v);
  }
  return worst;
}

double Objective::worst_joint(const metrics::TrackingMetrics& m) const {
  if (!m.available(metric)) return std::numeric_limits<double>::quiet_NaN();
  const double scale = metrics::file_scale(metrics::kMetrics[metric].unit);
  std::vector<double> values;
  for (Eigen::Index j = 0; j < m[metric].size(); ++j) values.push_back(m[metric][j] * scale);
  return worst_of(values);
}

std::vector<std::string> objective_keys() {
  std::vector<std::string> keys;
  for (const auto& m : metrics::kMetrics) {
    if (!m.higher_is_better) keys.emplace_back(m.json_key);
  }
  return keys;
}

Objective objective_named(const std::string& key) {
  for (int id = 0; id < metrics::kMetricCount; ++id) {
    const metrics::MetricInfo& m = metrics::kMetrics[id];
    if (key != m.json_key) continue;
    if (m.higher_is_better) {
      throw std::invalid_argument("'" + key + "' is better higher, not a cost to minimise (max_bound_ratio is its "
                                  "complement)");
    }
    return {static_cast<metrics::Metric>(id)};
  }
  std::string keys;
  for (const auto& k : objective_keys()) keys += (keys.empty() ? "" : ", ") + k;
  throw std::invalid_argument("no metric '" + key + "'; an objective is one of " + keys);
}

}  // namespace elbench::experiment
