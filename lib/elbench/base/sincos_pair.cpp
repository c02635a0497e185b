#include "elbench/base/sincos_pair.hpp"

#include <cmath>
#ifdef __SSE2__
#include <emmintrin.h>
#include <sleef.h>
#endif

namespace elbench {

SinCosPair sincos_pair(double a, double b) {
#ifdef __SSE2__
  // The SSE2 variant by name: SLEEF's dispatcher would pick SSE4.1 or AVX2
  // by CPU, and the last bits (which the proposed law's bursts amplify)
  // would then depend on the machine.
  const Sleef___m128d_2 r = Sleef_sincosd2_u10sse2(_mm_set_pd(b, a));
  double s[2], c[2];
  _mm_storeu_pd(s, r.x);
  _mm_storeu_pd(c, r.y);
  return {s[0], c[0], s[1], c[1]};
#else
  return {std::sin(a), std::cos(a), std::sin(b), std::cos(b)};
#endif
}

}  // namespace elbench
