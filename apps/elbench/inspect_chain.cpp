#include "inspect_chain.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "elbench/base/printable.hpp"
#include "elbench/base/units.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/scenario/joint_limits.hpp"

namespace elbench::cli {
namespace {

/// A per-joint pose from --q-deg (degrees, or metres for a prismatic joint),
/// or the arm's default pose, a scenario's (scenario/joint_limits.hpp).
Vector pose(const po::variables_map& vm, const model::ChainJoints& joints, const model::Plant& plant) {
  const auto n = static_cast<Eigen::Index>(joints.names.size());
  if (!vm.count("q-deg")) return scenario::default_pose(plant);
  Vector q(n);
  const auto given = vm["q-deg"].as<std::vector<double>>();
  if (given.size() != static_cast<std::size_t>(n)) {
    throw UsageError("--q-deg: needs " + std::to_string(n) + " values, one per joint, got " + std::to_string(given.size()));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double v = given[static_cast<std::size_t>(i)];
    if (!std::isfinite(v)) throw UsageError("--q-deg: value " + std::to_string(i + 1) + " is not a finite number");
    q[i] = joints.prismatic[static_cast<std::size_t>(i)] ? v : v / kDegPerRad;
  }
  return q;
}

/// The joints a pose puts outside the file's limits, as a note ("" when none):
/// M and G are still shown there (a look at the model), but no scenario may start there.
std::string outside_limits_note(const Vector& q, const model::ChainJoints& joints) {
  std::string outside;
  for (std::size_t i = 0; i < joints.names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double lower = joints.lower[k], upper = joints.upper[k];
    if (lower == upper || (q[k] >= lower - 1e-9 && q[k] <= upper + 1e-9)) continue;  // lower = upper: no <limit> values
    const double scale = joints.prismatic[i] ? 1.0 : kDegPerRad;
    outside += (outside.empty() ? "" : ", ") + printable(joints.names[i]) + " (" + describe(q[k] * scale) +
               " outside [" + describe(lower * scale) + ", " + describe(upper * scale) + "])";
  }
  return outside.empty() ? "" : "note: this pose is outside the file's joint limits: " + outside +
                                    "; a scenario may not start or move there";
}

std::string limit_text(double v, bool prismatic) {
  if (std::isinf(v)) return "—";
  std::ostringstream s;
  s << std::setprecision(4) << (prismatic ? v : v * kDegPerRad);
  return s.str();
}

}  // namespace

void print_joint_table(std::ostream& out, const model::ChainJoints& joints,
                       const std::vector<std::pair<std::string, Vector>>& columns) {
  out << "chain: " << joints.names.size() << " moving joints\n"
      << "  " << std::left << std::setw(24) << "joint" << std::right << std::setw(10) << "lower" << std::setw(10) << "upper"
      << std::setw(12) << "effort";
  for (const auto& [header, values] : columns) out << io::pad(header, 13);
  out << "   (limits in deg, or m for a prismatic joint)\n";
  for (std::size_t i = 0; i < joints.names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const bool prismatic = joints.prismatic[i];
    out << "  " << io::pad(printable(joints.names[i]), 24, false) << io::pad(limit_text(joints.lower[k], prismatic), 10)
        << io::pad(limit_text(joints.upper[k], prismatic), 10) << io::pad(limit_text(joints.effort[k], true), 12);
    for (const auto& [header, values] : columns) out << io::pad(describe(values[k]), 13);
    out << "\n";
  }
}

void print_dynamics(std::ostream& out, const po::variables_map& vm, const model::Plant& plant,
                    const model::ChainJoints& joints) {
  const Vector q = pose(vm, joints, plant);
  const auto n = plant.dofs();
  Matrix m(n, n);
  Vector g(n);
  plant.mass_matrix(q, 0.0, m);
  plant.gravity(q, 0.0, g);
  const Eigen::IOFormat rows(4, 0, "  ", "\n", "  ", "");
  Vector shown = q;
  for (Eigen::Index i = 0; i < n; ++i) shown[i] *= joints.prismatic[static_cast<std::size_t>(i)] ? 1.0 : kDegPerRad;
  out << "at q = [" << shown.transpose().format(Eigen::IOFormat(4, 0, ", ", "", "", "")) << "] (deg, or m):\n"
      << "M(q) (kg·m²):\n" << m.format(rows) << "\nG(q) (N·m):\n" << g.transpose().format(rows) << "\n";
  if (const std::string note = outside_limits_note(q, joints); !note.empty()) out << note << "\n";
}

std::map<std::string, double> locked_joints(const po::variables_map& vm) {
  std::map<std::string, double> locked;
  if (!vm.count("lock")) return locked;
  for (const auto& entry : vm["lock"].as<std::vector<std::string>>()) {
    const auto eq = entry.find('=');
    std::size_t used = 0;
    double value = 0.0;
    try {
      if (eq == std::string::npos) throw std::invalid_argument("no =");
      value = std::stod(entry.substr(eq + 1), &used);
    } catch (const std::exception&) {
      throw UsageError("--lock: '" + entry + "' is not NAME=VALUE");
    }
    if (used != entry.size() - eq - 1 || !std::isfinite(value)) throw UsageError("--lock: '" + entry + "' is not NAME=VALUE");
    locked[entry.substr(0, eq)] = value;
  }
  return locked;
}

}  // namespace elbench::cli
