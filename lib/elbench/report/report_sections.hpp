// The sections of elbench's HTML report, one per input kind, and the
// provenance that closes it. Each returns HTML (headings from <h2> down),
// written by the one writer (html.hpp): every value from an input is escaped.
#pragma once

#include <string>
#include <vector>

#include "elbench/report/html.hpp"
#include "elbench/report/report_inputs.hpp"

namespace elbench::report {

/// A run: its verdicts, its metrics one row per controller and joint (the
/// published figures beside ours where the scenario carries them), and
/// from its traces the errors against their bounds, the torques and the
/// adaptive estimates. Trace files read are added to `files`.
Markup run_section(const Input& input, std::vector<ReadFile>& files);

/// A sweep: its groups' outcome shares and error statistics with their
/// intervals, and the errors against the grid (or against the first draw).
Markup sweep_section(const Input& input, std::vector<ReadFile>& files);

/// A tune: default against tuned gains on the test draws, and each law's
/// best objective against evaluations.
Markup tune_section(const Input& input, std::vector<ReadFile>& files);

/// A suite: the ranking across its scenarios by its metric (mean rank with
/// its interval, the performance profile), every score, the win matrix,
/// and the mean ranks by each metric.
Markup suite_section(const Input& input);

/// Who made what: this report's command, elbench's version and commit, the
/// date and machine, each input's own provenance and scenario text, and
/// every file read with its size and SHA-256.
Markup provenance_section(const std::vector<Input>& inputs, const std::vector<ReadFile>& files,
                               const std::string& command);

}  // namespace elbench::report
