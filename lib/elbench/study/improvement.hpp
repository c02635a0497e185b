// The paper's "% improvement" row.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "elbench/study/run_study.hpp"

namespace elbench::study {

/// Per RMS column (e1, e2, ė1, ė2): 100 (1 − proposed / other), `other` the
/// smaller of ablf's and asmc's value among those that finished ok (by
/// controller type; the first of each type). Nullopt per column when the
/// proposed run or every comparison run is missing or failed.
std::array<std::optional<double>, 4> improvement_pct(const std::vector<ControllerRun>& runs);

/// The four RMS columns of a run, in degrees (and deg/s): e1, e2, ė1, ė2.
std::array<double, 4> rms_columns_deg(const ControllerRun& run);

}  // namespace elbench::study
