// Reads a scenario file into validated structs.
#pragma once

#include <string>
#include <vector>

#include "elbench/scenario/scenario.hpp"

namespace elbench::scenario {

/// Parses `file` (YAML), applies `overrides` ("key.path=value"), converts
/// degrees to radians once, and validates every value (controllers are built
/// once to check their gains). Throws ScenarioError with FILE:LINE:COL, the
/// key path and the rule; nothing else escapes for bad input.
Scenario load_scenario(const std::string& file, const std::vector<std::string>& overrides = {});

/// The bytes of a scenario file (throws ScenarioError when unreadable).
std::string read_scenario_file(const std::string& file);

/// Why `integrator` cannot run `s` (actuation.time_constant shorter than
/// rk4's fixed step, which it cannot integrate stably), or "" when it can.
std::string rk4_lag_problem(const Scenario& s, const std::string& integrator);

/// The same from text already in memory; `file` names it in messages.
Scenario parse_scenario(const std::string& text, const std::string& file, const std::vector<std::string>& overrides = {});

/// The scenario's tree after its overrides, as one line of flow YAML: what
/// a result depends on, however the file and the --set wrote it (comments,
/// layout, `--set a=1 --set a=2` against `--set a=2`). ScenarioError as parse_scenario.
std::string effective_text(const std::string& text, const std::string& file, const std::vector<std::string>& overrides);

}  // namespace elbench::scenario
