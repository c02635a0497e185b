// sin and cos of two angles at once: the two-link arm's joint angles, in
// its innermost function.
#pragma once

namespace elbench {

struct SinCosPair {
  double sin_a, cos_a, sin_b, cos_b;
};

/// SLEEF's two-lane SSE2 sincos (max error 1 ulp): one call for both
/// angles, 9 ns against 23 ns for two glibc sincos calls here (libm's on a
/// machine without SSE2).
SinCosPair sincos_pair(double a, double b);

}  // namespace elbench
