// The desired trajectory: rest-to-rest quintic (minimum-jerk) moves.
#pragma once

#include <algorithm>
#include <vector>

#include "elbench/model/joint_types.hpp"

namespace elbench::sim {

/// One move: starts at `at` (s), lasts `duration` (s, > 0), ends at `to` (rad, dim n).
struct Move {
  double at = 0.0;
  double duration = 1.0;
  Vector to;
};

/// q_d(t) = from + (to − from) p(x), p = 10x³ − 15x⁴ + 6x⁵, x = (t − at)/T in
/// [0, 1]; q̇_d, q̈_d its exact derivatives, zero outside a move. `from` is
/// where the previous move ended. Moves must be sorted and not overlap
/// (the scenario layer checks).
class ReferenceTrajectory {
 public:
  ReferenceTrajectory() = default;
  ReferenceTrajectory(Vector start, std::vector<Move> moves) : start_(std::move(start)), moves_(std::move(moves)) {
    Vector from = start_;
    for (const auto& m : moves_) {
      from_.push_back(from);
      from = m.to;
    }
  }

  const Vector& start() const { return start_; }
  const std::vector<Move>& moves() const { return moves_; }

  /// Writes q_d, q̇_d, q̈_d at t (s) into views of dim n; does not allocate.
  void at(double t, VecRef q, VecRef qd, VecRef qdd) const {
    // Scalar loops: called in every stage, where n is small and Eigen's
    // run-time-sized kernels (and their memsets) cost more than the arithmetic.
    const Eigen::Index n = q.size();
    // The last move that has started by t (moves sorted by start time).
    const auto it = std::upper_bound(moves_.begin(), moves_.end(), t, [](double tt, const Move& m) { return tt < m.at; });
    const Move* m = it == moves_.begin() ? nullptr : &*(it - 1);
    const double x = m ? (t - m->at) / m->duration : 0.0;
    if (!m || x >= 1.0) {
      const Vector& rest = m ? m->to : start_;
      for (Eigen::Index i = 0; i < n; ++i) q[i] = rest[i], qd[i] = 0.0, qdd[i] = 0.0;
      return;
    }
    const double x2 = x * x, x3 = x2 * x;
    const double p = x3 * (10.0 - 15.0 * x + 6.0 * x2);
    const double dp = 30.0 * x2 * (1.0 - 2.0 * x + x2) / m->duration;                       // 30x²(1−x)²/T
    const double ddp = 60.0 * x * (1.0 - 3.0 * x + 2.0 * x2) / (m->duration * m->duration);  // 60x(1−x)(1−2x)/T²
    const Vector& from = from_[static_cast<std::size_t>(m - moves_.data())];
    for (Eigen::Index i = 0; i < n; ++i) {
      const double delta = m->to[i] - from[i];
      q[i] = from[i] + delta * p;
      qd[i] = delta * dp;
      qdd[i] = delta * ddp;
    }
  }

 private:
  Vector start_;
  std::vector<Move> moves_;
  std::vector<Vector> from_;
};

}  // namespace elbench::sim
