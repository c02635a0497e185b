// sin x and cos x for the many nearby arguments of one run (the phase w t of
// the disturbance, at every stage), at a fraction of a libm call.
#pragma once

#include <cmath>

namespace elbench {

/// x = k/16 + δ with k the nearest integer of 16x, |δ| ≤ 1/32: sin and cos
/// of the anchor k/16 by libm, cached (the anchor changes every 1/16 rad),
/// then rotated by δ through Taylor series whose first omitted terms,
/// δ⁹/9! and δ¹⁰/10!, are below 1e-19. The result depends on x alone, not
/// on earlier calls, and lies within about 2 ulp of 1 (absolute: ~4e-16) of
/// std::sin, std::cos: the disturbance's amplitude times that. Not
/// thread-safe: one per run.
class AnchoredSinCos {
 public:
  void at(double x, double& s, double& c) {
    const double k = std::nearbyint(16.0 * x);
    if (k != k_) {
      k_ = k;
      s_k_ = std::sin(k / 16.0);
      c_k_ = std::cos(k / 16.0);
    }
    const double d = x - k / 16.0;  // exact (Sterbenz): for k ≠ 0, x and k/16 are within a factor 1.5
    const double d2 = d * d;
    // Horner forms of d − d³/3! + d⁵/5! − d⁷/7! and 1 − d²/2! + … + d⁸/8!.
    constexpr double i6 = 1.0 / 6, i20 = 1.0 / 20, i42 = 1.0 / 42;
    constexpr double i2 = 1.0 / 2, i12 = 1.0 / 12, i30 = 1.0 / 30, i56 = 1.0 / 56;
    const double sin_d = d * (1.0 - d2 * i6 * (1.0 - d2 * i20 * (1.0 - d2 * i42)));
    const double cos_d = 1.0 - d2 * i2 * (1.0 - d2 * i12 * (1.0 - d2 * i30 * (1.0 - d2 * i56)));
    s = s_k_ * cos_d + c_k_ * sin_d;
    c = c_k_ * cos_d - s_k_ * sin_d;
  }

 private:
  double k_ = 0.0, s_k_ = 0.0, c_k_ = 1.0;  // the anchor k = 0
};

}  // namespace elbench
