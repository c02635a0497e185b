// How a scenario is integrated (shared/spec/scenario.md, "Simulation modes").
#pragma once

namespace elbench::sim {

enum class Integrator {
  dopri5,   ///< Dormand–Prince 5(4), error control, dense output (default)
  rk4,      ///< classical Runge–Kutta, fixed step dt
  sampled,  ///< digital controller at control_rate, zero-order hold, plant by RK4 at dt
};

struct SimulationOptions {
  double duration = 150.0;  ///< s
  Integrator integrator = Integrator::dopri5;
  double rtol = 1e-7;        ///< dopri5 relative tolerance
  double atol = 1e-9;        ///< dopri5 absolute tolerance
  double max_step = 0.01;    ///< dopri5 largest step (s)
  double first_step = 1e-4;  ///< dopri5 first trial step (s)
  double min_step = 1e-12;   ///< dopri5: a failing step shorter than this ends the run (s)
  double dt = 1e-4;          ///< rk4 / sampled plant step (s)
  double control_rate = 1000.0;  ///< sampled: controller rate (Hz)
  double log_rate = 1000.0;      ///< metrics and trace sampling rate (Hz)
};

}  // namespace elbench::sim
