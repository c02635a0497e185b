#include "elbench/model/plant.hpp"

#include <Eigen/Cholesky>

namespace elbench::model {
namespace {

/// M, C, G and F at (q, q̇): what the default dynamics combine.
struct Terms {
  Matrix m, c;
  Vector g, f;
  Terms(const Plant& p, ConstVecRef q, ConstVecRef qd, double payload)
      : m(p.dofs(), p.dofs()), c(p.dofs(), p.dofs()), g(p.dofs()), f(p.dofs()) {
    p.mass_matrix(q, payload, m);
    p.coriolis_matrix(q, qd, payload, c);
    p.gravity(q, payload, g);
    p.friction(qd, f);
  }
};

}  // namespace

void Plant::forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const {
  const Terms t(*this, q, qd, payload);
  qdd = t.m.llt().solve(tau - t.c * qd - t.g - t.f);
}

void Plant::inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const {
  const Terms t(*this, q, qd, payload);
  tau = t.m * qdd + t.c * qd + t.g + t.f;
}

double Plant::kinetic_energy(ConstVecRef q, ConstVecRef qd, double payload) const {
  Matrix m(dofs(), dofs());
  mass_matrix(q, payload, m);
  return 0.5 * qd.dot(m * qd);
}

}  // namespace elbench::model
