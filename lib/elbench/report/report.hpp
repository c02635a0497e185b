// `elbench report`: one self-contained HTML file from runs, sweeps and
// tunes (docs/report.md).
#pragma once

#include <string>
#include <vector>

namespace elbench::report {

/// The report of `inputs` (paths: a run's JSON or trace folder, a sweep
/// folder, a tune folder), in the order given, then its provenance; `title`
/// heads it ("" names it after the inputs' scenarios) and `command` is
/// recorded as what made it. Throws InputError for an input it cannot read.
std::string make_report(const std::vector<std::string>& inputs, const std::string& title, const std::string& command);

}  // namespace elbench::report
