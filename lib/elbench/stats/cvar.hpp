// The conditional value at risk of a sample of costs: the mean of its worst
// (1 − α) share, the tuner's objective over its training draws.
#pragma once

#include <vector>

namespace elbench::stats {

/// CVaR_α of the empirical distribution of `costs` (non-empty, any order;
/// +inf allowed), 0 ≤ α < 1: (1/(1 − α)) ∫_α^1 F⁻¹(u) du with F⁻¹ the sample's
/// step quantile function (Rockafellar & Uryasev 2002). α = 0 is the mean;
/// as α → 1 it tends to the largest cost. A fractional share of the
/// boundary order statistic counts with its weight, so CVaR is continuous in α.
double cvar(std::vector<double> costs, double alpha);

}  // namespace elbench::stats
