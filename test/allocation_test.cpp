// The step loop does not allocate: a run's heap allocations are the same
// for a shorter and a longer run (set-up only).
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <new>

#include "elbench/control/controller.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/metrics/tracking_metrics.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "library_parts.hpp"
#include "elbench/sim/simulate.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

// Every heap allocation is counted: operator new (every replaceable form
// that can pair with another, so that memory from one form freed by another
// stays consistent, which AddressSanitizer checks), and malloc, calloc and
// realloc called from this binary and the static elbench library (Eigen
// allocates with malloc), wrapped at link time (-Wl,--wrap=malloc, …).
extern "C" {
void* __real_malloc(std::size_t size);
void* __real_calloc(std::size_t count, std::size_t size);
void* __real_realloc(void* p, std::size_t size);
void* __wrap_malloc(std::size_t size) {
  ++allocations;
  return __real_malloc(size);
}
void* __wrap_calloc(std::size_t count, std::size_t size) {
  ++allocations;
  return __real_calloc(count, size);
}
void* __wrap_realloc(void* p, std::size_t size) {
  ++allocations;
  return __real_realloc(p, size);
}
}

namespace {
void* counted(std::size_t size) noexcept {
  ++allocations;
  return __real_malloc(size ? size : 1);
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
                        const std::string& control, const std::string& plant = "plant.model=two_link",
                        const std::vector<std::string>& extra = {}) {
  std::vector<std::string> sets{plant, "simulation.duration=" + std::to_string(duration), "metrics.window=[0,1]",
                                "simulation.integrator=" + integrator, "simulation.control=" + control};
  sets.insert(sets.end(), extra.begin(), extra.end());
  const auto s = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml", sets);
  const scenario::ControllerSpec* spec = nullptr;
  for (const auto& c : s.controllers) {
    if (c.name == controller) spec = &c;
  }
  REQUIRE(spec);
  metrics::MetricsAccumulator metrics(s.dofs(), s.window_start, s.window_end, s.simulation.log_rate);
  const long before = allocations;
  const auto r = sim::simulate(*s.plant, *spec->law, s.problem, s.simulation, metrics);
  const long used = allocations - before;
  REQUIRE(r.end.reason == sim::EndReason::completed);
  return used;
}

/// Four decoupled mass–spring–dampers: allocation-free M, C, G, F, and the
/// Plant defaults for forward and inverse dynamics (per-thread scratch).
class SpringChain final : public model::Plant {
 public:
  SpringChain() : Plant({"a", "b", "c", "d"}) {}
  std::string type() const override { return "spring_chain"; }
  void mass_matrix(ConstVecRef, double payload, MatRef m) const override {
    m.setZero();
    m.diagonal().setConstant(1.0 + payload);
  }
  void coriolis_matrix(ConstVecRef, ConstVecRef, double, MatRef c) const override { c.setZero(); }
  void gravity(ConstVecRef q, double, VecRef g) const override { g = 4.0 * q; }  // springs, k = 4 N·m/rad
  void friction(ConstVecRef qd, VecRef f) const override { f = 0.1 * qd; }
  double potential_energy(ConstVecRef q, double) const override { return 2.0 * q.squaredNorm(); }
};

/// A law for any n that pushes joint 1 with a constant torque.
class Push final : public control::Controller {
 public:
  explicit Push(int n) : n_(n) {}
  std::string type() const override { return "push"; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    return std::nullopt;
  }
  control::ControlStatus evaluate(const control::ControlInput&, ConstVecRef, VecRef tau, VecRef) const override {
    tau.setZero();
    tau[0] = 1.0;
    return control::ControlStatus::ok;
  }

 private:
  int n_;
};

long allocations_of_chain_run(double duration) {
  const SpringChain plant;
  const Push law(4);
  sim::Problem p;
  p.initial = {Vector::Constant(4, 0.1), Vector::Zero(4)};
  p.reference = sim::ReferenceTrajectory(Vector::Zero(4), {});
  p.bound = {Vector::Constant(4, 10), Vector::Constant(4, 10), Vector::Zero(4)};
  sim::SimulationOptions opt;
  opt.duration = duration;
  metrics::MetricsAccumulator metrics(4, 0.0, duration, opt.log_rate);
  const long before = allocations;
  const auto r = sim::simulate(plant, law, p, opt, metrics);
  const long used = allocations - before;
  REQUIRE(r.end.reason == sim::EndReason::completed);
  return used;
}

}  // namespace

TEST_CASE("the run-time-sized step loop and the default dynamics allocate nothing", "[sim][allocation]") {
  // 4 joints: the simulator's Eigen::Dynamic path, and a plant that relies
  // on Plant's default forward dynamics (Cholesky in scratch on the stack).
  allocations_of_chain_run(0.1);  // the process's first run builds the scheme registry (a function-local static)
  CHECK(allocations_of_chain_run(6.0) == allocations_of_chain_run(2.0));
}

TEST_CASE("the two-joint step loop allocates nothing", "[sim][allocation]") {
  // 31 s against 50 s: both hold exactly one payload event (the attach at
  // 30 s; the set-up's list of event times is then the same size), so the
  // longer run has ~20 k more steps and samples, moves of the reference and
  // ~19 k more control periods. Any allocation per step, per log sample or
  // per period would make it allocate more.
  for (const auto& [integrator, control] : std::vector<std::pair<std::string, std::string>>{
           {"dopri5", "continuous"}, {"cvode_bdf", "continuous"}, {"rk4", "continuous"}, {"rk4", "sampled"}}) {
    // Every law of the library; proposed's stiff run has its own sections below.
    const auto shipped = scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml");
    for (const std::string& controller : test::kLibraryLaws) {
      if (controller == "proposed") continue;
      // Sampled at 1 kHz funnel leaves its derivative funnel at 0.44 s
      // (docs/baselines.md): a run too short to compare.
      if (control == "sampled" && controller == "funnel") continue;
      const std::vector<std::string> extra = test::sets_for(shipped, controller);
      DYNAMIC_SECTION(controller << " " << integrator << " " << control) {
        // A first, short run builds the thread's scratch (cbf_qp's QP), once per thread.
        (void)allocations_of_run(controller, 1.0, integrator, control, "plant.model=two_link", extra);
        const long short_run = allocations_of_run(controller, 31.0, integrator, control, "plant.model=two_link", extra);
        const long long_run = allocations_of_run(controller, 50.0, integrator, control, "plant.model=two_link", extra);
        CHECK(short_run > 0);  // the counter counts: set-up allocates
        CHECK(long_run == short_run);
      }
    }
  }
  // The same arm from models/two_link.urdf: KDL's solvers, borrowed from
  // the plant's pool, allocate only when first built (a model-based law's
  // own model is a second URDF plant).
  for (const char* controller : {"ablf", "computed_torque", "blf_model"}) {
    DYNAMIC_SECTION(controller << " on the URDF plant") {
      const std::string urdf = "plant={model: urdf, file: ../models/two_link.urdf, tip: tool}";
      CHECK(allocations_of_run(controller, 50.0, "dopri5", "continuous", urdf) ==
            allocations_of_run(controller, 31.0, "dopri5", "continuous", urdf));
    }
  }
  // Every sensing and actuation effect at once, and Coulomb friction: the
  // sensors' and actuators' rings are sized when the run starts.
  const std::vector<std::string> realistic{
      "plant.coulomb_friction=[0.5, 0.3]",
      "sensing={noise_q_deg: 0.01, encoder_counts: 65536, velocity: difference, velocity_cutoff_hz: 100, delay: 0.002}",
      "actuation={delay: 0.001, rate_limit: 5000, time_constant: 0.001}"};
  for (const char* controller : {"ablf", "computed_torque"}) {
    DYNAMIC_SECTION(controller << " sampled through sensors and actuators") {
      CHECK(allocations_of_run(controller, 50.0, "rk4", "sampled", "plant.model=two_link", realistic) ==
            allocations_of_run(controller, 31.0, "rk4", "sampled", "plant.model=two_link", realistic));
    }
  }
  for (const char* integrator : {"dopri5", "cvode_bdf"}) {
    // The stiff headline run (sampled, it leaves its domain at once).
    DYNAMIC_SECTION("proposed " << integrator << " continuous") {
      CHECK(allocations_of_run("proposed", 50.0, integrator, "continuous") ==
            allocations_of_run("proposed", 31.0, integrator, "continuous"));
    }
  }
}

TEST_CASE("the metrics allocate nothing per sample once built, bursts and p99 included", "[metrics][allocation]") {
  // A run's step loop comparison cannot see an allocation made once at a
  // fixed sample (both runs make it): count around the samples themselves.
  for (const int n : {2, 7}) {
    INFO(n << " joints");
    metrics::MetricsAccumulator acc(n, 0.0, 10.0, 1000.0);
    sim::Sample s(n, 0);
    s.q.setZero();
    s.q_ref.setZero();
    s.qd_ref.setZero();
    s.b.setOnes();
    const long before = allocations;
    for (long k = 0; k <= 10000; ++k) {
      s.t = static_cast<double>(k) * 1e-3;
      for (int i = 0; i < n; ++i) {
        s.tau[i] = 10.0 * std::sin(0.37 * static_cast<double>(k + i)) + (k % 700 == 0 ? 80.0 : 0.0);
        s.qd[i] = k % 700 == 1 ? 0.05 : 0.0;
      }
      acc.on_sample(s);
    }
    CHECK(allocations - before == 0);
  }
}

TEST_CASE("every registered law and its plant evaluate without allocating at 2, 3, 6 and 7 joints", "[control][allocation]") {
  // Direct evaluations at a state inside the bound, the allocation counter
  // around them: the closed-form two- and three-link arms, the PUMA 560
  // (6) and the synthetic 7-joint arm from URDF files (the own kernel),
  // every law through its Eigen::Dynamic path at 6 and 7 joints, the
  // model-based ones calling their model's M, C, G and inverse dynamics.
  const std::string src = ELBENCH_SOURCE_DIR;
  for (const auto& [file, n] : std::vector<std::pair<std::string, int>>{{src + "/configs/pick_place.yaml", 2},
                                                                      {src + "/configs/three_link_pick_place.yaml", 3},
                                                                      {src + "/configs/puma560_pick_place.yaml", 6},
                                                                      {src + "/test/data/synthetic_7dof.yaml", 7}}) {
    for (const auto& type : control::controller_types().entries()) {
      DYNAMIC_SECTION(type.name << " at " << n << " joints") {
        const auto shipped = scenario::load_scenario(file);
        if (type.name == "slotine_li" && !shipped.plant->regressor()) continue;  // refused at load (no regressor yet)
        std::vector<std::string> sets = test::scenario_needs(shipped, type.name);
        sets.push_back("controllers=[{type: " + type.name + test::gains_needed(shipped, type.name) + "}]");
        const auto s = scenario::load_scenario(file, sets);
        REQUIRE(s.dofs() == n);
        const control::Controller& law = *s.controllers.front().law;
        const model::Plant& plant = *s.plant;
        // On the reference at t = 3 s, the error a tenth of the bound.
        Vector q_ref(n), qd_ref(n), qdd_ref(n), b(n), bd(n), bdd(n);
        s.problem.reference.at(3.0, q_ref, qd_ref, qdd_ref);
        s.problem.bound.at(3.0, b, bd, bdd);
        const Vector q = q_ref + 0.1 * b, qd = qd_ref;
        const control::ControlInput in{3.0, q, qd, q_ref, qd_ref, qdd_ref, b, bd, bdd};
        const Vector z = law.z0();
        Vector tau(n), z_rate(law.adaptive_size()), qdd(n), g(n);
        Matrix m(n, n), c(n, n);
        // The first evaluation on a thread builds its thread's scratch (cbf_qp's QP), once.
        REQUIRE(law.evaluate(in, z, tau, z_rate) == control::ControlStatus::ok);
        const long before = allocations;
        for (int k = 0; k < 20; ++k) {
          REQUIRE(law.evaluate(in, z, tau, z_rate) == control::ControlStatus::ok);
          plant.forward_dynamics(q, qd, tau, 0.5, qdd);
          plant.inverse_dynamics(q, qd, qdd, 0.5, tau);
          plant.mass_matrix(q, 0.5, m);
          plant.coriolis_matrix(q, qd, 0.5, c);
          plant.gravity(q, 0.5, g);
        }
        CHECK(allocations - before == 0);
      }
    }
  }
}
