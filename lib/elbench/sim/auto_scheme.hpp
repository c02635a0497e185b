// `integrator: auto`: dopri5 while the loop is not stiff, CVODE's BDF from
// the moment it is. A tuned high-gain loop holds dopri5 at its stability
// limit (measured: a tuned ablf run takes 743 k steps under dopri5, 18 k
// under BDF, with figures equal to 1e-7); a default loop never trips the
// rule, and runs as under dopri5, bit for bit.
#pragma once

#include "elbench/sim/scheme.hpp"

namespace elbench::sim {

/// The registry entry "auto".
SchemeType auto_scheme_type();

}  // namespace elbench::sim
