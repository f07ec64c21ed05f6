"""Reference maximum-volume inscribed ellipsoids for crates/safe-mra/tests/integration/mvie.rs.

Generates random bounded polytopes {x : a_i x <= b_i} in 2D and 3D and solves
    maximize log det C   s.t.  |C a_i| + a_i^T d <= b_i,   C symmetric positive semidefinite
with cvxpy (conic solver: Clarabel, with SCS as a fallback). Run once and commit the output:
    pip install cvxpy && python3 tools/mvie_reference.py > crates/safe-mra/tests/data/mvie_reference.json
"""
import json
import numpy as np
import cvxpy as cp

rng = np.random.default_rng(20261213)
cases = []
for dim, count in ((2, 40), (3, 40)):
    for _ in range(count):
        m = int(rng.integers(2 * dim + 1, 6 * dim + 1))
        a = rng.normal(size=(m, dim))
        a /= np.linalg.norm(a, axis=1, keepdims=True)
        # a bounding box keeps every polytope bounded
        a = np.vstack([a, np.eye(dim), -np.eye(dim)])
        b = np.concatenate([rng.uniform(0.3, 2.0, size=m), rng.uniform(1.0, 3.0, size=2 * dim)])
        # shift so the polytope is not centered at the origin
        shift = rng.uniform(-2.0, 2.0, size=dim)
        b = b + a @ shift
        C = cp.Variable((dim, dim), PSD=True)
        d = cp.Variable(dim)
        cons = [cp.norm(C @ a[i]) + a[i] @ d <= b[i] for i in range(len(b))]
        prob = cp.Problem(cp.Maximize(cp.log_det(C)), cons)
        try:
            prob.solve(solver=cp.CLARABEL, tol_gap_abs=1e-10, tol_gap_rel=1e-10, tol_feas=1e-10)
        except Exception:
            prob.solve(solver=cp.SCS, eps=1e-10, max_iters=200000)
        cases.append({
            "dim": dim,
            "a": a.tolist(),
            "b": b.tolist(),
            "log_det": float(np.linalg.slogdet(C.value)[1]),
            "center": d.value.tolist(),
            "status": prob.status,
        })
print(json.dumps({"generator": "tools/mvie_reference.py (cvxpy %s)" % cp.__version__, "cases": cases}))
