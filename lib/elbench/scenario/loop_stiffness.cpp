#include "elbench/scenario/loop_stiffness.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>

#include "elbench/base/printable.hpp"
#include "elbench/model/payload_schedule.hpp"

namespace elbench::scenario {
namespace {

/// q̈ under one law at a state: the law's torque through the plant.
class LoopAcceleration {
 public:
  LoopAcceleration(const Scenario& s, const control::Controller& law)
      : s_(s), law_(law), n_(s.dofs()), z_(law.z0()), z_rate_(law.adaptive_size()), tau_(n_), q_ref_(n_), qd_ref_(n_),
        qdd_ref_(n_), b_(n_), bd_(n_), bdd_(n_) {}

  /// Loads the reference and the bound at t.
  void at(double t) {
    t_ = t;
    s_.problem.reference.at(t, q_ref_, qd_ref_, qdd_ref_);
    s_.problem.bound.at(t, b_, bd_, bdd_);
    payload_ = model::payload_at(s_.problem.payloads, t);
  }

  /// q̈ at (q, q̇); false where the law cannot be evaluated.
  bool operator()(ConstVecRef q, ConstVecRef qd, Vector& qdd) {
    const control::ControlInput in{t_, q, qd, q_ref_, qd_ref_, qdd_ref_, b_, bd_, bdd_};
    try {
      if (law_.evaluate(in, z_, tau_, z_rate_) != control::ControlStatus::ok || !tau_.allFinite()) return false;
    } catch (const std::exception&) {
      return false;  // a law that raises (a plugin's bug) is its run's to report, with its name
    }
    s_.plant->forward_dynamics(q, qd, tau_, payload_, qdd);
    return qdd.allFinite();
  }

  const Vector& q_ref() const { return q_ref_; }
  const Vector& qd_ref() const { return qd_ref_; }

 private:
  const Scenario& s_;
  const control::Controller& law_;
  int n_;
  double t_ = 0.0, payload_ = 0.0;
  Vector z_, z_rate_, tau_, q_ref_, qd_ref_, qdd_ref_, b_, bd_, bdd_;
};

/// The largest |λ| of [[0, I], [∂q̈/∂q, ∂q̈/∂q̇]] at the reference, or −1
/// where the law cannot be evaluated there.
double largest_rate(LoopAcceleration& acc, int n) {
  Matrix j = Matrix::Zero(2 * n, 2 * n);
  j.topRightCorner(n, n).setIdentity();
  Vector x(2 * n), up(n), down(n);
  x << acc.q_ref(), acc.qd_ref();
  for (int k = 0; k < 2 * n; ++k) {
    // A step well inside a law's boundary layer (a millidegree's): its slope there is the loop's.
    const double h = 1e-7 * std::max(1.0, std::abs(x[k]));
    Vector plus = x, minus = x;
    plus[k] += h, minus[k] -= h;
    if (!acc(plus.head(n), plus.tail(n), up) || !acc(minus.head(n), minus.tail(n), down)) return -1.0;
    j.block(n, k, n, 1) = (up - down) / (2 * h);
  }
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Matrix>(j, false).eigenvalues();
  if (!eigenvalues.allFinite()) return -1.0;
  return eigenvalues.cwiseAbs().maxCoeff();
}

/// The median time of one right-hand side at the reference's start (s).
double rhs_cost(LoopAcceleration& acc, int n) {
  acc.at(0.0);
  Vector qdd(n);
  std::vector<double> batches;
  for (int b = 0; b < 5; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 100; ++k) acc(acc.q_ref(), acc.qd_ref(), qdd);
    batches.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 100);
  }
  std::sort(batches.begin(), batches.end());
  return batches[batches.size() / 2];
}

}  // namespace

std::vector<LoopStiffness> loop_stiffness(const Scenario& s, const std::vector<ControllerSpec>& laws) {
  const int n = s.dofs();
  std::vector<LoopStiffness> out;
  for (const ControllerSpec& spec : laws) {
    LoopStiffness loop{spec.name};
    LoopAcceleration acc(s, *spec.law);
    constexpr int kTimes = 10;
    for (int k = 0; k <= kTimes; ++k) {
      const double t = s.simulation.duration * k / kTimes;
      acc.at(t);
      const double rate = largest_rate(acc, n);
      if (rate < 0.0) continue;
      if (!loop.evaluated || rate > loop.rate) loop.rate = rate, loop.time = t;
      loop.evaluated = true;
    }
    if (loop.evaluated) loop.rhs_cost = rhs_cost(acc, n);
    out.push_back(loop);
  }
  return out;
}

double least_steps(const Scenario& s, const LoopStiffness& loop) {
  return std::ceil(s.simulation.duration / std::min(s.simulation.max_step, loop.explicit_step()));
}

double least_run_time(const Scenario& s, const LoopStiffness& loop) { return least_steps(s, loop) * 6 * loop.rhs_cost; }

std::string slow_loop_note(const Scenario& s, const std::vector<ControllerSpec>& laws) {
  std::vector<ControllerSpec> explicit_laws;
  for (const ControllerSpec& spec : laws) {
    if ((spec.integrator.empty() ? s.simulation.integrator : spec.integrator) == "dopri5") explicit_laws.push_back(spec);
  }
  std::string slow;
  for (const LoopStiffness& loop : loop_stiffness(s, explicit_laws)) {
    if (!loop.evaluated || least_steps(s, loop) < kSlowSteps) continue;
    char text[160];
    std::snprintf(text, sizeof text, "%s%s (loop rate %.3g 1/s: %.2g steps, at least %.0f s here)",
                  slow.empty() ? "" : ", ", printable(loop.law).c_str(), loop.rate, least_steps(s, loop),
                  least_run_time(s, loop));
    slow += text;
  }
  if (slow.empty()) return "";
  return "note: " + printable(s.name) + ": slow runs ahead, each law's loop linearised on the reference: " + slow +
         "; elbench check says why (a stiff joint's armature, high gains, or an implicit integrator: "
         "controllers.NAME.integrator=cvode_bdf)";
}

}  // namespace elbench::scenario
