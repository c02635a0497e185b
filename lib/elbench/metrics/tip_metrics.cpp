#include "elbench/metrics/tip_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "elbench/sim/metrics_window.hpp"

namespace elbench::metrics {

void TipMetricsAccumulator::on_sample(const sim::Sample& s) {
  if (!sim::in_metrics_window(s.t, t0_, t1_)) return;
  const Eigen::Vector3d e = tip_.position(s.q) - tip_.position(s.q_ref);
  ++m_.window_samples;
  sum_e2_ += e.cwiseAbs2();
  m_.peak = m_.peak.cwiseMax(e.cwiseAbs());
  m_.peak_distance = std::max(m_.peak_distance, e.norm());
}

TipMetrics TipMetricsAccumulator::result() const {
  TipMetrics out = m_;
  if (out.window_samples > 0) out.rms = (sum_e2_ / static_cast<double>(out.window_samples)).cwiseSqrt();
  return out;
}

}  // namespace elbench::metrics
