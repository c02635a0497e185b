// What a digital controller measures instead of the true state: noise,
// encoder quantization, a velocity estimated from positions, and a delay,
// each off by default (docs/realism.md gives the exact semantics).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "elbench/base/counter_noise.hpp"
#include "elbench/model/joint_types.hpp"

namespace elbench::sim {

/// How joint velocities reach the controller.
enum class VelocitySource {
  measured,    ///< the true q̇ plus its own noise
  difference,  ///< (q̂_k − q̂_{k−1}) / T of the measured positions, optionally low-passed
};

/// The sensing layer's settings, every effect off by default. All act at
/// control ticks, so they need sampled control (the scenario checks).
struct SensingOptions {
  Vector noise_q;             ///< σ per joint (rad); empty: none
  Vector noise_qd;            ///< σ per joint (rad/s), measured velocity only; empty: none
  double encoder_counts = 0;  ///< counts per revolution (per 2π of q); 0: no quantization
  VelocitySource velocity = VelocitySource::measured;
  double velocity_cutoff = 0;  ///< first-order low-pass on the difference (Hz); 0: none
  int delay_periods = 0;       ///< the controller sees the measurement of k ticks ago
  std::uint64_t seed = 0;      ///< the noise's seed (scenario key)
  std::uint64_t stream = 0;    ///< which run of a sweep (the sweep sets it): its own noise

  bool active() const {
    return noise_q.size() > 0 || noise_qd.size() > 0 || encoder_counts > 0 || velocity == VelocitySource::difference ||
           delay_periods > 0;
  }
};

/// The sensor chain of one run. At tick k (t = k T) it turns the true (q, q̇)
/// into what the controller sees, in this order:
///   q̂ = Δ round((q + σ_q ε) / Δ), Δ = 2π / counts (noise, then the encoder:
///       what it reports is always a whole count);
///   v̂ = q̇ + σ_q̇ ε′ (measured), or (q̂_k − q̂_{k−1}) / T (difference; 0 at
///       k = 0, which has no earlier sample), low-passed when a cut-off f_c
///       is set: v_k = v_{k−1} + α (v̂ − v_{k−1}), α = 1 − exp(−2π f_c T),
///       the exact discretization of 1/(1 + s/(2π f_c)) for a held input;
///   then both are delayed by `delay_periods` ticks (before the first k
///       ticks the controller sees tick 0's measurement).
/// ε, ε′ are standard normal numbers addressed by (seed, stream, tick,
/// channel): the same for every controller of a run. Sized at construction:
/// measuring does not allocate.
class Sensors {
 public:
  Sensors(const SensingOptions& o, int n, double period)
      : o_(o), n_(n), period_(period), alpha_(o.velocity_cutoff > 0 ? 1.0 - std::exp(-2.0 * M_PI * o.velocity_cutoff * period) : 1.0),
        q_hat_(n), v_hat_(n), previous_q_(n), filtered_(Vector::Zero(n)),
        ring_(static_cast<std::size_t>(o.delay_periods + 1), Vector::Zero(2 * n)) {}

  /// Replaces (q, qd), the true state at tick k (k = 0, 1, 2, … in order),
  /// with what the controller sees.
  void measure(long tick, VecRef q, VecRef qd) {
    const auto k = static_cast<std::uint64_t>(tick);
    const double step = o_.encoder_counts > 0 ? 2.0 * M_PI / o_.encoder_counts : 0.0;
    for (int i = 0; i < n_; ++i) {
      const auto channel = static_cast<std::uint64_t>(i);
      double value = q[i];
      if (o_.noise_q.size() > 0) value += o_.noise_q[i] * counter_gaussian(o_.seed, o_.stream, k, channel);
      if (step > 0) value = step * std::round(value / step);
      q_hat_[i] = value;
      if (o_.velocity == VelocitySource::measured) {
        double v = qd[i];
        if (o_.noise_qd.size() > 0) v += o_.noise_qd[i] * counter_gaussian(o_.seed, o_.stream, k, channel + n_);
        v_hat_[i] = v;
      } else {
        const double raw = tick == 0 ? 0.0 : (q_hat_[i] - previous_q_[i]) / period_;
        filtered_[i] = tick == 0 ? 0.0 : filtered_[i] + alpha_ * (raw - filtered_[i]);
        v_hat_[i] = filtered_[i];
      }
    }
    previous_q_ = q_hat_;
    // The ring holds the last delay + 1 measurements; slot k mod (d + 1).
    const std::size_t slots = ring_.size();
    Vector& now = ring_[static_cast<std::size_t>(tick) % slots];
    now.head(n_) = q_hat_;
    now.tail(n_) = v_hat_;
    if (tick == 0) {
      for (auto& slot : ring_) slot = now;  // before the first d ticks: tick 0's
    }
    const Vector& seen = ring_[static_cast<std::size_t>(tick + 1) % slots];  // tick k − d
    q = seen.head(n_);
    qd = seen.tail(n_);
  }

 private:
  SensingOptions o_;
  int n_;
  double period_, alpha_;
  Vector q_hat_, v_hat_, previous_q_, filtered_;
  std::vector<Vector> ring_;
};

}  // namespace elbench::sim
