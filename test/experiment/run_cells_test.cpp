// The kernel's loop: results by index whatever the thread count, a law's
// exception either ends the loop or becomes its cell's outcome, and cancel
// stops it.
#include <catch2/catch.hpp>

#include "elbench/experiment/run_cells.hpp"
#include "elbench/scenario/load_scenario.hpp"

using namespace elbench;

namespace {

/// A law whose evaluation throws, as a plugin's bug would.
class Throwing final : public control::Controller {
 public:
  std::string type() const override { return "throwing"; }
  int dofs() const override { return 2; }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    return std::nullopt;
  }
  control::ControlStatus evaluate(const control::ControlInput&, ConstVecRef, VecRef, VecRef) const override {
    throw std::runtime_error("a bug in the law");
  }
};

scenario::Scenario short_study() {
  return scenario::load_scenario(std::string(ELBENCH_SOURCE_DIR) + "/configs/pick_place.yaml",
                                 {"simulation.duration=2", "metrics.window=[0,2]"});
}

/// Each law of `s` in a group of its own, replicas 0 and 1 of it: the max
/// RMS error of every cell, by (group, cell).
std::vector<std::vector<double>> errors_of(const scenario::Scenario& s, unsigned threads) {
  std::vector<std::vector<double>> out(s.controllers.size(), std::vector<double>(2));
  experiment::CellLoop loop;
  loop.threads = threads;
  experiment::run_cells(
      s.controllers.size(),
      [&](std::size_t g) {
        return std::vector<experiment::Cell>{{experiment::borrowed(s), s.controllers[g], 0, ""},
                                             {experiment::borrowed(s), s.controllers[g], 1, ""}};
      },
      [&](std::size_t g, std::size_t k, const experiment::Cell& cell, experiment::CellOutcome&& o) {
        CHECK(cell.replica == static_cast<int>(k));
        out[g][k] = o.run.metrics[metrics::rms_e].maxCoeff();
      },
      loop);
  return out;
}

}  // namespace

TEST_CASE("run_cells: results by index, the same on one thread and on two", "[experiment]") {
  const auto s = short_study();
  const auto one = errors_of(s, 1), two = errors_of(s, 2);
  CHECK(one == two);
  CHECK(one[0][0] == one[0][1]);  // the same cell twice is the same run
  CHECK(one[0][0] != one[1][0]);  // and another law another
}

TEST_CASE("run_cells: a law's exception ends the loop, or is its cell's outcome", "[experiment]") {
  auto s = short_study();
  s.controllers.resize(2);
  s.controllers[1] = {"broken", "throwing", std::make_shared<Throwing>(), "", ""};
  const auto cells_of = [&](std::size_t g) {
    return std::vector<experiment::Cell>{{experiment::borrowed(s), s.controllers[g], 0, ""}};
  };
  std::vector<experiment::CellOutcome> kept(2);
  const auto keep = [&](std::size_t g, std::size_t, const experiment::Cell&, experiment::CellOutcome&& o) {
    kept[g] = std::move(o);
  };
  experiment::CellLoop loop;
  try {
    experiment::run_cells(2, cells_of, keep, loop);
    FAIL("the law's exception was lost");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("controller 'broken'") && Catch::Contains("a bug in the law"));
  }
  loop.record_law_errors = true;
  experiment::run_cells(2, cells_of, keep, loop);
  CHECK(kept[0].law_error.empty());
  CHECK(kept[0].run.result.completed());
  CHECK_THAT(kept[1].law_error, Catch::Contains("controller 'broken'"));
}

TEST_CASE("run_cells: a cancel stops every run and throws Cancelled, even when law errors are recorded", "[experiment]") {
  const auto s = short_study();
  std::atomic<bool> cancel{true};
  experiment::CellLoop loop;
  loop.cancel = &cancel;
  loop.record_law_errors = true;
  std::atomic<int> kept{0};
  CHECK_THROWS_AS(experiment::run_cells(
                      s.controllers.size(),
                      [&](std::size_t g) {
                        return std::vector<experiment::Cell>{{experiment::borrowed(s), s.controllers[g], 0, ""}};
                      },
                      [&](std::size_t, std::size_t, const experiment::Cell&, experiment::CellOutcome&&) { ++kept; },
                      loop),
                  experiment::Cancelled);
  CHECK(kept == 0);
}
