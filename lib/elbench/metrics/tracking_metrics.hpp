// The paper's Table 1 metrics and what a user needs beside them, computed
// on the log grid while the run goes (constant memory).
#pragma once

#include <algorithm>
#include <cmath>

#include "elbench/sim/sample.hpp"

namespace elbench::metrics {

/// Per-joint figures of one run, SI units (rad, rad/s, N·m). Window figures
/// are over log samples with t in [t0, t1]; bound figures over the whole run.
template <int N>
struct TrackingMetrics {
  long window_samples = 0;  ///< 0: the run failed before the window opened
  Vec<N> rms_e = Vec<N>::Zero(), rms_ed = Vec<N>::Zero();    ///< sqrt(mean(e²)), sqrt(mean(ė²))
  Vec<N> peak_e = Vec<N>::Zero(), peak_ed = Vec<N>::Zero();  ///< max |e|, max |ė|
  Vec<N> rms_tau = Vec<N>::Zero(), peak_tau = Vec<N>::Zero();
  Vec<N> tv_tau = Vec<N>::Zero();  ///< Σ |τ_k − τ_{k−1}| (a chattering index)
  long run_samples = 0;
  Vec<N> max_bound_ratio = Vec<N>::Zero();  ///< max |e_i| / b_i over t ≥ 0 (≥ 1: violated)
  Vec<N> outside_share = Vec<N>::Zero();    ///< share of samples with |e_i| ≥ b_i
};

/// Accumulates TrackingMetrics from the samples it is sent.
template <int N>
class MetricsAccumulator final : public sim::SampleObserver<N> {
 public:
  MetricsAccumulator(double t0, double t1) : t0_(t0), t1_(t1) {}

  void on_sample(const sim::Sample<N>& s) override {
    const Vec<N> e = s.x.q - s.ref.q, ed = s.x.qd - s.ref.qd;
    const Vec<N> ratio = (e.array().abs() / s.bound.b.array()).matrix();
    ++m_.run_samples;
    m_.max_bound_ratio = m_.max_bound_ratio.cwiseMax(ratio);
    outside_ += (ratio.array() >= 1.0).template cast<double>().matrix();
    if (s.t < t0_ - kSlack || s.t > t1_ + kSlack) return;
    if (m_.window_samples > 0) m_.tv_tau += (s.tau - last_tau_).cwiseAbs();
    last_tau_ = s.tau;
    ++m_.window_samples;
    sum_e2_ += e.cwiseAbs2();
    sum_ed2_ += ed.cwiseAbs2();
    sum_tau2_ += s.tau.cwiseAbs2();
    m_.peak_e = m_.peak_e.cwiseMax(e.cwiseAbs());
    m_.peak_ed = m_.peak_ed.cwiseMax(ed.cwiseAbs());
    m_.peak_tau = m_.peak_tau.cwiseMax(s.tau.cwiseAbs());
  }

  /// The figures so far (a failed run's are those up to its failure).
  TrackingMetrics<N> result() const {
    TrackingMetrics<N> m = m_;
    if (m.window_samples > 0) {
      const double n = static_cast<double>(m.window_samples);
      m.rms_e = (sum_e2_ / n).cwiseSqrt();
      m.rms_ed = (sum_ed2_ / n).cwiseSqrt();
      m.rms_tau = (sum_tau2_ / n).cwiseSqrt();
    }
    if (m.run_samples > 0) m.outside_share = outside_ / static_cast<double>(m.run_samples);
    return m;
  }

 private:
  static constexpr double kSlack = 1e-9;  // s: log times carry round-off
  double t0_, t1_;
  TrackingMetrics<N> m_;
  Vec<N> sum_e2_ = Vec<N>::Zero(), sum_ed2_ = Vec<N>::Zero(), sum_tau2_ = Vec<N>::Zero();
  Vec<N> outside_ = Vec<N>::Zero();
  Vec<N> last_tau_ = Vec<N>::Zero();
};

}  // namespace elbench::metrics
