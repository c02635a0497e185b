#include "elbench/metrics/tracking_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "elbench/sim/metrics_window.hpp"

namespace elbench::metrics {

MetricsAccumulator::MetricsAccumulator(int n, MetricsPlan plan)
    : t0_(plan.t0), t1_(plan.t1), sum_e2_(Vector::Zero(n)), sum_ed2_(Vector::Zero(n)),
      sum_tau2_(Vector::Zero(n)), outside_(Vector::Zero(n)), last_tau_(Vector::Zero(n)), saturated_(Vector::Zero(n)),
      limit_(std::move(plan.torque_limit)), ed_(n) {
  for (auto& v : m_.values) v = Vector::Zero(n);
  // The log grid t_k = k / rate holds at most ⌈window · rate⌉ + 1 points of
  // [t0, t1] (its slack is a nanosecond); one more for safety. Unknown
  // (no rate, an open window): 0, every sample kept.
  const bool bounded = plan.log_rate > 0.0 && std::isfinite(t1_);
  const long most = bounded ? static_cast<long>(std::ceil(std::max(0.0, t1_ - t0_) * plan.log_rate)) + 2 : 0;
  for (int i = 0; i < n; ++i) abs_tau_.emplace_back(0.99, most);
  if (plan.log_rate > 0.0) {
    bursts_.emplace(n, plan.log_rate, plan.bursts, std::move(plan.payload_changes), t0_, t1_);
    m_.bursts_counted = true;
  }
}

MetricsAccumulator::MetricsAccumulator(int n, double t0, double t1, double log_rate)
    : MetricsAccumulator(n, [&] {
        MetricsPlan plan;
        plan.t0 = t0;
        plan.t1 = t1;
        plan.log_rate = log_rate;
        return plan;
      }()) {}

void MetricsAccumulator::on_sample(const sim::Sample& s) {
  // One scalar pass over the joints: called for every log sample, where n is
  // small and Eigen's run-time-sized kernels cost more than the arithmetic.
  auto& v = m_.values;
  const Eigen::Index n = s.q.size();
  ++m_.run_samples;
  const bool in_window = sim::in_metrics_window(s.t, t0_, t1_);
  const bool first = m_.window_samples == 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double e = s.q[i] - s.q_ref[i], ed = s.qd[i] - s.qd_ref[i], tau = s.tau[i];
    ed_[i] = ed;
    outside_[i] += std::abs(e) >= s.b[i] ? 1.0 : 0.0;
    if (!in_window) continue;
    if (!first) v[tv_tau][i] += std::abs(tau - last_tau_[i]);
    last_tau_[i] = tau;
    sum_e2_[i] += e * e;
    sum_ed2_[i] += ed * ed;
    sum_tau2_[i] += tau * tau;
    v[peak_e][i] = std::max(v[peak_e][i], std::abs(e));
    v[peak_ed][i] = std::max(v[peak_ed][i], std::abs(ed));
    v[peak_tau][i] = std::max(v[peak_tau][i], std::abs(tau));
    abs_tau_[static_cast<std::size_t>(i)].add(std::abs(tau));
    // At the limit to round-off: the simulator clamps the command to it.
    if (limit_) saturated_[i] += std::abs(tau) >= (*limit_)[i] * (1.0 - 1e-12) ? 1.0 : 0.0;
  }
  if (in_window) {
    ++m_.window_samples;
    // peers.md's report of a law's slack: the share of window samples where it relaxed, and how far.
    if (s.relaxation > kRelaxed) ++m_.relaxed_samples;
    m_.peak_relaxation = std::max(m_.peak_relaxation, s.relaxation);
  }
  // Every sample, in the window or not: the running median looks past the window's ends.
  if (bursts_) bursts_->add(s.t, s.tau, ed_);
}

TrackingMetrics MetricsAccumulator::result(const sim::ConstraintVerdict& constraint) const {
  TrackingMetrics m = m_;
  m.checked_window_points = constraint.window_points;
  m.values[max_bound_ratio] = constraint.max_ratio_window;
  m.values[max_bound_ratio_run] = constraint.max_ratio_run;
  m.values[bound_margin] = (1.0 - constraint.max_ratio_window.array()).matrix();
  if (m.window_samples > 0) {
    const double n = static_cast<double>(m.window_samples);
    m.values[rms_e] = (sum_e2_ / n).cwiseSqrt();
    m.values[rms_ed] = (sum_ed2_ / n).cwiseSqrt();
    m.values[rms_tau] = (sum_tau2_ / n).cwiseSqrt();
    m.values[saturated_share] = saturated_ / n;
    if (bursts_) m.values[bursts] = bursts_->counts();
    for (std::size_t i = 0; i < abs_tau_.size(); ++i) {
      m.values[p99_tau][static_cast<Eigen::Index>(i)] = abs_tau_[i].value();
    }
  }
  if (m.run_samples > 0) m.values[outside_share] = outside_ / static_cast<double>(m.run_samples);
  return m;
}

bool MetricsAccumulator::floor_of(Metric m, long window_samples, Vector& floor) const {
  const double n = static_cast<double>(std::max(window_samples, m_.window_samples));
  // A sum over the window only grows, and the whole window's count divides it.
  const auto rms = [&](const Vector& sum) {
    for (Eigen::Index i = 0; i < sum.size(); ++i) floor[i] = n > 0 ? std::sqrt(sum[i] / n) : 0.0;
    return true;
  };
  switch (m) {
    case rms_e: return rms(sum_e2_);
    case rms_ed: return rms(sum_ed2_);
    case rms_tau: return rms(sum_tau2_);
    case peak_e:
    case peak_ed:
    case peak_tau:
    case tv_tau: floor = m_.values[m]; return true;
    default: return false;
  }
}

}  // namespace elbench::metrics
