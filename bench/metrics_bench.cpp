// One log sample into the metrics, with and without the burst counter: what
// the counter adds per sample, beside the ~1.7 µs of simulation a pick_place
// log sample costs (ablf: 0.26 s for 150 001 samples).
#include <benchmark/benchmark.h>

#include <cmath>

#include "elbench/metrics/tracking_metrics.hpp"

using namespace elbench;

namespace {

void metrics_sample(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double log_rate = state.range(1) ? 1000.0 : 0.0;  // 0: no bursts counted
  metrics::MetricsAccumulator acc(n, 0.0, 1e4, log_rate);  // a window longer than the benchmark runs
  sim::Sample s(n, 0);
  s.q.setZero();
  s.q_ref.setZero();
  s.qd_ref.setZero();
  s.b.setOnes();
  long k = 0;
  for (auto _ : state) {
    s.t = static_cast<double>(k) * 1e-3;
    for (int i = 0; i < n; ++i) {
      s.tau[i] = 10.0 * std::sin(0.37 * static_cast<double>(k + i));  // a median that must move
      s.qd[i] = 1e-3 * std::cos(0.11 * static_cast<double>(k));
    }
    acc.on_sample(s);
    ++k;
  }
}

}  // namespace

BENCHMARK(metrics_sample)->Args({2, 0})->Args({2, 1})->Args({7, 0})->Args({7, 1});
