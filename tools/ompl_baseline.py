"""The planning peer of `safe-mra mbm` (issue 20): OMPL's RRT-Connect (PyPI `ompl` 2.0.1, the
planner most MoveIt users run) on the same MotionBenchMaker problems, with pinocchio + coal
collision checking of the same robot model (VAMP's spherized Fetch URDF, the SRDF's disabled
pairs removed) against the scene's own primitives (boxes and cylinders exact, as coal shapes).

    python3 -m venv /tmp/ov && /tmp/ov/bin/pip install ompl==2.0.1 pin==4.1.0 pyyaml numpy
    mkdir -p target/mbm && tar xjf data/mbm/fetch/problems.tar.bz2 -C target/mbm
    /tmp/ov/bin/python tools/ompl_baseline.py target/mbm/problems --count 20 --json target/ompl.json
    # the Panda with its OBJ collision meshes (coal triangle meshes), its seven joints
    /tmp/ov/bin/python tools/ompl_baseline.py target/mbm-panda/problems --count 3 \
        --urdf data/mbm/panda/panda.urdf --srdf data/mbm/panda/panda.srdf \
        --joints panda_joint1,panda_joint2,panda_joint3,panda_joint4,panda_joint5,panda_joint6,panda_joint7

Per class: tried, solved, median planning time (OMPL's own solve time), with a time limit per
problem (`--time`, default 10 s). OMPL's default motion validation (segments checked at 1 % of
the space's extent) and planner range are used. Start or goal states in collision under this
model count as failures, named.
"""
import argparse
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mbm_coal import FETCH, JOINTS, Checker, request_states, scene_shapes  # noqa: E402
from ompl import base as ob  # noqa: E402
from ompl import geometric as og  # noqa: E402
from ompl import util as ou  # noqa: E402


def solve(checker, joints, start, goal, time_limit):
    n = len(joints)
    space = ob.RealVectorStateSpace(n)
    b = ob.RealVectorBounds(n)
    for k, (lo, hi) in enumerate(checker.bounds):
        b.setLow(k, lo)
        b.setHigh(k, hi)
    space.setBounds(b)
    ss = og.SimpleSetup(space)
    base = start
    buf = [0.0] * n

    def valid(s):
        for k in range(n):
            buf[k] = s[k]
        return checker.free(checker.q_of(buf, base))

    ss.setStateValidityChecker(valid)
    s, g = space.allocState(), space.allocState()
    sv = [start[j] for j in joints]
    gv = [goal[j] for j in joints]
    for k in range(n):
        lo, hi = checker.bounds[k]
        s[k] = min(max(sv[k], lo), hi)
        g[k] = min(max(gv[k], lo), hi)
    if not valid(s):
        return False, None, "start in collision"
    if not valid(g):
        return False, None, "goal in collision"
    ss.setStartAndGoalStates(s, g)
    ss.setPlanner(og.RRTConnect(ss.getSpaceInformation()))
    status = ss.solve(time_limit)
    ok = bool(status) and str(status) == "Exact solution"
    return ok, ss.getLastPlanComputationTime(), None if ok else str(status)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--count", type=int, default=None)
    ap.add_argument("--classes", default=None)
    ap.add_argument("--time", type=float, default=10.0)
    ap.add_argument("--json", default=None)
    ap.add_argument("--urdf", default=os.path.join(FETCH, "fetch_spherized.urdf"),
                    help="the robot as coal sees it (default: VAMP's spherized Fetch)")
    ap.add_argument("--srdf", default=os.path.join(FETCH, "fetch.srdf"))
    ap.add_argument("--joints", default=",".join(JOINTS),
                    help="the planned joints, comma-separated (default: the Fetch's eight)")
    a = ap.parse_args()
    ou.setLogLevel(ou.LogLevel.LOG_ERROR)
    joints = a.joints.split(",")
    checker = Checker(a.urdf, a.srdf, joints)
    classes = sorted(d for d in os.listdir(a.dir) if os.path.isdir(os.path.join(a.dir, d)))
    if a.classes:
        want = a.classes.split(",")
        classes = [c for c in classes if any(c == w or c.startswith(w + "_") for w in want)]
    rows = []
    for c in classes:
        scenes = sorted(f for f in os.listdir(os.path.join(a.dir, c)) if f.startswith("scene"))
        for f in scenes[: a.count]:
            pid = f[len("scene") : -len(".yaml")]
            checker.load_scene(scene_shapes(os.path.join(a.dir, c, f)))
            start, goal = request_states(os.path.join(a.dir, c, f"request{pid}.yaml"))
            ok, t, why = solve(checker, joints, start, goal, a.time)
            rows.append({"class": c, "problem": pid, "solved": ok, "plan_time_s": t, "why": why})
    print("class                      tried  solved  plan_ms(median)")
    for c in classes:
        of = [r for r in rows if r["class"] == c]
        times = [r["plan_time_s"] for r in of if r["solved"]]
        med = 1e3 * statistics.median(times) if times else float("nan")
        print(f"{c:26} {len(of):5}  {sum(r['solved'] for r in of):6}  {med:15.1f}")
        for r in of:
            if not r["solved"]:
                print(f"  failed {r['problem']}: {r['why']}")
    times = [r["plan_time_s"] for r in rows if r["solved"]]
    med = 1e3 * statistics.median(times) if times else float("nan")
    solved = sum(r["solved"] for r in rows)
    print(f"median planning {med:.1f} ms (solved problems)")
    print(f"{solved} solved, {len(rows) - solved} failed")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    sys.exit(main())
