// What a model-based controller is told about the tip payload.
#pragma once

#include <vector>

#include "elbench/model/payload_schedule.hpp"

namespace elbench::control {

/// The payload a controller's own model assumes at time t: none (0 kg), a
/// fixed nominal mass, or the run's true schedule (an oracle). Scenarios say
/// which with a controller's `model_payload: none | true | KG`.
class PayloadKnowledge {
 public:
  enum class Kind { none, nominal, exact };
  /// A kind's name in scenarios and the JSON summary: "none", "nominal", "true".
  static const char* name(Kind k) { return k == Kind::none ? "none" : k == Kind::nominal ? "nominal" : "true"; }

  /// Knows nothing: its model carries no payload.
  static PayloadKnowledge none() { return PayloadKnowledge(Kind::none, {}, 0.0); }
  /// Assumes `kg` (≥ 0) throughout.
  static PayloadKnowledge nominal(double kg) { return PayloadKnowledge(Kind::nominal, {}, kg); }
  /// Knows the true schedule: the mass present at every instant.
  static PayloadKnowledge exact(std::vector<model::PayloadEvent> schedule) {
    return PayloadKnowledge(Kind::exact, std::move(schedule), 0.0);
  }

  /// The assumed tip mass (kg) at time t (s).
  double at(double t) const { return kind_ == Kind::exact ? model::payload_at(schedule_, t) : nominal_; }
  Kind kind() const { return kind_; }

 private:
  PayloadKnowledge(Kind kind, std::vector<model::PayloadEvent> s, double kg)
      : kind_(kind), schedule_(std::move(s)), nominal_(kg) {}

  Kind kind_;
  std::vector<model::PayloadEvent> schedule_;
  double nominal_;
};

}  // namespace elbench::control
