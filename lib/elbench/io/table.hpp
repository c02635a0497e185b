// The terminal report: the paper's Table 1 layout, then bound use, torque
// figures and cost per controller.
#pragma once

#include <ostream>
#include <vector>

#include "elbench/scenario/scenario.hpp"
#include "elbench/study/cross_check.hpp"
#include "elbench/study/run_study.hpp"

namespace elbench::io {

/// Prints the report; a scenario's `published` rows appear under ours. With
/// `checks` (one per run, --cross-check), every figure that moved more than
/// the cross-check's tolerance between integrators is marked `*`, with a
/// footnote.
void print_table(std::ostream& out, const scenario::Scenario& s, const std::vector<study::ControllerRun>& runs,
                 const std::vector<study::CrossCheck>* checks = nullptr);

/// The cross-check block: per controller, both schemes and outcomes, the
/// largest relative change of every metric (%), flagged above the tolerance.
void print_cross_check(std::ostream& out, const std::vector<study::ControllerRun>& runs,
                       const std::vector<study::CrossCheck>& checks);

/// The true constraint's verdict: "kept", "kept to 10.7 s" (a run that
/// ended early is credited with the horizon it ran), "violated at 0.27 s
/// (j2)", "not run".
std::string constraint_text(const sim::RunResult& r);

/// The run's end: "completed", "law_domain_exit at 10.7 s".
std::string end_text(const sim::RunEnd& end);

}  // namespace elbench::io
