// The metrics window [t0, t1] (s), shared by the constraint check and the
// metrics so that both count the same points.
#pragma once

namespace elbench::sim {

/// Window ends carry round-off, as the log grid's times do (s).
inline constexpr double kWindowSlack = 1e-9;

/// Whether time t (s) lies in the metrics window [t0, t1], to round-off.
inline bool in_metrics_window(double t, double t0, double t1) {
  return t >= t0 - kWindowSlack && t <= t1 + kWindowSlack;
}

}  // namespace elbench::sim
