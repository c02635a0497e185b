#include "elbench/scenario/read_task_constraint.hpp"

#include <cmath>
#include <string>

#include "elbench/model/tip_kinematics.hpp"
#include "elbench/scenario/node_rules.hpp"

namespace elbench::scenario {
namespace {
constexpr double kMetresPerMm = 1e-3;
constexpr const char* kAxes[] = {"x", "y", "z"};
}  // namespace

void read_constraint(const YamlNode& n, Scenario& s) {
  const std::string space = n.find("space") ? n.get("space").text() : "joint";
  if (space == "joint") {
    n.expect_keys({"space"});  // the joints' bound is `bounds:`
    return;
  }
  if (space != "task") n.locate("space").fail("must be joint or task, got '" + space + "'");
  n.expect_keys({"space", "rho0_mm", "rho_ss_mm", "omega"});
  const model::TipKinematics* tip = s.plant->tip();
  if (!tip) n.locate("space").fail("a task-space box needs the plant's tip; a " + s.plant->type() + " plant has none");
  // One number for every axis, or one per base axis x, y, z.
  control::ErrorBound b;
  b.rho0 = Vector::Constant(3, 100 * kMetresPerMm);
  b.rho_ss = Vector::Constant(3, 10 * kMetresPerMm);
  b.omega = Vector::Constant(3, 0.1);
  optional(n, "rho0_mm", [&](const YamlNode& v) { b.rho0 = per_joint(v, 3, kMetresPerMm, positive, true); });
  optional(n, "rho_ss_mm", [&](const YamlNode& v) { b.rho_ss = per_joint(v, 3, kMetresPerMm, positive, true); });
  optional(n, "omega", [&](const YamlNode& v) { b.omega = per_joint(v, 3, 1.0, nonnegative, true); });
  const int dofs = s.dofs();
  Vector q_ref(dofs), qd_ref(dofs), qdd_ref(dofs);
  s.problem.reference.at(0.0, q_ref, qd_ref, qdd_ref);
  const Eigen::Vector3d e0 = tip->position(s.problem.initial.q) - tip->position(q_ref);
  for (int k = 0; k < 3; ++k) {
    const std::string idx = std::to_string(k);
    if (b.rho_ss[k] > b.rho0[k]) {
      n.locate("rho_ss_mm." + idx).fail("must be <= rho0_mm." + idx + " (" + describe(b.rho0[k] / kMetresPerMm) +
                                        "), got " + describe(b.rho_ss[k] / kMetresPerMm));
    }
    if (std::abs(e0[k]) >= b.rho0[k]) {
      const YamlNode at = n.find("rho0_mm") ? n.locate("rho0_mm." + idx) : n;
      at.renamed(n.path() + ".rho0_mm." + idx)
          .fail(std::string("must exceed the tip's initial error on ") + kAxes[k] + ", |p(q0) - p(q_d(0))| = " +
                describe(std::abs(e0[k]) / kMetresPerMm) + " mm, got " + describe(b.rho0[k] / kMetresPerMm));
    }
  }
  s.problem.task_bound = b;
}

}  // namespace elbench::scenario
