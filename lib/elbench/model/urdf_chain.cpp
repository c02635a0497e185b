#include "elbench/model/urdf_chain.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <console_bridge/console.h>
#include <mutex>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <limits>
#include <map>
#include <set>
#include <urdf_parser/urdf_parser.h>

#include "elbench/model/parameter_error.hpp"
#include "elbench/model/physical_range.hpp"
#include "elbench/model/urdf_branches.hpp"
#include "elbench/model/xml_file.hpp"

namespace elbench::model {
namespace {

using urdf::Joint;

/// Links or joints in one file: a humanoid with hands has about a hundred.
constexpr std::size_t kMaxUrdfElements = 1000;

/// A mass no inertia option accepts: negative, not finite, or outside the
/// range of real links.
bool mass_refused(double m) {
  return !(m >= 0.0 && std::isfinite(m)) || (m != 0.0 && !(m >= kUrdfLinkMass.low && m <= kUrdfLinkMass.high));
}

/// urdfdom and kdl_parser report through console_bridge, whose handler is
/// process-wide: one handler, installed once, keeps each thread's errors
/// and warnings for that thread's reading instead of printing them.
class ParseMessages final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors() += (errors().empty() ? "" : "; ") + text;
    } else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      warnings().push_back(text);
    }
  }
  static std::string& errors() {
    thread_local std::string messages;
    return messages;
  }
  static std::vector<std::string>& warnings() {
    thread_local std::vector<std::string> messages;
    return messages;
  }
  /// Routes the messages here from now on, and clears this thread's.
  static void start() {
    static ParseMessages handler;
    static std::once_flag installed;
    std::call_once(installed, [] { console_bridge::useOutputHandler(&handler); });
    errors().clear();
    warnings().clear();
  }
};

/// The file's text, refused before urdfdom reads it when it is not safe to
/// parse (model/xml_file.hpp), has links or joints enough to exhaust the
/// stack of kdl_parser's recursive tree building, or is another kind of
/// file urdfdom would answer with a bare "no robot element".
std::string read_bounded(const std::string& file) {
  XmlFile xml = read_xml_file(file, "URDF");
  if (xml.shape.root == "mujoco") {
    throw ParameterError("file", "'" + file + "' is an MJCF (MuJoCo) file, not a URDF: read it with plant: {model: mjcf, "
                                     "file: ..., tip: BODY or SITE}");
  }
  if (xml.text.find("xmlns:xacro") != std::string::npos || xml.text.find("<xacro:") != std::string::npos) {
    throw ParameterError("file", "'" + file + "' is a xacro file, a URDF with macros: expand it first, e.g. `xacro " +
                                     file + " > arm.urdf` (ROS's xacro package), and read arm.urdf");
  }
  for (const char* element : {"link", "joint"}) {
    const auto count = xml.shape.root_children.count(element) ? xml.shape.root_children.at(element) : 0;
    if (count > kMaxUrdfElements) {
      throw ParameterError("file", "'" + file + "' has " + std::to_string(count) + " <" + element +
                                       "> elements; elbench reads robot descriptions of at most " +
                                       std::to_string(kMaxUrdfElements));
    }
  }
  return std::move(xml.text);
}

/// urdfdom's links own their children: a long chain of them is destroyed
/// by recursion and a cycle of them never (LeakSanitizer found it). The
/// model's maps own every link and joint anyway, so the links let go of
/// their children first.
void release_links(urdf::ModelInterface& model) {
  for (auto& entry : model.links_) {
    entry.second->child_links.clear();
    entry.second->child_joints.clear();
  }
}

/// Every link below `top`, found without recursion (top excluded).
std::vector<urdf::LinkConstSharedPtr> links_below(const urdf::ModelInterface& model, const std::string& top) {
  std::vector<urdf::LinkConstSharedPtr> found, open{model.getLink(top)};
  while (!open.empty()) {
    const auto link = open.back();
    open.pop_back();
    for (const auto& child : link->child_links) {
      found.push_back(child);
      open.push_back(child);
    }
  }
  return found;
}

/// A cycle of joints gives each of its links a parent, so urdfdom still
/// finds one root and accepts the file: its links are the ones the root
/// does not reach.
void check_connected(const urdf::ModelInterface& model) {
  const std::string root = model.getRoot()->name;
  std::set<std::string> reached{root};
  for (const auto& link : links_below(model, root)) reached.insert(link->name);
  for (const auto& [name, link] : model.links_) {
    if (!reached.count(name)) {
      throw ParameterError("file", "link '" + name + "' is not below the root link '" + root +
                                       "': its joints form a cycle, not a tree");
    }
  }
}

/// Limits and dynamics that no joint has: an upper limit below the lower
/// one, a negative effort limit, negative damping or friction.
void check_limits(const Joint& j) {
  const auto refuse = [&](const std::string& why) { throw ParameterError("file", "joint '" + j.name + "': " + why); };
  if (j.limits && (j.type == Joint::REVOLUTE || j.type == Joint::PRISMATIC) &&
      !(j.limits->lower <= j.limits->upper)) {
    refuse("its lower limit " + describe(j.limits->lower) + " is above its upper limit " + describe(j.limits->upper));
  }
  if (j.limits && !(j.limits->effort >= 0.0)) refuse("its effort limit " + describe(j.limits->effort) + " is negative");
  if (j.dynamics && !(j.dynamics->damping >= 0.0 && std::isfinite(j.dynamics->damping))) {
    refuse("its damping " + describe(j.dynamics->damping) + " is not >= 0 (damping takes energy out; it cannot put it in)");
  }
  if (j.dynamics && !(j.dynamics->friction >= 0.0 && std::isfinite(j.dynamics->friction))) {
    refuse("its friction " + describe(j.dynamics->friction) + " is not >= 0");
  }
}

/// urdfdom checks neither that a link has one parent nor that the joints
/// form no cycle (it overwrites a second parent): a link named as the child
/// of two joints is refused, which rules out both.
void check_one_parent_each(urdf::ModelInterface& model) {
  std::map<std::string, std::string> parent_of;
  for (const auto& [name, joint] : model.joints_) {
    const auto [it, fresh] = parent_of.emplace(joint->child_link_name, name);
    if (!fresh) {
      throw ParameterError("file", "link '" + joint->child_link_name + "' is the child of two joints ('" + it->second +
                                       "' and '" + name + "'): not a tree");
    }
  }
}

/// The joints from base down to tip, in that order; throws when the tip is
/// not below the base.
std::vector<urdf::JointConstSharedPtr> path_joints(const urdf::ModelInterface& model, const std::string& base,
                                                   const std::string& tip) {
  std::vector<urdf::JointConstSharedPtr> joints;
  for (urdf::LinkConstSharedPtr link = model.getLink(tip); link->name != base;) {
    if (!link->parent_joint || joints.size() > model.joints_.size()) {
      throw ParameterError("tip", "link '" + tip + "' is not below the base '" + base + "'");
    }
    joints.insert(joints.begin(), link->parent_joint);
    link = model.getLink(link->parent_joint->parent_link_name);
  }
  return joints;
}

void check_joint(const Joint& j) {
  const auto refuse = [&](const std::string& why) {
    throw ParameterError("tip", "joint '" + j.name + "' between base and tip " + why);
  };
  if (j.type == Joint::FLOATING) refuse("is floating: elbench simulates fixed-base serial arms");
  if (j.type == Joint::PLANAR) refuse("is planar: only revolute, continuous, prismatic and fixed joints are supported");
  if (j.type == Joint::UNKNOWN) refuse("has an unknown type");
  if (j.mimic) refuse("mimics '" + j.mimic->joint_name + "': coupled joints are not supported");
  const auto& a = j.axis;
  if (j.type != Joint::FIXED && !(a.x * a.x + a.y * a.y + a.z * a.z > 0.0)) refuse("has no axis (xyz=\"0 0 0\")");
}

/// What is wrong with a link's inertia, "" when nothing; `triangle`: only
/// its principal moments' triangle inequality (what balancing mends).
struct InertiaProblem {
  InertiaProblem(std::string w = "", bool t = false) : why(std::move(w)), triangle(t) {}
  InertiaProblem(const char* w) : why(w) {}
  std::string why;
  bool triangle = false;
};

/// Positive mass with a positive-definite inertia whose principal moments
/// meet the triangle inequality (each at most the sum of the other two), or
/// a massless frame; returns what is wrong, or "".
InertiaProblem inertia_problem(const urdf::Inertial& in) {
  if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) return "mass " + describe(in.mass) + " kg is not >= 0";
  if (in.mass != 0.0 && !(in.mass >= kUrdfLinkMass.low && in.mass <= kUrdfLinkMass.high)) {
    return "mass " + describe(in.mass) + " kg is neither 0 (a frame) nor within [" + describe(kUrdfLinkMass.low) + ", " +
           describe(kUrdfLinkMass.high) + "] kg (" + kUrdfLinkMass.why + ")";
  }
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!i.allFinite()) return "its inertia is not finite";
  if (in.mass == 0.0) return i.isZero(0.0) ? "" : "it has inertia but no mass";
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(p.minCoeff() > 0.0)) return "its inertia is not positive definite (principal moments " + describe(p[0]) + ", " +
                                    describe(p[1]) + ", " + describe(p[2]) + " kg·m²)";
  // Sorted ascending: the binding inequality is p0 + p1 ≥ p2. A relative
  // slack of 1e-9 lets a thin rod through (p0 tiny but > 0, p1 = p2); an
  // ideal rod (p0 = 0) is not positive definite and is refused above.
  if (p[0] + p[1] < p[2] * (1.0 - 1e-9)) {
    return {"its principal moments " + describe(p[0]) + ", " + describe(p[1]) + ", " + describe(p[2]) +
                " kg·m² break the triangle inequality (" + describe(p[0]) + " + " + describe(p[1]) + " < " +
                describe(p[2]) + "): no rigid body has this inertia",
            true};
  }
  return {};
}

/// The arm's reach: the lengths of the chain's joint offsets, the tip's
/// centre of mass added (m, at least 0.1 m).
double reach_of(const std::vector<urdf::JointConstSharedPtr>& path, const urdf::ModelInterface& model) {
  double reach = 0.0;
  for (const auto& j : path) {
    const auto& p = j->parent_to_joint_origin_transform.position;
    reach += std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
  }
  if (!path.empty()) {
    const auto tip = model.getLink(path.back()->child_link_name);
    if (tip && tip->inertial) {
      const auto& c = tip->inertial->origin.position;
      reach += std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
    }
  }
  return std::max(reach, 0.1);
}

/// The moving links whose inertia no body of the arm's size has: a radius
/// of gyration √(I_max/m) about the centre of mass larger than the whole
/// arm's reach (a link of the arm lies within it, so its k is at most the
/// reach; the shipped arms' largest is a seventh of theirs). A typical
/// placeholder: 1 kg·m² on a 0.1 kg link (k = 3.2 m). One warning line, or "".
std::string placeholder_inertias(const urdf::ModelInterface& model, const std::vector<urdf::JointConstSharedPtr>& path,
                                 const std::vector<urdf::LinkConstSharedPtr>& moving) {
  const double reach = reach_of(path, model);
  std::string found;
  for (const auto& link : moving) {
    if (!link->inertial || !(link->inertial->mass > 0.0)) continue;
    const urdf::Inertial& in = *link->inertial;
    Eigen::Matrix3d i;
    i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const double largest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i, Eigen::EigenvaluesOnly).eigenvalues()[2];
    const double k = std::sqrt(std::max(largest, 0.0) / in.mass);
    if (k <= reach) continue;
    found += (found.empty() ? "" : ", ") + std::string("'") + link->name + "' (" + describe(largest) + " kg·m² on " +
             describe(in.mass) + " kg: k = " + describe(k) + " m)";
  }
  if (found.empty()) return "";
  return "placeholder inertias? links whose radius of gyration √(I_max/m) exceeds the arm's reach (" + describe(reach) +
         " m): " + found + "; the dynamics take them as given (correct the file's <inertia> if they are not the links')";
}

}  // namespace

std::shared_ptr<urdf::ModelInterface> read_urdf_model(const std::string& file) {
  const std::string text = read_bounded(file);
  ParseMessages::start();
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(text);
  // urdfdom logs an error and still returns a model for some bad elements
  // (an <inertial> it cannot read leaves the link massless): any error refuses.
  if (!parsed || !ParseMessages::errors().empty()) {
    const std::string why = ParseMessages::errors();
    if (parsed) release_links(*parsed);
    throw ParameterError("file", "cannot parse URDF '" + file + "'" + (why.empty() ? "" : ": urdfdom says: " + why));
  }
  // Whoever drops the last handle releases the links first, however the reading ends.
  std::shared_ptr<urdf::ModelInterface> model(parsed.get(), [parsed](urdf::ModelInterface* m) mutable {
    release_links(*m);
    parsed.reset();
  });
  check_one_parent_each(*model);
  check_connected(*model);
  return model;
}

std::vector<std::string> parse_warnings() { return ParseMessages::warnings(); }

UrdfChain read_urdf_chain(const UrdfChainRequest& r) {
  const std::shared_ptr<urdf::ModelInterface> model = read_urdf_model(r.file);
  const std::string base = r.base.empty() ? model->getRoot()->name : r.base;
  if (!model->getLink(base)) throw ParameterError("base", "no link '" + base + "' in " + r.file);
  if (r.tip.empty() || !model->getLink(r.tip)) throw ParameterError("tip", "no link '" + r.tip + "' in " + r.file);
  const auto path = path_joints(*model, base, r.tip);
  for (const auto& j : path) check_joint(*j);
  // What moves: the first chain link and everything below it, branches
  // included. Links off the base never move, and a flaw there is not this
  // chain's to refuse.
  std::vector<urdf::LinkConstSharedPtr> moving;
  if (!path.empty()) {
    moving = links_below(*model, path.front()->child_link_name);
    moving.push_back(model->getLink(path.front()->child_link_name));
  }
  for (const auto& link : moving) check_limits(*link->parent_joint);

  UrdfChain out;
  for (const auto& link : moving) {
    if (!link->inertial) continue;
    // A mass below a milligram is a frame written with a placeholder mass
    // (a tool frame of 1e-9 kg): taken as massless, as MuJoCo's compiler
    // would drop it, and said, instead of refusing the file outright.
    if (const double m = link->inertial->mass; m > 0.0 && m < kUrdfLinkMass.low) {
      out.warnings.push_back("link '" + link->name + "': mass " + describe(m) + " kg is below " +
                             describe(kUrdfLinkMass.low) + " kg: taken as a massless frame (its inertia dropped)");
      std::const_pointer_cast<urdf::Link>(link)->inertial.reset();
      continue;
    }
    const InertiaProblem problem = inertia_problem(*link->inertial);
    if (problem.why.empty()) continue;
    const std::string what = "link '" + link->name + "': " + problem.why;
    if (mass_refused(link->inertial->mass)) throw ParameterError("file", what);  // never accepted
    if (r.balance_inertia && problem.triangle) {
      // MuJoCo's balanceinertia: the three principal moments set to their mean, so the
      // inertia about the centre of mass is isotropic, tr(I)/3 · 1, whatever its axes were.
      urdf::Inertial& in = *std::const_pointer_cast<urdf::Link>(link)->inertial;
      const double mean = (in.ixx + in.iyy + in.izz) / 3.0;
      in.ixx = in.iyy = in.izz = mean;
      in.ixy = in.ixz = in.iyz = 0.0;
      out.warnings.push_back(what + "; balanced: its principal moments set to their mean, " + describe(mean) +
                             " kg·m² (balance_inertia)");
      continue;
    }
    if (!r.allow_inconsistent_inertia) {
      throw ParameterError("file", what + " (balance_inertia: true sets its principal moments to their mean, as "
                                          "MuJoCo's balanceinertia does; allow_inconsistent_inertia: true accepts it as "
                                          "given, with a warning; or correct the file's <inertia>)");
    }
    out.warnings.push_back(what);
  }
  if (const std::string placeholder = placeholder_inertias(*model, path, moving); !placeholder.empty()) {
    out.warnings.push_back(placeholder);
  }

  // KDL's tree gives its root no inertia, and kdl_parser says so on stderr
  // past console_bridge (the Panda's and the Jaco's roots have some): the
  // root never moves, so its inertia is dropped here, silently.
  model->root_link_->inertial.reset();
  KDL::Tree tree;
  if (!kdl_parser::treeFromUrdfModel(*model, tree)) throw ParameterError("file", "KDL cannot build a tree from " + r.file);
  if (!tree.getChain(base, r.tip, out.chain)) {
    throw ParameterError("tip", "KDL finds no chain from '" + base + "' to '" + r.tip + "'");
  }
  out.folded = describe_folding(fold_branches(*model, tree, path, r.locked_joints, out.chain));
  for (const std::string& w : parse_warnings()) {
    // kdl_parser's note that it made a floating or planar joint fixed would
    // only confuse: on the chain that is refused, off it the fold holds the
    // joint at its origin and says so.
    if (w.find("into a fixed joint") != std::string::npos) continue;
    out.warnings.push_back("urdfdom: " + w);
  }
  std::vector<urdf::JointConstSharedPtr> actuated;
  for (const auto& j : path) {
    if (j->type != Joint::FIXED) actuated.push_back(j);
  }
  const auto n = static_cast<Eigen::Index>(actuated.size());
  const double inf = std::numeric_limits<double>::infinity();
  out.lower = Vector::Constant(n, -inf);
  out.upper = Vector::Constant(n, inf);
  out.effort = Vector::Constant(n, inf);
  out.damping = Vector::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Joint& j = *actuated[static_cast<std::size_t>(i)];
    out.joint_names.push_back(j.name);
    out.prismatic.push_back(j.type == Joint::PRISMATIC);
    if (j.limits) {
      if (j.type != Joint::CONTINUOUS) {
        out.lower[i] = j.limits->lower;
        out.upper[i] = j.limits->upper;
      }
      if (j.limits->effort > 0.0) out.effort[i] = j.limits->effort;
    }
    if (j.dynamics) out.damping[i] = j.dynamics->damping;
  }
  if (out.chain.getNrOfJoints() != static_cast<unsigned>(n)) {
    throw ParameterError("file", "KDL's chain has " + std::to_string(out.chain.getNrOfJoints()) + " joints, the URDF " +
                                     std::to_string(n));
  }
  if (n == 0) throw ParameterError("tip", "no actuated joint between '" + base + "' and '" + r.tip + "'");
  return out;
}

}  // namespace elbench::model
