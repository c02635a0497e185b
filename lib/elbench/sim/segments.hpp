// Integration segments: the run split at payload events.
#pragma once

#include <vector>

#include "elbench/sim/payload_schedule.hpp"

namespace elbench::sim {

/// Segment end times: every attach/detach inside the run, then `duration`.
/// The integrator stops exactly at each and continues with the new plant.
inline std::vector<double> segment_ends(const std::vector<PayloadEvent>& payloads, double duration) {
  std::vector<double> ends = event_times(payloads, duration);
  ends.push_back(duration);
  return ends;
}

}  // namespace elbench::sim
