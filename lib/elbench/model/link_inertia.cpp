#include "elbench/model/link_inertia.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "elbench/model/parameter_error.hpp"
#include "elbench/model/physical_range.hpp"

namespace elbench::model {
namespace {

Eigen::Matrix3d matrix_of(const urdf::Inertial& in) {
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return i;
}

void set_matrix(urdf::Inertial& in, const Eigen::Matrix3d& i) {
  in.ixx = i(0, 0), in.iyy = i(1, 1), in.izz = i(2, 2);
  in.ixy = i(0, 1), in.ixz = i(0, 2), in.iyz = i(1, 2);
}

std::string moments(const Eigen::Vector3d& p) {
  return describe(p[0]) + ", " + describe(p[1]) + ", " + describe(p[2]) + " kg·m²";
}

std::string give_inertia(const std::string& link) {
  return "link_inertia: {" + link + ": [ixx, iyy, izz, ixy, ixz, iyz]} gives its inertia";
}

/// What is wrong with an inertial no remedy has mended, "" when nothing,
/// and which rule it breaks (what decides the remedies that pass it).
struct InertiaProblem {
  enum class Rule { none, mass, finite, massless, positive_definite, triangle };
  std::string why;
  Rule rule = Rule::none;
};

/// Positive mass with a positive-definite inertia whose principal moments
/// meet the triangle inequality (each at most the sum of the other two), or
/// a massless frame.
InertiaProblem inertia_problem(const urdf::Inertial& in) {
  using R = InertiaProblem::Rule;
  if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) return {"mass " + describe(in.mass) + " kg is not >= 0", R::mass};
  if (in.mass != 0.0 && !(in.mass >= kUrdfLinkMass.low && in.mass <= kUrdfLinkMass.high)) {
    return {"mass " + describe(in.mass) + " kg is neither 0 (a frame) nor within [" + describe(kUrdfLinkMass.low) +
                ", " + describe(kUrdfLinkMass.high) + "] kg (" + kUrdfLinkMass.why + ")",
            R::mass};
  }
  const Eigen::Matrix3d i = matrix_of(in);
  if (!i.allFinite()) return {"its inertia is not finite", R::finite};
  if (in.mass == 0.0) return i.isZero(0.0) ? InertiaProblem{} : InertiaProblem{"it has inertia but no mass", R::massless};
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(p.minCoeff() > 0.0)) {
    return {"its inertia is not positive definite (principal moments " + moments(p) + ")", R::positive_definite};
  }
  // Sorted ascending: the binding inequality is p0 + p1 ≥ p2. A relative
  // slack of 1e-9 lets a thin rod through (p0 tiny but > 0, p1 = p2); an
  // ideal rod (p0 = 0) is not positive definite and is refused above.
  if (p[0] + p[1] < p[2] * (1.0 - 1e-9)) {
    return {"its principal moments " + moments(p) + " break the triangle inequality (" + describe(p[0]) + " + " +
                describe(p[1]) + " < " + describe(p[2]) + "): no rigid body has this inertia",
            R::triangle};
  }
  return {};
}

/// The remedies that would pass an inertia problem, in the scenario's words.
std::string remedies_for(const InertiaProblem& problem, const urdf::Link& link) {
  using R = InertiaProblem::Rule;
  if (problem.rule == R::mass) return "correct the file's <mass>";
  std::string r;
  if (problem.rule == R::triangle) {
    r += "balance_inertia: true sets its principal moments to their mean, as MuJoCo's balanceinertia does; ";
  }
  if (problem.rule == R::positive_definite) {
    r += "bound_inertia: X raises its principal moments to at least X kg·m², as MuJoCo's boundinertia does; ";
  }
  return r + "allow_inconsistent_inertia: true accepts it as given, with a warning; " +
         give_inertia(link.name) + "; or correct the file's <inertial>";
}

}  // namespace

std::string LinkFinding::line() const {
  return "link '" + link + "': " + problem + "; " + outcome + (remedy.empty() ? "" : " (" + remedy + ")");
}

std::vector<LinkFinding> treat_inertial(urdf::Link& link, const InertiaRemedies& r, double reach) {
  std::vector<LinkFinding> found;
  const auto find = [&](std::string problem, std::string outcome, std::string remedy = "", bool refused = false) {
    found.push_back({link.name, std::move(problem), std::move(outcome), std::move(remedy), refused});
  };
  if (const auto given = r.link_inertia.find(link.name); given != r.link_inertia.end()) {
    if (!link.inertial) {
      find("link_inertia gives an inertia to a link without <inertial> (no mass to go with it)", "refused",
           "give the link an <inertial> with its mass, or drop its link_inertia entry", true);
      return found;
    }
    urdf::Inertial& in = *link.inertial;
    const auto& e = given->second;
    find("the file's inertia (ixx, iyy, izz, ixy, ixz, iyz = " + describe(in.ixx) + ", " + describe(in.iyy) + ", " +
             describe(in.izz) + ", " + describe(in.ixy) + ", " + describe(in.ixz) + ", " + describe(in.iyz) + " kg·m²)",
         "replaced by link_inertia's");
    in.ixx = e[0], in.iyy = e[1], in.izz = e[2], in.ixy = e[3], in.ixz = e[4], in.iyz = e[5];
  }
  if (!link.inertial) return found;
  urdf::Inertial& in = *link.inertial;

  if (r.bound_mass > 0.0 && in.mass > 0.0 && in.mass < r.bound_mass) {
    find("mass " + describe(in.mass) + " kg is below bound_mass " + describe(r.bound_mass) + " kg",
         "raised to it (MuJoCo's boundmass)");
    in.mass = r.bound_mass;
  } else if (in.mass > 0.0 && in.mass < kUrdfLinkMass.low) {
    // A frame written with a placeholder mass (a tool frame of 1e-9 kg):
    // taken as massless, as MuJoCo's compiler would drop it, instead of
    // refusing the file outright.
    find("mass " + describe(in.mass) + " kg is below " + describe(kUrdfLinkMass.low) + " kg",
         "taken as a massless frame (its inertia dropped)", "bound_mass: X keeps it as a body of X kg");
    link.inertial.reset();
    return found;
  }

  if (Eigen::Matrix3d i = matrix_of(in); r.bound_inertia > 0.0 && in.mass > 0.0 && i.allFinite()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(i);
    const Eigen::Vector3d p = eigen.eigenvalues();
    if (p.minCoeff() < r.bound_inertia) {
      set_matrix(in, eigen.eigenvectors() * p.cwiseMax(r.bound_inertia).asDiagonal() * eigen.eigenvectors().transpose());
      find("principal moments " + moments(p) + " are below bound_inertia " + describe(r.bound_inertia) + " kg·m²",
           "raised to it, the principal axes kept (MuJoCo's boundinertia)");
    }
  }

  if (const InertiaProblem problem = inertia_problem(in); !problem.why.empty()) {
    if (r.balance_inertia && problem.rule == InertiaProblem::Rule::triangle) {
      // The three principal moments set to their mean, so the inertia about
      // the centre of mass is isotropic, tr(I)/3 · 1, whatever its axes were.
      const double mean = (in.ixx + in.iyy + in.izz) / 3.0;
      set_matrix(in, Eigen::Matrix3d::Identity() * mean);
      find(problem.why, "balanced: its principal moments set to their mean, " + describe(mean) + " kg·m² (balance_inertia)");
    } else if (r.allow_inconsistent_inertia && problem.rule != InertiaProblem::Rule::mass) {  // a mass no option accepts
      find(problem.why, kTakenAsGiven);
    } else {
      find(problem.why, "refused", remedies_for(problem, link), true);
    }
    return found;
  }

  if (in.mass > 0.0) {
    const double largest =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(matrix_of(in), Eigen::EigenvaluesOnly).eigenvalues()[2];
    if (const double k = std::sqrt(largest / in.mass); k > reach) {
      find("a placeholder inertia? " + describe(largest) + " kg·m² on " + describe(in.mass) +
               " kg: its radius of gyration √(I_max/m) = " + describe(k) + " m exceeds the arm's reach (" +
               describe(reach) + " m)",
           "taken as given", give_inertia(link.name) + "; or correct the file's <inertia>");
    }
  }
  return found;
}

}  // namespace elbench::model
