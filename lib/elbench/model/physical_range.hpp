// The ranges outside which a number describes no robot arm. A link of a
// nanogram or a friction of 2e9 N·m·s/rad is accepted by every rule of
// sign, and then makes the dynamics so stiff that a 0.5 s run takes minutes
// (issue 13): such values are refused at load, naming the key and the range.
// The ranges are wide on purpose: gram-scale fingers to ten-tonne arms.
#pragma once

#include <cmath>
#include <string>

#include "elbench/model/parameter_error.hpp"

namespace elbench::model {

struct PhysicalRange {
  double low, high;
  const char* unit;
  const char* why;
};

inline constexpr PhysicalRange kLinkMass{1e-3, 1e4, "kg", "a link's mass: a gram to ten tonnes"};
/// A URDF's links: dummy frames often carry a milligram or so instead of 0.
inline constexpr PhysicalRange kUrdfLinkMass{1e-6, 1e4, "kg", "a link's mass: a milligram to ten tonnes"};
inline constexpr PhysicalRange kLinkLength{1e-3, 100, "m", "a link's length: a millimetre to a hundred metres"};
inline constexpr PhysicalRange kLinkRadius{0, 100, "m", "a link's radius"};
inline constexpr PhysicalRange kGravity{0, 100, "m/s²", "gravity: none up to ten g"};
inline constexpr PhysicalRange kViscousFriction{0, 1e4, "N·m·s/rad",
                                                "viscous friction: a geared industrial joint has tens"};
inline constexpr PhysicalRange kArmature{0, 1e4, "kg·m²", "a motor's inertia through its gearbox"};
inline constexpr PhysicalRange kGyrationRadius{0, 100, "m", "a payload's radius of gyration"};
inline constexpr PhysicalRange kPayloadMass{0, 1e4, "kg", "a payload: up to ten tonnes"};

/// Throws ParameterError(key, "must be within [low, high] unit (why), got v").
inline void require_physical(double v, const std::string& key, const PhysicalRange& r) {
  require(std::isfinite(v) && v >= r.low && v <= r.high, key,
          "within [" + describe(r.low) + ", " + describe(r.high) + "] " + r.unit + " (" + r.why + ")", v);
}

}  // namespace elbench::model
