// What a study ranks or tunes by, named once: a cost metric of the schema
// (lower is better), the worst joint's value. A suite's `metric:` and a
// tune's `tune.objective` name one, so a metric added to the schema can be
// ranked or tuned by with no other edit; what each design does over draws
// (a suite's median over replicas, a tune's CVaR) stays the design's.
#pragma once

#include <string>
#include <vector>

#include "elbench/metrics/metric_schema.hpp"
#include "elbench/metrics/tracking_metrics.hpp"

namespace elbench::experiment {

struct Objective {
  metrics::Metric metric = metrics::rms_e;

  /// The metric's key in the JSON summary and the scenario: "rms_e_deg".
  std::string key() const { return metrics::kMetrics[metric].json_key; }
  /// The worst joint's value in file units (deg for angles, as the JSON
  /// has it); NaN where the run has none (it ended before the window).
  double worst_joint(const metrics::TrackingMetrics& m) const;
  /// The same of per-joint values already in file units (NaNs skipped).
  static double worst_of(const std::vector<double>& per_joint);
};

/// The objective `key` names. Throws std::invalid_argument naming the
/// accepted keys for an unknown key, and saying so for a metric that is
/// better higher (a margin is no cost: its complement is, max_bound_ratio).
Objective objective_named(const std::string& key);

/// Every key an objective may name: the schema's costs, in schema order.
std::vector<std::string> objective_keys();

}  // namespace elbench::experiment
