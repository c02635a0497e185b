// A small dense strictly convex QP, solved every control tick by the laws
// that filter or plan torques (cbf_qp, mpc): Goldfarb & Idnani's dual
// active-set method (Math. Programming 27:1-33, 1983), the method of
// quadprog. Chosen over an interior point (Ipopt, cvxopt) because these
// problems are tiny (n ≤ a few dozen), mostly have few active constraints,
// and are solved thousands of times a second: the dual method starts at
// the unconstrained minimum, adds one violated constraint at a time, and
// is exact (to rounding) when it stops; bench/qp_bench.cpp has its times.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace elbench::qp {

enum class QpStatus {
  optimal,          ///< x minimises the problem; multipliers() are its KKT multipliers
  infeasible,       ///< no x satisfies the constraints (the dual is unbounded)
  iteration_limit,  ///< stopped after iteration_limit() steps: x is not a solution
  not_convex,       ///< H is not symmetric positive definite (set_hessian failed)
};

/// "optimal", "infeasible", "iteration limit", "not convex".
const char* status_name(QpStatus s);

/// minimise ½ xᵀHx + gᵀx subject to Cᵢx = dᵢ (the first `equalities` rows)
/// and Cᵢx ≥ dᵢ (the others). Sized once (variables, most constraints):
/// solve() does not allocate, and one object serves one thread.
class DenseQp {
 public:
  DenseQp(int variables, int max_constraints);

  /// Factors H, kept across solves (a law's H is often constant). False,
  /// and every solve not_convex, when H is not symmetric positive definite.
  bool set_hessian(const Eigen::Ref<const Eigen::MatrixXd>& h);

  QpStatus solve(const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::MatrixXd>& c,
                 const Eigen::Ref<const Eigen::VectorXd>& d, int equalities = 0);

  /// The last solve's x (n) and multipliers λ (one per constraint of that
  /// solve): Hx + g = Cᵀλ, λᵢ ≥ 0 for inequalities, 0 where inactive.
  const Eigen::VectorXd& x() const { return x_; }
  Eigen::Ref<const Eigen::VectorXd> multipliers() const { return lambda_.head(constraints_); }
  /// ½ xᵀHx + gᵀx at x().
  double objective() const { return objective_; }
  /// Steps (a constraint added or dropped) the last solve took.
  int iterations() const { return iterations_; }
  /// Constraints active at x() (equalities included).
  int active_count() const { return active_; }

  /// Steps allowed per solve; default 5 (n + m) + 10 for the largest m.
  void set_iteration_limit(int steps) { iteration_limit_ = steps; }
  int iteration_limit() const { return iteration_limit_; }
  /// Warm start: a solve first adds those of the last solve's active
  /// constraints that are violated (consecutive ticks share most of their
  /// active set). It changes the order of steps, never the solution.
  void set_warm_start(bool on) { warm_start_ = on; }

 private:
  /// Adds constraint p (its row times `sign`) to the active set, dropping
  /// constraints as the dual step requires; false with status_ set when it
  /// cannot (infeasible, step limit).
  bool add_constraint(const Eigen::Ref<const Eigen::MatrixXd>& c, const Eigen::Ref<const Eigen::VectorXd>& d, int p,
                      double sign, bool equality);
  void drop_active(int k);
  /// The most violated inequality (warm-start ones first), or −1.
  int most_violated(const Eigen::Ref<const Eigen::MatrixXd>& c, const Eigen::Ref<const Eigen::VectorXd>& d,
                    int equalities);

  int n_, max_constraints_;
  Eigen::MatrixXd h_, j0_;  // H and L⁻ᵀ (H = L Lᵀ)
  bool factored_ = false;
  Eigen::MatrixXd j_, r_;   // J = L⁻ᵀ Q and R of L⁻¹ N = Q [R; 0], N the active normals
  Eigen::VectorXd x_, d_, z_, step_r_, u_, lambda_, slack_, row_norm_;
  std::vector<int> active_index_;    // the constraint in each active slot
  std::vector<double> active_sign_;  // −1 where an equality was added as −Cᵢx ≥ −dᵢ
  std::vector<char> is_active_, was_active_;
  int active_ = 0, constraints_ = 0, equalities_ = 0, iterations_ = 0, iteration_limit_;
  double objective_ = 0.0;
  bool warm_start_ = false;
  QpStatus status_ = QpStatus::optimal;
};

}  // namespace elbench::qp
