#include "elbench/model/plant.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <string>

namespace elbench::model {
namespace {

/// M, C, G and F at (q, q̇): what the default dynamics combine, on the
/// stack (room for kMaxJoints): plants are shared by the runs of a study,
/// so the scratch cannot live in the plant, and a thread_local would be
/// hidden state of every thread that ever evaluated one.
struct Terms {
  LocalMat<Eigen::Dynamic> m, c;
  LocalVec<Eigen::Dynamic> g, f, rhs;

  Terms(const Plant& p, ConstVecRef q, ConstVecRef qd, double payload)
      : m(p.dofs(), p.dofs()), c(p.dofs(), p.dofs()), g(p.dofs()), f(p.dofs()), rhs(p.dofs()) {
    p.mass_matrix(q, payload, m);
    p.coriolis_matrix(q, qd, payload, c);
    p.gravity(q, payload, g);
    p.friction(qd, f);
  }
};

}  // namespace

Plant::Plant(std::vector<std::string> joint_names) : joint_names_(std::move(joint_names)) {
  if (joint_names_.size() > static_cast<std::size_t>(kMaxJoints)) {
    throw std::invalid_argument("a plant has at most " + std::to_string(kMaxJoints) + " joints, this one " +
                                std::to_string(joint_names_.size()));
  }
}

// One operation a line below: a product inside a longer expression would be
// evaluated into a temporary.

void Plant::forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const {
  Terms t(*this, q, qd, payload);
  t.rhs = tau - t.g - t.f;
  t.rhs.noalias() -= t.c * qd;
  Eigen::LLT<Eigen::Ref<LocalMat<Eigen::Dynamic>>> llt(t.m);  // in place, in t.m
  llt.solveInPlace(t.rhs);
  qdd = t.rhs;
}

void Plant::inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const {
  const Terms t(*this, q, qd, payload);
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
