#include "elbench/base/sincos_pair.hpp"

#include <emmintrin.h>
#include <sleef.h>

namespace elbench {

SinCosPair sincos_pair(double a, double b) {
  const Sleef___m128d_2 r = Sleef_sincosd2_u10(_mm_set_pd(b, a));
  double s[2], c[2];
  _mm_storeu_pd(s, r.x);
  _mm_storeu_pd(c, r.y);
  return {s[0], c[0], s[1], c[1]};
}

}  // namespace elbench
