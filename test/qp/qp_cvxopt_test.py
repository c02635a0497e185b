#!/usr/bin/env python3
"""elbench's dense QP solver judged against cvxopt on 1300 problems.

    qp_cvxopt_test.py QP_SOLVE_TOOL

Random, degenerate and infeasible problems (seeded), each solved by
elbench (test/qp/qp_solve_tool.cpp) and by cvxopt: `coneqp` for the
solutions, `conelp` on the constraints alone for infeasibility (cvxopt's
`qp` needs a feasible problem). Judged as qpsolvers' qpbenchmark judges a
solver: success rate, primal residual, dual residual and duality gap at its
"high accuracy" bar (1e-9, absolute, on problems of unit scale), and agreement
with cvxopt's objective and solution. Times are in bench/ (Google Benchmark),
not here. Exit 1 on any failure, with the problem's class and index.
"""
import subprocess
import sys

import numpy as np
from cvxopt import matrix, solvers

solvers.options.update({"show_progress": False, "abstol": 1e-10, "reltol": 1e-10, "feastol": 1e-10,
                        "maxiters": 200})
# qpbenchmark's "high accuracy" settings: 1e-9 on each residual and the gap.
HIGH_ACCURACY = 1e-9
# cvxopt's interior point stops at its 1e-10 tolerances with a solution up
# to ~1e-6 from the exact one (the central path's bias near active bounds),
# at its default 1e-7 (the retry where 1e-10 is out of its reach) up to
# ~3e-4: the bars for agreement are its accuracy, not elbench's. Where
# cvxopt is loose, elbench's objective must also be no higher than its.
AGREE = {"tight": (1e-6, 1e-4), "default": (1e-5, 1e-3)}
STATUS = {0: "optimal", 1: "infeasible", 2: "iteration limit", 3: "not convex"}


def spd(rng, n):
    """H = AAᵀ + εI, ε from 1e-3 to 1: condition numbers up to ~10⁵."""
    a = rng.standard_normal((n, n))
    return a @ a.T + 10.0 ** rng.uniform(-3, 0) * np.eye(n)


def feasible(rng, n, m, eq, active_share):
    """m constraints met at a random x₀, a share of them active there."""
    h, g = spd(rng, n), rng.standard_normal(n) * 5
    c = rng.standard_normal((m, n))
    x0 = rng.standard_normal(n)
    d = c @ x0
    loose = rng.uniform(size=m) >= active_share
    d[loose] -= rng.uniform(0, 2, loose.sum())
    d[:eq] = c[:eq] @ x0
    return h, g, c, d, eq


def degenerate(rng, n):
    """Repeated and scaled rows, rows that combine others, zero rows, and
    more constraints active at one vertex than there are variables."""
    m0 = rng.integers(1, n + 3)
    h, g, c, d, _ = feasible(rng, n, m0, 0, 1.0)  # all active at x₀: a degenerate vertex when m0 > n
    extra_c, extra_d = [], []
    for _ in range(rng.integers(1, 6)):
        kind = rng.integers(4)
        i = rng.integers(m0)
        if kind == 0:  # a repeat
            extra_c.append(c[i]), extra_d.append(d[i])
        elif kind == 1:  # a scaled repeat
            s = rng.uniform(0.1, 10)
            extra_c.append(s * c[i]), extra_d.append(s * d[i])
        elif kind == 2:  # a positive combination of two, met at x₀ with equality
            j = rng.integers(m0)
            a, b = rng.uniform(0.1, 2, 2)
            extra_c.append(a * c[i] + b * c[j]), extra_d.append(a * d[i] + b * d[j])
        else:  # 0ᵀx ≥ −1
            extra_c.append(np.zeros(n)), extra_d.append(-1.0)
    c = np.vstack([c, np.array(extra_c)])
    d = np.concatenate([d, np.array(extra_d)])
    # Pull the unconstrained minimum outside, so the degenerate vertex matters.
    g = -h @ (np.linalg.lstsq(c, d, rcond=None)[0] - 3 * c.sum(axis=0) / max(1e-9, np.linalg.norm(c.sum(axis=0))))
    return h, g, c, d, 0


def infeasible(rng, n):
    """Constraints with a Farkas certificate y ≥ 0, yᵀC = 0, yᵀd > 0."""
    k = rng.integers(1, n + 2)
    c = rng.standard_normal((k, n))
    y = rng.uniform(0.2, 2, k + 1)
    last = -(y[:k] @ c) / y[k]
    c = np.vstack([c, last])
    d = rng.standard_normal(k + 1)
    d[k] = (rng.uniform(0.5, 2) - y[:k] @ d[:k]) / y[k]  # yᵀd > 0, clearly
    # Hidden among constraints that are met.
    h, g, c2, d2, _ = feasible(rng, n, rng.integers(0, 2 * n), 0, 0.3)
    order = rng.permutation(len(d) + len(d2))
    return h, g, np.vstack([c, c2])[order], np.concatenate([d, d2])[order], 0


def problems():
    rng = np.random.default_rng(20261224)
    out = []
    for i in range(700):
        n = int(rng.integers(1, 21))
        m = int(rng.integers(0, 3 * n + 1))
        eq = int(rng.integers(0, min(m, n // 2) + 1)) if i % 3 == 0 else 0
        out.append(("random", feasible(rng, n, m, eq, rng.uniform(0, 0.6))))
    for _ in range(300):
        out.append(("degenerate", degenerate(rng, int(rng.integers(2, 15)))))
    for _ in range(300):
        out.append(("infeasible", infeasible(rng, int(rng.integers(1, 15)))))
    return out


def as_text(problem):
    h, g, c, d, eq = problem
    n, m = len(g), len(d)
    numbers = [f"{n} {m} {eq}"] + [repr(float(v)) for v in np.concatenate([h.ravel(), g, c.ravel(), d])]
    return " ".join(numbers)


def cvxopt_reference(problem):
    """(status, x, objective, accuracy): ('optimal', x, f, 'tight' or 'default'),
    ('infeasible', None, None, None), or cvxopt's status when it is neither."""
    h, g, c, d, eq = problem
    n = len(g)
    ineq_g, ineq_h = -c[eq:], -d[eq:]
    kw = {}
    if eq:
        kw = {"A": matrix(c[:eq]), "b": matrix(d[:eq])}
    ineq = {"G": matrix(ineq_g if len(ineq_h) else np.zeros((0, n))), "h": matrix(ineq_h if len(ineq_h) else np.zeros(0))}
    # conelp needs rank [G; A] = n: a box |xᵢ| ≤ 10 gives it; it holds the
    # point x₀ ~ N(0, 1) every feasible set here is built around (P(|xᵢ| > 10)
    # ~ 1e-23), and no box helps a set with a Farkas certificate. (A box of
    # 1e3 leaves conelp undecided on a few of them.)
    box_g = np.vstack([ineq_g, np.eye(n), -np.eye(n)])
    box_h = np.concatenate([ineq_h, np.full(2 * n, 10.0)])
    feasibility = solvers.conelp(matrix(np.zeros(n)), matrix(box_g), matrix(box_h), **kw,
                                 options={"show_progress": False})  # its default tolerances: a yes or no
    if feasibility["status"] == "primal infeasible":
        return "infeasible", None, None, None
    accuracy = "tight"
    sol = solvers.coneqp(matrix(h), matrix(g), ineq["G"], ineq["h"], **kw)
    if sol["status"] == "unknown":  # its 1e-10 bars out of reach: its defaults, as a user would retry
        accuracy = "default"
        sol = solvers.coneqp(matrix(h), matrix(g), ineq["G"], ineq["h"], **kw, options={"show_progress": False})
    if sol["status"] != "optimal":
        return sol["status"], None, None, None
    x = np.array(sol["x"]).ravel()
    return "optimal", x, 0.5 * x @ h @ x + g @ x, accuracy


def residuals(problem, x, lam):
    """qpbenchmark's three: primal residual, dual residual, duality gap."""
    h, g, c, d, eq = problem
    slack = c @ x - d
    primal = max([0.0] + list(np.abs(slack[:eq])) + list(np.maximum(0.0, -slack[eq:])))
    dual = float(np.max(np.abs(h @ x + g - c.T @ lam))) if len(g) else 0.0
    gap = abs(x @ h @ x + g @ x - d @ lam)  # primal ½xᵀHx + gᵀx minus dual −½xᵀHx + dᵀλ
    if len(lam[eq:]):
        dual = max(dual, float(np.max(np.maximum(0.0, -lam[eq:]))))
    return primal, dual, gap


def main():
    tool = sys.argv[1]
    cases = problems()
    answer = subprocess.run([tool], input="\n".join(as_text(p) for _, p in cases) + "\n", capture_output=True,
                            text=True, check=True).stdout.splitlines()
    assert len(answer) == len(cases), f"{len(answer)} answers for {len(cases)} problems"
    failures, stats = [], {}
    for index, ((kind, problem), line) in enumerate(zip(cases, answer)):
        h, g, c, d, eq = problem
        n, m = len(g), len(d)
        fields = line.split()
        status, steps = STATUS[int(fields[0])], int(fields[1])
        objective = float(fields[2])
        x = np.array([float(v) for v in fields[3:3 + n]])
        lam = np.array([float(v) for v in fields[3 + n:3 + n + m]])
        ref_status, ref_x, ref_objective, accuracy = cvxopt_reference(problem)
        s = stats.setdefault(kind, {"problems": 0, "success": 0, "primal": 0.0, "dual": 0.0, "gap": 0.0,
                                    "steps": 0, "dx": 0.0})
        s["problems"] += 1
        where = f"{kind} problem {index} (n {n}, m {m}, equalities {eq})"
        if ref_status not in ("optimal", "infeasible"):
            failures.append(f"{where}: cvxopt says {ref_status}; the generator must make problems it solves")
            continue
        if status != ref_status:
            failures.append(f"{where}: elbench says {status}, cvxopt {ref_status}")
            continue
        s["success"] += 1
        s["steps"] = max(s["steps"], steps)
        if status != "optimal":
            continue
        primal, dual, gap = residuals(problem, x, lam)
        s["primal"], s["dual"], s["gap"] = max(s["primal"], primal), max(s["dual"], dual), max(s["gap"], gap)
        scale = max(1.0, np.max(np.abs(g)), np.max(np.abs(d)) if m else 1.0)
        if max(primal, dual, gap) > HIGH_ACCURACY * scale:
            failures.append(f"{where}: residuals primal {primal:.3g}, dual {dual:.3g}, gap {gap:.3g} over "
                            f"{HIGH_ACCURACY:g} × {scale:.3g}")
        dx = float(np.max(np.abs(x - ref_x))) / (1.0 + float(np.max(np.abs(ref_x))))
        s["dx"] = max(s["dx"], dx)
        agree_objective, agree_x = AGREE[accuracy]
        worse = accuracy == "default" and objective > ref_objective + HIGH_ACCURACY * (1.0 + abs(ref_objective))
        if abs(objective - ref_objective) > agree_objective * (1.0 + abs(ref_objective)) or dx > agree_x or worse:
            failures.append(f"{where}: objective {objective!r} vs cvxopt's {ref_objective!r} ({accuracy}), "
                            f"|Δx|/(1+|x|) {dx:.3g}")
    print(f"{'class':<11} {'problems':>8} {'agree':>6} {'max primal':>11} {'max dual':>10} {'max gap':>10} "
          f"{'max |Δx| vs cvxopt':>19} {'max steps':>9}")
    for kind, s in stats.items():
        print(f"{kind:<11} {s['problems']:>8} {s['success']:>6} {s['primal']:>11.2e} {s['dual']:>10.2e} "
              f"{s['gap']:>10.2e} {s['dx']:>19.2e} {s['steps']:>9}")
    for f in failures[:40]:
        print("FAIL", f)
    if failures:
        print(f"{len(failures)} of {len(cases)} problems failed")
        return 1
    print(f"all {len(cases)} problems agree with cvxopt")
    return 0


if __name__ == "__main__":
    sys.exit(main())
