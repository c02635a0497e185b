#include "elbench/model/mjcf_chain.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <mujoco/mujoco.h>
#include <mutex>
#include <set>

#include "elbench/base/printable.hpp"
#include "elbench/model/mjcf_assets.hpp"
#include "elbench/model/parameter_error.hpp"

namespace elbench::model {
namespace {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
using ModelPtr = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;

/// A frame's pose in another: x_outer = r x_inner + p.
struct Pose {
  M3 r = M3::Identity();
  V3 p = V3::Zero();
  Pose operator*(const Pose& b) const { return {r * b.r, p + r * b.p}; }
};

V3 v3(const mjtNum* a) { return V3(a[0], a[1], a[2]); }
M3 rotation(const mjtNum* quat) { return Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix(); }

/// Bodies in one file, as for a URDF's links: a humanoid with hands has about a hundred.
constexpr int kMaxBodies = 1000;

/// MuJoCo 2.2's loader keeps process-wide state (the last parsed model,
/// the user handlers): one reading at a time.
std::mutex& loader_mutex() {
  static std::mutex m;
  return m;
}

/// What MuJoCo warns of while it loads, kept instead of printed.
thread_local std::string* load_warnings = nullptr;
void keep_warning(const char* text) {
  if (load_warnings) *load_warnings += (load_warnings->empty() ? "" : "; ") + std::string(text);
}

/// A tetrahedron with edges `size` long, as an OBJ text or a binary STL:
/// a mesh MuJoCo compiles (a positive volume) standing in for a missing
/// visual one.
std::string placeholder_mesh(const std::string& name, double size) {
  const double s = size;
  const V3 v[4] = {V3(0, 0, 0), V3(s, 0, 0), V3(0, s, 0), V3(0, 0, s)};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const std::string ext = name.size() > 4 ? name.substr(name.size() - 4) : "";
  if (ext == ".stl" || ext == ".STL") {
    std::string stl(80, ' ');
    const std::uint32_t count = 4;
    stl.append(reinterpret_cast<const char*>(&count), 4);
    for (const auto& f : faces) {
      const float zero[3] = {0, 0, 0};
      stl.append(reinterpret_cast<const char*>(zero), 12);  // MuJoCo computes the normals
      for (const int k : f) {
        const float x[3] = {static_cast<float>(v[k].x()), static_cast<float>(v[k].y()), static_cast<float>(v[k].z())};
        stl.append(reinterpret_cast<const char*>(x), 12);
      }
      stl.append(2, '\0');
    }
    return stl;
  }
  std::string obj;
  for (const auto& x : v) obj += "v " + std::to_string(x.x()) + " " + std::to_string(x.y()) + " " + std::to_string(x.z()) + "\n";
  for (const auto& f : faces) obj += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + "\n";
  return obj;
}

/// MuJoCo's message, with what it most likely means when it does not know
/// an element or attribute: the file was written for a later MuJoCo.
std::string loader_message(const std::string& file, const std::string& error) {
  std::string why = "MuJoCo " + std::string(mj_versionString()) + " cannot read '" + file + "': " + printable(error);
  if (error.find("unrecognized") != std::string::npos) {
    why += " (a feature of a later MuJoCo than Debian's " + std::string(mj_versionString()) +
           "? remove it from the file, or read an older release of the model)";
  }
  return why;
}

/// The file compiled by MuJoCo, each missing mesh stood in for by a
/// tetrahedron of edge `size` (m) from MuJoCo's virtual file system.
ModelPtr load(const std::string& file, const std::vector<std::string>& missing, double size, std::string& warnings) {
  const auto vfs = std::make_unique<mjVFS>();  // 2 MB of file names: not on the stack
  mj_defaultVFS(vfs.get());
  struct Release {
    mjVFS* v;
    ~Release() { mj_deleteVFS(v); }
  } release{vfs.get()};
  for (const std::string& name : missing) {
    const std::string data = placeholder_mesh(name, size);
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(data.size())) != 0) {
      throw ParameterError("file", "'" + file + "' names more missing meshes than MuJoCo's virtual file system holds");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], data.data(), data.size());
  }
  char error[1000] = "";
  const std::lock_guard<std::mutex> lock(loader_mutex());
  load_warnings = &warnings;
  mju_user_warning = keep_warning;
  ModelPtr m(mj_loadXML(file.c_str(), vfs.get(), error, sizeof error), mj_deleteModel);
  mju_user_warning = nullptr;
  load_warnings = nullptr;
  if (!m) throw ParameterError("file", loader_message(file, error));
  if (m->nbody > kMaxBodies + 1) {  // the world is a body too
    throw ParameterError("file", "'" + file + "' has " + std::to_string(m->nbody - 1) +
                                     " bodies; elbench reads robot descriptions of at most " + std::to_string(kMaxBodies));
  }
  return m;
}

std::string name_of(const mjModel& m, mjtObj type, int id, const char* fallback) {
  const char* n = mj_id2name(&m, type, id);
  return n && *n ? n : fallback + std::to_string(id);
}

SpatialInertia body_inertia(const mjModel& m, int b) {
  const double mass = m.body_mass[b];
  const V3 c = v3(m.body_ipos + 3 * b);
  const M3 r = rotation(m.body_iquat + 4 * b);
  const M3 about_centre = r * v3(m.body_inertia + 3 * b).asDiagonal() * r.transpose();
  return {mass, mass * c, about_centre + mass * (c.squaredNorm() * M3::Identity() - c * c.transpose())};
}

void add(SpatialInertia& to, const SpatialInertia& i) {
  to.mass += i.mass;
  to.first_moment += i.first_moment;
  to.rotational += i.rotational;
}

/// A hinge's motion by `angle` about its axis through its anchor, or a
/// slide's by `distance` along its axis, in its body's frame.
Pose joint_motion(const mjModel& m, int j, double amount) {
  const V3 axis = v3(m.jnt_axis + 3 * j).normalized();
  if (m.jnt_type[j] == mjJNT_SLIDE) return {M3::Identity(), amount * axis};
  const V3 anchor = v3(m.jnt_pos + 3 * j);
  const M3 r = Eigen::AngleAxisd(amount, axis).toRotationMatrix();
  return {r, anchor - r * anchor};
}

Pose local_pose(const mjModel& m, int b) { return {rotation(m.body_quat + 4 * b), v3(m.body_pos + 3 * b)}; }

class Reader {
 public:
  Reader(const mjModel& m, const MjcfChainRequest& r) : m_(m), request_(r), children_(static_cast<std::size_t>(m.nbody)) {
    for (int b = 1; b < m.nbody; ++b) children_[static_cast<std::size_t>(m.body_parentid[b])].push_back(b);
  }

  MjcfChain read() {
    find_ends();
    walk();
    joint_facts();
    check_couplings();
    return std::move(out_);
  }

 private:
  void find_ends() {
    base_ = 0;
    if (!request_.base.empty()) {
      base_ = mj_name2id(&m_, mjOBJ_BODY, request_.base.c_str());
      if (base_ < 0) throw ParameterError("base", "no body '" + printable(request_.base) + "' in '" + request_.file + "'");
    }
    tip_body_ = mj_name2id(&m_, mjOBJ_BODY, request_.tip.c_str());
    if (tip_body_ >= 0) {
      tip_point_ = V3::Zero();
    } else if (const int site = mj_name2id(&m_, mjOBJ_SITE, request_.tip.c_str()); site >= 0) {
      tip_body_ = m_.site_bodyid[site];
      tip_point_ = v3(m_.site_pos + 3 * site);
    } else {
      throw ParameterError("tip", "no body or site '" + printable(request_.tip) + "' in '" + request_.file + "'");
    }
    for (int b = tip_body_; b != base_; b = m_.body_parentid[b]) {
      if (b == 0) {
        throw ParameterError("tip", "'" + printable(request_.tip) + "' is not below the base '" +
                                        printable(request_.base) + "'");
      }
      path_.insert(path_.begin(), b);
    }
    // The base is fixed: nothing between the world and it moves.
    Pose base_in_world;
    std::vector<int> above;
    for (int b = base_; b != 0; b = m_.body_parentid[b]) above.insert(above.begin(), b);
    for (const int b : above) {
      if (m_.body_jntnum[b] > 0) {
        throw ParameterError("base", "the base body '" + printable(name_of(m_, mjOBJ_BODY, base_, "body")) +
                                         "' moves: joint '" +
                                         printable(name_of(m_, mjOBJ_JOINT, m_.body_jntadr[b], "joint")) +
                                         "' lies between it and the world (elbench simulates fixed-base arms; "
                                         "name a body below it as plant.base)");
      }
      base_in_world = base_in_world * local_pose(m_, b);
    }
    out_.gravity = m_.opt.disableflags & mjDSBL_GRAVITY ? V3::Zero() : V3(base_in_world.r.transpose() * v3(m_.opt.gravity));
  }

  /// Where body b's frame is: the description body it rides on (−1: the
  /// base) and its pose in that body's frame F.
  struct Frame {
    int body = -1;
    Pose pose;
  };

  SpatialInertia& target(int body) {
    if (body >= 0) return out_.description.bodies[static_cast<std::size_t>(body)].inertia;
    out_.description.base_links.emplace_back();
    return out_.description.base_links.back();
  }

  void fold(int b, const Frame& f) {
    if (m_.body_mass[b] > 0) add(target(f.body), in_parent_frame(body_inertia(m_, b), f.pose.r, f.pose.p));
    frames_[b] = f;
  }

  /// The bodies below b off the chain, each at its joints' held values,
  /// folded into the body b rides on.
  void fold_branches(int b, int next_on_path) {
    std::vector<std::pair<int, Pose>> open;
    for (const int c : children_[static_cast<std::size_t>(b)]) {
      if (c != next_on_path) open.push_back({c, frames_[b].pose});
    }
    while (!open.empty()) {
      const auto [c, parent] = open.back();
      open.pop_back();
      Pose pose = parent * local_pose(m_, c);
      bool free = false;
      for (int j = m_.body_jntadr[c]; j < m_.body_jntadr[c] + m_.body_jntnum[c]; ++j) {
        if (m_.jnt_type[j] == mjJNT_FREE) free = true;
        if (m_.jnt_type[j] != mjJNT_SLIDE && m_.jnt_type[j] != mjJNT_HINGE) continue;  // a ball: held at rest
        const std::string name = name_of(m_, mjOBJ_JOINT, j, "joint");
        const double ref = m_.qpos0[m_.jnt_qposadr[j]];
        const auto held = request_.locked_joints.find(name);
        const double at = held == request_.locked_joints.end() ? ref : held->second;
        if (held != request_.locked_joints.end()) used_locks_.insert(name);
        pose = pose * joint_motion(m_, j, at - ref);
        held_ += (held_.empty() ? "" : ", ") + printable(name);
      }
      if (free) {
        left_out_ += (left_out_.empty() ? "" : ", ") + printable(name_of(m_, mjOBJ_BODY, c, "body"));
        continue;
      }
      fold(c, {frames_[b].body, pose});  // the body's frame, where its children hang
      folded_ += (folded_.empty() ? "" : ", ") + printable(name_of(m_, mjOBJ_BODY, c, "body"));
      for (const int g : children_[static_cast<std::size_t>(c)]) open.push_back({g, pose});
    }
  }

  void walk() {
    ChainDescription& d = out_.description;
    frames_[base_] = {-1, Pose{}};
    if (base_ != 0 && m_.body_mass[base_] > 0) d.base_links.push_back(body_inertia(m_, base_));
    fold_branches(base_, path_.empty() ? -1 : path_.front());
    int current = -1;
    Pose fixed;  // the body's frame in F of the body before it (the base's before the first joint)
    for (std::size_t k = 0; k < path_.size(); ++k) {
      const int b = path_[k];
      fixed = fixed * local_pose(m_, b);
      const int first = m_.body_jntadr[b], count = m_.body_jntnum[b];
      for (int j = first; j < first + count; ++j) {
        const std::string name = name_of(m_, mjOBJ_JOINT, j, "joint");
        if (m_.jnt_type[j] != mjJNT_HINGE && m_.jnt_type[j] != mjJNT_SLIDE) {
          throw ParameterError("tip", "joint '" + printable(name) + "' between base and tip is a " +
                                          (m_.jnt_type[j] == mjJNT_FREE ? "free" : "ball") +
                                          " joint: elbench simulates fixed-base arms of hinge and slide joints");
        }
        if (d.bodies.size() >= static_cast<std::size_t>(kMaxJoints)) {
          throw ParameterError("tip", "the chain to '" + printable(request_.tip) + "' has more than " +
                                          std::to_string(kMaxJoints) + " joints; elbench simulates at most " +
                                          std::to_string(kMaxJoints));
        }
        // MuJoCo moves a joint by q − ref: F(q) = F₀ · motion(−ref) · motion(q).
        const Pose at_zero = (j == first ? fixed : Pose{}) * joint_motion(m_, j, -m_.qpos0[m_.jnt_qposadr[j]]);
        ChainDescription::Body body;
        body.joint = name;
        body.rotation0 = at_zero.r;
        body.translation0 = at_zero.p;
        const V3 axis = v3(m_.jnt_axis + 3 * j).normalized();
        body.prismatic = m_.jnt_type[j] == mjJNT_SLIDE;
        body.angular = body.prismatic ? V3::Zero() : axis;
        body.linear = body.prismatic ? axis : V3(v3(m_.jnt_pos + 3 * j).cross(axis));
        d.bodies.push_back(body);
        chain_joints_.push_back(j);
        current = static_cast<int>(d.bodies.size()) - 1;
      }
      if (count > 0) fixed = Pose{};
      fold(b, {current, fixed});
      fold_branches(b, k + 1 < path_.size() ? path_[k + 1] : -1);
    }
    if (d.bodies.empty()) {
      throw ParameterError("tip", "no joint moves '" + printable(request_.tip) + "' against the base: nothing to control");
    }
    const Frame& tip = frames_.at(tip_body_);
    d.tip = tip.pose.p + tip.pose.r * tip_point_;
    place_payload();
    for (const auto& [name, value] : request_.locked_joints) {
      if (!used_locks_.count(name)) {
        throw ParameterError("locked_joints." + name, "no joint '" + printable(name) + "' off the chain in '" +
                                                          request_.file + "' (joints on the chain are simulated, not held)");
      }
    }
    if (!folded_.empty()) {
      out_.notes.push_back("bodies off the chain folded into the links they hang from: " + folded_ +
                           (held_.empty() ? "" : "; their joints held (at their reference, or locked_joints): " + held_));
    }
    if (!left_out_.empty()) out_.notes.push_back("free bodies left out (they are not part of the arm): " + left_out_);
  }

  void place_payload() {
    const std::string& name = request_.payload_body;
    const int body = name.empty() ? tip_body_ : mj_name2id(&m_, mjOBJ_BODY, name.c_str());
    if (body < 0 || !frames_.count(body)) {
      throw ParameterError("payload_body", "'" + printable(name) + "' is not a body of the arm below the base");
    }
    const V3 offset = request_.payload_offset ? *request_.payload_offset : body == tip_body_ ? tip_point_ : V3::Zero();
    const V3 k = request_.payload_gyration;
    // 1 kg at `offset` with principal moments k_x², k_y², k_z² about it.
    SpatialInertia p;
    p.mass = 1.0;
    p.first_moment = offset;
    p.rotational = V3(k.x() * k.x(), k.y() * k.y(), k.z() * k.z()).asDiagonal();
    p.rotational += offset.squaredNorm() * M3::Identity() - offset * offset.transpose();
    const Frame& f = frames_.at(body);
    out_.description.payload_body = f.body;
    out_.description.unit_payload = in_parent_frame(p, f.pose.r, f.pose.p);
  }

  /// Per chain joint: limits, effort from its actuators, damping, armature, friction loss, the home pose.
  void joint_facts() {
    const auto n = static_cast<int>(chain_joints_.size());
    ChainJoints& js = out_.joints;
    js.lower = Vector::Constant(n, -std::numeric_limits<double>::infinity());
    js.upper = Vector::Constant(n, std::numeric_limits<double>::infinity());
    js.effort = Vector::Zero(n);
    out_.damping = out_.armature = out_.frictionloss = Vector::Zero(n);
    for (int i = 0; i < n; ++i) {
      const int j = chain_joints_[static_cast<std::size_t>(i)];
      const int dof = m_.jnt_dofadr[j];
      js.names.push_back(out_.description.bodies[static_cast<std::size_t>(i)].joint);
      js.prismatic.push_back(m_.jnt_type[j] == mjJNT_SLIDE);
      if (m_.jnt_limited[j]) js.lower[i] = m_.jnt_range[2 * j], js.upper[i] = m_.jnt_range[2 * j + 1];
      if (m_.jnt_stiffness[j] != 0.0) {
        throw ParameterError("tip", "joint '" + printable(js.names.back()) + "' on the chain has a spring (stiffness " +
                                         describe(m_.jnt_stiffness[j]) +
                                         "), which elbench does not model: remove it, or model it as a disturbance");
      }
      out_.damping[i] = m_.dof_damping[dof];
      out_.armature[i] = m_.dof_armature[dof];
      out_.frictionloss[i] = m_.dof_frictionloss[dof];
      bool limited = false;
      for (int a = 0; a < m_.nu; ++a) {
        if (m_.actuator_trntype[a] != mjTRN_JOINT || m_.actuator_trnid[2 * a] != j) continue;
        const double gear = std::abs(m_.actuator_gear[6 * a]);
        const mjtNum* range = m_.actuator_forcerange + 2 * a;
        const mjtNum* ctrl = m_.actuator_ctrlrange + 2 * a;
        if (m_.actuator_forcelimited[a]) {
          js.effort[i] += gear * std::max(std::abs(range[0]), std::abs(range[1]));
          limited = true;
        } else if (m_.actuator_gaintype[a] == mjGAIN_FIXED && m_.actuator_biastype[a] == mjBIAS_NONE &&
                   m_.actuator_ctrllimited[a]) {  // a motor: force = gain · ctrl
          js.effort[i] += gear * std::abs(m_.actuator_gainprm[mjNGAIN * a]) * std::max(std::abs(ctrl[0]), std::abs(ctrl[1]));
          limited = true;
        } else {
          limited = false;
          break;
        }
      }
      if (!limited) js.effort[i] = std::numeric_limits<double>::infinity();
    }
    if (m_.nkey > 0) {
      int key = 0;
      for (int k = 0; k < m_.nkey; ++k) {
        if (name_of(m_, mjOBJ_KEY, k, "") == "home") key = k;
      }
      Vector home(n);
      for (int i = 0; i < n; ++i) home[i] = m_.key_qpos[key * m_.nq + m_.jnt_qposadr[chain_joints_[static_cast<std::size_t>(i)]]];
      out_.home = home;
    }
  }

  /// Equality constraints and tendons bind joints to each other: on the
  /// chain they make it another system; off it, they are left out with
  /// the bodies they act on held.
  void check_couplings() {
    std::set<int> on_chain(chain_joints_.begin(), chain_joints_.end());
    std::set<int> chain_bodies(path_.begin(), path_.end());
    const auto refuse = [&](const std::string& what) {
      throw ParameterError("tip", what + " couples joints of the chain; elbench simulates an open chain (remove it, "
                                          "or end the chain before it)");
    };
    for (int e = 0; e < m_.neq; ++e) {
      const int a = m_.eq_obj1id[e], b = m_.eq_obj2id[e];
      const bool joints = m_.eq_type[e] == mjEQ_JOINT;
      const bool bodies = m_.eq_type[e] == mjEQ_CONNECT || m_.eq_type[e] == mjEQ_WELD;
      if ((joints && (on_chain.count(a) || on_chain.count(b))) || (bodies && (chain_bodies.count(a) || chain_bodies.count(b)))) {
        refuse("equality constraint '" + printable(name_of(m_, mjOBJ_EQUALITY, e, "equality")) + "'");
      }
    }
    for (int w = 0; w < m_.nwrap; ++w) {
      const int obj = m_.wrap_objid[w];
      const bool joint = m_.wrap_type[w] == mjWRAP_JOINT && on_chain.count(obj);
      const bool site = m_.wrap_type[w] == mjWRAP_SITE && chain_bodies.count(m_.site_bodyid[obj]);
      if (joint || site) {
        int tendon = 0;
        while (tendon + 1 < m_.ntendon && m_.tendon_adr[tendon + 1] <= w) ++tendon;
        refuse("tendon '" + printable(name_of(m_, mjOBJ_TENDON, tendon, "tendon")) + "'");
      }
    }
  }

  const mjModel& m_;
  const MjcfChainRequest& request_;
  MjcfChain out_;
  int base_ = 0, tip_body_ = 0;
  V3 tip_point_ = V3::Zero();
  std::vector<int> path_;          ///< the bodies from below the base to the tip's
  std::vector<int> chain_joints_;  ///< MuJoCo's joint ids, base to tip
  std::vector<std::vector<int>> children_;  ///< each body's children, by id
  std::map<int, Frame> frames_;
  std::set<std::string> used_locks_;
  std::string folded_, held_, left_out_;
};

/// The files the model names, refused when the file is no MJCF.
MjcfAssets mjcf_assets(const std::string& file) {
  MjcfAssets assets = scan_mjcf_assets(file);
  if (assets.root == "robot") {
    throw ParameterError("file", "'" + file + "' is a URDF, not an MJCF file: read it with plant: {model: urdf, "
                                     "file: ..., tip: LINK}");
  }
  if (assets.root != "mujoco") {
    throw ParameterError("file", "'" + file + "' is not an MJCF file: its root element is <" + printable(assets.root) +
                                     ">, not <mujoco>");
  }
  return assets;
}

/// The bodies whose mass or inertia moves with the stand-ins' size: MuJoCo
/// took it from the missing meshes.
std::string bodies_from_meshes(const mjModel& a, const mjModel& b) {
  std::string found;
  for (int k = 1; k < a.nbody; ++k) {
    bool same = a.body_mass[k] == b.body_mass[k];
    for (int i = 0; i < 3; ++i) same = same && a.body_inertia[3 * k + i] == b.body_inertia[3 * k + i];
    if (!same) found += (found.empty() ? "'" : ", '") + printable(name_of(a, mjOBJ_BODY, k, "body")) + "'";
  }
  return found;
}

}  // namespace

MjcfChain read_mjcf_chain(const MjcfChainRequest& request) {
  const MjcfAssets assets = mjcf_assets(request.file);
  std::string warnings;
  const ModelPtr m = load(request.file, assets.missing_meshes, 0.01, warnings);
  MjcfChain chain = Reader(*m, request).read();
  if (!assets.missing_meshes.empty()) {
    std::string ignored;
    const ModelPtr larger = load(request.file, assets.missing_meshes, 0.02, ignored);
    if (const std::string bodies = bodies_from_meshes(*m, *larger); !bodies.empty()) {
      throw ParameterError("file", "bod" + std::string(bodies.find(',') == std::string::npos ? "y " : "ies ") + bodies +
                                       " of '" + request.file + "' take their inertia from meshes the folder does not "
                                       "hold (" + printable(assets.missing_meshes.front()) +
                                       (assets.missing_meshes.size() > 1 ? ", …" : "") +
                                       "): ship the meshes beside the model, or give the bodies an <inertial>");
    }
    std::string list;
    for (std::size_t i = 0; i < assets.missing_meshes.size() && i < 3; ++i) {
      list += (i ? ", " : "") + printable(assets.missing_meshes[i]);
    }
    if (assets.missing_meshes.size() > 3) list += ", … (" + std::to_string(assets.missing_meshes.size()) + " in all)";
    chain.notes.push_back("meshes the folder does not hold were stood in for: the dynamics take every body's "
                          "<inertial>, not its meshes (" + list + ")");
  }
  if (!warnings.empty()) chain.notes.push_back("MuJoCo warns: " + printable(warnings));
  return chain;
}

std::vector<MjcfBody> mjcf_bodies(const std::string& file) {
  const std::shared_ptr<mjModel> m = compile_mjcf(file);
  static const char* const types[] = {"free", "ball", "slide", "hinge"};
  std::vector<MjcfBody> bodies;
  for (int b = 0; b < m->nbody; ++b) {
    MjcfBody body{name_of(*m, mjOBJ_BODY, b, "body"), b ? m->body_parentid[b] : -1, {}, m->body_mass[b], {}};
    for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      body.joints.push_back({name_of(*m, mjOBJ_JOINT, j, "joint"), types[m->jnt_type[j]]});
    }
    bodies.push_back(std::move(body));
  }
  for (int s = 0; s < m->nsite; ++s) bodies[static_cast<std::size_t>(m->site_bodyid[s])].sites.push_back(name_of(*m, mjOBJ_SITE, s, "site"));
  return bodies;
}

std::shared_ptr<mjModel_> compile_mjcf(const std::string& file) {
  std::string warnings;
  return load(file, mjcf_assets(file).missing_meshes, 0.01, warnings);
}

}  // namespace elbench::model
