// The fast trigonometry of the inner loop against libm: sincos_pair (SLEEF)
// and AnchoredSinCos (anchor plus Taylor rotation).
#include <catch2/catch.hpp>
#include <cmath>
#include <algorithm>
#include <limits>
#include <random>

#include "elbench/base/anchored_sincos.hpp"
#include "elbench/base/sincos_pair.hpp"

using namespace elbench;

namespace {

/// |got − want| in units of the last place of want (libm's own error is
/// below 1 ulp, so this measures ours to within one).
double ulps(double got, double want) {
  const double ulp = std::nextafter(std::abs(want), INFINITY) - std::abs(want);
  return std::abs(got - want) / std::max(ulp, std::numeric_limits<double>::denorm_min());
}

}  // namespace

TEST_CASE("sincos_pair is within SLEEF's 1 ulp of libm, both lanes", "[math]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-50.0, 50.0);  // joint angles, many turns
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double a = angle(rng), b = angle(rng);
    const SinCosPair r = sincos_pair(a, b);
    for (const double e : {ulps(r.sin_a, std::sin(a)), ulps(r.cos_a, std::cos(a)), ulps(r.sin_b, std::sin(b)),
                           ulps(r.cos_b, std::cos(b))}) {
      worst = std::max(worst, e);
    }
  }
  // SLEEF's bound (1.0) plus libm's own (0.5) from the true value (seen: 1.0).
CHECK(worst <= 1.5);
  const SinCosPair zero = sincos_pair(0.0, M_PI / 2);
  CHECK(zero.sin_a == 0.0);
  CHECK(zero.cos_a == 1.0);
  CHECK(zero.sin_b == 1.0);
}

TEST_CASE("AnchoredSinCos: within 2 ulp of 1 from libm, a function of its argument alone", "[math]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> phase(-1000.0, 1000.0), step(-1e-3, 1e-3);
  AnchoredSinCos walker;
  double worst = 0.0, x = 0.0;
  for (int i = 0; i < 300000; ++i) {
    // A run's stages (small steps), far jumps, and the edges between anchors.
    if (i % 3 == 0) x = phase(rng);
    else if (i % 3 == 1) x += step(rng);
    else x = (std::round(16.0 * x) + 0.5) / 16.0 + step(rng) * 1e-9;
    double s, c;
    walker.at(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    // The same bits from a fresh evaluator: nothing depends on earlier calls.
    double s_fresh, c_fresh;
    AnchoredSinCos().at(x, s_fresh, c_fresh);
    REQUIRE(s == s_fresh);
    REQUIRE(c == c_fresh);
  }
  // Absolute error, as |sin|, |cos| ≤ 1: the anchor's two libm roundings,
  // the rotation's four, and the series' omitted terms (< 1e-19). 2 ulp of
  // 1.0 (4.4e-16) bounds them with room (seen: 2.2e-16).
CHECK(worst <= 4.5e-16);
}
