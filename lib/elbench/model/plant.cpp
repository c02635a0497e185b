#include "elbench/model/plant.hpp"

#include <Eigen/Cholesky>

namespace elbench::model {
namespace {

/// M, C, G and F at (q, q̇): what the default dynamics combine. One per
/// thread, sized to the plant last evaluated: plants are shared by the runs
/// of a study, so the scratch cannot live in the plant, and once sized the
/// default dynamics allocate nothing. Not re-entrant: a plant's M, C, G or
/// F must not call the default dynamics.
struct Terms {
  Matrix m, c;
  Vector g, f, rhs;
  Eigen::LLT<Matrix> llt;

  void evaluate(const Plant& p, ConstVecRef q, ConstVecRef qd, double payload) {
    const int n = p.dofs();
    m.resize(n, n);
    c.resize(n, n);
    g.resize(n);
    f.resize(n);
    rhs.resize(n);
    p.mass_matrix(q, payload, m);
    p.coriolis_matrix(q, qd, payload, c);
    p.gravity(q, payload, g);
    p.friction(qd, f);
  }
};

Terms& scratch() {
  thread_local Terms terms;
  return terms;
}

}  // namespace

// One operation a line below: a product inside a longer expression would be
// evaluated into a temporary (an allocation at run-time size).

void Plant::forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const {
  Terms& t = scratch();
  t.evaluate(*this, q, qd, payload);
  t.rhs = tau - t.g - t.f;
  t.rhs.noalias() -= t.c * qd;
  t.llt.compute(t.m);
  t.llt.solveInPlace(t.rhs);
  qdd = t.rhs;
}

void Plant::inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const {
  Terms& t = scratch();
  t.evaluate(*this, q, qd, payload);
  tau = t.g + t.f;
  tau.noalias() += t.m * qdd;
  tau.noalias() += t.c * qd;
}

double Plant::kinetic_energy(ConstVecRef q, ConstVecRef qd, double payload) const {
  Matrix m(dofs(), dofs());
  mass_matrix(q, payload, m);
  return 0.5 * qd.dot(m * qd);
}

}  // namespace elbench::model
