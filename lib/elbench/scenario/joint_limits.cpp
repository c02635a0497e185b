#include "elbench/scenario/joint_limits.hpp"

#include <cmath>

#include "elbench/base/printable.hpp"
#include "elbench/base/units.hpp"
#include "elbench/scenario/node_rules.hpp"

namespace elbench::scenario {
namespace {

// A nanoradian of slack: 175 deg converted to radians may land one ulp past
// a file's 3.0543261909900763.
constexpr double kSlack = 1e-9;

/// lower = upper: a <limit> that gives neither (urdfdom reads 0, 0), not a locked joint.
bool limited(double lower, double upper) { return lower != upper; }

std::string range_text(double lower, double upper) {
  return "[" + describe(lower * kDegPerRad) + ", " + describe(upper * kDegPerRad) + "] deg";
}

/// The description's home pose, when it gives one inside its limits.
std::optional<Vector> home_inside_limits(const model::Plant& plant) {
  const auto home = plant.home_pose();
  const auto limits = plant.position_limits();
  if (!home || !limits) return home;
  for (int i = 0; i < plant.dofs(); ++i) {
    const double lower = limits->lower[i], upper = limits->upper[i];
    if (limited(lower, upper) && !((*home)[i] >= lower - kSlack && (*home)[i] <= upper + kSlack)) return std::nullopt;
  }
  return home;
}

}  // namespace

Vector default_pose(const model::Plant& plant) {
  if (const auto home = home_inside_limits(plant)) return *home;
  Vector q = Vector::Zero(plant.dofs());
  const auto limits = plant.position_limits();
  if (!limits) return q;
  for (int i = 0; i < plant.dofs(); ++i) {
    const double lower = limits->lower[i], upper = limits->upper[i];
    if (!limited(lower, upper) || (lower <= 0.0 && 0.0 <= upper)) continue;
    if (std::isfinite(lower) && std::isfinite(upper)) {
      q[i] = 0.5 * (lower + upper);
    } else {
      q[i] = std::isfinite(lower) ? lower : upper;
    }
  }
  return q;
}

std::string default_pose_note(const model::Plant& plant) {
  if (home_inside_limits(plant)) {
    return "note: the scenario gives no initial pose or reference start: they start at the description's home pose";
  }
  const Vector q = default_pose(plant);
  const auto limits = plant.position_limits();
  std::string moved;
  for (int i = 0; i < plant.dofs(); ++i) {
    if (q[i] == 0.0) continue;
    moved += (moved.empty() ? "" : ", ") + printable(plant.joint_names()[static_cast<std::size_t>(i)]) + " at " +
             describe(q[i] * kDegPerRad) + " deg (its range " + range_text(limits->lower[i], limits->upper[i]) + ")";
  }
  if (moved.empty()) return "";
  return "note: the scenario gives no initial pose or reference start and the arm's zero pose is outside its limits: "
         "they start with " + moved + ", the other joints at 0";
}

void check_position_limits(const YamlNode& top, const Scenario& s) {
  const auto limits = s.plant->position_limits();
  if (!limits) return;
  const auto check = [&](const Vector& q, const std::string& path) {
    int first = -1;
    std::string outside;
    for (int i = 0; i < s.dofs(); ++i) {
      const double lower = limits->lower[i], upper = limits->upper[i];
      if (!limited(lower, upper) || (q[i] >= lower - kSlack && q[i] <= upper + kSlack)) continue;
      if (first < 0) first = i;
      outside += (outside.empty() ? "" : "; ") + std::string("'") +
                 printable(s.plant->joint_names()[static_cast<std::size_t>(i)]) + "' at " +
                 describe(q[i] * kDegPerRad) + " deg, its range " + range_text(lower, upper);
    }
    if (first < 0) return;
    // Located at the first offending entry (or the section, for a default the file did not write).
    const std::string key = path + "." + std::to_string(first);
    top.locate(key).renamed(path).fail("outside the joint limits of the plant's description: " + outside);
  };
  check(s.problem.initial.q, "initial.q_deg");
  const auto& reference = s.problem.reference;
  check(reference.start(), "reference.start_deg");
  for (std::size_t k = 0; k < reference.moves().size(); ++k) {
    check(reference.moves()[k].to, "reference.moves." + std::to_string(k) + ".to_deg");
  }
}

}  // namespace elbench::scenario
