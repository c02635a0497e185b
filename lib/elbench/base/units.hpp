// Radians inside, degrees at the boundary: the one conversion constant.
#pragma once

#include <cmath>

namespace elbench {

/// Degrees per radian: multiply radians by it to show degrees, divide
/// degrees by it to read radians.
inline constexpr double kDegPerRad = 180.0 / M_PI;

}  // namespace elbench
