"""The Python package: conversion, errors, and answers checked against independent methods
(finite differences of the edge points, a QP solved by scipy, LPs for region exactness, the
command line's own summary)."""

import json
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
import pytest
from scipy.optimize import linprog, minimize

import safe_mra

RNG = np.random.default_rng(7)


def random_mra(n_ep):
    return safe_mra.Robot.mra(links=list(RNG.uniform(0.2, 0.8, n_ep - 1)))


def random_q(robot):
    base = [RNG.uniform(-1, 1), RNG.uniform(-1, 1), 0.2] if robot.dim == 3 else list(RNG.uniform(-1, 1, 2))
    return np.array(base + list(RNG.uniform(-1.5, 1.5, robot.n_q - robot.dim)))


def ellipsoid_around(points):
    lo, hi = points.min(axis=0), points.max(axis=0)
    center = 0.5 * (lo + hi)
    half = np.maximum(0.5 * np.linalg.norm(hi - lo) * RNG.uniform(1.05, 1.6), 0.05)
    semi = half * RNG.uniform(1.0, 1.3, points.shape[1])
    return center, np.diag(1.0 / semi**2)


def move(robot, q, u, h):
    """q after holding u for h: the driven base axes (x, y here), then the joints."""
    q = q.copy()
    nb = robot.n_inputs - (robot.n_q - robot.dim)
    q[:nb] += h * u[:nb]
    q[robot.dim:] += h * u[nb:]
    return q


def fd_jacobians(robot, q, h=1e-6):
    m = robot.n_inputs
    cols = []
    for j in range(m):
        e = np.zeros(m)
        e[j] = 1.0
        cols.append((robot.edge_points(move(robot, q, e, h)) - robot.edge_points(move(robot, q, e, -h))) / (2 * h))
    return np.stack(cols, axis=-1)  # (n_ep, dim, m)


def test_jacobians_match_finite_differences():
    for n_ep in (2, 4, 7):
        robot = random_mra(n_ep)
        for _ in range(10):
            q = random_q(robot)
            np.testing.assert_allclose(robot.jacobians(q), fd_jacobians(robot, q), atol=1e-6)


def independent_solution(robot, q, center, matrix, nominal, alpha):
    """min 1/2 |u - K|^2 s.t. grad H(x_i)^T J_i u >= -alpha H(x_i), rows from finite
    differences, solved by scipy (SLSQP)."""
    x = robot.edge_points(q)
    J = fd_jacobians(robot, q)
    e = x - center
    H = 1.0 - np.einsum("ij,jk,ik->i", e, matrix, e)
    G = -2.0 * e @ matrix
    A = np.einsum("id,idm->im", G, J)
    b = -alpha * H
    res = minimize(
        lambda u: 0.5 * np.sum((u - nominal) ** 2),
        np.zeros_like(nominal),
        jac=lambda u: u - nominal,
        constraints=[{"type": "ineq", "fun": lambda u: A @ u - b, "jac": lambda u: A}],
        method="SLSQP",
        options={"ftol": 1e-14, "maxiter": 500},
    )
    assert res.success, res.message
    return res.x


def test_filter_agrees_with_an_independent_qp():
    active = 0
    for case in range(80):
        robot = random_mra(2 + case % 6)
        q = random_q(robot)
        center, matrix = ellipsoid_around(robot.edge_points(q))
        nominal = 3.0 * RNG.normal(size=robot.n_inputs)
        alpha = RNG.uniform(0.5, 3.0)
        res = safe_mra.SafetyFilter(robot, alpha=alpha).filter(q, nominal, center, matrix)
        assert res.status == "optimal"
        expected = independent_solution(robot, q, center, matrix, nominal, alpha)
        np.testing.assert_allclose(res.u, expected, atol=1e-5 * (1 + np.abs(expected).max()))
        active += bool(res.active)
    assert active >= 20, f"only {active} cases had active constraints"


def test_filter_polytope_keeps_points_inside_and_warm_starts():
    robot = safe_mra.Robot.rod(0.8)
    f = safe_mra.SafetyFilter(robot, alpha=2.0)
    A = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
    b = np.array([2.0, 2.0, 2.0, 2.0])
    q = np.array([0.0, 0.0, 0.3])
    for _ in range(300):
        res = f.filter_polytope(q, np.array([5.0, 1.0, 2.0]), A, b)
        assert res.status == "optimal"
        q = move(robot, q, res.u, 0.01)
        assert np.all(robot.edge_points(q) @ A.T <= b + 1e-3)


def test_dt_certifies_the_whole_held_step():
    """Without dt a Python loop had no safety between samples: a fast spin held for a long
    period swings the rod tip out of the set between two samples that are both inside. With
    dt the answer is halved until the held motion, checked here on 200 sub-steps, stays in."""
    robot = safe_mra.Robot.rod(1.0)
    A = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
    b = np.array([0.5, 0.5, 1.05, 1.05])
    q = np.array([0.0, 0.0, 0.0])
    nominal = np.array([0.0, 0.0, 40.0])
    dt = 0.16

    def worst(u):
        return max(
            float(np.max(robot.edge_points(move(robot, q, u, t)) @ A.T - b))
            for t in np.linspace(0.0, dt, 201)
        )

    f = safe_mra.SafetyFilter(robot, alpha=50.0)
    plain = f.filter_polytope(q, nominal, A, b)
    assert plain.status == "optimal" and plain.guard is None
    assert worst(plain.u) > 0.1, "the case must leave the set between samples"
    res = f.filter_polytope(q, nominal, A, b, dt=dt)
    assert res.guard in ("scaled", "stopped") and res.halvings > 0
    assert worst(res.u) <= 1e-9
    assert np.linalg.norm(res.u) > 0.0
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="dt"):
            f.filter_polytope(q, nominal, A, b, dt=bad)


def test_regions_are_exact():
    for _ in range(10):
        lower, upper = np.zeros(3), np.full(3, 10.0)
        obstacles = []
        for _ in range(8):
            c = RNG.uniform(1, 9, 3)
            h = RNG.uniform(0.3, 1.0, 3)
            corners = np.array([[c[0] + sx * h[0], c[1] + sy * h[1], c[2] + sz * h[2]]
                                for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
            obstacles.append(np.clip(corners, 0.0, 10.0))
        while True:
            seed = RNG.uniform(0.5, 9.5, 3)
            if all(np.any(seed < o.min(0) - 0.05) or np.any(seed > o.max(0) + 0.05) for o in obstacles):
                break
        r = safe_mra.inflate_region(obstacles, seed, lower, upper)
        # the ellipsoid lies in the polytope: max over it of a.x is a.c + sqrt(a^T B^-1 a)
        binv = np.linalg.inv(r.matrix)
        reach = r.A @ r.center + np.sqrt(np.einsum("ij,jk,ik->i", r.A, binv, r.A))
        assert np.all(reach <= r.b + 1e-9)
        # the seed is inside the polytope (IRIS on its own lets the ellipsoid grow away from a
        # seed beside a wall, as FIRI does); no obstacle meets the polytope (an LP over convex
        # combinations)
        assert np.all(r.A @ seed <= r.b + 1e-9)
        for o in obstacles:
            # a point of the obstacle (w >= 0, sum w = 1) at least 1e-6 inside every face;
            # planes touch obstacles at a vertex by construction, so "inside" needs a margin,
            # and a witness must really be inside (the LP's own tolerance is 1e-7)
            lp = linprog(np.zeros(len(o)), A_ub=r.A @ o.T, b_ub=r.b - 1e-6,
                         A_eq=np.ones((1, len(o))), b_eq=[1.0], bounds=(0, None))
            if lp.status == 0:
                x = o.T @ lp.x
                assert np.max(r.A @ x - r.b) > -0.5e-6, f"the region holds obstacle point {x}"


def box_surface(lo, hi, h):
    """Points on the faces of the box [lo, hi] on a grid of step <= h."""
    axes = [np.linspace(lo[k], hi[k], int(np.ceil((hi[k] - lo[k]) / h)) + 1) for k in range(3)]
    out = []
    for k in range(3):
        a, b = [j for j in range(3) if j != k]
        u, v = np.meshgrid(axes[a], axes[b], indexing="ij")
        for side in (lo[k], hi[k]):
            p = np.empty((u.size, 3))
            p[:, k], p[:, a], p[:, b] = side, u.ravel(), v.ravel()
            out.append(p)
    return np.vstack(out)


def test_regions_from_a_cloud_hold_no_point():
    lower, upper = np.zeros(3), np.full(3, 10.0)
    boxes = []
    for _ in range(8):
        size = RNG.uniform(0.5, 2.0, 3)
        lo = RNG.uniform(0, 10 - size)
        boxes.append((lo, lo + size))
    cloud = np.vstack([box_surface(lo, hi, 0.1) for lo, hi in boxes])
    seeds = []
    while len(seeds) < 6:
        p = RNG.uniform(0.3, 9.7, 3)
        if all(np.linalg.norm(np.maximum(0, np.maximum(lo - p, p - hi))) > 0.3 for lo, hi in boxes):
            seeds.append(p)
    seeds = np.array(seeds)
    regions = safe_mra.regions_from_cloud(cloud, 0.1, seeds, lower, upper, radius=0.05)
    assert len(regions) == len(seeds)
    for r, s in zip(regions, seeds):
        assert np.all(r.A @ s <= r.b + 1e-9), "a seed outside its polytope"
        # every cloud point is outside the polytope by at least the margin: some face has it beyond
        slack = cloud @ r.A.T - r.b  # (N, faces)
        assert np.all(slack.max(axis=1) >= 0.05 - 1e-9), "a region holds a cloud point"
    with pytest.raises(ValueError, match="voxel"):
        safe_mra.regions_from_cloud(cloud, 0.0, seeds, lower, upper)
    bad = cloud.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="point 3"):
        safe_mra.regions_from_cloud(bad, 0.1, seeds, lower, upper)
    with pytest.raises(ValueError, match="cloud"):
        safe_mra.regions_from_cloud(cloud[:, :2], 0.1, seeds, lower, upper)
    with pytest.raises(ValueError, match="seeds"):
        safe_mra.regions_from_cloud(cloud, 0.1, np.array([boxes[0][0] + 0.01]), lower, upper)


CLI = os.environ.get("SAFE_MRA_BIN")


@pytest.mark.parametrize("name", ["maze2d", "mra3d", "chain3d"])
def test_run_equals_the_command_line(name):
    out = safe_mra.run(safe_mra.builtin(name))
    s = out.summary
    assert s["reached_goal"] and s["collisions"] == 0
    t = out.trajectory
    assert t.q.shape == (len(t), out.plan.regions and len(safe_mra.builtin(name).start))
    assert t.points.shape[0] == len(t) and t.u.shape[0] == len(t)
    if not CLI:
        pytest.skip("SAFE_MRA_BIN not set: no command line to compare with")
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([CLI, "run", name, "--no-figures", "--out", d], check=True, capture_output=True)
        cli = json.loads(pathlib.Path(d, "summary.json").read_text())
    assert set(cli) == set(s)
    for key in ("reached_goal", "steps", "regions", "regions_built", "collisions", "safe_set",
                "min_barrier", "min_clearance", "stalls", "message"):
        assert cli[key] == s[key], key


def test_run_writes_its_outputs():
    with tempfile.TemporaryDirectory() as d:
        safe_mra.run(safe_mra.builtin("maze2d"), out_dir=d, figures=True)
        for f in ("summary.json", "trajectory.csv", "regions.json", "motion.png", "scene_regions.svg"):
            assert pathlib.Path(d, f).exists(), f


def test_plan_has_one_waypoint_per_route_region():
    p = safe_mra.plan(safe_mra.builtin("mra3d", n_ep=4))
    assert len(p.waypoints) == len(p.route)
    assert p.route[0] == 0 and p.route[-1] == 1
    assert p.safe_set in ("ellipsoid", "polytope")


def test_bad_input_raises_value_error_naming_the_argument():
    robot = safe_mra.Robot.mra(links=[1.0, 0.5])
    f = safe_mra.SafetyFilter(robot)
    q = np.array([0.0, 0.0, 0.2, 0.1, 0.2])
    c, B = np.array([0.0, 0.0, 1.0]), np.eye(3) * 0.2
    k = np.ones(robot.n_inputs)
    cases = [
        (lambda: f.filter(q[:4], k, c, B), "q"),
        (lambda: f.filter(q.astype(np.int64), k, c, B), "q"),
        (lambda: f.filter(q, k[:2], c, B), "u_nominal"),
        (lambda: f.filter(q, k, c[:2], B), "center"),
        (lambda: f.filter(q, k, c, np.eye(2)), "matrix"),
        (lambda: f.filter(q, k, c, -np.eye(3)), "positive definite"),
        (lambda: f.filter(q, k, c, B.reshape(-1)), "matrix"),
        (lambda: f.filter(np.full(5, np.nan), k, c, B), "q[0]"),
        (lambda: f.filter(q, np.full(4, np.inf), c, B), "nominal"),
        (lambda: f.filter_polytope(q, k, np.zeros((2, 3)), np.ones(2)), "A[0]"),
        (lambda: f.filter_polytope(q, k, np.eye(3), np.ones(2)), "b"),
        (lambda: safe_mra.SafetyFilter(robot, alpha=-1.0), "alpha"),
        (lambda: safe_mra.SafetyFilter(robot, weights=np.zeros(4)), "weights"),
        (lambda: safe_mra.SafetyFilter(robot, lower=np.ones(4), upper=np.zeros(4)), "lower"),
        (lambda: safe_mra.SafetyFilter(robot, lower=np.ones(3)), "lower"),
        (lambda: safe_mra.Robot.mra(links=[1.0, -1.0]), "links"),
        (lambda: safe_mra.Robot.mra(links=[0.1] * 300), "at most"),
        (lambda: safe_mra.Robot.rod(1.0, radius=-1.0), "radius"),
        (lambda: safe_mra.Robot.chain([([0, 1, 0], [1, 0, 0])], dim=2), "2D"),
        (lambda: safe_mra.builtin("nope"), "nope"),
        (lambda: safe_mra.builtin("maze2d", n_ep=3), "n_ep"),
        (lambda: safe_mra.inflate_region([np.zeros((4, 3))], np.ones(3), np.zeros(3), np.ones(2)), "upper"),
        (lambda: safe_mra.inflate_region([], np.ones(2), np.zeros(3), np.ones(3)), "seed"),
        (lambda: safe_mra.run(safe_mra.builtin("maze2d"), figures=True), "out_dir"),
    ]
    for call, needle in cases:
        with pytest.raises(ValueError, match=None) as e:
            call()
        assert needle in str(e.value), f"{needle!r} not in {e.value!r}"


def test_files_errors():
    with pytest.raises(FileNotFoundError):
        safe_mra.load_scenario("/no/such/scenario.toml")
    with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as t:
        t.write("[workspace]\nmin = [0.0]\n")
    with pytest.raises(ValueError, match="malformed|max"):
        safe_mra.load_scenario(t.name)
    os.unlink(t.name)


def test_infeasible_returns_the_stop():
    robot = safe_mra.Robot.rod(1.0)
    f = safe_mra.SafetyFilter(robot, lower=np.array([30.0, -1.0, -1.0]), upper=np.array([40.0, 1.0, 1.0]))
    res = f.filter(np.array([0.0, 0.0, 0.0]), np.zeros(3), np.array([-0.5, 0.5]), np.eye(2))
    assert res.status == "infeasible"
    assert np.all(res.u == 0.0)
    assert res.infeasible_constraint


REPO = pathlib.Path(__file__).resolve().parents[3]


def test_urdf_robot_matches_its_scenario_and_finite_differences():
    urdf = REPO / "crates/safe-mra/scenarios/mobile_arm.urdf"
    robot = safe_mra.Robot.from_urdf(urdf, "base_footprint", "tool0")
    scenario = safe_mra.builtin("mobile_arm")
    assert robot.joint_names == scenario.robot.joint_names
    assert robot.joint_names[:2] == ["base_yaw", "shoulder_pan_joint"]
    assert robot.n_q == 3 + 7 and robot.n_inputs == 2 + 7
    np.testing.assert_array_equal(robot.edge_points(scenario.start), scenario.robot.edge_points(scenario.start))
    limits = np.array(robot.joint_limits)
    assert np.isinf(limits[0]).all()  # the base's yaw
    np.testing.assert_allclose(limits[2], [-np.pi, np.pi])
    for _ in range(10):
        lo, hi = np.maximum(limits[:, 0], -3), np.minimum(limits[:, 1], 3)
        q = np.concatenate([RNG.uniform(-1, 1, 2), [0.0], RNG.uniform(lo, hi)])
        np.testing.assert_allclose(robot.jacobians(q), fd_jacobians(robot, q), atol=1e-6)


BOXES_URDF = """<robot name="boxes">
  <link name="base"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <link name="arm"><collision><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.08 0.06"/></geometry></collision></link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="j2" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="0.4 0 0"/></joint>
</robot>"""


def test_urdf_bodies_within_an_excess_bound(tmp_path):
    urdf = tmp_path / "boxes.urdf"
    urdf.write_text(BOXES_URDF)
    free = safe_mra.Robot.from_urdf(urdf, "base", "tool", base="fixed")
    bounded = safe_mra.Robot.from_urdf(urdf, "base", "tool", base="fixed", max_excess=0.03)
    # the boxes are cut into more pieces, each its own edge points
    assert bounded.n_ep > free.n_ep
    assert bounded.joint_names == free.joint_names == ["j1"]
    for bad in (0.0, -0.01, float("nan")):
        with pytest.raises(ValueError, match="max_excess"):
            safe_mra.Robot.from_urdf(urdf, "base", "tool", base="fixed", max_excess=bad)


def test_urdf_errors(tmp_path):
    urdf = REPO / "crates/safe-mra/scenarios/mobile_arm.urdf"
    with pytest.raises(ValueError, match="base"):
        safe_mra.Robot.from_urdf(urdf, "base_footprint", "tool0", base="diff")
    with pytest.raises(FileNotFoundError):
        safe_mra.Robot.from_urdf(tmp_path / "none.urdf", "a", "b")
    bad = tmp_path / "bad.urdf"
    bad.write_text(urdf.read_text().replace('<child link="forearm_link"/>', '<child link="arm"/>'))
    with pytest.raises(ValueError, match="bad.urdf.*elbow_joint"):
        safe_mra.Robot.from_urdf(bad, "base_footprint", "tool0")


def test_ray_suite_gathers_batch_rows(tmp_path):
    """examples/python/ray_suite.py on a local Ray runtime: one row per scenario, the same
    keys as the command line's batch rows, a bad file reported in its row and exit 1."""
    pytest.importorskip("ray")
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 'bad'\n[workspace]\nmin = [0, 0]\n")
    script = REPO / "examples/python/ray_suite.py"
    out = tmp_path / "out"
    r = subprocess.run(
        [sys.executable, str(script), "--cpus", "2", "--out", str(out), "maze2d", "mra3d", "mobile_arm", str(bad)],
        capture_output=True, text=True, timeout=600,
    )
    assert r.returncode == 1, r.stdout + r.stderr
    rows = [json.loads(l) for l in (out / "batch.jsonl").read_text().splitlines()]
    assert [row["file"] for row in rows] == ["maze2d", "mra3d", "mobile_arm", str(bad)]
    for row in rows[:3]:
        assert row["error"] is None and row["reached_goal"] and row["collisions"] == 0, row
    assert "bad.toml" in rows[3]["error"] and "max" in rows[3]["error"]
    if CLI:
        cli_out = tmp_path / "cli"
        subprocess.run([CLI, "batch", "maze2d", "--out", str(cli_out)], check=True, capture_output=True)
        cli_row = json.loads((cli_out / "batch.jsonl").read_text().splitlines()[0])
        assert set(rows[0]) == set(cli_row), set(rows[0]) ^ set(cli_row)
