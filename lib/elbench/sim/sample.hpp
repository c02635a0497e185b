// One point of the log grid, and who receives it.
#pragma once

#include "elbench/control/controller.hpp"

namespace elbench::sim {

/// The closed loop at a log time t = k / log_rate.
template <int N>
struct Sample {
  double t = 0.0;                     ///< s
  JointState<N> x;                    ///< measured state (rad, rad/s)
  control::ReferencePoint<N> ref;     ///< desired trajectory
  control::BoundPoint<N> bound;       ///< b(t), ḃ(t)
  Vec<N> tau = Vec<N>::Zero();        ///< torque actually applied (N·m)
  control::AdaptiveState z;           ///< adaptive estimates
};

/// Receives every log sample in time order (metrics, traces). Implementations
/// keep what they need; the simulator keeps nothing.
template <int N>
class SampleObserver {
 public:
  virtual ~SampleObserver() = default;
  virtual void on_sample(const Sample<N>& s) = 0;
};

}  // namespace elbench::sim
