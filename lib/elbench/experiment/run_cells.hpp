// The only parallel loop around runs: every study kind (a study's laws,
// replicas, cross-checks, sweeps, tunes, suites) hands it cells and keeps
// what comes back, so threads, cancel, progress and a law's exception are
// handled once.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "elbench/base/parallel_for.hpp"
#include "elbench/experiment/run_cell.hpp"

namespace elbench::experiment {

/// A cell: a scenario variant, one of its laws, a replica of it (the
/// variant has it applied), where its traces go, and when its run may end
/// before its end (a design's stop rule; none for a table's runs).
struct Cell {
  std::shared_ptr<const scenario::Scenario> scenario;
  scenario::ControllerSpec law;
  int replica = 0;
  std::string trace_dir;  ///< "" for none
  StopRule stop{};
};

/// A scenario the caller keeps alive for the whole loop, shared by its
/// cells without a copy.
inline std::shared_ptr<const scenario::Scenario> borrowed(const scenario::Scenario& s) {
  return {std::shared_ptr<const scenario::Scenario>(), &s};  // no owner: nothing is freed
}

/// A cell's outcome: its run, or, where the loop records them, the message
/// of the exception its law threw (a plugin's or a Python law's bug).
struct CellOutcome {
  ControllerRun run;
  std::string law_error;  ///< "" when it ran
};

struct CellLoop {
  unsigned threads = 0;  ///< 0: one per core; at most one per group
  /// Set from another thread: every run stops at its next logged sample
  /// and the loop throws Cancelled. Null: never.
  const std::atomic<bool>* cancel = nullptr;
  std::function<void()> on_group_done{};  ///< after each group, from its thread (progress)
  metrics::TraceSpec trace{};  ///< the traces' format and rate, where a cell writes one
  /// false: a law's exception ends the loop, rethrown once every thread
  /// has joined; true: it is that cell's outcome and the others go on.
  bool record_law_errors = false;
};

/// Runs `groups` groups of cells: group g's cells come from cells_of(g),
/// called on the worker (a sweep's millions of cells are never all held),
/// run one after another, each outcome handed to keep(g, k, cell, outcome)
/// on that thread. Groups are independent, so what keep stores by index
/// does not depend on the thread count. An exception of cells_of or keep
/// is rethrown after every thread has joined (the lowest group's), as
/// parallel_for does.
template <class CellsOf, class Keep>
void run_cells(std::size_t groups, CellsOf&& cells_of, Keep&& keep, const CellLoop& loop) {
  parallel_for(groups, thread_count(loop.threads, groups), [&](std::size_t g) {
    const std::vector<Cell> cells = cells_of(g);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const Cell& cell = cells[k];
      CellOutcome out;
      try {
        // Replica 0 alone keeps its motion, as it alone writes traces: an ensemble of
        // thousands of replicas would otherwise hold thousands of drawings.
        metrics::TraceSpec trace = loop.trace;
        trace.motion = trace.motion && cell.replica == 0;
        out.run = run_controller(*cell.scenario, cell.law, cell.trace_dir, loop.cancel, trace, cell.stop);
      } catch (const Cancelled&) {
        throw;  // the whole loop stops; no outcome is made of it
      } catch (const std::exception& e) {
        if (!loop.record_law_errors) throw;
        out.law_error = e.what();
      }
      keep(g, k, cell, std::move(out));
    }
    if (loop.on_group_done) loop.on_group_done();
  });
}

}  // namespace elbench::experiment
