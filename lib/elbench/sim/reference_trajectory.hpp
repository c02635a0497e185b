// The desired trajectory: rest-to-rest quintic (minimum-jerk) moves.
#pragma once

#include <algorithm>
#include <vector>

#include "elbench/control/controller.hpp"

namespace elbench::sim {

/// One move: starts at `at` (s), lasts `duration` (s, > 0), ends at `to` (rad).
template <int N>
struct Move {
  double at = 0.0;
  double duration = 1.0;
  Vec<N> to = Vec<N>::Zero();
};

/// q_d(t) = from + (to − from) p(x), p = 10x³ − 15x⁴ + 6x⁵, x = (t − at)/T in
/// [0, 1]; q̇_d, q̈_d its exact derivatives, zero outside a move. `from` is
/// where the previous move ended. Moves must be sorted and not overlap
/// (the scenario layer checks; asserted here).
template <int N>
class ReferenceTrajectory {
 public:
  ReferenceTrajectory() = default;
  ReferenceTrajectory(const Vec<N>& start, std::vector<Move<N>> moves) : start_(start), moves_(std::move(moves)) {
    from_.reserve(moves_.size());
    Vec<N> from = start_;
    for (const auto& m : moves_) {
      from_.push_back(from);
      from = m.to;
    }
  }

  const Vec<N>& start() const { return start_; }
  const std::vector<Move<N>>& moves() const { return moves_; }

  control::ReferencePoint<N> at(double t) const {
    control::ReferencePoint<N> r;
    // The last move that has started by t (moves sorted by start time).
    const auto it = std::upper_bound(moves_.begin(), moves_.end(), t,
                                     [](double tt, const Move<N>& m) { return tt < m.at; });
    if (it == moves_.begin()) {
      r.q = start_;
      return r;
    }
    const std::size_t i = static_cast<std::size_t>(it - moves_.begin()) - 1;
    const Move<N>& m = moves_[i];
    const double x = (t - m.at) / m.duration;
    if (x >= 1.0) {
      r.q = m.to;
      return r;
    }
    const Vec<N> delta = m.to - from_[i];
    const double x2 = x * x, x3 = x2 * x;
    const double p = x3 * (10.0 - 15.0 * x + 6.0 * x2);
    const double dp = 30.0 * x2 * (1.0 - 2.0 * x + x2) / m.duration;         // 30x²(1−x)²/T
    const double ddp = 60.0 * x * (1.0 - 3.0 * x + 2.0 * x2) / (m.duration * m.duration);  // 60x(1−x)(1−2x)/T²
    r.q = from_[i] + delta * p;
    r.qd = delta * dp;
    r.qdd = delta * ddp;
    return r;
  }

 private:
  Vec<N> start_ = Vec<N>::Zero();
  std::vector<Move<N>> moves_;
  std::vector<Vec<N>> from_;
};

}  // namespace elbench::sim
