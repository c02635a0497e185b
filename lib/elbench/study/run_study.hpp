// Runs every controller of a scenario, in parallel, and collects outcomes
// and metrics.
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "elbench/metrics/trace_file.hpp"
#include "elbench/metrics/tracking_metrics.hpp"
#include "elbench/scenario/scenario.hpp"
#include "elbench/sim/run_result.hpp"

namespace elbench::study {

struct ControllerRun {
  std::string name;
  std::string type;
  std::string model_payload;  ///< what a model-based law's model knew of the payload ("" model-free)
  std::string integrator;     ///< the scheme that integrated this run
  sim::RunResult result;
  metrics::TrackingMetrics metrics;
  double wall_s = 0.0;  ///< this controller's simulation, wall clock (s)
};

struct StudyOptions {
  std::vector<std::string> only;  ///< controller names to run, in this order; empty: all
  std::string csv_dir;            ///< write DIR/NAME.csv (or .npy) traces when set
  unsigned threads = 0;           ///< 0: one per core, at most one per controller
  std::function<void()> on_run_done{};  ///< called after each controller's run, from its thread (progress)
  /// Set from another thread to stop every run at its next logged sample
  /// (Ctrl-C in Python): they throw Cancelled. Null: never.
  const std::atomic<bool>* cancel = nullptr;
  metrics::TraceFormat trace_format = metrics::TraceFormat::csv;  ///< the traces' format
};

/// A run stopped because StudyOptions::cancel was set.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("stopped: interrupted") {}
};

/// The controllers `options.only` picks, in its order (throws
/// std::invalid_argument naming the unknown one and the valid names).
std::vector<scenario::ControllerSpec> select_controllers(const scenario::Scenario& s,
                                                         const std::vector<std::string>& only);

/// Runs the chosen controllers; results come back in selection order and do
/// not depend on the thread count (each run is independent and serial).
std::vector<ControllerRun> run_study(const scenario::Scenario& s, const StudyOptions& options);

/// One controller of `s` (the unit of work of run_study).
ControllerRun run_controller(const scenario::Scenario& s, const scenario::ControllerSpec& spec,
                             const std::string& csv_dir = "", const std::atomic<bool>* cancel = nullptr,
                             metrics::TraceFormat format = metrics::TraceFormat::csv);

}  // namespace elbench::study
