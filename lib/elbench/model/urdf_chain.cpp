#include "elbench/model/urdf_chain.hpp"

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

#include "elbench/model/link_inertia.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/model/physical_range.hpp"
#include "elbench/model/urdf_branches.hpp"
#include "elbench/model/xml_file.hpp"

namespace elbench::model {
namespace {

using urdf::Joint;

/// Links or joints in one file: a humanoid with hands has about a hundred.
constexpr std::size_t kMaxUrdfElements = 1000;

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

namespace {

/// The chain's joints from base to tip, and what moves: the first chain
/// link and everything below it, branches included (links off the base
/// never move, and a flaw there is not this chain's to refuse), checked.
struct ChainLinks {
  std::vector<urdf::JointConstSharedPtr> path;
  std::vector<urdf::LinkConstSharedPtr> moving;
};

ChainLinks chain_links(const urdf::ModelInterface& model, const UrdfChainRequest& r, const std::string& base) {
  if (!model.getLink(base)) throw ParameterError("base", "no link '" + base + "' in " + r.file);
  if (r.tip.empty() || !model.getLink(r.tip)) throw ParameterError("tip", "no link '" + r.tip + "' in " + r.file);
  ChainLinks out;
  out.path = path_joints(model, base, r.tip);
  for (const auto& j : out.path) check_joint(*j);
  if (!out.path.empty()) {
    out.moving = links_below(model, out.path.front()->child_link_name);
    out.moving.push_back(model.getLink(out.path.front()->child_link_name));
  }
  for (const auto& link : out.moving) check_limits(*link->parent_joint);
  return out;
}

/// Each moving link's findings with the remedies applied (links mended in
/// place): with `refuse`, the first refusal is raised; the rest go to
/// `found`. A link_inertia entry must name a moving link.
void treat_inertials(const std::vector<urdf::LinkConstSharedPtr>& moving, const InertiaRemedies& remedies,
                     double reach, bool refuse, std::vector<LinkFinding>& found) {
  for (const auto& entry : remedies.link_inertia) {
    const std::string& name = entry.first;  // a named variable: clang 14 does not capture a structured binding
    if (std::none_of(moving.begin(), moving.end(), [&](const auto& link) { return link->name == name; })) {
      throw ParameterError("link_inertia." + name, "no link '" + name + "' moves on this chain");
    }
  }
  for (const auto& link : moving) {
    // The model is this reading's own copy: mending its links is what the remedies ask.
    for (LinkFinding& f : treat_inertial(const_cast<urdf::Link&>(*link), remedies, reach)) {
      if (refuse && f.refused) {
        throw ParameterError(remedies.link_inertia.count(f.link) ? "link_inertia." + f.link : "file", f.line());
      }
      found.push_back(std::move(f));
    }
  }
}

}  // namespace

InertialCheck check_urdf_inertials(const UrdfChainRequest& r) {
  const std::shared_ptr<urdf::ModelInterface> model = read_urdf_model(r.file);
  const std::string base = r.base.empty() ? model->getRoot()->name : r.base;
  InertialCheck out;
  std::vector<urdf::LinkConstSharedPtr> links;
  if (!r.tip.empty()) {
    const ChainLinks chain = chain_links(*model, r, base);
    links = chain.moving;
    out.reach = reach_of(chain.path, *model);
  } else {
    // No chain named: every link below the base, as if all of it moved, and
    // the reach of its farthest link.
    if (!model->getLink(base)) throw ParameterError("base", "no link '" + base + "' in " + r.file);
    links = links_below(*model, base);
    out.reach = 0.1;
    for (const auto& link : links) out.reach = std::max(out.reach, reach_of(path_joints(*model, base, link->name), *model));
  }
  out.links = links.size();
  treat_inertials(links, r.remedies, out.reach, false, out.findings);
  return out;
}

UrdfChain read_urdf_chain(const UrdfChainRequest& r) {
  const std::shared_ptr<urdf::ModelInterface> model = read_urdf_model(r.file);
  const std::string base = r.base.empty() ? model->getRoot()->name : r.base;
  const auto [path, moving] = chain_links(*model, r, base);

  UrdfChain out;
  std::vector<LinkFinding> found;
  treat_inertials(moving, r.remedies, reach_of(path, *model), true, found);
  for (const LinkFinding& f : found) {
    out.warnings.push_back(f.line());
    if (f.outcome == kTakenAsGiven) out.accepted.push_back(f);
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
