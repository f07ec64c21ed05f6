"""The verifier against an independent collision checker: coal through pinocchio (PyPI `pin`).

- Self-collision on 1,000 random configurations of the benchmark Fetch (its collision meshes as
  convex hulls, the verifier's own model of them; its SRDF's pairs removed) and of the TIAGo
  (no SRDF: joined links and pairs touching at the start exempt): `safe-mra poses`
  and coal agree on which configurations touch, and the verifier's smallest distance between
  two parts that may touch is coal's (or a lower bound of it, never above).
- The two-wheel runs (TIAGo, Stretch, Fetch) replayed through coal with the real (non-convex) meshes:
  no part meets an obstacle, no part the base does not carry meets the floor, no pair that may
  not touch meets, at the recorded steps.
- A MotionBenchMaker Fetch problem solved with per-body safe sets (`safe-mra mbm`), replayed
  through coal against the scene's own primitives at and between the recorded steps.

Needs the command line (`SAFE_MRA_BIN`), pinocchio and the robot files (`SAFE_MRA_ROBOTS`, from
`tools/fetch_robots.sh`); skipped without them, unless `SAFE_MRA_REQUIRE_ROBOTS` is set.
"""

import csv
import math
import os
import pathlib
import subprocess
import tempfile
import tomllib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
CLI = os.environ.get("SAFE_MRA_BIN")
ROBOTS = pathlib.Path(os.environ.get("SAFE_MRA_ROBOTS", ROOT / "target" / "robots"))
REQUIRED = bool(os.environ.get("SAFE_MRA_REQUIRE_ROBOTS"))


def need(what, ok):
    if not ok:
        if REQUIRED:
            pytest.fail(f"{what} is required (SAFE_MRA_REQUIRE_ROBOTS is set)")
        pytest.skip(f"{what} not available")


try:
    import coal
    import pinocchio as pin
except ImportError:  # pragma: no cover - depends on the machine
    pin = None


def setup():
    need("pinocchio (PyPI pin)", pin is not None)
    need("the command line (SAFE_MRA_BIN)", CLI is not None)
    need("the robot files", (ROBOTS / "example-robot-data" / "tiago_description").is_dir())


def scenario_text(name):
    """An example scenario with its robot paths made absolute, written to a temporary file."""
    text = (ROOT / "examples" / "robots" / name).read_text()
    text = text.replace("../../target/robots/", f"{ROBOTS}/").replace("../../data/", f"{ROOT}/data/")
    return text


def robot_files(spec):
    """URDF path and package folders (for package:// meshes) of a scenario's robot."""
    urdf = pathlib.Path(spec["robot"]["file"])
    if "example-robot-data" in str(urdf):
        # package://example-robot-data/robots/... : the folder holding example-robot-data
        share = pathlib.Path(os.path.realpath(ROBOTS / "example-robot-data")).parents[1]
        return urdf, [str(share)]
    return urdf, [str(urdf.parent)]


def srdf_pairs(spec):
    if "srdf" not in spec["robot"]:
        return None
    import xml.etree.ElementTree as ET

    tree = ET.parse(spec["robot"]["srdf"])
    return {frozenset((d.get("link1"), d.get("link2"))) for d in tree.iter("disable_collisions")}


def load(spec, planar):
    urdf, dirs = robot_files(spec)
    if planar:
        model = pin.buildModelFromUrdf(str(urdf), pin.JointModelPlanar())
    else:
        model = pin.buildModelFromUrdf(str(urdf))
    geom = pin.buildGeomFromUrdf(model, str(urdf), pin.GeometryType.COLLISION, dirs)
    return model, geom


def link_of(model, g):
    return model.frames[g.parentFrame].name


def joined_links(urdf):
    import xml.etree.ElementTree as ET

    tree = ET.parse(urdf)
    return {frozenset((j.find("parent").get("link"), j.find("child").get("link"))) for j in tree.getroot().findall("joint")}


def configuration(model, row, names, base):
    """pinocchio's q for a row of trajectory.csv's columns (joints not named stay at 0)."""
    q = pin.neutral(model)
    for j in range(1, model.njoints):
        jm = model.joints[j]
        name = model.names[j]
        if jm.shortname() == "JointModelPlanar":
            q[jm.idx_q : jm.idx_q + 4] = [base[0], base[1], math.cos(base[3]), math.sin(base[3])]
            continue
        col = "q_" + name
        if col not in row:
            continue
        v = float(row[col])
        if jm.nq == 2:  # continuous joint: cos, sin
            q[jm.idx_q : jm.idx_q + 2] = [math.cos(v), math.sin(v)]
        else:
            q[jm.idx_q] = v
    return q


def convex_hull(bvh):
    """coal's convex hull (qhull) of a mesh's vertices."""
    pts = coal.StdVec_Vec3s()
    for k in range(bvh.num_vertices):
        pts.append(np.array(bvh.vertices(k), dtype=float))
    return coal.Convex.convexHull(pts, False, "")


def pair_distance(geom, gdata, a, b):
    req, res = coal.DistanceRequest(), coal.DistanceResult()
    return coal.distance(
        geom.geometryObjects[a].geometry, gdata.oMg[a], geom.geometryObjects[b].geometry, gdata.oMg[b], req, res
    )


@pytest.mark.parametrize("name", ["fetch_diff_drive.toml", "tiago_diff_drive.toml"])
def test_self_collision_agrees_with_coal_on_1000_configurations(name):
    """The Fetch with its SRDF's pairs removed; the TIAGo (no SRDF ships with it) with the
    verifier's rule: links joined by a joint, and pairs touching in the first row (the run's
    start), are exempt."""
    setup()
    spec = tomllib.loads(scenario_text(name))
    model, geom = load(spec, planar=False)
    # the verifier holds each mesh as its convex hull: so does coal here (qhull's hull of the
    # mesh's vertices; `buildConvexRepresentation` keeps the mesh's own faces, and coal's
    # support search climbs along them, which a non-convex mesh such as the TIAGo's base
    # traps: it reported 16 mm between hulls that overlap by 10 mm)
    for g in geom.geometryObjects:
        if isinstance(g.geometry, coal.BVHModelBase):
            g.geometry = convex_hull(g.geometry)
    disabled = srdf_pairs(spec)
    links = [link_of(model, g) for g in geom.geometryObjects]
    exempt = disabled if disabled is not None else joined_links(robot_files(spec)[0])
    pairs = [
        (a, b)
        for a in range(len(links))
        for b in range(a + 1, len(links))
        if links[a] != links[b] and frozenset((links[a], links[b])) not in exempt
    ]
    assert len(pairs) > 20
    data, gdata = model.createData(), geom.createData()
    # 1,000 random configurations of the chain's joints within their limits, after the start
    with tempfile.TemporaryDirectory() as d:
        scen = pathlib.Path(d, "s.toml")
        scen.write_text(scenario_text(name))
        out = subprocess.run([CLI, "run", str(scen), "--no-figures", "--out", d], capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        reader = csv.DictReader(open(pathlib.Path(d, "trajectory.csv")))
        cols = [c for c in reader.fieldnames if c.startswith("q_")]
        first = next(reader)
        start = {"base_x": 1.0, "base_y": 2.5, "base_z": 0.0, "base_yaw": 0.0}
        start.update({c: float(first[c]) for c in cols})
        rng = np.random.default_rng(19)
        rows = []
        for _ in range(1000):
            row = dict(start)
            for c in cols:
                j = model.getJointId(c[2:])
                jm = model.joints[j]
                lo, hi = model.lowerPositionLimit[jm.idx_q], model.upperPositionLimit[jm.idx_q]
                lo, hi = max(lo, -math.pi), min(hi, math.pi)
                row[c] = rng.uniform(lo, hi)
            rows.append(row)
        poses = pathlib.Path(d, "poses.csv")
        names = ["base_x", "base_y", "base_z", "base_yaw"] + cols
        with open(poses, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=names)
            w.writeheader()
            w.writerows([start] + rows)
        out = subprocess.run([CLI, "poses", str(scen), str(poses)], capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        verifier = [float(r["self_clearance"]) for r in csv.DictReader(out.stdout.splitlines())][1:]
    assert len(verifier) == 1000
    if disabled is None:
        # pairs touching at the start are exempt from then on (the verifier's rule without an SRDF)
        pin.updateGeometryPlacements(model, data, geom, gdata, configuration(model, start, cols, None))
        pairs = [(a, b) for a, b in pairs if pair_distance(geom, gdata, a, b) > 1e-6]
    above, disagree, touching, close = 0.0, 0, 0, 0
    for row, v in zip(rows, verifier):
        q = configuration(model, row, cols, None)
        pin.updateGeometryPlacements(model, data, geom, gdata, q)
        c = min(pair_distance(geom, gdata, a, b) for a, b in pairs)
        touching += c <= 0.0
        # contact or not: the same answer (a contact is reported as -max(radius, 1e-9)); apart,
        # the verifier's distance is a certified lower bound: never above coal's (mesh
        # vertices carry a micrometre of slack each), and equal to it almost always
        if (c > 1e-6) != (v > 1e-6):
            disagree += 1
        if c > 0.0 and v > 0.0:
            above = max(above, v - c)
            close += abs(c - v) < 1e-4
    apart = 1000 - touching
    print(f"{name} self-collision: {touching} of 1000 configurations touching by coal, the "
          f"verifier agrees on all but {disagree}; apart, its distance is within 0.1 mm of "
          f"coal's in {close} of {apart} and at most {above:.1e} m above it")
    assert touching > 50, "random configurations should often fold the arm into the robot"
    assert disagree == 0
    assert above <= 1e-5
    assert close >= 0.95 * apart


def replay(name, every=5):
    """Runs an example, replays its trajectory through coal with the real meshes."""
    spec = tomllib.loads(scenario_text(name))
    model, geom = load(spec, planar=True)
    with tempfile.TemporaryDirectory() as d:
        scen = pathlib.Path(d, "s.toml")
        scen.write_text(scenario_text(name))
        out = subprocess.run([CLI, "run", str(scen), "--no-figures", "--out", d], capture_output=True, text=True)
        assert out.returncode == 0, out.stdout + out.stderr
        rows = list(csv.DictReader(open(pathlib.Path(d, "trajectory.csv"))))
    cols = [c for c in rows[0] if c.startswith("q_")]
    driven = {model.getJointId(c[2:]) for c in cols}
    # the links the base carries: the planar root and every joint below it that no column drives
    carried = {0, 1}
    for j in range(2, model.njoints):
        if model.parents[j] in carried and j not in driven:
            carried.add(j)
    nrobot = len(geom.geometryObjects)
    links = [link_of(model, g) for g in geom.geometryObjects]
    # obstacles and the floor (a slab below the workspace's lower face), fixed in the world
    for k, o in enumerate(spec.get("obstacles", [])):
        lo, hi = np.array(o["min"]), np.array(o["max"])
        g = pin.GeometryObject(f"obstacle{k}", 0, 0, pin.SE3(np.eye(3), (lo + hi) / 2), coal.Box(*(hi - lo)))
        geom.addGeometryObject(g)
    floor_z = spec["workspace"]["min"][2]
    geom.addGeometryObject(
        pin.GeometryObject("floor", 0, 0, pin.SE3(np.eye(3), np.array([0.0, 0.0, floor_z - 0.5])), coal.Box(100.0, 100.0, 1.0))
    )
    nall = len(geom.geometryObjects)
    floor = nall - 1
    exempt = srdf_pairs(spec)
    if exempt is None:
        exempt = joined_links(robot_files(spec)[0])
    pairs = []
    for a in range(nrobot):
        for o in range(nrobot, floor):
            pairs.append(("obstacle", a, o))
        if geom.geometryObjects[a].parentJoint not in carried:
            pairs.append(("floor", a, floor))
        for b in range(a + 1, nrobot):
            if links[a] != links[b] and frozenset((links[a], links[b])) not in exempt:
                pairs.append(("self", a, b))
    data, gdata = model.createData(), geom.createData()

    def collide(a, b):
        req, res = coal.CollisionRequest(), coal.CollisionResult()
        return coal.collide(geom.geometryObjects[a].geometry, gdata.oMg[a], geom.geometryObjects[b].geometry, gdata.oMg[b], req, res) > 0

    def place(row):
        base = [float(row["base_x"]), float(row["base_y"]), float(row["base_z"]), float(row.get("base_yaw", 0.0))]
        assert base[2] == 0.0
        q = configuration(model, row, cols, base)
        pin.updateGeometryPlacements(model, data, geom, gdata, q)

    # without an SRDF, pairs touching at the start are exempt (as the verifier has them)
    place(rows[0])
    if srdf_pairs(spec) is None:
        pairs = [p for p in pairs if p[0] != "self" or not collide(p[1], p[2])]
    hits = {"obstacle": 0, "floor": 0, "self": 0}
    checked = 0
    for i in list(range(0, len(rows), every)) + [len(rows) - 1]:
        place(rows[i])
        checked += 1
        for kind, a, b in pairs:
            if collide(a, b):
                hits[kind] += 1
                print(f"{name} row {i}: {kind} {geom.geometryObjects[a].name} meets {geom.geometryObjects[b].name}")
    return hits, checked, len(pairs)


@pytest.mark.parametrize("name", ["tiago_diff_drive.toml", "stretch_diff_drive.toml", "fetch_diff_drive.toml"])
def test_two_wheel_runs_replay_clear_through_coal(name):
    setup()
    hits, checked, npairs = replay(name)
    print(f"{name}: {checked} steps, {npairs} pairs, {hits}")
    assert checked > 100
    assert hits == {"obstacle": 0, "floor": 0, "self": 0}


def test_a_motionbenchmaker_run_replays_clear_through_coal():
    """`safe-mra mbm` solving a MotionBenchMaker Fetch problem with per-body safe sets (issue
    20), replayed by tools/mbm_replay.py through pinocchio + coal against the scene's own
    primitives (the cylinder exact, not the polytope safe-mra keeps): no configuration, recorded
    or between two recorded ones, meets the table, the can or the robot itself."""
    need("pinocchio (PyPI pin)", pin is not None)
    need("the command line (SAFE_MRA_BIN)", CLI is not None)
    import sys

    sys.path.insert(0, str(ROOT / "tools"))
    import mbm_replay
    from mbm_coal import FETCH, Checker

    slice_dir = ROOT / "data" / "mbm" / "fetch" / "slice"
    with tempfile.TemporaryDirectory() as out:
        run = subprocess.run(
            [CLI, "mbm", str(slice_dir), "--robot", str(ROOT / "examples/robots/fetch_spheres.toml"),
             "--classes", "table_pick", "--count", "1", "--jobs", "1", "--out", out],
            capture_output=True, text=True,
        )
        assert run.returncode == 0, run.stdout + run.stderr
        checker = Checker(os.path.join(FETCH, "fetch_spherized.urdf"), os.path.join(FETCH, "fetch.srdf"))
        row = {"class": "table_pick_fetch", "problem": "0001"}
        checked, collisions, dmin = mbm_replay.replay(checker, str(slice_dir), out, row, 2, 25)
        assert checked > 1000
        assert collisions == 0
        assert dmin > 0.0
