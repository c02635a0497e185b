// The machine-readable summary of a run (docs/cli.md, --json).
#pragma once

#include <string>
#include <vector>

#include "elbench/scenario/scenario.hpp"
#include "elbench/study/cross_check.hpp"
#include "elbench/study/ensemble.hpp"
#include "elbench/study/ensemble_summary.hpp"
#include "elbench/study/run_study.hpp"

namespace elbench::io {

/// Where the numbers came from.
struct Provenance {
  std::string scenario_sha256;         ///< of the scenario file's bytes
  std::vector<std::string> overrides;  ///< the --set options, as typed
  std::string scenario_text;           ///< the file's text, for a report to show what ran ("" leaves it out)
  std::string command;                 ///< the command line that ran it ("" leaves it out)
};

/// An ensemble's replicas and what they say (elbench run --repeat R).
struct EnsembleReport {
  const std::vector<std::vector<study::ControllerRun>>& runs;  ///< [replica][controller]
  const study::EnsembleSummary& summary;
  const study::RepeatOptions& repeat;
};

/// The summary as JSON text: scenario, window, duration, payloads,
/// controllers (name, type, the two verdicts `constraint` {kept,
/// violated_at, joint, checked_until, max_ratio, margin} and `end` {reason,
/// t, detail, true_state_inside}, the derived `status` and `t_fail` of
/// earlier outputs, metrics in deg / deg/s / N·m, steps, wall_s),
/// improvement_pct, provenance. Window metrics are null when the run
/// failed before the window.
/// With `checks` (--cross-check), a "cross_check" section too; with
/// `ensemble` (--repeat R > 1), an "ensemble" section: its settings, and
/// per controller the shares, medians and paired differences with their
/// intervals and every replica's verdicts and metrics (`runs` is replica 0).
std::string json_summary(const scenario::Scenario& s, const std::vector<study::ControllerRun>& runs,
                         const Provenance& provenance, const std::vector<study::CrossCheck>* checks = nullptr,
                         const EnsembleReport* ensemble = nullptr);

/// SHA-256 of `bytes`, lower-case hex (OpenSSL).
std::string sha256_hex(const std::string& bytes);

}  // namespace elbench::io
