find_package(benchmark REQUIRED)
add_executable(elbench_bench
  dynamics_bench.cpp
  control_law_bench.cpp
)
target_link_libraries(elbench_bench PRIVATE elbench::core benchmark::benchmark_main elbench_warnings)
