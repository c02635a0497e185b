// Tip payloads attached and detached at given times: an input of a run.
#pragma once

#include <algorithm>
#include <vector>

namespace elbench::model {

/// A point mass (kg) at the tip, present on [attach, detach) (s).
struct PayloadEvent {
  double attach = 0.0;
  double detach = 0.0;
  double mass = 0.0;
};

/// Total tip mass (kg) present at time t: masses of overlapping payloads add.
inline double payload_at(const std::vector<PayloadEvent>& events, double t) {
  double m = 0.0;
  for (const auto& e : events) {
    if (e.attach <= t && t < e.detach) m += e.mass;
  }
  return m;
}

/// Sorted, distinct attach/detach times strictly inside (0, end): where the
/// integrator must stop and continue with the new plant.
inline std::vector<double> event_times(const std::vector<PayloadEvent>& events, double end) {
  std::vector<double> times;
  for (const auto& e : events) {
    for (double t : {e.attach, e.detach}) {
      if (t > 0.0 && t < end) times.push_back(t);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace elbench::model
