// Fixed-step helpers of the rk4 scheme.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace elbench::sim {

/// [t0, t1] cut into equal steps no longer than dt; the last step ends on t1
/// exactly, so events at t1 are hit without round-off.
struct EqualSteps {
  EqualSteps(double t0, double t1, double dt)
      : t0_(t0), t1_(t1), count_(std::max(1L, static_cast<long>(std::ceil((t1 - t0) / dt - 1e-9)))),
        h_((t1 - t0) / static_cast<double>(count_)) {}
  long count() const { return count_; }
  /// End time of step k (0-based).
  double end(long k) const { return k + 1 == count_ ? t1_ : t0_ + static_cast<double>(k + 1) * h_; }

 private:
  double t0_, t1_;
  long count_;
  double h_;
};

/// Writes into `out` the state at tl between steps (t, a) and (t_new, b),
/// linearly (the spec allows it for log samples: < 0.2% from dense output).
inline void interpolate(const std::vector<double>& a, double t, const std::vector<double>& b, double t_new, double tl,
                        std::vector<double>& out) {
  const double w = std::clamp((tl - t) / (t_new - t), 0.0, 1.0);
  out.resize(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = (1.0 - w) * a[i] + w * b[i];
}

}  // namespace elbench::sim
