// Torque bursts: short pulses of τ that jump the velocity error, counted
// while the run goes on a fixed window of log samples (no allocation after
// construction). The definition is docs/verdicts.md's; scripts/count-bursts
// applies it to a trace file.
#pragma once

#include <vector>

#include "elbench/base/units.hpp"
#include "elbench/model/joint_types.hpp"

namespace elbench::metrics {

/// What counts as a burst of joint i's torque. A log sample is flagged when
/// τ_i departs from its centred running median (±half_window) by more than
/// `threshold`, unless it lies within `payload_guard` after a payload attach
/// or detach (there the load itself steps). Flagged samples at most `gap`
/// apart form a group; a group is a burst when, from its first sample to one
/// past its last, some joint's velocity error changes between consecutive
/// samples faster than `min_velocity_step`.
struct BurstRule {
  double threshold = 5.0;                        ///< N·m
  double half_window = 0.025;                    ///< s
  double gap = 0.02;                             ///< s
  double payload_guard = 0.005;                  ///< s
  double min_velocity_step = 500.0 / kDegPerRad; ///< rad/s² (500 deg/s²: 0.5 deg/s per 1-ms sample)
};

/// Counts each joint's bursts whose flagged samples lie in [t0, t1], from
/// log samples sent in time order at `log_rate` (Hz).
class BurstCounter {
 public:
  /// `payload_changes`: attach and detach times (s).
  BurstCounter(int n, double log_rate, const BurstRule& rule, std::vector<double> payload_changes, double t0,
               double t1);
  /// One log sample: its time (s), applied torque (N·m) and velocity error (rad/s), each of dim n.
  void add(double t, ConstVecRef tau, ConstVecRef ed);
  /// Bursts per joint, taking the samples so far as the whole run.
  Vector counts() const;

 private:
  struct Group {
    bool open = false;
    double last_t = 0.0;       // s: the group's last flagged sample
    double jump = 0.0;         // rad/s²: its largest velocity-error step so far
    double since_last = 0.0;   // rad/s²: largest step after last flagged + 1
  };
  long slot(long k) const { return k % ring_; }
  void insert(int joint, double v);
  void erase(int joint, double v);
  double median(int joint) const;
  bool guarded(double t) const;
  /// Judges sample c, whose running median window is complete; `next`: whether c + 1 exists.
  void judge(long c, bool next);
  void close(int joint);

  int n_;
  long half_;  // samples each side of the median's centre
  long ring_;  // samples kept: the median's window and one more
  BurstRule rule_;
  std::vector<double> changes_;
  double t0_, t1_;
  long count_ = 0;  // samples received
  std::vector<double> t_, tau_, jump_;  // ring of times, torques (n per sample), velocity-error steps
  std::vector<double> last_ed_;
  std::vector<std::vector<double>> sorted_;  // per joint, the median window's torques, sorted
  std::vector<Group> groups_;
  Vector bursts_;
};

}  // namespace elbench::metrics
