#include "elbench/model/kdl_chain.hpp"

namespace elbench::model {
namespace {

Eigen::Vector3d v3(const KDL::Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

Eigen::Matrix3d m3(const KDL::Rotation& r) {
  Eigen::Matrix3d m;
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

void add(SpatialInertia& to, const SpatialInertia& i) {
  to.mass += i.mass;
  to.first_moment += i.first_moment;
  to.rotational += i.rotational;
}

bool is_prismatic(KDL::Joint::JointType type) {
  return type == KDL::Joint::TransAxis || type == KDL::Joint::TransX || type == KDL::Joint::TransY ||
         type == KDL::Joint::TransZ;
}

}  // namespace

ChainDescription describe_kdl_chain(const KDL::Chain& chain, std::size_t payload_segment,
                                    const KDL::RigidBodyInertia& unit_payload) {
  ChainDescription out;
  // `fixed`: the pose of the segment tip just read in the frame F of the body
  // it is rigidly attached to (or of the base, before the first joint).
  KDL::Frame fixed = KDL::Frame::Identity();
  for (std::size_t k = 0; k < chain.getNrOfSegments(); ++k) {
    const KDL::Segment& seg = chain.getSegment(static_cast<unsigned>(k));
    const KDL::Joint::JointType type = seg.getJoint().getType();
    if (type == KDL::Joint::Fixed) {
      fixed = fixed * seg.pose(0.0);
      const SpatialInertia i = from_kdl(fixed * seg.getInertia());
      if (out.bodies.empty()) {
        out.base_links.push_back(i);
      } else {
        add(out.bodies.back().inertia, i);
      }
    } else {
      ChainDescription::Body b;
      b.joint = seg.getJoint().getName();
      const KDL::Frame at_zero = fixed * seg.pose(0.0);  // F in the previous body's F, at q = 0
      b.rotation0 = m3(at_zero.M);
      b.translation0 = v3(at_zero.p);
      // KDL's unit twist of the segment, moved to its tip and turned into its
      // tip's frame (as KDL's own RNEA does): the joint's motion in F.
      const KDL::Twist s = seg.pose(0.0).M.Inverse(seg.twist(0.0, 1.0));
      b.angular = v3(s.rot);
      b.linear = v3(s.vel);
      b.prismatic = is_prismatic(type);
      b.inertia = from_kdl(seg.getInertia());
      out.bodies.push_back(b);
      fixed = KDL::Frame::Identity();
    }
    if (k == payload_segment) {
      out.payload_body = static_cast<int>(out.bodies.size()) - 1;
      out.unit_payload = from_kdl(fixed * unit_payload);
    }
  }
  out.tip = v3(fixed.p);
  return out;
}

}  // namespace elbench::model
