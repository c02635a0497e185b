#include "elbench/model/urdf_plant.hpp"

#include <Eigen/Cholesky>
#include <iostream>
#include <limits>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <stdexcept>

#include "elbench/model/parameter_error.hpp"
#include "elbench/model/physical_range.hpp"

namespace elbench::model {
namespace {

KDL::Vector to_kdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

/// The index of `link`'s segment in the chain.
std::size_t segment_of(const KDL::Chain& chain, const std::string& link) {
  for (std::size_t i = 0; i < chain.segments.size(); ++i) {
    if (chain.segments[i].getName() == link) return i;
  }
  throw ParameterError("payload_link", "'" + link + "' is not a link of the chain below the base");
}

void check(int kdl_status, const char* what) {
  if (kdl_status < 0) throw std::logic_error(std::string("KDL ") + what + " failed with code " + std::to_string(kdl_status));
}

}  // namespace

/// KDL's solvers and their buffers, all sized once: an evaluation allocates
/// nothing. The set owns its copy of the chain: KDL's solvers keep a
/// reference to their chain, and a chain's joints cache their last pose in
/// mutable members, so two threads evaluating one chain race (measured: a
/// study's results changed with the thread count before the copies). The
/// payload is folded into the copy's segment inertia when it changes (at
/// events only), so every evaluation is one pass of each algorithm.
struct UrdfPlant::Solvers {
  Solvers(const UrdfPlant& p)
      : chain(p.chain_.chain),
        n(chain.getNrOfJoints()),
        payload_segment(p.payload_segment_),
        unloaded(chain.segments[payload_segment].getInertia()),
        unit(p.unit_payload_),
        mass(chain, to_kdl(p.gravity_)),
        with_gravity(chain, to_kdl(p.gravity_)),
        bias(chain, KDL::Vector::Zero()),
        position(chain),
        q(n), v(n), a(n), zero(n), out(n), h(n),
        f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero()), m(n, n), rhs(n), hv(n), he(n), hve(n), f(n), llt(n) {
    SetToZero(zero);
  }

  /// The chain carries `payload` kg at the payload point from now on.
  void carry(double payload) {
    if (payload == carried) return;
    chain.segments[payload_segment].setInertia(unloaded + payload * unit);
    carried = payload;
  }

  /// RNE at (q, vel, acc) into `result`.
  void rne(KDL::ChainIdSolver_RNE& solver, const KDL::JntArray& vel, const KDL::JntArray& acc, Vector& result) {
    check(solver.CartToJnt(q, vel, acc, f_ext, out), "inverse dynamics");
    result = out.data;
  }

  KDL::Chain chain;  ///< referenced by the solvers below: declared first
  unsigned n;
  std::size_t payload_segment;
  KDL::RigidBodyInertia unloaded, unit;
  double carried = 0.0;
  KDL::ChainDynParam mass;
  KDL::ChainIdSolver_RNE with_gravity;  ///< M q̈ + C q̇ + G
  KDL::ChainIdSolver_RNE bias;          ///< C(q, v) v
  KDL::ChainFkSolverPos_recursive position;
  KDL::JntArray q, v, a, zero, out;
  KDL::JntSpaceInertiaMatrix h;
  KDL::Wrenches f_ext;
  Matrix m;
  Vector rhs, hv, he, hve, f;
  Eigen::LLT<Matrix> llt;
};

/// Borrows a solver set for one evaluation and returns it to the pool.
class UrdfPlant::Lease {
 public:
  /// A set carrying `payload` kg.
  Lease(const UrdfPlant& p, double payload) : plant_(p) {
    {
      const std::lock_guard<std::mutex> lock(p.pool_mutex_);
      if (!p.pool_.empty()) {
        solvers_ = std::move(p.pool_.back());
        p.pool_.pop_back();
      }
    }
    if (!solvers_) solvers_ = std::make_unique<Solvers>(p);
    solvers_->carry(payload);
  }
  ~Lease() {
    const std::lock_guard<std::mutex> lock(plant_.pool_mutex_);
    plant_.pool_.push_back(std::move(solvers_));
  }
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;
  Solvers* operator->() const { return solvers_.get(); }

 private:
  const UrdfPlant& plant_;
  std::unique_ptr<Solvers> solvers_;
};

UrdfPlant::UrdfPlant(UrdfChain chain, const UrdfPlantOptions& o)
    : Plant(chain.joint_names),
      chain_(std::move(chain)),
      payload_segment_(segment_of(chain_.chain, o.payload_link)),
      unit_payload_(1.0, to_kdl(o.payload_offset),
                    KDL::RotationalInertia(o.payload_gyration.x() * o.payload_gyration.x(),
                                           o.payload_gyration.y() * o.payload_gyration.y(),
                                           o.payload_gyration.z() * o.payload_gyration.z())),
      gravity_(o.gravity),
      friction_(o.viscous_friction.size() ? o.viscous_friction : chain_.damping),
      coulomb_(o.coulomb),
      armature_(o.armature.size() ? o.armature : Vector::Zero(dofs())) {
  if (friction_.size() != dofs()) {
    throw ParameterError("viscous_friction", "needs " + std::to_string(dofs()) + " values, one per joint");
  }
  if (armature_.size() != dofs()) throw ParameterError("armature", "needs " + std::to_string(dofs()) + " values, one per joint");
  check_joints(coulomb_, dofs());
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
}

UrdfPlant::~UrdfPlant() = default;

void UrdfPlant::mass_matrix(ConstVecRef q, double payload, MatRef m) const {
  const Lease s(*this, payload);
  s->q.data = q;
  check(s->mass.JntToMass(s->q, s->h), "mass matrix");
  m = s->h.data;
  m.diagonal() += armature_;
}

void UrdfPlant::coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const {
  const Lease s(*this, payload);
  s->q.data = q;
  s->v.data = qd;
  s->rne(s->bias, s->v, s->zero, s->hv);  // h(v)
  for (int j = 0; j < dofs(); ++j) {
    s->a.data.setZero();  // a holds e_j here, then v + e_j
    s->a.data[j] = 1.0;
    s->rne(s->bias, s->a, s->zero, s->he);
    s->a.data += qd;
    s->rne(s->bias, s->a, s->zero, s->hve);
    c.col(j) = 0.5 * (s->hve - s->hv - s->he);
  }
}

void UrdfPlant::gravity(ConstVecRef q, double payload, VecRef g) const {
  const Lease s(*this, payload);
  s->q.data = q;
  s->rne(s->with_gravity, s->zero, s->zero, s->rhs);
  g = s->rhs;
}

double UrdfPlant::potential_energy(ConstVecRef q, double payload) const {
  const Lease s(*this, payload);
  s->q.data = q;
  double v = 0.0;
  for (unsigned i = 0; i < s->chain.getNrOfSegments(); ++i) {
    const KDL::RigidBodyInertia& inertia = s->chain.getSegment(i).getInertia();
    if (inertia.getMass() == 0.0) continue;
    KDL::Frame frame;  // the segment's own frame, in which KDL keeps its inertia
    check(s->position.JntToCart(s->q, frame, static_cast<int>(i) + 1), "forward kinematics");
    v -= inertia.getMass() * dot(to_kdl(gravity_), frame * inertia.getCOG());
  }
  return v;
}

void UrdfPlant::forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload, VecRef qdd) const {
  const Lease s(*this, payload);
  s->q.data = q;
  s->v.data = qd;
  s->rne(s->with_gravity, s->v, s->zero, s->hv);  // C q̇ + G
  check(s->mass.JntToMass(s->q, s->h), "mass matrix");
  s->h.data.diagonal() += armature_;
  friction(qd, s->f);
  s->rhs = tau - s->hv - s->f;
  s->llt.compute(s->h.data);
  if (s->llt.info() != Eigen::Success) {  // M singular here: the run diverges, not a wrong answer
    qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  s->llt.solveInPlace(s->rhs);
  qdd = s->rhs;
}

void UrdfPlant::inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, VecRef tau) const {
  const Lease s(*this, payload);
  s->q.data = q;
  s->v.data = qd;
  s->a.data = qdd;
  s->rne(s->with_gravity, s->v, s->a, s->rhs);
  friction(qd, s->f);
  tau = s->rhs + s->f + armature_.cwiseProduct(qdd);
}

PlantType urdf_plant_type() {
  return {"urdf", "a serial arm from a URDF file (Orocos KDL): file, base, tip, payload_link, payload_offset, payload_gyration, gravity",
          [](ParameterReader& r) -> std::shared_ptr<const Plant> {
            UrdfChainRequest request;
            request.file = r.text("file", "");
            if (request.file.empty()) throw ParameterError("file", "a urdf plant needs the URDF file's path");
            request.base = r.text("base", "");
            request.tip = r.text("tip", "");
            if (request.tip.empty()) throw ParameterError("tip", "a urdf plant needs the tip link's name");
            request.allow_inconsistent_inertia =
                r.choice("allow_inconsistent_inertia", "false", {"false", "true"}, "value") == "true";
            UrdfChain chain = read_urdf_chain(request);
            for (const auto& w : chain.warnings) std::cerr << "warning: " << request.file << ": " << w << "\n";
            UrdfPlantOptions o;
            o.payload_link = r.text("payload_link", request.tip);
            const auto offset = r.list("payload_offset", {0.0, 0.0, 0.0}, Rule::finite);
            o.payload_offset = Eigen::Vector3d(offset[0], offset[1], offset[2]);
            const auto k = r.list("payload_gyration", {0.0, 0.0, 0.0}, Rule::nonnegative);
            for (int a = 0; a < 3; ++a) require_physical(k[a], "payload_gyration." + std::to_string(a), kGyrationRadius);
            o.payload_gyration = Eigen::Vector3d(k[0], k[1], k[2]);
            // Principal moments k_x², k_y², k_z² (per kg): a body has them
            // only if each is at most the sum of the other two.
            const Eigen::Vector3d moments = o.payload_gyration.cwiseProduct(o.payload_gyration);
            if (2 * moments.maxCoeff() > moments.sum() * (1 + 1e-12)) {
              throw ParameterError("payload_gyration",
                                   "no body has these radii: the largest squared radius must be at most the sum of the "
                                   "other two (the triangle inequality of its principal moments), got " +
                                       describe(k[0]) + ", " + describe(k[1]) + ", " + describe(k[2]) + " m");
            }
            const auto g = r.list("gravity", {0.0, 0.0, -9.81}, Rule::finite);
            o.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
            require_physical(o.gravity.norm(), "gravity", kGravity);
            const int n = static_cast<int>(chain.joint_names.size());
            o.viscous_friction = r.has("viscous_friction") ? r.per_joint("viscous_friction", n, 0.0, Rule::nonnegative)
                                                           : chain.damping;
            o.armature = r.per_joint("armature", n, 0.0, Rule::nonnegative);
            o.coulomb = read_coulomb_friction(r, n);
            for (int i = 0; i < n; ++i) {
              const std::string idx = "." + std::to_string(i);
              if (r.has("viscous_friction")) {
                require_physical(o.viscous_friction[i], "viscous_friction" + idx, kViscousFriction);
              } else if (!(o.viscous_friction[i] <= kViscousFriction.high)) {  // the file's <dynamics damping>
                throw ParameterError("file", "joint '" + chain.joint_names[static_cast<std::size_t>(i)] + "': damping " +
                                                 describe(o.viscous_friction[i]) + " N·m·s/rad is more than " +
                                                 describe(kViscousFriction.high) + " (" + kViscousFriction.why +
                                                 "); plant.viscous_friction overrides it");
              }
              require_physical(o.armature[i], "armature" + idx, kArmature);
            }
            return std::make_shared<UrdfPlant>(std::move(chain), o);
          }};
}

}  // namespace elbench::model
