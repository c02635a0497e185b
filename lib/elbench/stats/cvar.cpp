#include "elbench/stats/cvar.hpp"

#include <algorithm>
#include <cmath>

namespace elbench::stats {

double cvar(std::vector<double> costs, double alpha) {
  std::sort(costs.begin(), costs.end(), std::greater<double>());
  // The worst (1 − α) n samples' worth of mass, from the largest down; the
  // last one taken only in part.
  const double n = static_cast<double>(costs.size());
  double mass = (1.0 - alpha) * n, sum = 0.0;
  const double total = mass;
  for (const double c : costs) {
    const double w = std::min(1.0, mass);
    if (w <= 0.0) break;
    sum += w * c;
    mass -= w;
  }
  return sum / total;
}

}  // namespace elbench::stats
