// One cell's run: a scenario (variant) and one of its laws, simulated, its
// metrics computed — the unit of work of every study kind.
#pragma once

#include <atomic>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "elbench/experiment/stop_rule.hpp"
#include "elbench/metrics/trace_file.hpp"
#include "elbench/metrics/tip_metrics.hpp"
#include "elbench/metrics/tracking_metrics.hpp"
#include "elbench/scenario/scenario.hpp"
#include "elbench/sim/run_result.hpp"

namespace elbench::experiment {

/// The arm's pose at evenly spaced times of a run, for the report's drawing
/// of it moving: q and the reference's q_d at each frame.
struct MotionFrames {
  std::vector<double> t;       ///< s
  std::vector<Vector> q, q_ref;  ///< rad (or m)
};

struct ControllerRun {
  std::string name;
  std::string type;
  std::string model_payload;  ///< what a model-based law's model knew of the payload ("" model-free)
  std::string integrator;     ///< the scheme that integrated this run
  sim::RunResult result;
  metrics::TrackingMetrics metrics;
  std::optional<metrics::TipMetrics> tip;  ///< in a scenario with a task-space box
  std::string relaxation_unit;  ///< its slack's unit, for a law that may relax its constraints; "" otherwise
  MotionFrames motion;          ///< the pose at up to kMotionFrames + 1 times, t = 0 first
  double wall_s = 0.0;  ///< this controller's simulation, wall clock (s)
};

/// Frames of a run's motion kept for the report (a 150 s run: one per 1.25 s).
inline constexpr int kMotionFrames = 120;

/// A run stopped because its cancel flag was set (Ctrl-C in Python).
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("stopped: interrupted") {}
};

/// The controllers `only` picks, in its order; all of them when empty
/// (throws std::invalid_argument naming the unknown one and the valid names).
std::vector<scenario::ControllerSpec> select_controllers(const scenario::Scenario& s,
                                                         const std::vector<std::string>& only);

/// Runs law `spec` of `s`; traces to CSV_DIR/NAME.csv (or .npy, at the
/// spec's rate) when `csv_dir` is set; ends where `stop` decides the run
/// (none: at its end); throws Cancelled once `cancel` is set, and a law's
/// own exception (a plugin's) with the controller named.
ControllerRun run_controller(const scenario::Scenario& s, const scenario::ControllerSpec& spec,
                             const std::string& csv_dir = "", const std::atomic<bool>* cancel = nullptr,
                             const metrics::TraceSpec& trace = {}, const StopRule& stop = {});

}  // namespace elbench::experiment
