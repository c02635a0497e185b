// A metrics window of log samples, and one sample into the burst counter
// alone: what the metrics add per sample, beside the ~1.7 µs of simulation a pick_place
// log sample costs (ablf: 0.26 s for 150 001 samples).
#include <benchmark/benchmark.h>

#include <cmath>

#include "elbench/metrics/burst_counter.hpp"
#include "elbench/metrics/tracking_metrics.hpp"

using namespace elbench;

namespace {

/// A torque whose running median must move, and a small velocity error.
void fill(long k, Vector& tau, Vector& qd) {
  for (Eigen::Index i = 0; i < tau.size(); ++i) {
    tau[i] = 10.0 * std::sin(0.37 * static_cast<double>(k + i));
    qd[i] = 1e-3 * std::cos(0.11 * static_cast<double>(k));
  }
}

/// A pick_place metrics window: 130 s of 1 kHz log samples through a fresh
/// accumulator (bursts counted, the 99th percentile from its top 1 %).
void metrics_window(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  constexpr long kSamples = 130001;
  sim::Sample s(n, 0);
  s.q.setZero();
  s.q_ref.setZero();
  s.qd_ref.setZero();
  s.b.setOnes();
  for (auto _ : state) {
    metrics::MetricsAccumulator acc(n, 0.0, 130.0, 1000.0);
    for (long k = 0; k < kSamples; ++k) {
      s.t = static_cast<double>(k) * 1e-3;
      fill(k, s.tau, s.qd);
      acc.on_sample(s);
    }
    benchmark::DoNotOptimize(acc.result(sim::ConstraintVerdict{true, 0.0, -1, Vector::Zero(n), Vector::Zero(n), 0}));
  }
  state.SetItemsProcessed(state.iterations() * kSamples);
}

void burst_counter_add(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  metrics::BurstCounter counter(n, 1000.0, metrics::BurstRule{}, {}, 0.0, 1e5);
  Vector tau(n), ed(n);
  long k = 0;
  for (auto _ : state) {
    fill(k, tau, ed);
    counter.add(static_cast<double>(k++) * 1e-3, tau, ed);
  }
}

}  // namespace

BENCHMARK(metrics_window)->Arg(2)->Arg(7)->Unit(benchmark::kMillisecond);
BENCHMARK(burst_counter_add)->Arg(2)->Arg(7);
