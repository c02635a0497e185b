// The terminal report: the paper's Table 1 layout, then bound use, torque
// figures and cost per controller.
#pragma once

#include <ostream>
#include <vector>

#include "elbench/scenario/scenario.hpp"
#include "elbench/study/cross_check.hpp"
#include "elbench/study/run_study.hpp"

namespace elbench::io {

/// Prints the report; a scenario's `published` rows appear under ours.
void print_table(std::ostream& out, const scenario::Scenario& s, const std::vector<study::ControllerRun>& runs);

/// The cross-check block: per controller, both schemes and outcomes, the
/// largest relative change of every metric (%), flagged above the tolerance.
void print_cross_check(std::ostream& out, const std::vector<study::ControllerRun>& runs,
                       const std::vector<study::CrossCheck>& checks);

/// "ok", "violated at 0.0043 s", "diverged at 12.5 s".
std::string outcome_text(const sim::RunResult& r);

}  // namespace elbench::io
