// The two-joint step loop does not allocate: a run's heap allocations are
// the same for a 2 s and a 20 s run (set-up only), counted by replacing the
// global operator new for this test binary.
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "elbench/metrics/tracking_metrics.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/simulate.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

// Every replaceable form that can pair with another, all on malloc/free, so
// that memory from one form freed by another stays consistent (AddressSanitizer
// checks the pairing).
namespace {
void* counted(std::size_t size) noexcept {
  ++allocations;
  return std::malloc(size ? size : 1);
}
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = counted(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = counted(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace elbench;

namespace {

/// Heap allocations made by simulating `controller` of pick_place for `duration` seconds.
long allocations_of_run(const std::string& controller, double duration, const std::string& integrator,
                        const std::string& control) {
  const auto s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml",
                                         {"simulation.duration=" + std::to_string(duration), "metrics.window=[0,1]",
                                          "simulation.integrator=" + integrator, "simulation.control=" + control});
  const scenario::ControllerSpec* spec = nullptr;
  for (const auto& c : s.controllers) {
    if (c.name == controller) spec = &c;
  }
  metrics::MetricsAccumulator metrics(s.dofs(), s.window_start, s.window_end);
  const long before = allocations;
  const auto r = sim::simulate(*s.plant, *spec->law, s.problem, s.simulation, metrics);
  const long used = allocations - before;
  REQUIRE(r.outcome == sim::Outcome::ok);
  return used;
}

}  // namespace

TEST_CASE("the two-joint step loop allocates nothing", "[sim][allocation]") {
  // 31 s against 50 s: both hold exactly one payload event (the attach at
  // 30 s; the set-up's list of event times is then the same size), so the
  // longer run has ~20 k more steps and samples, moves of the reference and
  // ~19 k more control periods. Any allocation per step, per log sample or
  // per period would make it allocate more.
  for (const auto& [integrator, control] : std::vector<std::pair<std::string, std::string>>{
           {"dopri5", "continuous"}, {"rk4", "continuous"}, {"rk4", "sampled"}}) {
    for (const char* controller : {"ablf", "asmc", "pd_gravity", "computed_torque"}) {
      DYNAMIC_SECTION(controller << " " << integrator << " " << control) {
        const long short_run = allocations_of_run(controller, 31.0, integrator, control);
        const long long_run = allocations_of_run(controller, 50.0, integrator, control);
        CHECK(short_run > 0);  // the counter counts: set-up allocates
        CHECK(long_run == short_run);
      }
    }
  }
  SECTION("proposed dopri5 continuous") {  // the stiff headline run (sampled, it leaves its domain at once)
    CHECK(allocations_of_run("proposed", 50.0, "dopri5", "continuous") ==
          allocations_of_run("proposed", 31.0, "dopri5", "continuous"));
  }
}
