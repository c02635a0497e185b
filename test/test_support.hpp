// Seeded random states and finite-difference helpers shared by the tests.
#pragma once

#include <random>

#include "elbench/model/two_link_arm.hpp"

namespace elbench::test {

using V2 = Vec<2>;

/// Uniform vector in [lo, hi]².
inline V2 uniform2(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  const double a = u(rng);
  return V2(a, u(rng));
}

/// Parameters with friction and disturbance switched off (conservative arm).
inline model::TwoLinkParameters conservative(model::TwoLinkParameters p = {}) {
  p.viscous_friction = {0.0, 0.0};
  p.disturbance_amplitude = {0.0, 0.0};
  return p;
}

/// An arm with unequal links, so typos that swap r1/r2 or l1/l2 would show.
inline model::TwoLinkParameters asymmetric() {
  model::TwoLinkParameters p;
  p.mass = {1.3, 0.7};
  p.length = {1.1, 0.8};
  p.com = {0.45, 0.3};
  p.radius = 0.04;
  return p;
}

}  // namespace elbench::test
