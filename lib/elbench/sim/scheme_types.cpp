// The library's own integration schemes. Adding one: its file in sim/, one line here.
#include <algorithm>
#include <cmath>

#include "elbench/sim/dopri5.hpp"
#include "elbench/sim/rk4.hpp"

namespace elbench::sim {

Registry<SchemeType>& scheme_types() {
  static Registry<SchemeType> types = [] {
    Registry<SchemeType> r;
    r.add(dopri5_type());
    r.add(rk4_type());
    return r;
  }();
  return types;
}

bool sane(const OdeSystem::State& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v) && std::abs(v) < kRunaway; });
}

}  // namespace elbench::sim
