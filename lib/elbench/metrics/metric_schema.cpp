#include "elbench/metrics/metric_schema.hpp"

#include "elbench/base/units.hpp"

namespace elbench::metrics {

double file_scale(Unit u) { return u == Unit::angle || u == Unit::rate ? kDegPerRad : 1.0; }

std::string column_name(const MetricInfo& m, int joint) {
  const char* suffix = m.unit == Unit::angle ? "_deg" : m.unit == Unit::rate ? "_deg_s" : "";
  return m.key + std::to_string(joint + 1) + suffix;
}

}  // namespace elbench::metrics
