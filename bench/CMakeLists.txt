# Google Benchmark timings: built when ELBENCH_BUILD_BENCHMARKS is on
# (scripts/setup turns it on), never part of the test run. scripts/bench runs them.
find_package(benchmark REQUIRED)
add_executable(elbench_bench
  dynamics_bench.cpp
  control_law_bench.cpp
  step_bench.cpp
  run_bench.cpp
  metrics_bench.cpp
  sweep_bench.cpp
  qp_bench.cpp
)
target_link_libraries(elbench_bench PRIVATE elbench::core benchmark::benchmark_main elbench_warnings)
target_compile_definitions(elbench_bench PRIVATE ELBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
