// The paper's "% improvement" row.
#pragma once

#include <optional>
#include <vector>

#include "elbench/study/run_study.hpp"

namespace elbench::study {

/// The RMS columns of a run in degrees (and deg/s): e_1..e_n, then ė_1..ė_n.
std::vector<double> rms_columns_deg(const ControllerRun& run);

/// Per RMS column: 100 (1 − proposed / other), `other` the smaller of
/// ablf's and asmc's value among those that finished ok (by controller
/// type; the first of each type). Nullopt per column when the proposed run
/// or every comparison run is missing or failed. 2n columns.
std::vector<std::optional<double>> improvement_pct(const std::vector<ControllerRun>& runs, int dofs);

}  // namespace elbench::study
