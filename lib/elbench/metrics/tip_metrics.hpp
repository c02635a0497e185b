// The tip's tracking error in task space over the metrics window, from the
// log samples: what a task-space constraint is judged in (m here, mm in
// outputs). The bound figures (|e|/b per axis) come from the continuous
// check (sim::ConstraintVerdict), as the joints' do.
#pragma once

#include <Eigen/Core>

#include "elbench/model/tip_kinematics.hpp"
#include "elbench/sim/sample.hpp"

namespace elbench::metrics {

struct TipMetrics {
  long window_samples = 0;  ///< 0: the run ended before the window opened
  Eigen::Vector3d rms = Eigen::Vector3d::Zero();   ///< per base axis x, y, z (m)
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();  ///< largest |p_k − p_ref,k| (m)
  double peak_distance = 0.0;                      ///< largest ‖p − p_ref‖ (m)
};

class TipMetricsAccumulator final : public sim::SampleObserver {
 public:
  /// `tip` outlives the accumulator; the window is [t0, t1] (s).
  TipMetricsAccumulator(const model::TipKinematics& tip, double t0, double t1) : tip_(tip), t0_(t0), t1_(t1) {}
  void on_sample(const sim::Sample& s) override;
  TipMetrics result() const;

 private:
  const model::TipKinematics& tip_;
  double t0_, t1_;
  TipMetrics m_;
  Eigen::Vector3d sum_e2_ = Eigen::Vector3d::Zero();
};

}  // namespace elbench::metrics
