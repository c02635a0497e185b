// A robustness sweep: random draws over scenario paths, crossed with grids,
// each run's draws reproducible from (seed, run index) alone.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "elbench/scenario/scenario.hpp"
#include "elbench/scenario/scenario_template.hpp"

namespace elbench::sweep {

enum class DrawKind { uniform, normal, loguniform, choice };

/// One random draw at a concrete path (a `*` in the file expands to one
/// Draw per list element). Parameters: uniform/loguniform [low, high],
/// normal [mean, standard deviation], choice: the values (as YAML text).
struct Draw {
  std::string path;
  DrawKind kind = DrawKind::uniform;
  std::vector<double> params;
  std::vector<std::string> choices;
};

/// One grid axis: a path and the values it takes (as YAML text).
struct GridAxis {
  std::string path;
  std::vector<std::string> values;
};

/// At most this many simulations per controller (runs × grid points × replicas): 1e6
/// five-controller runs take a day on two cores; more is a typo.
inline constexpr double kMaxUnits = 1e6;

/// The sweep block of a scenario, validated, with the base scenario: its text
/// parsed once, its plant built once (ScenarioTemplate). Thread-safe.
class SweepPlan {
 public:
  /// Reads `text` (the scenario file) with `overrides` applied first, so
  /// `--set sweep.runs=10` works. Throws ScenarioError (FILE:LINE:COL).
  static SweepPlan parse(const std::string& text, const std::string& file, const std::vector<std::string>& overrides);
  ~SweepPlan();
  SweepPlan(SweepPlan&&) noexcept;

  const std::string& name() const { return name_; }
  /// Joint count of the base scenario's plant (a sweep cannot change it).
  int dofs() const { return dofs_; }
  long runs() const { return runs_; }
  /// Replicas of every run and grid point (sweep.repeat; study::replica_of).
  long replicas() const { return replicas_; }
  std::uint64_t seed() const { return seed_; }
  const std::vector<Draw>& draws() const { return draws_; }
  const std::vector<GridAxis>& grid() const { return grid_; }
  /// Number of grid points: the product of the axes' sizes (1 without a grid).
  std::size_t grid_points() const;
  /// The value of each axis at grid point g (last axis fastest).
  std::vector<std::string> grid_values(std::size_t g) const;
  /// The drawn value of each draw for run i, as YAML text; a function of
  /// (seed, i) only: the same for every grid point and controller.
  std::vector<std::string> drawn_values(long run) const;
  /// The scenario of run i at grid point g. Throws ScenarioError when the
  /// drawn scenario is invalid (the sweep records that and goes on).
  /// `extra` ("key.path=value", said to come from `extra_origin`) is applied
  /// after the draws: a tuner's gains.
  scenario::Scenario scenario(long run, std::size_t g, const std::vector<std::string>& extra = {},
                    const std::string& extra_origin = "tune") const;
  /// The controller names of the base scenario, in order.
  const std::vector<std::string>& controller_names() const { return controllers_; }

 private:
  explicit SweepPlan(scenario::ScenarioTemplate base);
  scenario::ScenarioTemplate base_;
  std::string name_;
  int dofs_ = 0;
  long runs_ = 1;
  long replicas_ = 1;
  std::uint64_t seed_ = 0;
  std::vector<Draw> draws_;
  std::vector<GridAxis> grid_;
  std::vector<std::string> controllers_;
};

}  // namespace elbench::sweep
