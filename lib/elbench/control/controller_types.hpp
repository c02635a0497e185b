// The registry of controllers: a type name, what the law may know, and how
// to build it from its gains.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "elbench/base/registry.hpp"
#include "elbench/control/controller.hpp"
#include "elbench/control/error_bound.hpp"
#include "elbench/control/payload_knowledge.hpp"
#include "elbench/model/parameters.hpp"
#include "elbench/model/plant.hpp"

namespace elbench::control {

/// What a controller is given when it is built.
struct ControllerContext {
  int dofs = 0;                               ///< joint count n
  std::shared_ptr<const model::Plant> model;  ///< its own model; null for model-free types
  PayloadKnowledge payload = PayloadKnowledge::none();  ///< what that model assumes
  /// The actuators' limits (N·m per joint) for laws that plan within them:
  /// the scenario's plant.torque_limit, else the plant description's effort
  /// limits; none when neither is given.
  std::optional<Vector> torque_limit;
  /// The scenario's task-space box on the tip (constraint: {space: task}),
  /// for laws that keep it; none in a joint-space scenario.
  std::optional<ErrorBound> task_bound;
};

/// A gain `elbench tune` may change: its key (as in the scenario), the range
/// searched (in the gain's unit) and its scale. A per-joint gain is tuned as
/// one value that every joint takes, so a law's search stays 2–3 dimensional.
struct TunableGain {
  std::string key;
  double default_value = 0.0;  ///< the law's own default, where a search starts
  double low = 0.0, high = 0.0;
  bool log = true;         ///< searched on a log scale (a gain's size matters by ratio), else linear
  bool per_joint = false;  ///< a list of n values in the scenario, set alike
};

/// A registered kind of controller: `controllers: [{type: NAME, ...}]`.
struct ControllerType {
  std::string name;
  std::string summary;  ///< one line for --help, with the paper or equation it follows
  /// Model-based laws get a model and a `model_payload` key; model-free
  /// laws never see the plant.
  bool uses_model = false;
  /// Their knowledge when a scenario does not say (`model_payload`): none
  /// or exact (a nominal mass is the scenario's to give).
  PayloadKnowledge::Kind default_payload = PayloadKnowledge::Kind::none;
  /// Reads and validates the gains (throws ParameterError naming the key)
  /// and builds the law for ctx.dofs joints.
  std::function<std::unique_ptr<const Controller>(ParameterReader& gains, const ControllerContext& ctx)> make;
  /// The gains `elbench tune` searches, each range around the default the
  /// law's spec gives; empty: the law is run as given, untuned.
  std::vector<TunableGain> tunable = {};
};

/// Every known controller, in the order the paper's study runs them, then
/// whatever code outside the library adds.
Registry<ControllerType>& controller_types();

/// Throws std::invalid_argument naming `law` and the gain unless every
/// declaration is sound: a key, once; a finite range low < high, above 0
/// when log-scaled; the default inside it. The library's are tested; a
/// plugin's or a Python law's are checked when registered or tuned.
void check_tunable(const std::string& law, const std::vector<TunableGain>& gains);

/// Builds controller `type` from `gains` (defaults fill the rest). Throws
/// ParameterError: key "type" for an unknown type (listing the valid ones),
/// the gain's key for a bad or unknown gain.
std::shared_ptr<const Controller> make_controller(const std::string& type, const ParameterValues& gains,
                                                  const ControllerContext& ctx);

/// Law<N> with N fixed for the joint counts elbench unrolls (2 and 3),
/// Law<Eigen::Dynamic> for any other: the fast path stays inside the law.
/// Throws ParameterError ("type") past kMaxJoints joints.
template <template <int> class Law, class Gains>
std::unique_ptr<const Controller> make_sized(const Gains& gains, const ControllerContext& ctx) {
  if (ctx.dofs > kMaxJoints) {
    throw ParameterError("type", "a law runs on at most " + std::to_string(kMaxJoints) + " joints, this plant has " +
                                     std::to_string(ctx.dofs));
  }
  switch (ctx.dofs) {
    case 2: return std::make_unique<Law<2>>(gains, ctx);
    case 3: return std::make_unique<Law<3>>(gains, ctx);
    default: return std::make_unique<Law<Eigen::Dynamic>>(gains, ctx);
  }
}

}  // namespace elbench::control
