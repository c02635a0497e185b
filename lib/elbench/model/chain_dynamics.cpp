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

void add(SpatialInertia& to, const SpatialInertia& i, double scale = 1.0) {
  to.mass += scale * i.mass;
  to.first_moment += scale * i.first_moment;
  to.rotational += scale * i.rotational;
}

/// A joint frame's axes in its body's frame: the third column is the joint's
/// unit axis. Where the axis is one of the frame's own, a cyclic turn of the
/// axes (x → (y, z, x), y → (z, x, y)), so the shipped arms' poses keep
/// their zeros; else any right-handed completion.
M3 joint_axes(const V3& axis) {
  if (axis == V3::UnitZ()) return M3::Identity();
  M3 a;
  a.col(2) = axis;
  if (axis == V3::UnitX()) a.col(0) = V3::UnitY();
  else if (axis == V3::UnitY()) a.col(0) = V3::UnitZ();
  else a.col(0) = axis.unitOrthogonal();
  a.col(1) = axis.cross(a.col(0));
  return a;
}

/// a × e_z = (a_y, −a_x, 0), times `rate`.
V3 cross_z(const V3& a, double rate) { return V3(rate * a.y(), -rate * a.x(), 0.0); }

}  // namespace

/// A child's inertia in its parent's frame, the child's frame at rotation R
/// and origin p there: Ī' = R Ī Rᵀ − [h']×[p]× − [p]×[h']× − m [p]×[p]×
/// with h' = R h (the parallel-axis theorem for a reference point moved by
/// −p), written with [a]×[b]× = b aᵀ − (a·b) 1 as rank-one terms:
/// Ī' = R Ī Rᵀ + (2 h'·p + m p·p) 1 − p h'ᵀ − h' pᵀ − m p pᵀ.
SpatialInertia in_parent_frame(const SpatialInertia& i, const M3& r, const V3& p) {
  SpatialInertia out;
  out.mass = i.mass;
  const V3 h = r * i.first_moment;
  out.first_moment = h + i.mass * p;
  out.rotational.noalias() = r * i.rotational * r.transpose();
  out.rotational.diagonal().array() += 2.0 * h.dot(p) + i.mass * p.squaredNorm();
  out.rotational.noalias() -= p * h.transpose() + h * p.transpose() + i.mass * p * p.transpose();
  return out;
}

/// Each body's pose in its parent's frame at the evaluated q.
struct ChainDynamics::Poses {
  std::array<M3, kMax> rotation;
  std::array<V3, kMax> translation;
};

ChainDynamics::ChainDynamics(const ChainDescription& chain, const Eigen::Vector3d& gravity) : gravity_(gravity) {
  if (chain.bodies.size() > static_cast<std::size_t>(kMax)) {
    throw std::invalid_argument("the chain has " + std::to_string(chain.bodies.size()) + " joints; at most " +
                                std::to_string(kMax) + " are supported");
  }
  for (const SpatialInertia& i : chain.base_links) base_potential_ -= gravity_.dot(i.first_moment);  // m g·c
  // Read first in each body's segment-tip frame F, then moved to its joint
  // frame J: x_F = axes x_J + origin, the origin on the joint's axis.
  std::vector<M3> axes;
  std::vector<V3> origin;
  for (const ChainDescription::Body& d : chain.bodies) {
    ChainBody b;
    b.rotation0 = d.rotation0;
    b.translation0 = d.translation0;
    b.prismatic = d.prismatic;
    const double length = b.prismatic ? d.linear.norm() : d.angular.norm();
    if (std::abs(length - 1.0) > 1e-12) {
      throw std::invalid_argument("joint '" + d.joint + "' moves " + std::to_string(length) +
                                  " per unit of its coordinate, not 1 (a scaled joint)");
    }
    axes.push_back(joint_axes(b.prismatic ? d.linear : d.angular));
    // A revolute axis through p moves F's origin at v = p × ω: ω × v is
    // the axis' point nearest that origin.
    origin.push_back(b.prismatic ? V3::Zero() : V3(d.angular.cross(d.linear)));
    b.inertia = d.inertia;
    bodies_.push_back(b);
  }
  payload_body_ = chain.payload_body;
  unit_payload_ = chain.unit_payload;
  // F_i at q = 0 is (R, t) in F_{i−1}; so J_i is (A_{i−1}ᵀ R A_i,
  // A_{i−1}ᵀ (t + R o_i − o_{i−1})) in J_{i−1}, with the base's A = 1, o = 0.
  const auto to_joint_frame = [&](const SpatialInertia& i, std::size_t k) {
    return in_parent_frame(i, axes[k].transpose(), -axes[k].transpose() * origin[k]);
  };
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    ChainBody& b = bodies_[i];
    const M3 up_axes = i ? axes[i - 1] : M3::Identity();
    const V3 up_origin = i ? origin[i - 1] : V3::Zero();
    b.translation0 = up_axes.transpose() * (b.translation0 + b.rotation0 * origin[i] - up_origin);
    b.rotation0 = up_axes.transpose() * b.rotation0 * axes[i];
    b.inertia = to_joint_frame(b.inertia, i);
  }
  if (payload_body_ >= 0) unit_payload_ = to_joint_frame(unit_payload_, static_cast<std::size_t>(payload_body_));
  // The chain's end in the last body's frame F: into its J.
  tip_translation_ = chain.tip;
  if (!bodies_.empty()) tip_translation_ = axes.back().transpose() * (tip_translation_ - origin.back());
}

namespace {

/// Each body's frame in the base frame, from the poses in their parents'.
struct BaseFrames {
  std::array<M3, kMax> rotation;
  std::array<V3, kMax> origin;
};

}  // namespace

Eigen::Vector3d ChainDynamics::tip_position(ConstVecRef q) const {
  Poses x;
  poses(q, x);
  M3 r = M3::Identity();
  V3 p = V3::Zero();
  for (int i = 0; i < dofs(); ++i) {
    p += r * x.translation[i];
    r = r * x.rotation[i];
  }
  return p + r * tip_translation_;
}

std::vector<Eigen::Vector3d> ChainDynamics::skeleton(ConstVecRef q) const {
  Poses x;
  poses(q, x);
  std::vector<Eigen::Vector3d> points{V3::Zero()};
  M3 r = M3::Identity();
  V3 p = V3::Zero();
  for (int i = 0; i < dofs(); ++i) {
    p += r * x.translation[i];
    r = r * x.rotation[i];
    points.push_back(p);
  }
  points.push_back(p + r * tip_translation_);
  return points;
}

void ChainDynamics::tip_jacobian(ConstVecRef q, MatRef j) const {
  Poses x;
  poses(q, x);
  BaseFrames f;
  M3 r = M3::Identity();
  V3 p = V3::Zero();
  for (int i = 0; i < dofs(); ++i) {
    p += r * x.translation[i];
    r = r * x.rotation[i];
    f.rotation[i] = r, f.origin[i] = p;
  }
  const V3 tip = p + r * tip_translation_;
  for (int i = 0; i < dofs(); ++i) {
    const V3 axis = f.rotation[i].col(2);
    j.col(i) = bodies_[static_cast<std::size_t>(i)].prismatic ? axis : V3(axis.cross(tip - f.origin[i]));
  }
}

Eigen::Vector3d ChainDynamics::tip_bias_acceleration(ConstVecRef q, ConstVecRef qd) const {
  if (dofs() == 0) return V3::Zero();
  Poses x;
  poses(q, x);
  Motions m;
  motions(x, qd.data(), nullptr, false, m);
  const int last = dofs() - 1;
  // dv is the spatial acceleration: a point r of the body accelerates at
  // dv + dw × r + w × (v + w × r).
  const V3& w = m.w[last];
  const V3& r = tip_translation_;
  const V3 a = m.dv[last] + m.dw[last].cross(r) + w.cross(m.v[last] + w.cross(r));
  M3 base = M3::Identity();
  for (int i = 0; i < dofs(); ++i) base = base * x.rotation[i];
  return base * a;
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
      x.translation[i] = b.translation0 + q[i] * b.rotation0.col(2);
    } else {  // rotation0 · Rz(q): columns 0 and 1 turn, column 2 stays
      const double c = std::cos(q[i]), s = std::sin(q[i]);
      x.rotation[i].col(0) = c * b.rotation0.col(0) + s * b.rotation0.col(1);
      x.rotation[i].col(1) = c * b.rotation0.col(1) - s * b.rotation0.col(0);
      x.rotation[i].col(2) = b.rotation0.col(2);
      x.translation[i] = b.translation0;
    }
  }
}

void ChainDynamics::motions(const Poses& x, const double* qd, const double* qdd, bool with_gravity,
                            Motions& m) const {
  // Per body, in its own frame: angular and linear velocity and (spatial)
  // acceleration. With S = e_z, S q̇ and the velocity-product terms
  // w × S q̇, v × S q̇ are sparse.
  V3 wp = V3::Zero(), vp = V3::Zero(), dwp = V3::Zero();
  V3 dvp = with_gravity ? V3(-gravity_) : V3::Zero();  // the base accelerating up against gravity
  for (int i = 0; i < dofs(); ++i) {
    const ChainBody& b = bodies_[static_cast<std::size_t>(i)];
    const M3& r = x.rotation[i];
    const V3& p = x.translation[i];
    const double rate = qd ? qd[i] : 0.0, acc = qdd ? qdd[i] : 0.0;
    V3 &w = m.w[i], &v = m.v[i], &dw = m.dw[i], &dv = m.dv[i];
    w.noalias() = r.transpose() * wp;
    v.noalias() = r.transpose() * (vp + wp.cross(p));
    dw.noalias() = r.transpose() * dwp;
    dv.noalias() = r.transpose() * (dvp + dwp.cross(p));
    if (b.prismatic) {  // S = [0; e_z]: w × S q̇
      dv += cross_z(w, rate);
      dv.z() += acc;
      v.z() += rate;
    } else {  // S = [e_z; 0]: w × S q̇ (S q̇ × S q̇ = 0) and v × S q̇
      dw += cross_z(w, rate);
      dw.z() += acc;
      dv += cross_z(v, rate);
      w.z() += rate;
    }
    wp = w, vp = v, dwp = dw, dvp = dv;
  }
}

void ChainDynamics::rnea(const Poses& x, const double* qd, const double* qdd, double payload, bool with_gravity,
                         double* tau) const {
  const int n = dofs();
  // The bodies' motions, then the moment and force each one's parent exerts on it.
  Motions mo;
  motions(x, qd, qdd, with_gravity, mo);
  const auto &w = mo.w, &v = mo.v, &dw = mo.dw, &dv = mo.dv;
  std::array<V3, kMax> moment, force;
  for (int i = 0; i < n; ++i) {
    const SpatialInertia in = inertia_of(i, payload);
    const V3 lv = in.rotational * w[i] + in.first_moment.cross(v[i]);  // I v: angular, then linear
    const V3 pv = in.mass * v[i] - in.first_moment.cross(w[i]);
    moment[i] = in.rotational * dw[i] + in.first_moment.cross(dv[i]) + w[i].cross(lv) + v[i].cross(pv);
    force[i] = in.mass * dv[i] - in.first_moment.cross(dw[i]) + w[i].cross(pv);
  }
  for (int i = n - 1; i >= 0; --i) {
    tau[i] = bodies_[static_cast<std::size_t>(i)].prismatic ? force[i].z() : moment[i].z();  // Sᵀ f
    if (i == 0) break;
    const V3 f = x.rotation[i] * force[i];
    force[i - 1] += f;
    moment[i - 1] += x.rotation[i] * moment[i] + x.translation[i].cross(f);
  }
}

Vector ChainDynamics::inertial_parameters(double payload) const {
  Vector phi(10 * dofs());
  for (int i = 0; i < dofs(); ++i) {
    const SpatialInertia in = inertia_of(i, payload);
    const M3& r = in.rotational;
    phi.segment<10>(10 * i) << in.mass, in.first_moment, r(0, 0), r(0, 1), r(0, 2), r(1, 1), r(1, 2), r(2, 2);
  }
  return phi;
}

void ChainDynamics::inertial_regressor(ConstVecRef q, ConstVecRef qd, ConstVecRef v, ConstVecRef a, MatRef y) const {
  const int n = dofs();
  Poses x;
  poses(q, x);
  y.setZero();
  add_regressor(x, nullptr, a.data(), true, 1.0, y);  // M a + G
  std::array<double, kMax> sum{}, difference{};
  for (int i = 0; i < n; ++i) sum[i] = qd[i] + v[i], difference[i] = qd[i] - v[i];
  add_regressor(x, sum.data(), nullptr, false, 0.25, y);  // + ¼ h(q̇ + v)
  add_regressor(x, difference.data(), nullptr, false, -0.25, y);  // − ¼ h(q̇ − v)
}

void ChainDynamics::add_regressor(const Poses& x, const double* qd, const double* qdd, bool with_gravity,
                                  double weight, MatRef y) const {
  const int n = dofs();
  Motions mo;
  motions(x, qd, qdd, with_gravity, mo);
  const auto &w = mo.w, &v = mo.v, &dw = mo.dw, &dv = mo.dv;
  // Body i's wrench (moment about its origin, force) is linear in its
  // parameters: rnea's moment = Ī ω̇ + h × v̇ + ω × (Ī ω + h × v) + v × (m v − h × ω)
  // and force = m v̇ − h × ω̇ + ω × (m v − h × ω), column by column; then
  // carried down the chain as rnea's backward pass carries the wrench.
  using Block = Eigen::Matrix<double, 6, 10>;
  const V3 e[3] = {V3::UnitX(), V3::UnitY(), V3::UnitZ()};
  for (int i = 0; i < n; ++i) {
    Block block = Block::Zero();
    block.col(0).tail<3>() = dv[i] + w[i].cross(v[i]);
    for (int k = 0; k < 3; ++k) {
      block.col(1 + k).head<3>() = e[k].cross(dv[i]) + w[i].cross(e[k].cross(v[i])) - v[i].cross(e[k].cross(w[i]));
      block.col(1 + k).tail<3>() = -e[k].cross(dw[i]) - w[i].cross(e[k].cross(w[i]));
    }
    int column = 4;
    for (int a = 0; a < 3; ++a) {
      for (int c = a; c < 3; ++c, ++column) {  // Ī = E_ac + E_ca (once on the diagonal)
        M3 unit = M3::Zero();
        unit(a, c) = unit(c, a) = 1.0;
        block.col(column).head<3>() = unit * dw[i] + w[i].cross(unit * w[i]);
      }
    }
    for (int j = i; j >= 0; --j) {
      const int row = bodies_[static_cast<std::size_t>(j)].prismatic ? 5 : 2;  // Sᵀ: force z or moment z
      y.block(j, 10 * i, 1, 10) += weight * block.row(row);
      if (j == 0) break;
      const M3& r = x.rotation[j];
      for (int col = 0; col < 10; ++col) {
        const V3 f = r * block.col(col).tail<3>();
        block.col(col).head<3>() = r * block.col(col).head<3>() + x.translation[j].cross(f);
        block.col(col).tail<3>() = f;
      }
    }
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
    const SpatialInertia up = in_parent_frame({mass[i], first[i], rotational[i]}, x.rotation[i], x.translation[i]);
    mass[i - 1] += up.mass, first[i - 1] += up.first_moment, rotational[i - 1] += up.rotational;
  }
  for (int i = 0; i < n; ++i) {
    // F = I^c S, the force that moves body i's composite at unit rate:
    // S = [e_z; 0] gives [Ī e_z; −h × e_z], S = [0; e_z] gives [h × e_z; m e_z].
    V3 fn, ff;
    if (bodies_[static_cast<std::size_t>(i)].prismatic) {
      fn = cross_z(first[i], 1.0);
      ff = V3(0.0, 0.0, mass[i]);
    } else {
      fn = rotational[i].col(2);
      ff = -cross_z(first[i], 1.0);
    }
    m(i, i) = bodies_[static_cast<std::size_t>(i)].prismatic ? ff.z() : fn.z();
    for (int j = i; j > 0; --j) {
      ff = x.rotation[j] * ff;
      fn = x.rotation[j] * fn + x.translation[j].cross(ff);
      m(i, j - 1) = m(j - 1, i) = bodies_[static_cast<std::size_t>(j - 1)].prismatic ? ff.z() : fn.z();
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
