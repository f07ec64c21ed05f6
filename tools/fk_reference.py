"""Reference forward kinematics of real URDF robots for crates/safe-mra/tests/integration/urdf_robots.rs.

For each robot: 1,000 random configurations of the actuated chain base_link -> tip_link (inside
the joint limits; +-pi for continuous joints, every joint off the chain at its neutral value),
and, computed by pinocchio (PyPI `pin`), the position of every chain joint's frame and of the
tip link's frame, in base_link's frame. Run once and commit the output:
    pip install pin example-robot-data
    python3 tools/fk_reference.py ROBOTS_DIR > crates/safe-mra/tests/data/fk_reference.json
ROBOTS_DIR is example-robot-data's `robots` folder (cmeel.prefix/share/example-robot-data/robots).
"""
import json
import sys

import numpy as np
import pinocchio as pin

ROBOTS = [
    ("tiago_description/robots/tiago_no_hand.urdf", "base_footprint", "arm_7_link"),
    ("panda_description/urdf/panda_collision.urdf", "panda_link0", "panda_hand"),
    # the project's own robot (path relative to the repository)
    ("repo:crates/safe-mra/scenarios/mobile_arm.urdf", "base_footprint", "tool0"),
]
COUNT = 1000


def chain(model, base, tip):
    """Joint ids from base_link's frame to the tip link's frame (pinocchio's parent joints)."""
    fb = model.frames[model.getFrameId(base)].parentJoint
    ft = model.frames[model.getFrameId(tip)].parentJoint
    ids = []
    j = ft
    while j != fb:
        if j == 0:
            raise SystemExit(f"{tip} is not below {base}")
        ids.append(j)
        j = model.parents[j]
    return ids[::-1]


def main(root):
    rng = np.random.default_rng(20261214)
    out = []
    for path, base, tip in ROBOTS:
        full = path[5:] if path.startswith("repo:") else f"{root}/{path}"
        model = pin.buildModelFromUrdf(full)
        data = model.createData()
        ids = chain(model, base, tip)
        names = [model.names[j] for j in ids]
        configs, frames, tips = [], [], []
        for _ in range(COUNT):
            q = pin.neutral(model)
            vals = []
            for j in ids:
                jm = model.joints[j]
                lo = model.lowerPositionLimit[jm.idx_q]
                hi = model.upperPositionLimit[jm.idx_q]
                if jm.nq == 2:  # continuous: (cos, sin)
                    v = rng.uniform(-np.pi, np.pi)
                    q[jm.idx_q : jm.idx_q + 2] = [np.cos(v), np.sin(v)]
                else:
                    v = rng.uniform(lo, hi) if np.isfinite(lo) and np.isfinite(hi) else rng.uniform(-np.pi, np.pi)
                    q[jm.idx_q] = v
                vals.append(v)
            pin.forwardKinematics(model, data, q)
            pin.updateFramePlacements(model, data)
            inv = data.oMf[model.getFrameId(base)].inverse()
            configs.append(vals)
            frames.append([list((inv * data.oMi[j]).translation) for j in ids])
            tips.append(list((inv * data.oMf[model.getFrameId(tip)]).translation))
        out.append(
            {
                "file": path,
                "base_link": base,
                "tip_link": tip,
                "joints": names,
                "configs": configs,
                "frames": frames,
                "tip": tips,
            }
        )
    json.dump({"pinocchio": pin.__version__, "robots": out}, sys.stdout, separators=(",", ":"))


if __name__ == "__main__":
    main(sys.argv[1])
