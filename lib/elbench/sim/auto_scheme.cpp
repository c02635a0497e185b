#include "elbench/sim/auto_scheme.hpp"

#include "elbench/sim/cvode_bdf.hpp"
#include "elbench/sim/dopri5.hpp"

namespace elbench::sim {
namespace {

class AutoScheme final : public Scheme {
 public:
  explicit AutoScheme(const SimulationOptions& o)
      : opt_(o), explicit_(dopri5_until_stiff(o, StiffnessRule{}, stiff_)) {}

  std::optional<Stop> advance(OdeSystem& sys, double& t, OdeSystem::State& x, double t_end, StepSink& sink,
                              RunResult& counters) override {
    if (!stiff_) {
      auto stop = explicit_->advance(sys, t, x, t_end, sink, counters);
      if (stop || !stiff_) return stop;
      counters.stiff_at = t;
      implicit_ = cvode_bdf_type().make(opt_);  // starts from (t, x), as after an event
    }
    return implicit_->advance(sys, t, x, t_end, sink, counters);
  }

  void restart() override {
    explicit_->restart();
    if (implicit_) implicit_->restart();
  }

 private:
  SimulationOptions opt_;
  bool stiff_ = false;
  std::unique_ptr<Scheme> explicit_, implicit_;
};

}  // namespace

SchemeType auto_scheme_type() {
  return {"auto",
          "dopri5, and CVODE's BDF from where the loop turns stiff (over 2000 dopri5 steps per simulated "
          "second, three 0.05 s windows in a row); continuous control only",
          [](const SimulationOptions& o) -> std::unique_ptr<Scheme> {
            // Sampled control restarts the scheme at every tick, where BDF's
            // restart costs more than the held-torque plant's few explicit steps.
            if (o.control == ControlMode::sampled) return dopri5_type().make(o);
            return std::make_unique<AutoScheme>(o);
          },
          adaptive_settings};
}

}  // namespace elbench::sim
