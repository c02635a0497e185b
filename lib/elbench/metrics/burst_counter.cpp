#include "elbench/metrics/burst_counter.hpp"

#include <algorithm>
#include <cmath>

#include "elbench/sim/metrics_window.hpp"

namespace elbench::metrics {
namespace {
constexpr double kTimeSlack = 1e-9;  // s: the gap and the guard compare log times, which carry round-off
}

BurstCounter::BurstCounter(int n, double log_rate, const BurstRule& rule, std::vector<double> payload_changes,
                           double t0, double t1)
    : n_(n), half_(std::max(1L, std::lround(rule.half_window * log_rate))), ring_(2 * half_ + 2), rule_(rule),
      changes_(std::move(payload_changes)), t0_(t0), t1_(t1),
      t_(static_cast<std::size_t>(ring_)), tau_(static_cast<std::size_t>(ring_ * n)),
      jump_(static_cast<std::size_t>(ring_)), last_ed_(static_cast<std::size_t>(n)),
      sorted_(static_cast<std::size_t>(n)), groups_(static_cast<std::size_t>(n)), bursts_(Vector::Zero(n)) {
  // add() inserts the new sample before judge() drops the leaving one: 2·half + 2 at most.
  for (auto& s : sorted_) s.reserve(static_cast<std::size_t>(2 * half_ + 2));
}

void BurstCounter::insert(int joint, double v) {
  auto& s = sorted_[static_cast<std::size_t>(joint)];
  s.insert(std::upper_bound(s.begin(), s.end(), v), v);  // within the reserved capacity: no allocation
}

void BurstCounter::erase(int joint, double v) {
  auto& s = sorted_[static_cast<std::size_t>(joint)];
  s.erase(std::lower_bound(s.begin(), s.end(), v));  // v is there: it was inserted from the same ring
}

double BurstCounter::median(int joint) const {
  const auto& s = sorted_[static_cast<std::size_t>(joint)];
  const std::size_t m = s.size();
  return m % 2 ? s[m / 2] : 0.5 * (s[m / 2 - 1] + s[m / 2]);
}

bool BurstCounter::guarded(double t) const {
  return std::any_of(changes_.begin(), changes_.end(),
                     [&](double c) { return t - c > 0.0 && t - c <= rule_.payload_guard + kTimeSlack; });
}

void BurstCounter::add(double t, ConstVecRef tau, ConstVecRef ed) {
  const long k = count_++;
  const auto at = static_cast<std::size_t>(slot(k));
  double jump = 0.0;
  const double dt = k > 0 ? t - t_[static_cast<std::size_t>(slot(k - 1))] : 0.0;
  for (int i = 0; i < n_; ++i) {
    if (dt > 0.0) jump = std::max(jump, std::abs(ed[i] - last_ed_[static_cast<std::size_t>(i)]) / dt);
    last_ed_[static_cast<std::size_t>(i)] = ed[i];
  }
  t_[at] = t;
  jump_[at] = jump;
  for (int i = 0; i < n_; ++i) {
    tau_[at * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i)] = tau[i];
    insert(i, tau[i]);
  }
  if (k >= half_) judge(k - half_, true);
}

void BurstCounter::judge(long c, bool next) {
  // The median's window for c is [c − half, c + half], clipped to the samples there are.
  const long leaving = c - half_ - 1;
  const auto at = static_cast<std::size_t>(slot(c));
  const double t = t_[at];
  const double here = c > 0 ? jump_[at] : 0.0;
  const double after = next ? jump_[static_cast<std::size_t>(slot(c + 1))] : 0.0;
  const bool counted = sim::in_metrics_window(t, t0_, t1_) && !guarded(t);
  for (int i = 0; i < n_; ++i) {
    if (leaving >= 0) {
      erase(i, tau_[static_cast<std::size_t>(slot(leaving)) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i)]);
    }
    Group& g = groups_[static_cast<std::size_t>(i)];
    g.since_last = std::max(g.since_last, after);
    const double tau = tau_[at * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i)];
    if (!counted || !(std::abs(tau - median(i)) > rule_.threshold)) continue;
    if (g.open && t - g.last_t <= rule_.gap + kTimeSlack) {
      g.jump = std::max(g.jump, g.since_last);  // the steps from one past the last flagged to c + 1
    } else {
      close(i);
      g.open = true;
      g.jump = std::max(here, after);
    }
    g.last_t = t;
    g.since_last = 0.0;
  }
}

void BurstCounter::close(int joint) {
  Group& g = groups_[static_cast<std::size_t>(joint)];
  if (g.open && g.jump > rule_.min_velocity_step) bursts_[joint] += 1.0;
  g.open = false;
}

Vector BurstCounter::counts() const {
  // The last half-window of samples has no later samples to wait for: judge
  // them, with their medians' windows clipped at the end, on a copy.
  BurstCounter rest = *this;
  for (long c = std::max(0L, count_ - half_); c < count_; ++c) rest.judge(c, c + 1 < count_);
  for (int i = 0; i < n_; ++i) rest.close(i);
  return rest.bursts_;
}

}  // namespace elbench::metrics
