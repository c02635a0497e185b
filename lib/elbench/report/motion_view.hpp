// The report's view of a run's motion and margins: each law's arm as a
// stick figure moving (SVG frames from the summary's `motion` block, one
// slider for every law), and a law × joint heatmap of the bound's margin.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "elbench/report/html.hpp"

namespace elbench::report {

/// The arm moving, one small drawing per law on its own axes (the same
/// scale for all), frames shown by the page's script; empty Markup when no
/// controller has a motion block. Throws InputError (naming `path`, the
/// controller and the rule) for a motion block elbench would not write.
Markup motion_section(const nlohmann::json& summary, const std::string& path);

/// 1 − max |e|/b per law and joint, coloured from red (at or past the
/// bound) to green (never near it); empty Markup without controllers.
Markup margin_heatmap(const nlohmann::json& summary);

}  // namespace elbench::report
