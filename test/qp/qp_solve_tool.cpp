// Reads QPs from stdin and prints DenseQp's answer to each, for
// test/qp/qp_cvxopt_test.py to judge against cvxopt. Each problem, in
// whitespace-separated numbers: n m equalities, then H (n×n, row-major),
// g (n), C (m×n, row-major), d (m). Each answer, one line:
// STATUS ITERATIONS OBJECTIVE x₁…xₙ λ₁…λₘ (status 0 optimal, 1 infeasible,
// 2 iteration limit, 3 not convex; %.17g, so the numbers read back exact).
#include <Eigen/Core>
#include <cstdio>
#include <iostream>

#include "elbench/qp/dense_qp.hpp"

int main() {
  int n = 0, m = 0, equalities = 0;
  while (std::cin >> n >> m >> equalities) {
    Eigen::MatrixXd h(n, n), c(m, n);
    Eigen::VectorXd g(n), d(m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) std::cin >> h(i, j);
    for (int i = 0; i < n; ++i) std::cin >> g[i];
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) std::cin >> c(i, j);
    for (int i = 0; i < m; ++i) std::cin >> d[i];
    if (!std::cin) {
      std::cerr << "qp_solve_tool: a truncated problem\n";
      return 2;
    }
    elbench::qp::DenseQp qp(n, m);
    qp.set_hessian(h);
    const auto status = qp.solve(g, c, d, equalities);
    std::printf("%d %d %.17g", static_cast<int>(status), qp.iterations(), qp.objective());
    for (int i = 0; i < n; ++i) std::printf(" %.17g", qp.x()[i]);
    for (int i = 0; i < m; ++i) std::printf(" %.17g", qp.multipliers()[i]);
    std::printf("\n");
  }
  return 0;
}
