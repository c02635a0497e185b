// The classical fixed-step Runge–Kutta scheme.
#pragma once

#include "elbench/sim/scheme.hpp"

namespace elbench::sim {

/// The registry entry "rk4".
SchemeType rk4_type();

}  // namespace elbench::sim
