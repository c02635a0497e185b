// Plain value types shared by plants, controllers and the simulator.
#pragma once

#include <Eigen/Core>

namespace elbench {

/// Joint-space vector of N entries (rad, rad/s, N·m, … as the name says).
template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

/// N×N joint-space matrix.
template <int N>
using Mat = Eigen::Matrix<double, N, N>;

/// Measured joint state: angles q (rad) and velocities qd (rad/s), dim N each.
template <int N>
struct JointState {
  Vec<N> q = Vec<N>::Zero();
  Vec<N> qd = Vec<N>::Zero();
};

}  // namespace elbench
