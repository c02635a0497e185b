// DenseQp against facts that do not come from it: the KKT conditions, the
// clip that solves a separable box QP exactly, the linear KKT system of an
// equality-constrained QP. (test/qp/qp_cvxopt_test.py judges it against
// cvxopt on 1000+ problems.)
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

#include "elbench/qp/dense_qp.hpp"

using elbench::qp::DenseQp;
using elbench::qp::QpStatus;

namespace {

struct Problem {
  Eigen::MatrixXd h, c;
  Eigen::VectorXd g, d;
};

/// H = AAᵀ + I/10 (condition ≲ 10³), and m constraints all met at a random
/// x₀, the first `eq` (equalities) and a random share of the others active there.
Problem random_problem(std::mt19937& rng, int n, int m, int eq = 0) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const auto random_matrix = [&](int rows, int cols) {
    Eigen::MatrixXd a(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) a(i, j) = normal(rng);
    return a;
  };
  Problem p;
  const Eigen::MatrixXd a = random_matrix(n, n);
  p.h = a * a.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.g = random_matrix(n, 1) * 10.0;
  p.c = random_matrix(m, n);
  const Eigen::VectorXd x0 = random_matrix(n, 1);
  p.d = p.c * x0;
  for (int i = eq; i < m; ++i) p.d[i] -= uniform(rng) < 0.3 ? 0.0 : uniform(rng);
  return p;
}

/// The largest violation of the KKT conditions of min ½xᵀHx + gᵀx, Cx ≥ d
/// (first `eq` rows =): stationarity, primal and dual feasibility,
/// complementarity, each relative to its terms' size.
double kkt_error(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda, int eq) {
  const Eigen::VectorXd gradient = p.h * x + p.g - p.c.transpose() * lambda;
  const double scale = 1.0 + (p.h * x).cwiseAbs().maxCoeff() + p.g.cwiseAbs().maxCoeff();
  double worst = gradient.cwiseAbs().maxCoeff() / scale;
  const Eigen::VectorXd slack = p.c * x - p.d;
  for (Eigen::Index i = 0; i < slack.size(); ++i) {
    const double size = 1.0 + std::abs(p.d[i]) + p.c.row(i).cwiseAbs().sum() * x.cwiseAbs().maxCoeff();
    if (i < eq) {
      worst = std::max(worst, std::abs(slack[i]) / size);
    } else {
      worst = std::max({worst, -slack[i] / size, -lambda[i] / scale, std::abs(lambda[i] * slack[i]) / (size * scale)});
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("dense QP: random feasible problems meet the KKT conditions", "[qp]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 12, m = trial % 25, eq = std::min(m, trial % 3 == 0 ? n / 2 : 0);
    const Problem p = random_problem(rng, n, m, eq);
    DenseQp qp(n, m);
    REQUIRE(qp.set_hessian(p.h));
    INFO("trial " << trial << ", n " << n << ", m " << m << ", equalities " << eq);
    REQUIRE(qp.solve(p.g, p.c, p.d, eq) == QpStatus::optimal);
    // 1e-9: rounding of a dual method on condition numbers ≲ 10³ is ~1e-13;
    // the bar leaves room and still fails any wrong active set.
    CHECK(kkt_error(p, qp.x(), qp.multipliers(), eq) < 1e-9);
    CHECK(qp.objective() == Approx(0.5 * qp.x().dot(p.h * qp.x()) + p.g.dot(qp.x())).epsilon(1e-12));
  }
}

TEST_CASE("dense QP: a separable box QP is solved by the clip", "[qp]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  const int n = 7;
  Eigen::VectorXd weight(n), target(n), lower(n), upper(n);
  for (int i = 0; i < n; ++i) {
    weight[i] = 0.5 + std::abs(normal(rng));
    target[i] = 3.0 * normal(rng);
    lower[i] = -std::abs(normal(rng));
    upper[i] = std::abs(normal(rng));
  }
  // min Σ wᵢ(xᵢ − targetᵢ)², lower ≤ x ≤ upper, as C x ≥ d: [I; −I] x ≥ [lower; −upper].
  Eigen::MatrixXd c(2 * n, n);
  c << Eigen::MatrixXd::Identity(n, n), -Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd d(2 * n);
  d << lower, -upper;
  DenseQp qp(n, 2 * n);
  REQUIRE(qp.set_hessian((2.0 * weight).asDiagonal().toDenseMatrix()));
  REQUIRE(qp.solve(-2.0 * weight.cwiseProduct(target), c, d) == QpStatus::optimal);
  const Eigen::VectorXd clipped = target.cwiseMax(lower).cwiseMin(upper);
  CHECK((qp.x() - clipped).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("dense QP: equality constraints alone give the KKT system's solution", "[qp]") {
  std::mt19937 rng(3);
  const int n = 6, m = 3;
  const Problem p = random_problem(rng, n, m, m);
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
  kkt.topLeftCorner(n, n) = p.h;
  kkt.topRightCorner(n, m) = -p.c.transpose();
  kkt.bottomLeftCorner(m, n) = p.c;
  Eigen::VectorXd rhs(n + m);
  rhs << -p.g, p.d;
  const Eigen::VectorXd solution = kkt.fullPivLu().solve(rhs);
  DenseQp qp(n, m);
  REQUIRE(qp.set_hessian(p.h));
  REQUIRE(qp.solve(p.g, p.c, p.d, m) == QpStatus::optimal);
  CHECK((qp.x() - solution.head(n)).cwiseAbs().maxCoeff() < 1e-10);
  CHECK((qp.multipliers() - solution.tail(m)).cwiseAbs().maxCoeff() < 1e-10);
  CHECK(qp.active_count() == m);
}

TEST_CASE("dense QP: degenerate constraints (repeated, dependent, redundant equalities) still solve", "[qp]") {
  // min ½‖x − (2, 2)‖², x₁ + x₂ ≤ 1 stated three times, once scaled, and an
  // equality x₁ = x₂ stated twice: the answer is (½, ½).
  Eigen::MatrixXd c(5, 2);
  c << 1, -1, 2, -2, -1, -1, -1, -1, -3, -3;
  Eigen::VectorXd d(5);
  d << 0, 0, -1, -1, -3;
  DenseQp qp(2, 5);
  REQUIRE(qp.set_hessian(Eigen::Matrix2d::Identity()));
  const Eigen::VectorXd g = Eigen::Vector2d(-2, -2);
  REQUIRE(qp.solve(g, c, d, 2) == QpStatus::optimal);
  CHECK((qp.x() - Eigen::Vector2d(0.5, 0.5)).norm() < 1e-14);
  // The multipliers are not unique here; the stationarity they satisfy is.
  CHECK((qp.x() - Eigen::Vector2d(2, 2) - c.transpose() * qp.multipliers()).norm() < 1e-12);
}

TEST_CASE("dense QP: an infeasible problem is an outcome, not a crash", "[qp]") {
  DenseQp qp(2, 3);
  REQUIRE(qp.set_hessian(Eigen::Matrix2d::Identity()));
  Eigen::MatrixXd c(3, 2);
  c << 1, 0, -1, 0, 0, 1;  // x₁ ≥ 1 and x₁ ≤ 0
  const Eigen::VectorXd g = Eigen::VectorXd::Zero(2), d = Eigen::Vector3d(1, 0, -5);
  CHECK(qp.solve(g, c, d) == QpStatus::infeasible);
  const Eigen::MatrixXd zero_row = Eigen::MatrixXd::Zero(1, 2);
  const Eigen::VectorXd one = Eigen::VectorXd::Constant(1, 1.0);
  CHECK(qp.solve(g, zero_row, one) == QpStatus::infeasible);  // 0 ≥ 1
  // Two inconsistent equalities x₁ = 1, x₁ = 2.
  Eigen::MatrixXd e(2, 2);
  e << 1, 0, 1, 0;
  const Eigen::VectorXd e_rhs = Eigen::Vector2d(1, 2);
  CHECK(qp.solve(g, e, e_rhs, 2) == QpStatus::infeasible);
}

TEST_CASE("dense QP: a step limit and a non-convex H are reported", "[qp]") {
  std::mt19937 rng(5);
  const Problem p = random_problem(rng, 8, 20);
  DenseQp qp(8, 20);
  REQUIRE(qp.set_hessian(p.h));
  REQUIRE(qp.solve(p.g, p.c, p.d) == QpStatus::optimal);
  REQUIRE(qp.iterations() > 1);
  qp.set_iteration_limit(1);
  CHECK(qp.solve(p.g, p.c, p.d) == QpStatus::iteration_limit);
  CHECK_FALSE(qp.set_hessian(-Eigen::MatrixXd::Identity(8, 8)));
  CHECK(qp.solve(p.g, p.c, p.d) == QpStatus::not_convex);
  Eigen::MatrixXd asymmetric = Eigen::MatrixXd::Identity(8, 8);
  asymmetric(0, 1) = 0.5;
  CHECK_FALSE(qp.set_hessian(asymmetric));
}

TEST_CASE("dense QP: a warm start changes the steps, not the solution", "[qp]") {
  std::mt19937 rng(13);
  std::normal_distribution<double> normal;
  const Problem p = random_problem(rng, 10, 30);
  DenseQp cold(10, 30), warm(10, 30);
  REQUIRE(cold.set_hessian(p.h));
  REQUIRE(warm.set_hessian(p.h));
  warm.set_warm_start(true);
  int cold_steps = 0, warm_steps = 0;
  Eigen::VectorXd g = p.g;
  for (int tick = 0; tick < 50; ++tick) {  // a slowly moving linear term, as over control ticks
    for (Eigen::Index i = 0; i < g.size(); ++i) g[i] += 0.05 * normal(rng);
    REQUIRE(cold.solve(g, p.c, p.d) == QpStatus::optimal);
    REQUIRE(warm.solve(g, p.c, p.d) == QpStatus::optimal);
    CHECK((cold.x() - warm.x()).cwiseAbs().maxCoeff() < 1e-10);
    cold_steps += cold.iterations();
    warm_steps += warm.iterations();
  }
  CHECK(warm_steps <= cold_steps);
}
