#include "elbench/model/plant.hpp"

#include <Eigen/Cholesky>

namespace elbench::model {

void Plant::forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const {
  const int n = dofs();
  Matrix m(n, n), c(n, n);
  Vector g(n), f(n);
  mass_matrix(q, payload, m);
  coriolis_matrix(q, qd, payload, c);
  gravity(q, payload, g);
  friction(qd, f);
  qdd = m.llt().solve(tau - c * qd - g - f);
}

void Plant::inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const {
  const int n = dofs();
  Matrix m(n, n), c(n, n);
  Vector g(n), f(n);
  mass_matrix(q, payload, m);
  coriolis_matrix(q, qd, payload, c);
  gravity(q, payload, g);
  friction(qd, f);
  tau = m * qdd + c * qd + g + f;
}

double Plant::kinetic_energy(ConstVecRef q, ConstVecRef qd, double payload) const {
  Matrix m(dofs(), dofs());
  mass_matrix(q, payload, m);
  return 0.5 * qd.dot(m * qd);
}

}  // namespace elbench::model
