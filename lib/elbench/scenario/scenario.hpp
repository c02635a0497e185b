// A scenario as plain, validated structs in SI units (radians inside).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "elbench/control/gains.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "elbench/sim/closed_loop.hpp"
#include "elbench/sim/simulation_options.hpp"

namespace elbench::scenario {

/// One controller entry: unique name, factory type and its gains.
struct ControllerSpec {
  std::string name;
  std::string type;
  control::GainValues gains;
};

/// A paper's own figures for one controller, keyed like the JSON metrics
/// (rms_e_deg, rms_ed_deg, peak_e_deg, peak_ed_deg), shown beside ours.
struct PublishedRow {
  std::string controller;
  std::map<std::string, std::vector<double>> metrics;
};

/// A published table to compare with (e.g. the seed paper's Table 1).
struct Published {
  std::string source;
  std::string note;
  std::vector<PublishedRow> rows;
  std::vector<double> improvement_pct;  ///< the paper's "% improvement" row, RMS columns
};

struct Scenario {
  std::string name;
  model::TwoLinkParameters plant;
  sim::Problem<2> problem;  ///< initial state, reference, bound, payloads, torque limit
  sim::SimulationOptions simulation;
  double window_start = 20.0;  ///< metrics window [start, end] (s)
  double window_end = 150.0;
  std::vector<ControllerSpec> controllers;  ///< run in this order
  std::optional<Published> published;
};

}  // namespace elbench::scenario
