// The one interface every controller implements, and what it sees.
#pragma once

#include <Eigen/Core>
#include <string>

#include "elbench/control/error_bound.hpp"
#include "elbench/model/joint_types.hpp"

namespace elbench::control {

/// Largest adaptive state any controller keeps; fixed so the two-joint path
/// never allocates (the proposed law has five estimates K̂_0..K̂_4).
inline constexpr int kMaxAdaptiveStates = 8;

/// A controller's adaptive state z (e.g. K̂), integrated by the simulator.
using AdaptiveState = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxAdaptiveStates, 1>;

/// Desired trajectory at one instant: q_d, q̇_d, q̈_d (rad, rad/s, rad/s²).
template <int N>
struct ReferencePoint {
  Vec<N> q = Vec<N>::Zero();
  Vec<N> qd = Vec<N>::Zero();
  Vec<N> qdd = Vec<N>::Zero();
};

/// Everything a model-free controller may see at time t (s).
template <int N>
struct ControlInput {
  double t = 0.0;
  JointState<N> x;
  ReferencePoint<N> ref;
  BoundPoint<N> bound;
};

/// The law's outputs: applied torque τ (N·m, dim N) and ż (dim adaptive_size()).
template <int N>
struct ControlOutput {
  Vec<N> tau = Vec<N>::Zero();
  AdaptiveState z_rate;
};

/// Whether the law could be evaluated. Barrier laws are undefined once some
/// |e_i| ≥ b_i: that is reported, never turned into NaN or infinity.
enum class ControlStatus { ok, outside_domain };

/// A feedback law τ = κ(t, x, ref, b, z) with adaptive dynamics ż = f(...).
/// The adaptive state lives outside the controller, so evaluation is a pure
/// function, reruns are deterministic, and the simulator integrates z with
/// the plant's state (its accuracy is the integrator's).
template <int N>
class Controller {
 public:
  virtual ~Controller() = default;
  /// Factory type name, e.g. "proposed".
  virtual std::string type() const = 0;
  /// Dimension of z (0 for non-adaptive laws), at most kMaxAdaptiveStates.
  virtual int adaptive_size() const = 0;
  /// Initial adaptive state z(0).
  virtual AdaptiveState z0() const = 0;
  /// Whether the law has a domain (|e_i| < b_i) it can leave.
  virtual bool has_domain() const { return false; }
  /// Torque and adaptive rate at `in` with adaptive state `z`.
  virtual ControlStatus evaluate(const ControlInput<N>& in, const AdaptiveState& z,
                                 ControlOutput<N>& out) const = 0;
};

/// Boundary-layer unit vector unit_ϖ(s) = s / max(‖s‖, ϖ) (paper's Remark on
/// continuity, after Roy & Baldi 2020): s/‖s‖ outside the layer, linear inside.
template <int N>
Vec<N> unit_with_boundary_layer(const Vec<N>& s, double layer) {
  return s / std::max(s.norm(), layer);
}

/// Tracking errors e = q − q_d and ė = q̇ − q̇_d, never wrapped.
template <int N>
struct TrackingError {
  Vec<N> e;
  Vec<N> ed;
  explicit TrackingError(const ControlInput<N>& in) : e(in.x.q - in.ref.q), ed(in.x.qd - in.ref.qd) {}
};

/// True when every |e_i| < b_i, the barrier laws' domain.
template <int N>
bool inside_bound(const Vec<N>& e, const Vec<N>& b) {
  return (e.array().abs() < b.array()).all();
}

}  // namespace elbench::control
