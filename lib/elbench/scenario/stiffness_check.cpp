#include "elbench/scenario/stiffness_check.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cstdio>
#include <limits>

#include "elbench/base/printable.hpp"
#include "elbench/base/say_once.hpp"
#include "elbench/scenario/node_rules.hpp"

namespace elbench::scenario {

std::vector<JointStiffness> joint_stiffness(const Scenario& s) {
  const int n = s.dofs();
  std::vector<JointStiffness> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    out[static_cast<std::size_t>(i)].joint = s.plant->joint_names()[static_cast<std::size_t>(i)];
    out[static_cast<std::size_t>(i)].inertia = std::numeric_limits<double>::infinity();
  }
  Vector q(n), qd(n), qdd(n);
  Matrix m(n, n);
  const Matrix identity = Matrix::Identity(n, n);
  constexpr int kPoses = 100;
  for (int k = 0; k <= kPoses; ++k) {
    const double t = s.simulation.duration * k / kPoses;
    s.problem.reference.at(t, q, qd, qdd);
    s.plant->mass_matrix(q, 0.0, m);
    const Eigen::LLT<Matrix> llt(m);
    if (llt.info() != Eigen::Success) continue;  // the plant refuses such an M itself, at its run
    const Matrix inverse = llt.solve(identity);
    for (int i = 0; i < n; ++i) {
      auto& joint = out[static_cast<std::size_t>(i)];
      if (1.0 / inverse(i, i) < joint.inertia) joint.inertia = 1.0 / inverse(i, i), joint.time = t;
    }
  }
  const Vector amplitude = s.problem.disturbance.amplitude(n);
  for (int i = 0; i < n; ++i) {
    auto& joint = out[static_cast<std::size_t>(i)];
    joint.acceleration = amplitude[i] / joint.inertia;
  }
  return out;
}

std::string stiffness_warning(const Scenario& s) {
  std::string stiff;
  for (const JointStiffness& joint : joint_stiffness(s)) {
    if (!joint.stiff()) continue;
    char line[240];
    std::snprintf(line, sizeof line,
                  "\n  %s: %.3g kg·m², a unit gain's loop rate %.3g 1/s (explicit steps under %.2g s);"
                  "\n    an armature of %.2g kg·m² lifts it to %g",
                  printable(joint.joint).c_str(), joint.inertia, joint.rate(), joint.explicit_step(),
                  joint.armature_to_lift(), kStiffInertia);
    stiff += line;
  }
  if (stiff.empty()) return "";
  return "warning: " + printable(s.name) + ": a stiff arm: effective inertia 1/(M⁻¹)_ii on the reference under " +
         describe(kStiffInertia) + " kg·m²\n  (every law's loop is stiff there; a run may take minutes):" + stiff +
         "\n  (plant.armature: a motor's reflected inertia, which a URDF cannot carry)";
}

void warn_if_stiff(const Scenario& s) {
  if (const std::string warning = stiffness_warning(s); !warning.empty()) say_once(warning);
}

}  // namespace elbench::scenario
