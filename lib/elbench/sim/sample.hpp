// One point of the log grid, and who receives it.
#pragma once

#include <string>

#include "elbench/model/joint_types.hpp"
#include "elbench/sim/run_result.hpp"

namespace elbench::sim {

/// The closed loop at a log time t = k / log_rate; vectors of dim n (z: its own).
struct Sample {
  Sample(int n, int nz) : q(n), qd(n), q_ref(n), qd_ref(n), b(n), tau(Vector::Zero(n)), z(nz) {}
  double t = 0.0;      ///< s
  Vector q, qd;        ///< the arm's true state (rad, rad/s), not what its sensors report
  Vector q_ref, qd_ref;  ///< desired trajectory (rad, rad/s)
  Vector b;            ///< error bound b(t) (rad)
  Vector tau;          ///< torque actually applied (N·m)
  Vector z;            ///< adaptive estimates
  double relaxation = 0.0;  ///< the largest slack the law used for this torque (its relaxation_unit()); 0: none
};

/// Thrown by an observer's on_sample when the run's use is decided at that
/// sample (a design's stop rule: a torque budget broken, a race lost): the
/// run ends there with `reason` (a stopped_* one) and `detail`, its
/// verdicts as checked so far (to the end of the step holding t). Thrown from the schemes' own loop, never
/// from CVODE's callbacks, it unwinds C++ frames only.
struct StopRun {
  EndReason reason;
  double t;  ///< s: the sample's time
  std::string detail;
};

/// Receives every log sample in time order (metrics, traces). Implementations
/// keep what they need; the simulator keeps nothing.
class SampleObserver {
 public:
  virtual ~SampleObserver() = default;
  virtual void on_sample(const Sample& s) = 0;
};

}  // namespace elbench::sim
