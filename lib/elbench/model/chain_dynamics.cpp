#include "elbench/model/chain_dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace elbench::model {
namespace {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
constexpr int kMax = ChainDynamics::kMaxJoints;
/// n×n and n on the stack: an evaluation never allocates.
using StackMatrix = LocalMat<Eigen::Dynamic>;
using StackVector = LocalVec<Eigen::Dynamic>;

V3 v3(const KDL::Vector& v) { return V3(v.x(), v.y(), v.z()); }

M3 m3(const KDL::Rotation& r) {
  M3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
  }
  return m;
}

SpatialInertia from_kdl(const KDL::RigidBodyInertia& i) {
  SpatialInertia s;
  s.mass = i.getMass();
  s.first_moment = s.mass * v3(i.getCOG());
  const KDL::RotationalInertia r = i.getRotationalInertia();  // about the frame's origin
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) s.rotational(a, b) = r.data[3 * a + b];
  }
  return s;
}

void add(SpatialInertia& to, const SpatialInertia& i, double scale = 1.0) {
  to.mass += scale * i.mass;
  to.first_moment += scale * i.first_moment;
  to.rotational += scale * i.rotational;
}

/// A child's inertia in its parent's frame, the child's frame at rotation R
/// and origin p there: Ī' = R Ī Rᵀ − [h']×[p]× − [p]×[h']× − m [p]×[p]×
/// with h' = R h (the parallel-axis theorem for a reference point moved by
/// −p), written with [a]×[b]× = b aᵀ − (a·b) 1 as rank-one terms:
/// Ī' = R Ī Rᵀ + (2 h'·p + m p·p) 1 − p h'ᵀ − h' pᵀ − m p pᵀ.
SpatialInertia in_parent(const SpatialInertia& i, const M3& r, const V3& p) {
  SpatialInertia out;
  out.mass = i.mass;
  const V3 h = r * i.first_moment;
  out.first_moment = h + i.mass * p;
  out.rotational.noalias() = r * i.rotational * r.transpose();
  out.rotational.diagonal().array() += 2.0 * h.dot(p) + i.mass * p.squaredNorm();
  out.rotational.noalias() -= p * h.transpose() + h * p.transpose() + i.mass * p * p.transpose();
  return out;
}

}  // namespace

/// Each body's pose in its parent's frame at the evaluated q.
struct ChainDynamics::Poses {
  std::array<M3, kMax> rotation;
  std::array<V3, kMax> translation;
};

ChainDynamics::ChainDynamics(const KDL::Chain& chain, std::size_t payload_segment,
                             const KDL::RigidBodyInertia& unit_payload, const Eigen::Vector3d& gravity)
    : gravity_(gravity) {
  if (chain.getNrOfJoints() > static_cast<unsigned>(kMax)) {
    throw std::invalid_argument("the chain has " + std::to_string(chain.getNrOfJoints()) + " joints; at most " +
                                std::to_string(kMax) + " are supported");
  }
  // `fixed`: the pose of the segment tip just read in the frame of the body
  // it is rigidly attached to (or of the base, before the first joint).
  KDL::Frame fixed = KDL::Frame::Identity();
  for (std::size_t k = 0; k < chain.getNrOfSegments(); ++k) {
    const KDL::Segment& seg = chain.getSegment(static_cast<unsigned>(k));
    const KDL::Joint::JointType type = seg.getJoint().getType();
    if (type == KDL::Joint::Fixed) {
      fixed = fixed * seg.pose(0.0);
      const SpatialInertia i = from_kdl(fixed * seg.getInertia());
      if (bodies_.empty()) {
        base_potential_ -= gravity_.dot(i.first_moment);  // m g·c, c in the base frame
      } else {
        add(bodies_.back().inertia, i);
      }
    } else {
      ChainBody b;
      const KDL::Frame at_zero = fixed * seg.pose(0.0);
      b.rotation0 = m3(at_zero.M);
      b.translation0 = v3(at_zero.p);
      // KDL's unit twist of the segment, moved to its tip and turned into its
      // tip's frame (as KDL's own RNEA does): the joint's motion there.
      const KDL::Twist s = seg.pose(0.0).M.Inverse(seg.twist(0.0, 1.0));
      b.angular = v3(s.rot);
      b.linear = v3(s.vel);
      b.prismatic = type == KDL::Joint::TransAxis || type == KDL::Joint::TransX || type == KDL::Joint::TransY ||
                    type == KDL::Joint::TransZ;
      const double length = b.prismatic ? b.linear.norm() : b.angular.norm();
      if (std::abs(length - 1.0) > 1e-12) {
        throw std::invalid_argument("joint '" + seg.getJoint().getName() + "' moves " + std::to_string(length) +
                                    " per unit of its coordinate, not 1 (a scaled joint)");
      }
      if (b.prismatic) {
        b.angular.setZero();
      } else {
        b.axis_point = b.angular.cross(b.linear);  // v = p × ω for the axis through p
      }
      b.inertia = from_kdl(seg.getInertia());
      bodies_.push_back(b);
      fixed = KDL::Frame::Identity();
    }
    if (k == payload_segment) {
      payload_body_ = static_cast<int>(bodies_.size()) - 1;
      unit_payload_ = from_kdl(fixed * unit_payload);
    }
  }
}

SpatialInertia ChainDynamics::inertia_of(int body, double payload) const {
  SpatialInertia i = bodies_[static_cast<std::size_t>(body)].inertia;
  if (body == payload_body_ && payload != 0.0) add(i, unit_payload_, payload);
  return i;
}

void ChainDynamics::poses(ConstVecRef q, Poses& x) const {
  for (int i = 0; i < dofs(); ++i) {
    const ChainBody& b = bodies_[static_cast<std::size_t>(i)];
    if (b.prismatic) {
      x.rotation[i] = b.rotation0;
      x.translation[i] = b.translation0 + b.rotation0 * (b.linear * q[i]);
    } else {
      // A rotation by q about the axis through axis_point, after the pose at 0.
      const M3 turn = Eigen::AngleAxisd(q[i], b.angular).toRotationMatrix();
      x.rotation[i] = b.rotation0 * turn;
      x.translation[i] = b.translation0 + b.rotation0 * (b.axis_point - turn * b.axis_point);
    }
  }
}

void ChainDynamics::rnea(const Poses& x, const double* qd, const double* qdd, double payload, bool with_gravity,
                         double* tau) const {
  const int n = dofs();
  // Per body, in its own frame: angular and linear velocity and (spatial)
  // acceleration, then the moment and force its parent exerts on it.
  std::array<V3, kMax> w, v, dw, dv, moment, force;
  V3 wp = V3::Zero(), vp = V3::Zero(), dwp = V3::Zero();
  V3 dvp = with_gravity ? V3(-gravity_) : V3::Zero();  // the base accelerating up against gravity
  for (int i = 0; i < n; ++i) {
    const ChainBody& b = bodies_[static_cast<std::size_t>(i)];
    const M3& r = x.rotation[i];
    const V3& p = x.translation[i];
    const double rate = qd ? qd[i] : 0.0, acc = qdd ? qdd[i] : 0.0;
    const V3 sw = b.angular * rate, sv = b.linear * rate;
    w[i] = r.transpose() * wp + sw;
    v[i] = r.transpose() * (vp + wp.cross(p)) + sv;
    dw[i] = r.transpose() * dwp + b.angular * acc + w[i].cross(sw);
    dv[i] = r.transpose() * (dvp + dwp.cross(p)) + b.linear * acc + w[i].cross(sv) + v[i].cross(sw);
    const SpatialInertia in = inertia_of(i, payload);
    const V3 lv = in.rotational * w[i] + in.first_moment.cross(v[i]);  // I v: angular, then linear
    const V3 pv = in.mass * v[i] - in.first_moment.cross(w[i]);
    moment[i] = in.rotational * dw[i] + in.first_moment.cross(dv[i]) + w[i].cross(lv) + v[i].cross(pv);
    force[i] = in.mass * dv[i] - in.first_moment.cross(dw[i]) + w[i].cross(pv);
    wp = w[i], vp = v[i], dwp = dw[i], dvp = dv[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    const ChainBody& b = bodies_[static_cast<std::size_t>(i)];
    tau[i] = b.angular.dot(moment[i]) + b.linear.dot(force[i]);
    if (i == 0) break;
    const V3 f = x.rotation[i] * force[i];
    force[i - 1] += f;
    moment[i - 1] += x.rotation[i] * moment[i] + x.translation[i].cross(f);
  }
}

void ChainDynamics::crba(const Poses& x, double payload, MatRef m) const {
  const int n = dofs();
  // Composite inertias, uninitialised storage (Eigen's fixed-size types are
  // not zeroed): zeroing kMax of them cost more than the algorithm at n = 2.
  std::array<double, kMax> mass;
  std::array<V3, kMax> first;
  std::array<M3, kMax> rotational;
  for (int i = 0; i < n; ++i) {
    const SpatialInertia own = inertia_of(i, payload);
    mass[i] = own.mass, first[i] = own.first_moment, rotational[i] = own.rotational;
  }
  for (int i = n - 1; i > 0; --i) {
    const SpatialInertia up = in_parent({mass[i], first[i], rotational[i]}, x.rotation[i], x.translation[i]);
    mass[i - 1] += up.mass, first[i - 1] += up.first_moment, rotational[i - 1] += up.rotational;
  }
  for (int i = 0; i < n; ++i) {
    const ChainBody& b = bodies_[static_cast<std::size_t>(i)];
    // F = I^c S: the force that moves body i's composite at unit rate.
    V3 fn = rotational[i] * b.angular + first[i].cross(b.linear);
    V3 ff = mass[i] * b.linear - first[i].cross(b.angular);
    m(i, i) = b.angular.dot(fn) + b.linear.dot(ff);
    for (int j = i; j > 0; --j) {
      ff = x.rotation[j] * ff;
      fn = x.rotation[j] * fn + x.translation[j].cross(ff);
      const ChainBody& a = bodies_[static_cast<std::size_t>(j - 1)];
      m(i, j - 1) = m(j - 1, i) = a.angular.dot(fn) + a.linear.dot(ff);
    }
  }
}

void ChainDynamics::mass_matrix(ConstVecRef q, double payload, MatRef m) const {
  Poses x;
  poses(q, x);
  crba(x, payload, m);
}

void ChainDynamics::inverse_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef qdd, double payload, bool with_gravity,
                                     VecRef tau) const {
  Poses x;
  poses(q, x);
  rnea(x, qd.data(), qdd.data(), payload, with_gravity, tau.data());
}

void ChainDynamics::coriolis_matrix(ConstVecRef q, ConstVecRef qd, double payload, MatRef c) const {
  const int n = dofs();
  Poses x;
  poses(q, x);
  std::array<double, kMax> hv{}, he{}, hve{}, rate{};
  rnea(x, qd.data(), nullptr, payload, false, hv.data());
  for (int j = 0; j < n; ++j) {
    std::fill(rate.begin(), rate.begin() + n, 0.0);
    rate[j] = 1.0;
    rnea(x, rate.data(), nullptr, payload, false, he.data());
    for (int i = 0; i < n; ++i) rate[i] += qd[i];
    rnea(x, rate.data(), nullptr, payload, false, hve.data());
    for (int i = 0; i < n; ++i) c(i, j) = 0.5 * (hve[i] - hv[i] - he[i]);
  }
}

void ChainDynamics::gravity(ConstVecRef q, double payload, VecRef g) const {
  Poses x;
  poses(q, x);
  rnea(x, nullptr, nullptr, payload, true, g.data());
}

double ChainDynamics::potential_energy(ConstVecRef q, double payload) const {
  Poses x;
  poses(q, x);
  M3 r = M3::Identity();  // body i's pose in the base frame
  V3 p = V3::Zero();
  double v = base_potential_;
  if (payload_body_ < 0) v -= payload * gravity_.dot(unit_payload_.first_moment);  // a payload fixed to the base
  for (int i = 0; i < dofs(); ++i) {
    p += r * x.translation[i];
    r = r * x.rotation[i];
    const SpatialInertia in = inertia_of(i, payload);
    v -= gravity_.dot(in.mass * p + r * in.first_moment);  // m g·c, c = p + R h/m
  }
  return v;
}

void ChainDynamics::forward_dynamics(ConstVecRef q, ConstVecRef qd, ConstVecRef tau, double payload,
                                     ConstVecRef armature, ConstVecRef f, VecRef qdd) const {
  const int n = dofs();
  Poses x;
  poses(q, x);
  StackVector rhs(n);
  rnea(x, qd.data(), nullptr, payload, true, rhs.data());  // C q̇ + G
  rhs = tau - rhs - f;
  StackMatrix m(n, n);
  crba(x, payload, m);
  m.diagonal() += armature;
  const Eigen::LLT<Eigen::Ref<StackMatrix>> llt(m);  // in place, in m (as Plant's default does): no second matrix
  if (llt.info() != Eigen::Success) {  // M singular here: the run diverges, not a wrong answer
    qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  qdd = llt.solve(rhs);
}

}  // namespace elbench::model
