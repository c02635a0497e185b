// The terminal report of an ensemble (elbench run --repeat R): the shares
// of the two verdicts and the RMS errors with their intervals, then every
// law against the reference, replica by replica.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "elbench/study/ensemble.hpp"
#include "elbench/study/ensemble_summary.hpp"

namespace elbench::io {

/// Prints the ensemble block; `joints` names the columns (θ1..θn when empty).
void print_ensemble(std::ostream& out, const study::EnsembleSummary& e, const study::RepeatOptions& repeat,
                    const std::vector<std::string>& joints);

}  // namespace elbench::io
