// What happens to a torque command between the controller and the joint:
// a transport delay and a rate limit at the control ticks, then a
// first-order actuator lag in continuous time (the closed loop integrates
// it). Each is off by default; docs/realism.md gives the exact semantics.
#pragma once

#include <algorithm>
#include <vector>

#include "elbench/model/joint_types.hpp"

namespace elbench::sim {

struct ActuationOptions {
  int delay_periods = 0;     ///< a command reaches the drive k ticks after it is computed (sampled only)
  Vector rate_limit;         ///< |Δτ| ≤ r_i T per tick (N·m/s, sampled only); empty: none
  double time_constant = 0;  ///< T_a (s) of τ̇_a = (τ_c − τ_a) / T_a, both modes; 0: none

  /// Whether anything acts at the ticks (the lag acts between them).
  bool at_ticks() const { return delay_periods > 0 || rate_limit.size() > 0; }
};

/// The tick-side actuator chain of one run. At tick k the saturated command
/// u_k of the law becomes the held command c_k the drive applies until the
/// next tick: delayed, c_k uses u_{k−d} (zero for the first d ticks: no
/// command has arrived yet); rate-limited, c_k = c_{k−1} + clip(u − c_{k−1},
/// ±r T) from c_{−1} = 0. Sized at construction: no allocation.
class Actuators {
 public:
  Actuators(const ActuationOptions& o, int n, double period)
      : o_(o), n_(n), period_(period), ring_(static_cast<std::size_t>(o.delay_periods + 1), Vector::Zero(n)),
        last_(Vector::Zero(n)) {}

  /// Replaces the command u of tick k (k = 0, 1, 2, … in order) with what the drive applies.
  void command(long tick, VecRef u) {
    const std::size_t slots = ring_.size();
    ring_[static_cast<std::size_t>(tick) % slots] = u;
    const Vector& arrived = ring_[static_cast<std::size_t>(tick + 1) % slots];  // u_{k−d}, zero before
    for (int i = 0; i < n_; ++i) {
      double c = tick >= o_.delay_periods ? arrived[i] : 0.0;
      if (o_.rate_limit.size() > 0) {
        const double step = o_.rate_limit[i] * period_;
        c = last_[i] + std::clamp(c - last_[i], -step, step);
      }
      last_[i] = c;
      u[i] = c;
    }
  }

 private:
  ActuationOptions o_;
  int n_;
  double period_;
  std::vector<Vector> ring_;
  Vector last_;
};

}  // namespace elbench::sim
