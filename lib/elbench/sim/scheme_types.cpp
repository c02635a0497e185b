// The library's own integration schemes. Adding one: its file in sim/, one line here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "elbench/sim/auto_scheme.hpp"
#include "elbench/sim/cvode_bdf.hpp"
#include "elbench/sim/dopri5.hpp"
#include "elbench/sim/rk4.hpp"

namespace elbench::sim {

Registry<SchemeType>& scheme_types() {
  static Registry<SchemeType> types = [] {
    Registry<SchemeType> r;
    r.add(dopri5_type());
    r.add(rk4_type());
    r.add(cvode_bdf_type());
    r.add(auto_scheme_type());
    return r;
  }();
  return types;
}

std::string adaptive_settings(const SimulationOptions& o) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "rtol %g, atol %g, max step %g s", o.rtol, o.atol, o.max_step);
  return buf;
}

std::string describe_scheme(const std::string& name, const SimulationOptions& options) {
  const SchemeType* type = scheme_types().find(name);
  if (!type || !type->settings) return name;
  return name + " (" + type->settings(options) + ")";
}

bool sane(const OdeSystem::State& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v) && std::abs(v) < kRunaway; });
}

}  // namespace elbench::sim
