// A scenario as plain, validated structs in SI units (radians inside), its
// plant and controllers built once.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "elbench/control/controller.hpp"
#include "elbench/metrics/burst_counter.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/sim/problem.hpp"
#include "elbench/sim/simulation_options.hpp"

namespace elbench::scenario {

/// One controller entry: unique name, registry type, and the law built
/// from its validated gains (shared by every run: evaluation is pure).
struct ControllerSpec {
  std::string name;
  std::string type;
  std::shared_ptr<const control::Controller> law;
  std::string model_payload;  ///< what its model knows: "none", "true", "nominal" ("" model-free)
  std::string integrator;     ///< its own integration scheme; "": the scenario's simulation.integrator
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
  std::shared_ptr<const model::Plant> plant;  ///< the simulated plant
  std::string plant_file;                     ///< the plant's description file (a URDF), resolved; "" for a closed form
  std::string plant_label;                    ///< e.g. "two_link, variant consistent", for reports
  sim::Problem problem;  ///< initial state, reference, bound, payloads, disturbance, torque limit
  sim::SimulationOptions simulation;
  double window_start = 20.0;  ///< metrics window [start, end] (s)
  double window_end = 150.0;
  metrics::BurstRule bursts;  ///< what counts as a torque burst
  std::vector<ControllerSpec> controllers;  ///< run in this order
  std::optional<Published> published;

  /// Joint count n of the plant (every per-joint vector has it).
  int dofs() const { return plant->dofs(); }
};

}  // namespace elbench::scenario
