// What a URDF link's <inertial> may be, what is implausible in one, and the
// remedies a user may ask for instead of editing a vendor's file: those
// MuJoCo's compiler offers (balanceinertia, boundmass, boundinertia), an
// explicit inertia per link, or taking the file as given. The chain reader
// applies them; `elbench check` lists what they find.
#pragma once

#include <array>
#include <map>
#include <string>
#include <urdf_model/link.h>
#include <vector>

namespace elbench::model {

/// A link's inertia about its centre of mass in its <inertial> frame:
/// ixx, iyy, izz, ixy, ixz, iyz (kg·m²), as the URDF writes it.
using InertiaEntries = std::array<double, 6>;

/// What may be done with an implausible inertial; all off by default.
struct InertiaRemedies {
  /// Accept a link whose inertia no rigid body has, with a warning.
  bool allow_inconsistent_inertia = false;
  /// A positive-definite inertia that breaks the triangle inequality gets
  /// its principal moments set to their mean (MuJoCo's balanceinertia).
  bool balance_inertia = false;
  /// kg: a link's positive mass below it is raised to it (boundmass); 0: off.
  double bound_mass = 0.0;
  /// kg·m²: a link's principal moments below it are raised to it, its
  /// principal axes kept (boundinertia); 0: off.
  double bound_inertia = 0.0;
  /// By link name: the inertia to use instead of the file's (a measured or
  /// CAD value for a placeholder), checked like the file's.
  std::map<std::string, InertiaEntries> link_inertia{};
};

/// The outcome of an inconsistent inertia that allow_inconsistent_inertia accepted.
inline const std::string kTakenAsGiven = "taken as given (allow_inconsistent_inertia)";

/// One thing found in a link's inertial and what became of it.
struct LinkFinding {
  std::string link;
  std::string problem;  ///< what the file (or a remedy) gives, and the rule
  std::string outcome;  ///< what the reading did: "refused", or what it changed or kept
  std::string remedy;   ///< the options that pass or mend it; "" when one already did
  bool refused = false;

  /// One line: "link 'L': problem; outcome (remedy)".
  std::string line() const;
};

/// Applies `remedies` to one link's inertial in place (it may be replaced,
/// mended or dropped) and returns what was found, in order; empty when the
/// link is plausible as given. `reach` (m) is the arm's: a radius of
/// gyration √(I_max/m) beyond it is taken for a placeholder, as a link of
/// the arm lies within it. A link with no <inertial> is a frame.
std::vector<LinkFinding> treat_inertial(urdf::Link& link, const InertiaRemedies& remedies, double reach);

}  // namespace elbench::model
