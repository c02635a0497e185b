// The one interface every controller implements, and what it sees.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string>

#include "elbench/model/joint_types.hpp"

namespace elbench::control {

/// Everything a model-free controller may see at time t (s): views into the
/// simulator's buffers, valid for one evaluation, each of dimension n.
struct ControlInput {
  double t;
  ConstVecRef q, qd;                   ///< measured state (rad, rad/s)
  ConstVecRef q_ref, qd_ref, qdd_ref;  ///< desired trajectory (rad, rad/s, rad/s²)
  ConstVecRef b, bd;                   ///< error bound b(t), ḃ(t) (rad, rad/s)
};

/// Whether the law could be evaluated. Barrier laws are undefined once some
/// |e_i| ≥ b_i: that is reported, never turned into NaN or infinity.
enum class ControlStatus { ok, outside_domain };

/// A feedback law τ = κ(t, x, ref, b, z) with adaptive dynamics ż = f(...).
/// The adaptive state lives outside the controller, so evaluation is a pure
/// function, reruns are deterministic, one controller object serves every
/// run at once (threads included), and the simulator integrates z with the
/// plant's state (its accuracy is the integrator's).
class Controller {
 public:
  virtual ~Controller() = default;
  /// Registry type name, e.g. "proposed".
  virtual std::string type() const = 0;
  /// Joint count n the law was built for.
  virtual int dofs() const = 0;
  /// Dimension of z (0 for non-adaptive laws).
  virtual int adaptive_size() const = 0;
  /// Initial adaptive state z(0).
  virtual Vector z0() const = 0;
  /// Torque τ (N·m, dim n) and adaptive rate ż (dim adaptive_size()) at
  /// `in` with adaptive state `z`. Does not allocate for small n.
  virtual ControlStatus evaluate(const ControlInput& in, ConstVecRef z, VecRef tau, VecRef z_rate) const = 0;
};

/// A view of `v` as a fixed-size vector when N is fixed: the fast path that
/// lets one law, written once, run unrolled for small n.
template <int N>
Eigen::Map<const Vec<N>> sized(const ConstVecRef& v) {
  return Eigen::Map<const Vec<N>>(v.data(), v.size());
}

/// A writable view of `v` as a fixed-size vector when N is fixed, so
/// stores into the law's outputs are unrolled too.
template <int N>
Eigen::Map<Vec<N>> sized(VecRef& v) {
  return Eigen::Map<Vec<N>>(v.data(), v.size());
}

/// Boundary-layer unit vector unit_ϖ(s) = s / max(‖s‖, ϖ) (paper's Remark on
/// continuity, after Roy & Baldi 2020): s/‖s‖ outside the layer, linear inside.
template <class Derived>
auto unit_with_boundary_layer(const Eigen::MatrixBase<Derived>& s, double layer) {
  return s / std::max(s.norm(), layer);
}

/// True when every |e_i| < b_i, the barrier laws' domain.
template <class E, class B>
bool inside_bound(const Eigen::MatrixBase<E>& e, const Eigen::MatrixBase<B>& b) {
  return (e.array().abs() < b.array()).all();
}

}  // namespace elbench::control
