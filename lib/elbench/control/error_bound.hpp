// The time-varying tracking-error bound b(t) of the seed paper, eq. (2).
#pragma once

#include <cmath>

#include "elbench/model/joint_types.hpp"

namespace elbench::control {

/// b(t) and ḃ(t) at one instant, per joint (rad, rad/s).
template <int N>
struct BoundPoint {
  Vec<N> b = Vec<N>::Ones();
  Vec<N> bd = Vec<N>::Zero();
};

/// b_i(t) = (ρ0_i − ρss_i) exp(−ω_i t) + ρss_i (paper eq. 2).
template <int N>
struct ErrorBound {
  Vec<N> rho0;    ///< initial bound ρ0 (rad), > 0
  Vec<N> rho_ss;  ///< steady-state bound ρss (rad), 0 < ρss ≤ ρ0
  Vec<N> omega;   ///< convergence rate ω (1/s), ≥ 0

  BoundPoint<N> at(double t) const {
    BoundPoint<N> p;
    double decay = 1.0;
    for (int i = 0; i < N; ++i) {
      // Joints usually share ω: reuse the exponential (called in every stage).
      if (i == 0 || omega[i] != omega[i - 1]) decay = std::exp(-omega[i] * t);
      const double decaying = (rho0[i] - rho_ss[i]) * decay;
      p.b[i] = decaying + rho_ss[i];
      p.bd[i] = -omega[i] * decaying;
    }
    return p;
  }
};

}  // namespace elbench::control
