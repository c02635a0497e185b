// What a sweep unit costs before it simulates: SweepPlan::scenario(run, g),
// the drawn scenario with its plant and laws, on the two-link payload sweep
// and on the PUMA 560 (a URDF arm) with a payload draw. Per unit of a sweep
// this is paid once per (run, grid point), before every controller's run.
#include <benchmark/benchmark.h>

#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sweep/sweep_plan.hpp"

using namespace elbench;

namespace {

const std::string kConfigs = std::string(ELBENCH_SOURCE_DIR) + "/configs/";

void sweep_unit_scenario(benchmark::State& state, const char* file, const char* sweep_block) {
  const std::string path = kConfigs + file;
  const std::string text = scenario::read_scenario_file(path) + sweep_block;
  const sweep::SweepPlan plan = sweep::SweepPlan::parse(text, path, {});
  long run = 0;
  for (auto _ : state) {
    const scenario::Scenario s = plan.scenario(run++ % plan.runs(), 0);
    benchmark::DoNotOptimize(s.plant.get());
  }
}

}  // namespace

BENCHMARK_CAPTURE(sweep_unit_scenario, two_link_payload, "sweep_payload.yaml", "")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sweep_unit_scenario, puma560_payload, "puma560_pick_place.yaml",
                  "\nsweep: {runs: 100, seed: 1, draws: {payloads.*.mass: {uniform: [0.5, 2.5]}}}\n")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(sweep_unit_scenario, fr3_payload, "fr3_pick_place.yaml",
                  "\nsweep: {runs: 100, seed: 1, draws: {payloads.*.mass: {uniform: [0.5, 3.0]}}}\n")
    ->Unit(benchmark::kMicrosecond);
