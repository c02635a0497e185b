// The dense QP at the sizes the laws solve every tick: cbf_qp's (n joints:
// accelerations and one slack each; barrier, slack and torque-box rows) and
// a condensed MPC's (N steps × n inputs with input and state boxes). The
// problems are built outside the timed loop; each iteration is one solve.
#include <Eigen/Dense>
#include <benchmark/benchmark.h>
#include <random>

#include "elbench/qp/dense_qp.hpp"

namespace {

using elbench::qp::DenseQp;
using elbench::qp::QpStatus;

/// cbf_qp's QP at n joints, with the arm's mass matrix a random SPD one of
/// inertias ~1 kg·m²: variables (u, δ), rows uᵢ + δᵢ ≥ lᵢ, −uᵢ + δᵢ ≥ −rᵢ,
/// δᵢ ≥ 0, ±(M u + h) ≥ −τmax. `binding` barriers have u_nom outside [l, r]
/// (as when the filter acts); the torque box binds on one joint.
struct CbfQp {
  Eigen::MatrixXd h, c;
  Eigen::VectorXd g, d;
  CbfQp(int n, int binding) : h(Eigen::MatrixXd::Zero(2 * n, 2 * n)), c(Eigen::MatrixXd::Zero(5 * n, 2 * n)),
                              g(2 * n), d(5 * n) {
    std::mt19937 rng(1);
    std::normal_distribution<double> normal;
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = 0.3 * normal(rng);
    const Eigen::MatrixXd mass = a * a.transpose() + Eigen::MatrixXd::Identity(n, n);
    const double rho = 1e4;
    h.diagonal().head(n).setConstant(2.0);
    h.diagonal().tail(n).setConstant(2.0 * rho);
    Eigen::VectorXd nominal(n), bias(n);
    for (int i = 0; i < n; ++i) {
      nominal[i] = i < binding ? 40.0 : 2.0 * normal(rng);  // rad/s²: the first ones outside [−20, 20]
      bias[i] = 5.0 * normal(rng);
    }
    g.head(n) = -2.0 * nominal;
    g.tail(n).setZero();
    for (int i = 0; i < n; ++i) {
      c(i, i) = 1.0, c(i, n + i) = 1.0, d[i] = -20.0;
      c(n + i, i) = -1.0, c(n + i, n + i) = 1.0, d[n + i] = -20.0;
      c(2 * n + i, n + i) = 1.0, d[2 * n + i] = 0.0;
    }
    const double tau_max = 60.0;
    c.block(3 * n, 0, n, n) = mass;
    d.segment(3 * n, n) = -Eigen::VectorXd::Constant(n, tau_max) - bias;
    c.block(4 * n, 0, n, n) = -mass;
    d.segment(4 * n, n) = -Eigen::VectorXd::Constant(n, tau_max) + bias;
  }
};

void BM_qp_cbf(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), binding = static_cast<int>(state.range(1));
  const CbfQp p(n, binding);
  DenseQp qp(2 * n, 5 * n);
  qp.set_hessian(p.h);
  qp.set_warm_start(state.range(2) != 0);
  int steps = 0;
  for (auto _ : state) {
    const QpStatus s = qp.solve(p.g, p.c, p.d);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(qp.x().data());
    steps = qp.iterations();
  }
  state.counters["steps"] = steps;
}
// n joints, barriers binding, warm start.
BENCHMARK(BM_qp_cbf)->Args({2, 0, 0})->Args({2, 2, 0})->Args({7, 0, 0})->Args({7, 3, 0})->Args({7, 3, 1})->Args({7, 7, 0});

/// A condensed linear MPC of horizon N on n double integrators (the
/// feedback-linearised error dynamics): variables the N·n accelerations,
/// boxes on them (±a_max) and on the predicted errors (±b), from a start
/// (e near b, ė towards it) that only braking keeps inside: several bind.
void BM_qp_mpc(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), horizon = static_cast<int>(state.range(1));
  const double dt = 0.001;  // the 1 ms control period: 10 ms of horizon at N = 10
  const int v = n * horizon;
  // e_k = e0 + k dt ė0 + Σ_{j<k} (k − j − ½) dt² u_j per joint: S maps u to the predicted errors.
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(v, v);
  for (int k = 1; k <= horizon; ++k)
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < n; ++i) s((k - 1) * n + i, j * n + i) = (k - j - 0.5) * dt * dt;
  Eigen::VectorXd free(v);
  for (int k = 1; k <= horizon; ++k)
    for (int i = 0; i < n; ++i) free[(k - 1) * n + i] = 0.015 + k * dt * (0.5 + 0.15 * i);  // e0 0.015 rad, ė0 0.5–1.4 rad/s
  const double weight_e = 1e4, weight_u = 1e-6, bound = 0.02, a_max = 300.0;
  const Eigen::MatrixXd h = 2.0 * (weight_e * s.transpose() * s + weight_u * Eigen::MatrixXd::Identity(v, v));
  const Eigen::VectorXd g = 2.0 * weight_e * s.transpose() * free;
  Eigen::MatrixXd c(4 * v, v);
  Eigen::VectorXd d(4 * v);
  c << Eigen::MatrixXd::Identity(v, v), -Eigen::MatrixXd::Identity(v, v), s, -s;
  d << Eigen::VectorXd::Constant(v, -a_max), Eigen::VectorXd::Constant(v, -a_max),
      Eigen::VectorXd::Constant(v, -bound) - free, Eigen::VectorXd::Constant(v, -bound) + free;
  DenseQp qp(v, 4 * v);
  qp.set_hessian(h);
  int steps = 0;
  QpStatus status = QpStatus::optimal;
  for (auto _ : state) {
    status = qp.solve(g, c, d);
    benchmark::DoNotOptimize(qp.x().data());
    steps = qp.iterations();
  }
  state.counters["steps"] = steps;
  state.counters["optimal"] = status == QpStatus::optimal;
}
// n joints, horizon N: the two-link arm and the FR3 at N = 10.
BENCHMARK(BM_qp_mpc)->Args({2, 10})->Args({7, 10})->Unit(benchmark::kMicrosecond);

/// The factorisation, paid once per law (cbf_qp) or per tick where H moves (mpc).
void BM_qp_factor(benchmark::State& state) {
  const int v = static_cast<int>(state.range(0));
  std::mt19937 rng(2);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(v, v);
  for (int i = 0; i < v; ++i)
    for (int j = 0; j < v; ++j) a(i, j) = normal(rng);
  const Eigen::MatrixXd h = a * a.transpose() + Eigen::MatrixXd::Identity(v, v);
  DenseQp qp(v, 1);
  for (auto _ : state) benchmark::DoNotOptimize(qp.set_hessian(h));
}
BENCHMARK(BM_qp_factor)->Arg(14)->Arg(70)->Unit(benchmark::kMicrosecond);

}  // namespace
