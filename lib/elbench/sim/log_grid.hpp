// The log grid t_k = k / log_rate on [0, duration], walked once in order.
#pragma once

#include <cmath>

#include "elbench/sim/metrics_window.hpp"

namespace elbench::sim {

class LogGrid {
 public:
  LogGrid(double rate, double duration)
      : rate_(rate), last_(static_cast<long>(std::floor(duration * rate + 1e-9))) {}

  /// How many t_k lie in the metrics window [t0, t1] (to its round-off):
  /// the window samples of a run that reaches its end.
  long count_in_window(double t0, double t1) const {
    long n = 0;
    for (long k = 0; k <= last_; ++k) n += in_metrics_window(time(k), t0, t1) ? 1 : 0;
    return n;
  }

  /// Calls emit(t_k) for every not-yet-emitted t_k ≤ t_end, in order. The
  /// slack absorbs round-off in step end times; emit returns false to stop.
  template <class Emit>
  bool emit_until(double t_end, Emit&& emit) {
    while (next_ <= last_ && time(next_) <= t_end + kSlack) {
      if (!emit(time(next_))) return false;
      ++next_;
    }
    return true;
  }

 private:
  static constexpr double kSlack = 1e-9;  // s, far below any log period
  double time(long k) const { return static_cast<double>(k) / rate_; }

  double rate_;
  long last_;
  long next_ = 0;
};

}  // namespace elbench::sim
