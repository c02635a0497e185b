// A tune under tune.conditions also scores each law's tuned gains on the
// test draws as the scenario is written: whether gains tuned under one
// setting (sampled control, sensors, actuators) hold in the other.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "elbench/tune/tune_output.hpp"

namespace elbench::tune {

/// After the table, where the tune had conditions: per law the test
/// objective of its tuned gains under the conditions and as written.
void print_transfer_section(std::ostream& out, const TuneInfo& info, const std::vector<LawTuning>& tunings);

/// A law's transfer for summary.json: the objective and the test figures
/// as written; null without conditions.
nlohmann::json transfer_json(const LawTuning& t, const std::string& objective);

}  // namespace elbench::tune
