// Which global stage a tune's search runs (a scenario's tune.global).
#pragma once

namespace elbench::tune {

/// NLopt's CRS2 with local mutation (Kaelo & Ali 2006), or its ESCH
/// evolution strategy (da Silva Santos et al. 2010).
enum class GlobalSearch { crs2, esch };

}  // namespace elbench::tune
