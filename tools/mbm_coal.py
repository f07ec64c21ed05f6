"""The benchmark Fetch in pinocchio + coal, for the tools that check `safe-mra mbm` independently
(`tools/mbm_replay.py`, the OMPL baseline `tools/ompl_baseline.py`): VAMP's spherized Fetch
URDF with the SRDF's disabled pairs removed, and a MotionBenchMaker scene's own primitives as
coal shapes (boxes, cylinders and spheres exact: not the polytopes safe-mra keeps).
"""
import math
import os

import numpy as np
import pinocchio as pin
import coal
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
FETCH = os.path.join(HERE, "..", "data", "mbm", "fetch")
JOINTS = [
    "torso_lift_joint",
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "upperarm_roll_joint",
    "elbow_flex_joint",
    "forearm_roll_joint",
    "wrist_flex_joint",
    "wrist_roll_joint",
]


def quat(o):
    x, y, z, w = (float(v) for v in o)
    return pin.Quaternion(w, x, y, z).normalized().matrix()


def scene_shapes(path):
    """(name, coal shape, SE3) of every primitive of the scene's collision objects."""
    with open(path) as f:
        doc = yaml.safe_load(f)
    out = []
    for obj in doc["world"]["collision_objects"]:
        base = pin.SE3.Identity()
        if "pose" in obj:
            p = obj["pose"]
            base = pin.SE3(quat(p["orientation"]), np.array(p["position"], float))
        for k, (prim, pose) in enumerate(zip(obj["primitives"], obj["primitive_poses"])):
            d = [float(v) for v in prim["dimensions"]]
            t = prim["type"]
            if t == "box":
                shape = coal.Box(*d)
            elif t == "cylinder":
                shape = coal.Cylinder(d[1], d[0])
            elif t == "sphere":
                shape = coal.Sphere(d[0])
            else:
                raise ValueError(f"{path}: primitive {t} not supported")
            m = base * pin.SE3(quat(pose["orientation"]), np.array(pose["position"], float))
            out.append((f"{obj['id']}_{k}", shape, m))
    return out


def request_states(path):
    with open(path) as f:
        doc = yaml.safe_load(f)
    js = doc["start_state"]["joint_state"]
    start = dict(zip(js["name"], (float(v) for v in js["position"])))
    goal = dict(start)
    for c in doc["goal_constraints"][0]["joint_constraints"]:
        goal[c["joint_name"]] = float(c["position"])
    return start, goal


class Checker:
    """pinocchio + coal: the robot's spheres against the scene and against themselves."""

    def __init__(self, urdf, srdf, joints=JOINTS, package_dirs=None):
        """`joints`: the actuated joints, in the order `q_of` takes their values;
        `package_dirs`: folders for `package://` mesh paths (default: the URDF's folder), so
        a robot with collision meshes (the benchmark Panda's OBJ files) loads them as coal
        triangle meshes."""
        self.model = pin.buildModelFromUrdf(urdf)
        dirs = package_dirs or [os.path.dirname(os.path.abspath(urdf))]
        self.geom = pin.buildGeomFromUrdf(
            self.model, urdf, pin.GeometryType.COLLISION, package_dirs=dirs
        )
        self.robot_geoms = len(self.geom.geometryObjects)
        self.geom.addAllCollisionPairs()
        pin.removeCollisionPairs(self.model, self.geom, srdf)
        self.self_pairs = [
            (p.first, p.second) for p in self.geom.collisionPairs
        ]
        self.joints = list(joints)
        self.idx = []
        for n in joints:
            j = self.model.joints[self.model.getJointId(n)]
            self.idx.append((j.idx_q, j.nq))
        lo = self.model.lowerPositionLimit
        hi = self.model.upperPositionLimit
        self.bounds = []
        for (q, nq) in self.idx:
            if nq == 2:  # continuous: cos, sin
                self.bounds.append((-math.pi, math.pi))
            else:
                self.bounds.append((float(lo[q]), float(hi[q])))

    def load_scene(self, shapes):
        """A fresh geometry model: the robot's, the scene's shapes, robot-scene and self pairs."""
        g = self.geom.copy()
        g.removeAllCollisionPairs()
        first = len(g.geometryObjects)
        for name, shape, m in shapes:
            g.addGeometryObject(pin.GeometryObject(name, 0, 0, m, shape))
        for i in range(self.robot_geoms):
            for k in range(first, len(g.geometryObjects)):
                g.addCollisionPair(pin.CollisionPair(i, k))
        for a, b in self.self_pairs:
            g.addCollisionPair(pin.CollisionPair(a, b))
        self.scene = g
        self.data = self.model.createData()
        self.gdata = pin.GeometryData(g)

    def q_of(self, values, named=None):
        q = pin.neutral(self.model)
        if named:
            for n, v in named.items():
                if self.model.existJointName(n):
                    j = self.model.joints[self.model.getJointId(n)]
                    if j.nq == 1:
                        q[j.idx_q] = v
        for (qi, nq), v in zip(self.idx, values):
            if nq == 2:
                q[qi], q[qi + 1] = math.cos(v), math.sin(v)
            else:
                q[qi] = v
        return q

    def free(self, q):
        return not pin.computeCollisions(
            self.model, self.data, self.scene, self.gdata, q, True
        )



    def distance(self, q):
        """The smallest distance over every checked pair (negative: penetration)."""
        pin.computeDistances(self.model, self.data, self.scene, self.gdata, q)
        return min(r.min_distance for r in self.gdata.distanceResults)
