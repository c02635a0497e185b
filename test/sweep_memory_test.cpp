// The sweep memory bound: rows counted as runs × replicas × grid points ×
// controllers, the bound from ELBENCH_SWEEP_MEMORY_GB or 8 GB, a refusal
// that names the numbers.
#include <catch2/catch.hpp>
#include <cstdlib>

#include "elbench/sweep/sweep_memory.hpp"

using namespace elbench;

namespace {

sweep::SweepInfo info_of(long runs, long replicas, long grid_points, int controllers) {
  sweep::SweepInfo i;
  i.dofs = 2;
  i.runs = runs;
  i.replicas = replicas;
  i.grid_points = grid_points;
  i.controllers.assign(static_cast<std::size_t>(controllers), "law");
  return i;
}

/// Sets the variable for one test and restores "unset" after it.
struct BoundFromEnvironment {
  explicit BoundFromEnvironment(const char* gb) { setenv("ELBENCH_SWEEP_MEMORY_GB", gb, 1); }
  ~BoundFromEnvironment() { unsetenv("ELBENCH_SWEEP_MEMORY_GB"); }
};

}  // namespace

TEST_CASE("a row's bytes grow with the joints and the drawn values", "[sweep]") {
  CHECK(sweep::row_bytes(6, 1) > sweep::row_bytes(2, 1));
  CHECK(sweep::row_bytes(2, 5) - sweep::row_bytes(2, 4) == Approx(128));
  // The model's figures the docs quote (measured 1.9 and 3.3 kB).
  CHECK(sweep::row_bytes(2, 5) == Approx(2368));
  CHECK(sweep::row_bytes(6, 1) == Approx(3648));
}

TEST_CASE("a sweep over the bound is refused with its numbers", "[sweep]") {
  unsetenv("ELBENCH_SWEEP_MEMORY_GB");
  CHECK(sweep::sweep_memory_bound() == 8e9);
  // The caps: 1e6 simulations per controller, 10 controllers: 1e7 rows, ~24 GB.
  CHECK_THROWS_WITH(sweep::check_sweep_memory(info_of(1000000, 1, 1, 10)),
                    Catch::Contains("would hold 10000000 rows") && Catch::Contains("the bound is 8.0 GB"));
  CHECK_NOTHROW(sweep::check_sweep_memory(info_of(100000, 1, 1, 10)));  // 1e6 rows, 2.2 GB
  // Replicas and grid points count as runs do: 1e5 × 2 × 5 × 10 = 1e7.
  CHECK_THROWS(sweep::check_sweep_memory(info_of(100000, 2, 5, 10)));
  {
    const BoundFromEnvironment bound("0.001");  // 1 MB: 1000 rows of 2.2 kB do not fit, 100 do
    CHECK_THROWS_WITH(sweep::check_sweep_memory(info_of(1000, 1, 1, 1)), Catch::Contains("1000 rows"));
    CHECK_NOTHROW(sweep::check_sweep_memory(info_of(100, 1, 1, 1)));
  }
  for (const char* bad : {"abc", "0", "-1", "inf", "8GB"}) {
    const BoundFromEnvironment bound(bad);
    CHECK_THROWS_WITH(sweep::sweep_memory_bound(), Catch::Contains("ELBENCH_SWEEP_MEMORY_GB") && Catch::Contains(bad));
  }
}
