#include "elbench/experiment/stop_rule.hpp"

#include <cmath>
#include <sstream>

#include "elbench/base/exact_text.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/sim/metrics_window.hpp"

namespace elbench::experiment {
namespace {

std::string vector_text(const std::optional<Vector>& v) {
  if (!v) return "none";
  std::string out = "[";
  for (Eigen::Index i = 0; i < v->size(); ++i) out += (i ? "," : "") + exact_text((*v)[i]);
  return out + "]";
}

}  // namespace

bool StopRule::any() const {
  return at_violation || torque_p99 || torque_rms || std::isfinite(race_above) || decided;
}

std::string StopRule::identity() const {
  if (!at_violation && !torque_p99 && !torque_rms && !std::isfinite(race_above)) return "";
  std::ostringstream out;
  out << "stop at violation " << (at_violation ? "yes" : "no") << "; p99 budget " << vector_text(torque_p99)
      << "; rms budget " << vector_text(torque_rms) << "; race "
      << (std::isfinite(race_above) ? race.key() + " >= " + exact_text(race_above) : std::string("none"));
  return out.str();
}

StopWatch::StopWatch(const StopRule& rule, const metrics::MetricsAccumulator& metrics, long window_samples,
                     double t0, double t1)
    : rule_(rule), metrics_(metrics), window_samples_(window_samples), t0_(t0), t1_(t1),
      floor_(Vector::Zero(metrics.dofs())) {
  if (rule.torque_p99) {
    above_p99_.assign(static_cast<std::size_t>(rule.torque_p99->size()), 0);
    // The type-7 quantile of N values lies at or above the order statistic
    // ⌊q (N − 1)⌋ (0-based, ascending): once that many from the top are
    // over the budget, so is the percentile, whatever the rest of the run.
    const auto lo = static_cast<long>(std::floor(0.99 * static_cast<double>(window_samples - 1)));
    decides_p99_ = window_samples - lo;
  }
}

void StopWatch::on_sample(const sim::Sample& s) {
  if (rule_.decided && rule_.decided->load(std::memory_order_relaxed)) {
    throw sim::StopRun{sim::EndReason::stopped_by_race, s.t, "another draw decided the candidate: the race ends it"};
  }
  if (!sim::in_metrics_window(s.t, t0_, t1_)) return;
  const auto joint_text = [](Eigen::Index j) { return "joint " + std::to_string(j + 1); };
  if (const auto& budget = rule_.torque_p99) {
    for (Eigen::Index j = 0; j < budget->size(); ++j) {
      if (std::abs(s.tau[j]) > (*budget)[j] && ++above_p99_[static_cast<std::size_t>(j)] >= decides_p99_) {
        throw sim::StopRun{sim::EndReason::stopped_over_budget, s.t,
                           joint_text(j) + ": " + std::to_string(decides_p99_) + " window samples over its p99 |tau| "
                               "budget of " + describe((*budget)[j]) + " N·m; the completed run's p99 would be too"};
      }
    }
  }
  if (const auto& budget = rule_.torque_rms) {
    metrics_.floor_of(metrics::rms_tau, window_samples_, floor_);
    for (Eigen::Index j = 0; j < budget->size(); ++j) {
      if (floor_[j] > (*budget)[j]) {
        throw sim::StopRun{sim::EndReason::stopped_over_budget, s.t,
                           joint_text(j) + ": the window's |tau| energy so far puts its RMS over the budget of " +
                               describe((*budget)[j]) + " N·m"};
      }
    }
  }
  if (std::isfinite(rule_.race_above)) {
    if (metrics_.floor_of(rule_.race.metric, window_samples_, floor_)) {
      const double scale = metrics::file_scale(metrics::kMetrics[rule_.race.metric].unit);
      const double worst = floor_.maxCoeff() * scale;
      if (worst >= rule_.race_above) {
        throw sim::StopRun{sim::EndReason::stopped_by_race, s.t,
                           rule_.race.key() + " is at least " + describe(worst) + ", not below the race's " +
                               describe(rule_.race_above) + ": the race ends it"};
      }
    }
  }
}

}  // namespace elbench::experiment
