#include "elbench/qp/dense_qp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace elbench::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// A constraint counts as violated below −kFeasibility × its scale (|dᵢ|,
/// |Cᵢ|·|x|, 1): well above the rounding of Cᵢx, well below any tolerance
/// a law states.
constexpr double kFeasibility = 1e-12;
/// A new normal whose part outside the active normals' span (in H's metric)
/// is below kDependent of its size is taken as dependent on them.
constexpr double kDependent = 1e-12;

/// A Givens rotation (c, s) with c a + s b = hypot(a, b), −s a + c b = 0.
struct Rotation {
  double c, s, h;
  Rotation(double a, double b) : h(std::hypot(a, b)) {
    c = h > 0.0 ? a / h : 1.0;
    s = h > 0.0 ? b / h : 0.0;
  }
};

/// Columns (i, k) of m ← (c mᵢ + s mₖ, −s mᵢ + c mₖ).
void rotate_columns(Eigen::MatrixXd& m, int i, int k, const Rotation& g) {
  for (Eigen::Index row = 0; row < m.rows(); ++row) {
    const double a = m(row, i), b = m(row, k);
    m(row, i) = g.c * a + g.s * b;
    m(row, k) = -g.s * a + g.c * b;
  }
}

}  // namespace

const char* status_name(QpStatus s) {
  switch (s) {
    case QpStatus::optimal: return "optimal";
    case QpStatus::infeasible: return "infeasible";
    case QpStatus::iteration_limit: return "iteration limit";
    case QpStatus::not_convex: return "not convex";
  }
  return "?";
}

DenseQp::DenseQp(int variables, int max_constraints)
    : n_(variables),
      max_constraints_(max_constraints),
      h_(Eigen::MatrixXd::Zero(variables, variables)),
      j0_(Eigen::MatrixXd::Zero(variables, variables)),
      j_(Eigen::MatrixXd::Zero(variables, variables)),
      r_(Eigen::MatrixXd::Zero(variables, variables)),
      x_(Eigen::VectorXd::Zero(variables)),
      d_(Eigen::VectorXd::Zero(variables)),
      z_(Eigen::VectorXd::Zero(variables)),
      step_r_(Eigen::VectorXd::Zero(variables)),
      u_(Eigen::VectorXd::Zero(variables)),
      lambda_(Eigen::VectorXd::Zero(max_constraints)),
      slack_(Eigen::VectorXd::Zero(max_constraints)),
      row_norm_(Eigen::VectorXd::Zero(max_constraints)),
      active_index_(static_cast<std::size_t>(variables)),
      active_sign_(static_cast<std::size_t>(variables)),
      is_active_(static_cast<std::size_t>(max_constraints)),
      was_active_(static_cast<std::size_t>(max_constraints)),
      iteration_limit_(5 * (variables + max_constraints) + 10) {
  if (variables < 1 || max_constraints < 0) throw std::invalid_argument("DenseQp: needs ≥ 1 variable, ≥ 0 constraints");
}

bool DenseQp::set_hessian(const Eigen::Ref<const Eigen::MatrixXd>& h) {
  if (h.rows() != n_ || h.cols() != n_) throw std::invalid_argument("DenseQp::set_hessian: H must be n × n");
  factored_ = false;
  if (!h.allFinite() || !h.isApprox(h.transpose(), 1e-12)) return false;
  h_ = h;
  const Eigen::LLT<Eigen::MatrixXd> llt(h_);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::MatrixXd l = llt.matrixL();
  if (!(l.diagonal().minCoeff() > 0.0)) return false;
  // L⁻ᵀ: the dual method's J before any constraint is active.
  j0_ = l.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(n_, n_)).transpose();
  factored_ = true;
  return true;
}

QpStatus DenseQp::solve(const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::MatrixXd>& c,
                        const Eigen::Ref<const Eigen::VectorXd>& d, int equalities) {
  const auto m = static_cast<int>(c.rows());
  if (g.size() != n_ || (m > 0 && c.cols() != n_) || d.size() != m || m > max_constraints_ || equalities < 0 ||
      equalities > m) {
    throw std::invalid_argument("DenseQp::solve: sizes (g " + std::to_string(g.size()) + ", C " +
                                std::to_string(c.rows()) + "×" + std::to_string(c.cols()) + ", d " +
                                std::to_string(d.size()) + ") do not fit n = " + std::to_string(n_) + ", m ≤ " +
                                std::to_string(max_constraints_));
  }
  if (constraints_ != m) std::fill(was_active_.begin(), was_active_.end(), 0);  // another problem
  constraints_ = m;
  equalities_ = equalities;
  iterations_ = 0;
  active_ = 0;
  lambda_.head(m).setZero();
  if (!factored_) return status_ = QpStatus::not_convex;
  for (int i = 0; i < m; ++i) row_norm_[i] = c.row(i).norm();
  std::fill(is_active_.begin(), is_active_.begin() + m, 0);
  j_ = j0_;
  // The unconstrained minimum, x = −H⁻¹g = −L⁻ᵀL⁻¹g.
  d_.noalias() = j0_.transpose() * g;
  x_.noalias() = -j0_ * d_;
  status_ = QpStatus::optimal;

  bool ok = true;
  for (int p = 0; p < equalities && ok; ++p) {
    const double s = c.row(p).dot(x_) - d[p];
    ok = add_constraint(c, d, p, s > 0.0 ? -1.0 : 1.0, true);
  }
  while (ok) {
    const int p = most_violated(c, d, equalities);
    if (p < 0) break;
    ok = add_constraint(c, d, p, 1.0, false);
  }
  if (!ok) return status_;

  for (int k = 0; k < active_; ++k) lambda_[active_index_[k]] = active_sign_[k] * u_[k];
  for (int i = 0; i < m; ++i) was_active_[i] = is_active_[i];
  z_.noalias() = h_ * x_;
  objective_ = 0.5 * x_.dot(z_) + g.dot(x_);
  return status_;
}

int DenseQp::most_violated(const Eigen::Ref<const Eigen::MatrixXd>& c, const Eigen::Ref<const Eigen::VectorXd>& d,
                           int equalities) {
  const auto m = static_cast<int>(c.rows());
  slack_.head(m).noalias() = c * x_;
  slack_.head(m) -= d;
  const double x_size = x_.cwiseAbs().maxCoeff();
  int best = -1, best_warm = -1;
  double worst = 0.0, worst_warm = 0.0;
  for (int i = equalities; i < m; ++i) {
    if (is_active_[i]) continue;
    const double scale = 1.0 + std::abs(d[i]) + row_norm_[i] * x_size;
    if (!(slack_[i] < -kFeasibility * scale)) continue;
    // 0ᵀx ≥ dᵢ > 0 is never met; normalised otherwise, so a row's scale
    // does not decide which constraint goes first.
    const double violation = row_norm_[i] > 0.0 ? -slack_[i] / row_norm_[i] : kInf;
    if (violation > worst) worst = violation, best = i;
    if (warm_start_ && was_active_[i] && violation > worst_warm) worst_warm = violation, best_warm = i;
  }
  return best_warm >= 0 ? best_warm : best;
}

bool DenseQp::add_constraint(const Eigen::Ref<const Eigen::MatrixXd>& c, const Eigen::Ref<const Eigen::VectorXd>& d,
                             int p, double sign, bool equality) {
  if (row_norm_[p] == 0.0) {  // 0 = dₚ or 0 ≥ dₚ: met or never
    const bool met = equality ? std::abs(d[p]) <= kFeasibility : d[p] <= kFeasibility;
    if (!met) status_ = QpStatus::infeasible;
    return met;
  }
  double u_new = 0.0;  // the multiplier p has gathered so far
  for (;;) {
    if (++iterations_ > iteration_limit_) {
      status_ = QpStatus::iteration_limit;
      return false;
    }
    const int q = active_;
    d_.noalias() = j_.transpose() * c.row(p).transpose();
    d_ *= sign;
    // z: the primal step, the part of H⁻¹nₚ the active constraints allow;
    // r: how the active multipliers change per unit of p's multiplier.
    z_.noalias() = j_.rightCols(n_ - q) * d_.tail(n_ - q);
    step_r_.head(q) = d_.head(q);
    r_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(step_r_.head(q));

    // Partial (dual) step: the largest before an active inequality's multiplier reaches 0.
    double t_dual = kInf;
    int leaving = -1;
    const double r_scale = q > 0 ? std::max(1.0, step_r_.head(q).cwiseAbs().maxCoeff()) : 1.0;
    for (int k = 0; k < q; ++k) {
      if (active_index_[static_cast<std::size_t>(k)] < equalities_ || !(step_r_[k] > kDependent * r_scale)) continue;  // equalities stay
      const double t = u_[k] / step_r_[k];
      if (t < t_dual) t_dual = t, leaving = k;
    }
    // Full (primal) step: the one that makes constraint p hold with equality.
    const double slack = sign * (c.row(p).dot(x_) - d[p]);
    const double curvature = d_.tail(n_ - q).squaredNorm();  // zᵀnₚ
    const bool dependent = !(curvature > kDependent * kDependent * d_.squaredNorm());
    if (dependent && equality && std::abs(slack) <= kFeasibility * (1.0 + std::abs(d[p]) + row_norm_[p] * x_.cwiseAbs().maxCoeff())) {
      return true;  // an equality the active ones already imply
    }
    const double t_full = dependent ? kInf : std::max(0.0, -slack / curvature);
    const double t = std::min(t_dual, t_full);
    if (t == kInf) {  // nothing to drop and no direction that helps: no x meets them all
      status_ = QpStatus::infeasible;
      return false;
    }
    if (!dependent) x_ += t * z_;
    u_.head(q) -= t * step_r_.head(q);
    u_new += t;
    if (t_full <= t_dual) {
      // Add p: rotate d's tail onto its first entry, the new column of R.
      for (int k = n_ - 1; k > q; --k) {
        const Rotation rot(d_[k - 1], d_[k]);
        d_[k - 1] = rot.h;
        d_[k] = 0.0;
        rotate_columns(j_, k - 1, k, rot);
      }
      r_.col(q).head(q + 1) = d_.head(q + 1);
      active_index_[static_cast<std::size_t>(q)] = p;
      active_sign_[static_cast<std::size_t>(q)] = sign;
      u_[q] = u_new;
      is_active_[static_cast<std::size_t>(p)] = 1;
      ++active_;
      return true;
    }
    drop_active(leaving);
  }
}

void DenseQp::drop_active(int k) {
  const int q = active_;
  is_active_[static_cast<std::size_t>(active_index_[static_cast<std::size_t>(k)])] = 0;
  for (int i = k; i + 1 < q; ++i) {
    r_.col(i).head(q) = r_.col(i + 1).head(q);
    active_index_[static_cast<std::size_t>(i)] = active_index_[static_cast<std::size_t>(i) + 1];
    active_sign_[static_cast<std::size_t>(i)] = active_sign_[static_cast<std::size_t>(i) + 1];
    u_[i] = u_[i + 1];
  }
  // R is now upper Hessenberg from column k: rotate rows (i, i+1) back to
  // triangular, and J's columns with them (L⁻¹N = Q R stays true).
  for (int i = k; i + 1 < q; ++i) {
    const Rotation rot(r_(i, i), r_(i + 1, i));
    for (int col = i; col + 1 < q; ++col) {
      const double a = r_(i, col), b = r_(i + 1, col);
      r_(i, col) = rot.c * a + rot.s * b;
      r_(i + 1, col) = -rot.s * a + rot.c * b;
    }
    rotate_columns(j_, i, i + 1, rot);
  }
  r_.col(q - 1).setZero();
  --active_;
}

}  // namespace elbench::qp
