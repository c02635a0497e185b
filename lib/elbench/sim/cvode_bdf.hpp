// SUNDIALS CVODE's stiff BDF scheme, for closed loops that make dopri5 crawl.
#pragma once

#include "elbench/sim/scheme.hpp"

namespace elbench::sim {

/// The registry entry "cvode_bdf".
SchemeType cvode_bdf_type();

}  // namespace elbench::sim
