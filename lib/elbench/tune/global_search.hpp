// How a tune's search runs: its global stage (a scenario's tune.global)
// and whether it races its candidates (tune.prune).
#pragma once

namespace elbench::tune {

/// NLopt's CRS2 with local mutation (Kaelo & Ali 2006), or its ESCH
/// evolution strategy (da Silva Santos et al. 2010).
enum class GlobalSearch { crs2, esch };

/// Whether a candidate's evaluation may end once it cannot matter (search.hpp
/// says when): `race` prunes, `none` evaluates every candidate in full.
enum class Prune { none, race };

}  // namespace elbench::tune
