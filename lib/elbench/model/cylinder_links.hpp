// The parameters planar arms of cylinder links share, and their rules.
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "elbench/model/parameter_error.hpp"
#include "elbench/model/physical_range.hpp"

namespace elbench::model {

/// Throws ParameterError naming the first parameter that breaks its rule:
/// masses and lengths > 0, each centre of mass within its link, friction,
/// radius and gravity ≥ 0 (keys "mass.1", "com.0", "radius", …), and each
/// within its physical range (physical_range.hpp).
template <std::size_t N>
void validate_cylinder_links(const std::array<double, N>& mass, const std::array<double, N>& length,
                             const std::array<double, N>& com, const std::array<double, N>& friction, double radius,
                             double gravity) {
  for (std::size_t i = 0; i < N; ++i) {
    const std::string idx = "." + std::to_string(i);
    require(std::isfinite(mass[i]) && mass[i] > 0, "mass" + idx, "> 0", mass[i]);
    require_physical(mass[i], "mass" + idx, kLinkMass);
    require(std::isfinite(length[i]) && length[i] > 0, "length" + idx, "> 0", length[i]);
    require_physical(length[i], "length" + idx, kLinkLength);
    require(std::isfinite(com[i]) && com[i] >= 0 && com[i] <= length[i], "com" + idx,
            "within the link [0, " + describe(length[i]) + "] m", com[i]);
    require(std::isfinite(friction[i]) && friction[i] >= 0, "viscous_friction" + idx, ">= 0", friction[i]);
    require_physical(friction[i], "viscous_friction" + idx, kViscousFriction);
  }
  require(std::isfinite(radius) && radius >= 0, "radius", ">= 0", radius);
  require_physical(radius, "radius", kLinkRadius);
  require(std::isfinite(gravity) && gravity >= 0, "gravity", ">= 0", gravity);
  require_physical(gravity, "gravity", kGravity);
}

}  // namespace elbench::model
