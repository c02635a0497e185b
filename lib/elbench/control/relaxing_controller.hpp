// A law that relaxes its own constraints where they cannot all hold (the QP
// laws' slack): it writes evaluate_relaxed() once, and its evaluate() is
// that with the slack dropped.
#pragma once

#include <string>

#include "elbench/control/controller.hpp"

namespace elbench::control {

class RelaxingController : public Controller {
 public:
  ControlStatus evaluate(const ControlInput& in, ConstVecRef z, VecRef tau, VecRef z_rate) const final {
    double slack = 0.0;
    return evaluate_relaxed(in, z, tau, z_rate, slack);
  }
  ControlStatus evaluate_relaxed(const ControlInput& in, ConstVecRef z, VecRef tau, VecRef z_rate,
                                 double& slack) const override = 0;
  std::string relaxation_unit() const override = 0;
};

/// The torque box −τmax ≤ M̂ u + ĥ ≤ τmax as the 2n rows of C u ≥ d from
/// `row` on: M̂ u ≥ −τmax − ĥ, then −M̂ u ≥ −τmax + ĥ (a QP law's u = q̈).
template <class MassMatrix, class Bias, class Limit>
void set_torque_box_rows(const MassMatrix& m, const Bias& bias, const Limit& tau_max, Eigen::MatrixXd& c,
                         Eigen::VectorXd& d, Eigen::Index row) {
  const Eigen::Index n = m.rows();
  c.block(row, 0, n, n) = m;
  d.segment(row, n) = -tau_max - bias;
  c.block(row + n, 0, n, n) = -m;
  d.segment(row + n, n) = -tau_max + bias;
}

}  // namespace elbench::control
