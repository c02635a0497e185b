// Runs every controller of a scenario, in parallel, and collects outcomes
// and metrics.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "elbench/experiment/run_cells.hpp"

namespace elbench::study {

// A cell's run is the kernel's (experiment/run_cell.hpp); the study kinds
// name its parts as their own.
using experiment::Cancelled;
using experiment::ControllerRun;
using experiment::run_controller;
using experiment::select_controllers;

struct StudyOptions {
  std::vector<std::string> only;  ///< controller names to run, in this order; empty: all
  std::string csv_dir;            ///< write DIR/NAME.csv (or .npy) traces when set
  unsigned threads = 0;           ///< 0: one per core, at most one per controller
  std::function<void()> on_run_done{};  ///< called after each controller's run, from its thread (progress)
  /// Set from another thread to stop every run at its next logged sample
  /// (Ctrl-C in Python): they throw Cancelled. Null: never.
  const std::atomic<bool>* cancel = nullptr;
  metrics::TraceSpec trace{};  ///< the traces' format and rate
};

/// The kernel's loop as these options ask for it.
inline experiment::CellLoop loop_of(const StudyOptions& o) {
  experiment::CellLoop loop;
  loop.threads = o.threads;
  loop.cancel = o.cancel;
  loop.on_group_done = o.on_run_done;
  loop.trace = o.trace;
  return loop;
}

/// Runs the chosen controllers; results come back in selection order and do
/// not depend on the thread count (each run is independent and serial).
std::vector<ControllerRun> run_study(const scenario::Scenario& s, const StudyOptions& options);

}  // namespace elbench::study
