// A test plugin: a PD law registered as "plugin_pd" through the one entry
// point (built twice: as itself, and claiming another elbench version), and
// "plugin_throws", a law whose evaluation throws once t passes 0.5 s.
#include <memory>
#include <stdexcept>

#include "elbench/control/controller_types.hpp"
#include "elbench/plugin.hpp"

namespace {

using namespace elbench;

/// τ = −Kp e − Kd ė.
class PluginPd final : public control::Controller {
 public:
  PluginPd(Vector kp, Vector kd) : kp_(std::move(kp)), kd_(std::move(kd)) {}
  std::string type() const override { return "plugin_pd"; }
  int dofs() const override { return static_cast<int>(kp_.size()); }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    return std::nullopt;
  }
  control::ControlStatus evaluate(const control::ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    for (int i = 0; i < dofs(); ++i) tau[i] = -kp_[i] * (in.q[i] - in.q_ref[i]) - kd_[i] * (in.qd[i] - in.qd_ref[i]);
    return control::ControlStatus::ok;
  }

 private:
  Vector kp_, kd_;
};

/// Throws from evaluate() past t = 0.5 s: what a buggy plugin law does.
class PluginThrows final : public control::Controller {
 public:
  explicit PluginThrows(int n) : n_(n) {}
  std::string type() const override { return "plugin_throws"; }
  int dofs() const override { return n_; }
  int adaptive_size() const override { return 0; }
  Vector z0() const override { return Vector(0); }
  std::optional<control::Infeasibility> check_initial(const control::ControlInput&) const override {
    return std::nullopt;
  }
  control::ControlStatus evaluate(const control::ControlInput& in, ConstVecRef, VecRef tau, VecRef) const override {
    if (in.t > 0.5) throw std::runtime_error("an index past its table");
    tau.setZero();
    return control::ControlStatus::ok;
  }

 private:
  int n_;
};

void register_plugin_pd() {
  control::controller_types().add(
      {"plugin_pd", "test plugin: PD", false, control::PayloadKnowledge::Kind::none,
       [](ParameterReader& g, const control::ControllerContext& ctx) -> std::unique_ptr<const control::Controller> {
         return std::make_unique<PluginPd>(g.per_joint("Kp", ctx.dofs, 100.0, Rule::positive),
                                           g.per_joint("Kd", ctx.dofs, 20.0, Rule::positive));
       }});
  control::controller_types().add(
      {"plugin_throws", "test plugin: throws past 0.5 s", false, control::PayloadKnowledge::Kind::none,
       [](ParameterReader&, const control::ControllerContext& ctx) -> std::unique_ptr<const control::Controller> {
         return std::make_unique<PluginThrows>(ctx.dofs);
       }});
}

}  // namespace

ELBENCH_PLUGIN(register_plugin_pd)
