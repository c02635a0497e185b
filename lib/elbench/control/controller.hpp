// The one interface every controller implements, and what it sees.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <optional>
#include <string>

#include "elbench/model/joint_types.hpp"

namespace elbench::control {

/// Everything a model-free controller may see at time t (s): views into the
/// simulator's buffers, valid for one evaluation, each of dimension n.
struct ControlInput {
  double t;
  ConstVecRef q, qd;                   ///< measured state (rad, rad/s)
  ConstVecRef q_ref, qd_ref, qdd_ref;  ///< desired trajectory (rad, rad/s, rad/s²)
  ConstVecRef b, bd, bdd;              ///< error bound b(t), ḃ(t), b̈(t) (rad, rad/s, rad/s²)
};

/// Whether the law could be evaluated, and if not, which of its constraints
/// the state has left. Barrier laws are undefined once some |e_i| ≥ b_i
/// (the position bound); some have a second funnel on a velocity. That is
/// reported, never turned into NaN or infinity. A law that solves an
/// optimisation each tick (cbf_qp, mpc) ends the same way when the solver
/// finds no answer (unsolved_qp): never a clipped guess.
enum class ControlStatus { ok, outside_position_bound, outside_velocity_funnel, outside_derivative_funnel, unsolved_qp };

/// The constraint a status names, as the table and the JSON say it:
/// "position bound", "velocity funnel", "derivative funnel", "QP's domain"
/// (the states where its QP is solved; "" for ok).
inline const char* constraint_name(ControlStatus s) {
  switch (s) {
    case ControlStatus::ok: return "";
    case ControlStatus::outside_position_bound: return "position bound";
    case ControlStatus::outside_velocity_funnel: return "velocity funnel";
    case ControlStatus::outside_derivative_funnel: return "derivative funnel";
    case ControlStatus::unsolved_qp: return "QP's domain";
  }
  return "?";
}

/// An initial state that breaks a law's precondition: the joint (0-based)
/// and the condition with its numbers, e.g. "|w(0)| = 58.9 rad/s ≥ psi0 =
/// 50 rad/s (derivative funnel)".
struct Infeasibility {
  int joint;
  std::string condition;
};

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
  /// The preconditions of the law's guarantee, checked once at t = 0 on
  /// the initial state: the first one broken, or none. A law without one
  /// (a global result, or no guarantee) says so in its override.
  virtual std::optional<Infeasibility> check_initial(const ControlInput& in0) const = 0;
  /// Torque τ (N·m, dim n) and adaptive rate ż (dim adaptive_size()) at
  /// `in` with adaptive state `z`. Does not allocate for small n.
  virtual ControlStatus evaluate(const ControlInput& in, ConstVecRef z, VecRef tau, VecRef z_rate) const = 0;
  /// A law that is digital by design (mpc) holds its torque over this
  /// period (s), also in a continuous scenario; 0 (the default): the
  /// scenario's control decides. A sampled scenario's own period wins.
  virtual double hold_period() const { return 0.0; }
  /// The unit of the slack a law may use where its constraints cannot all
  /// hold (a QP law's relaxation: "rad/s²" for cbf_qp), or "" for a law
  /// that never relaxes them.
  virtual std::string relaxation_unit() const { return ""; }
  /// evaluate(), and the largest slack it used there (0: none). The
  /// simulator asks at log samples and control ticks, never in a stage;
  /// the default evaluates and reports none.
  virtual ControlStatus evaluate_relaxed(const ControlInput& in, ConstVecRef z, VecRef tau, VecRef z_rate,
                                         double& slack) const {
    slack = 0.0;
    return evaluate(in, z, tau, z_rate);
  }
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
