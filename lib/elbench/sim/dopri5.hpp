// The adaptive Dormand–Prince 5(4) scheme with the spec's step control.
#pragma once

#include "elbench/sim/scheme.hpp"

namespace elbench::sim {

/// The registry entry "dopri5".
SchemeType dopri5_type();

}  // namespace elbench::sim
