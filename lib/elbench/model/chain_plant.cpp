#include "elbench/model/chain_plant.hpp"

#include <Eigen/Cholesky>

#include "elbench/model/parameter_error.hpp"
#include "elbench/model/regressor.hpp"
#include "elbench/model/tip_kinematics.hpp"

namespace elbench::model {
namespace {

/// A joint-space vector on the stack, for the friction torque.
using StackVector = LocalVec<Eigen::Dynamic>;

}  // namespace

/// The chain's end, with its own copy of the compiled chain (a plant is constant).
class ChainTip final : public TipKinematics {
 public:
  explicit ChainTip(ChainDynamics dynamics) : dynamics_(std::move(dynamics)) {}
  Eigen::Vector3d position(ConstVecRef q) const override { return dynamics_.tip_position(q); }
  void jacobian(ConstVecRef q, MatRef j) const override { dynamics_.tip_jacobian(q, j); }
  Eigen::Vector3d bias_acceleration(ConstVecRef q, ConstVecRef qd) const override {
    return dynamics_.tip_bias_acceleration(q, qd);
  }
  std::vector<Eigen::Vector3d> skeleton(ConstVecRef q) const override { return dynamics_.skeleton(q); }

 private:
  ChainDynamics dynamics_;
};

/// The plant's regressor, with its own copy of the compiled chain: the
/// chain's inertial regressor, then armature and viscous columns.
class ChainRegressor final : public Regressor {
 public:
  ChainRegressor(ChainDynamics dynamics, std::vector<std::string> joints, Vector armature, Vector viscous)
      : dynamics_(std::move(dynamics)), joints_(std::move(joints)), armature_(std::move(armature)),
        viscous_(std::move(viscous)) {}
  int parameters() const override { return 12 * dofs(); }
  std::vector<std::string> parameter_names() const override {
    std::vector<std::string> names;
    for (const auto& j : joints_) {
      for (const char* p : {"m", "hx", "hy", "hz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"}) names.push_back(j + "." + p);
    }
    for (const auto& j : joints_) names.push_back(j + ".armature");
    for (const auto& j : joints_) names.push_back(j + ".viscous");
    return names;
  }
  Vector parameters_at(double payload) const override {
    Vector theta(parameters());
    theta << dynamics_.inertial_parameters(payload), armature_, viscous_;
    return theta;
  }
  void regressor(ConstVecRef q, ConstVecRef qd, ConstVecRef v, ConstVecRef a, MatRef y) const override {
    const int n = dofs();
    dynamics_.inertial_regressor(q, qd, v, a, y.leftCols(10 * n));
    y.rightCols(2 * n).setZero();
    for (int i = 0; i < n; ++i) {
      y(i, 10 * n + i) = a[i];
      y(i, 11 * n + i) = v[i];
    }
  }

 private:
  int dofs() const { return static_cast<int>(joints_.size()); }
  ChainDynamics dynamics_;
  std::vector<std::string> joints_;
  Vector armature_, viscous_;
};

const Regressor* ChainPlant::regressor() const { return regressor_.get(); }
const TipKinematics* ChainPlant::tip() const { return tip_.get(); }

ChainPlant::ChainPlant(std::string type, const ChainDescription& chain, ChainJoints joints, const ChainPlantOptions& o)
    : Plant(joints.names),
      type_(std::move(type)),
      joints_(std::move(joints)),
      dynamics_(chain, o.gravity),
      friction_(o.viscous_friction),
      coulomb_(o.coulomb),
      armature_(o.armature.size() ? o.armature : Vector::Zero(dofs())),
      home_(o.home.size() ? std::optional<Vector>(o.home) : std::nullopt) {
  if (friction_.size() != dofs()) {
    throw ParameterError("viscous_friction", "needs " + std::to_string(dofs()) + " values, one per joint");
  }
  if (armature_.size() != dofs()) throw ParameterError("armature", "needs " + std::to_string(dofs()) + " values, one per joint");
  check_joints(coulomb_, dofs());
  if (home_ && home_->size() != dofs()) throw ParameterError("home", "needs " + std::to_string(dofs()) + " values, one per joint");
  // A joint that moves no mass (massless links beyond it, no armature)
  // makes M singular: refused here rather than solved into garbage.
  Matrix m(dofs(), dofs());
  for (const double angle : {0.0, 0.7, -1.9}) {
    const Vector q = Vector::Constant(dofs(), angle);
    mass_matrix(q, 0.0, m);
    const Eigen::LLT<Matrix> llt(m);
    if (llt.info() != Eigen::Success || !(llt.matrixLLT().diagonal().minCoeff() > 0.0)) {
      throw ParameterError("file", "M(q) is not positive definite at q = " + describe(angle) +
                                       " rad on every joint: some joint moves no mass (give the links beyond it "
                                       "their inertia, or the joint an armature)");
    }
  }
  regressor_ = std::make_shared<const ChainRegressor>(dynamics_, joint_names(), armature_, friction_);
  tip_ = std::make_shared<const ChainTip>(dynamics_);
}

void ChainPlant::mass_matrix(ConstVecRef q, double payload, MatRef m) const {
  dynamics_.mass_matrix(q, payload, m);
  m.diagonal() += armature_;
}

void ChainPlant::coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const {
  dynamics_.coriolis_matrix(q, qd, payload, c);
}

void ChainPlant::gravity(ConstVecRef q, double payload, VecRef g) const { dynamics_.gravity(q, payload, g); }

double ChainPlant::potential_energy(ConstVecRef q, double payload) const {
  return dynamics_.potential_energy(q, payload);
}

void ChainPlant::forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const {
  StackVector f(dofs());
  friction(qd, f);
  dynamics_.forward_dynamics(q, qd, tau, payload, armature_, f, qdd);
}

void ChainPlant::inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const {
  dynamics_.inverse_dynamics(q, qd, qdd, payload, true, tau);
  StackVector f(dofs());
  friction(qd, f);
  tau += f + armature_.cwiseProduct(qdd);
}

}  // namespace elbench::model
