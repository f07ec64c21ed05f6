"""SafetyFilter.filter called from Python, beside the same QP solved by cvxpy (what users write
today) and by the daqp package, and the cost of an empty call into the extension; then a
10,000-step closed loop. Same states, same QPs, one process.

    pip install cvxpy daqp        # the peers (optional: missing ones are skipped)
    python examples/python/bench_filter.py [--n-ep 6] [--calls 20000]
"""

import argparse
import time

import numpy as np

import safe_mra


def instances(rng, robot, count):
    out = []
    for _ in range(count):
        q = np.concatenate([[rng.uniform(-1, 1), rng.uniform(-1, 1), 0.2],
                            rng.uniform(-1.5, 1.5, robot.n_q - 3)])
        x = robot.edge_points(q)
        lo, hi = x.min(0), x.max(0)
        half = max(0.5 * np.linalg.norm(hi - lo) * rng.uniform(1.05, 1.6), 0.05)
        semi = half * rng.uniform(1.0, 1.3, 3)
        out.append((q, 3.0 * rng.normal(size=robot.n_inputs), 0.5 * (lo + hi), np.diag(1 / semi**2)))
    return out


def rows(robot, q, c, B, alpha=1.0):
    """A u >= b of eq. 12 (for the peers), from the library's Jacobians."""
    x = robot.edge_points(q)
    J = robot.jacobians(q)
    e = x - c
    H = 1 - np.einsum("ij,jk,ik->i", e, B, e)
    G = -2 * e @ B
    return np.einsum("id,idm->im", G, J), -alpha * H


def per_call(fn, items, repeat):
    t0 = time.perf_counter()
    for k in range(repeat):
        fn(items[k % len(items)])
    return (time.perf_counter() - t0) / repeat * 1e6


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n-ep", type=int, default=6)
    ap.add_argument("--calls", type=int, default=20000)
    args = ap.parse_args()
    rng = np.random.default_rng(1000 + args.n_ep)
    robot = safe_mra.Robot.mra(links=list(rng.uniform(0.2, 0.8, args.n_ep - 1)))
    items = instances(rng, robot, 64)
    f = safe_mra.SafetyFilter(robot)
    results = {}
    results["empty pyo3 call"] = per_call(lambda _: safe_mra._safe_mra._noop(), items, args.calls)
    results["safe_mra SafetyFilter.filter (full step)"] = per_call(
        lambda it: f.filter(it[0], it[1], it[2], it[3]), items, args.calls)
    qps = [(it[1], *rows(robot, it[0], it[2], it[3])) for it in items]
    try:
        import daqp
        from ctypes import c_int

        n = robot.n_inputs
        H = np.eye(n)
        sense = np.zeros(robot.n_ep, dtype=c_int)

        def solve_daqp(qp):
            K, A, b = qp
            return daqp.solve(H, -K, A, np.full(len(b), 1e30), b, sense)

        x, *_ = solve_daqp(qps[0])
        ours = f.filter(items[0][0], items[0][1], items[0][2], items[0][3]).u
        assert np.allclose(x, ours, atol=1e-6), (x, ours)
        results["daqp.solve (QP alone, rows given)"] = per_call(solve_daqp, qps, args.calls)
    except ImportError:
        print("daqp is not installed: skipped")
    try:
        import cvxpy as cp

        n = robot.n_inputs
        u = cp.Variable(n)
        Kp = cp.Parameter(n)
        Ap = cp.Parameter((robot.n_ep, n))
        bp = cp.Parameter(robot.n_ep)
        prob = cp.Problem(cp.Minimize(0.5 * cp.sum_squares(u - Kp)), [Ap @ u >= bp])

        def solve_cvxpy(qp):
            Kp.value, Ap.value, bp.value = qp
            prob.solve(solver=cp.OSQP if "OSQP" in cp.installed_solvers() else None, warm_start=True)
            return u.value

        results["cvxpy (parametrized, QP alone)"] = per_call(solve_cvxpy, qps, max(200, args.calls // 100))
    except ImportError:
        print("cvxpy is not installed: skipped")
    print(f"N_ep = {args.n_ep}, mean time per call [us] over {args.calls} calls:")
    base = results["safe_mra SafetyFilter.filter (full step)"]
    for k, v in results.items():
        print(f"  {k:44s} {v:10.2f}   x{v / base:.2f}")
    # the closed loop: filter + integration in Python
    q, K, c, B = items[0]
    nb = robot.n_inputs - (robot.n_q - robot.dim)
    steps = 10_000
    loop_f = safe_mra.SafetyFilter(robot, margin=0.01)
    t0 = time.perf_counter()
    for _ in range(steps):
        u = loop_f.filter(q, K, c, B).u
        q = q.copy()
        q[:nb] += 0.001 * u[:nb]
        q[robot.dim:] += 0.001 * u[nb:]
    rate = steps / (time.perf_counter() - t0)
    print(f"10,000-step Python loop (filter + integration): {rate:,.0f} steps/s")


if __name__ == "__main__":
    main()
