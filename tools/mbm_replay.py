"""Replays `safe-mra mbm --out OUT` runs through pinocchio + coal (issue 20): every recorded
configuration of every problem, and `--sub` configurations between each two (the joints move
linearly between samples while the input is held), checked against the scene's own primitives
(boxes, cylinders exact) and the robot's own collision geometry, spheres or meshes (self pairs
not disabled by the SRDF).
Shares no code with safe-mra.

    /tmp/ov/bin/pip install pin==4.1.0 pyyaml numpy
    target/release/safe-mra mbm data/mbm/fetch/slice --robot examples/robots/fetch_spheres.toml --out target/mbm-out
    /tmp/ov/bin/python tools/mbm_replay.py data/mbm/fetch/slice target/mbm-out
    # the Panda with its OBJ collision meshes (coal triangle meshes)
    target/release/safe-mra mbm target/mbm-panda/problems --robot examples/robots/panda_meshes.toml --out target/mbm-panda-out
    /tmp/ov/bin/python tools/mbm_replay.py target/mbm-panda/problems target/mbm-panda-out \
        --urdf data/mbm/panda/panda.urdf --srdf data/mbm/panda/panda.srdf

Prints one line per replayed problem (configurations checked, collisions, the smallest distance
at the recorded samples) and exits 1 if any configuration collides.
"""
import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mbm_coal import FETCH, JOINTS, Checker, request_states, scene_shapes  # noqa: E402


def replay(checker, problems, out, row, sub, distance_every):
    c, pid = row["class"], row["problem"]
    checker.load_scene(scene_shapes(os.path.join(problems, c, f"scene{pid}.yaml")))
    start, _ = request_states(os.path.join(problems, c, f"request{pid}.yaml"))
    with open(os.path.join(out, "trajectories", f"{c}_{pid}.csv")) as f:
        rows = list(csv.DictReader(f))
    qs = [[float(r[j]) for j in checker.joints] for r in rows]
    checked, collisions, dmin = 0, 0, float("inf")
    for k, q in enumerate(qs):
        nxt = qs[k + 1] if k + 1 < len(qs) else None
        for s in range(sub if nxt else 1):
            t = s / sub
            v = q if nxt is None else [a + (b - a) * t for a, b in zip(q, nxt)]
            full = checker.q_of(v, start)
            checked += 1
            if not checker.free(full):
                collisions += 1
            if s == 0 and k % distance_every == 0:
                dmin = min(dmin, checker.distance(full))
    return checked, collisions, dmin


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("problems", help="the MotionBenchMaker folder the runs came from")
    ap.add_argument("out", help="safe-mra mbm's --out folder (mbm.jsonl, trajectories/)")
    ap.add_argument("--sub", type=int, default=4, help="configurations per held step")
    ap.add_argument("--distance-every", type=int, default=10)
    ap.add_argument("--urdf", default=os.path.join(FETCH, "fetch_spherized.urdf"),
                    help="the robot as coal sees it (default: VAMP's spherized Fetch); meshes "
                         "load from the URDF's folder")
    ap.add_argument("--srdf", default=os.path.join(FETCH, "fetch.srdf"))
    a = ap.parse_args()
    with open(os.path.join(a.out, "mbm.jsonl")) as f:
        runs = [json.loads(line) for line in f]
    joints = JOINTS
    for r in runs:
        path = os.path.join(a.out, "trajectories", f"{r['class']}_{r['problem']}.csv")
        if os.path.exists(path):
            with open(path) as f:
                joints = next(csv.reader(f))[1:]  # the recorded joints, after `step`
            break
    checker = Checker(a.urdf, a.srdf, joints)
    bad, replayed = 0, 0
    for r in runs:
        if not r["planned"] or not os.path.exists(
            os.path.join(a.out, "trajectories", f"{r['class']}_{r['problem']}.csv")
        ):
            continue
        n, hits, dmin = replay(checker, a.problems, a.out, r, a.sub, a.distance_every)
        replayed += 1
        bad += hits > 0
        print(f"{r['class']} {r['problem']}: {n} configurations, {hits} in collision, "
              f"min distance {dmin:.4f} m")
    print(f"{replayed} replayed, {bad} with a collision")
    return 1 if bad or replayed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
