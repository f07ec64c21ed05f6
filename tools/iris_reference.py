"""Reference regions from Drake's IRIS (pydrake.geometry.optimization.Iris) on random 3D box
fields, for the region-volume test (crates/safe-mra/tests/integration/iris_volume.rs) and BENCHMARKS.md.

    python3 -m venv /tmp/dv && /tmp/dv/bin/pip install drake numpy
    /tmp/dv/bin/python tools/iris_reference.py crates/safe-mra/tests/data/iris_reference.json

Each field: `--boxes` random axis-aligned boxes (sides 0.4-1.6 m, clipped) in the 10 m cube,
`--seeds` free seeds (at least 0.05 m from every box). For each seed, Drake's IRIS with its
default options (domain: the cube) and the volume of its final ellipsoid
(`MaximumVolumeInscribedEllipsoid` of the returned polytope), whether that ellipsoid holds the
seed (Drake does not keep it: its region may grow away from the seed), whether its polytope
does, and the wall time. Then the same with `require_sample_point_is_contained` (Drake's
option that keeps the seed in the polytope, as ours does): that region's ellipsoid volume is
`drake_contained_volume`, the like-for-like reference for every seed. Last,
`drake_blocked_from_seed`: whether some point on a segment from the seed to a point of Drake's
default ellipsoid lies inside a box (4,000 seeded random segments; a point found is a
certificate that no convex free set holds both the seed and that ellipsoid).
The field and seed generator is a small LCG written out here so the JSON fully describes the
input (the Rust test reads boxes and seeds from it, not from a generator).
"""
import argparse
import json
import sys
import time

import numpy as np
from pydrake.geometry.optimization import HPolyhedron, Iris, IrisOptions


class Lcg:
    def __init__(self, seed):
        self.s = seed & 0xFFFFFFFFFFFFFFFF

    def uniform(self, lo, hi):
        self.s = (6364136223846793005 * self.s + 1442695040888963407) & 0xFFFFFFFFFFFFFFFF
        return lo + (hi - lo) * ((self.s >> 11) / float(1 << 53))


def field(rng, n):
    boxes = []
    for _ in range(n):
        c = [rng.uniform(0.5, 9.5) for _ in range(3)]
        h = [rng.uniform(0.2, 0.8) for _ in range(3)]
        lo = [max(0.0, c[k] - h[k]) for k in range(3)]
        hi = [min(10.0, c[k] + h[k]) for k in range(3)]
        boxes.append((lo, hi))
    return boxes


def free(p, boxes, clearance=0.05):
    for lo, hi in boxes:
        d2 = sum(max(lo[k] - p[k], 0.0, p[k] - hi[k]) ** 2 for k in range(3))
        if d2 < clearance ** 2:
            return False
    return True


def blocked_from_seed(p, ellipsoid, boxes, samples=4000):
    """Whether a sampled point between `p` and a point of `ellipsoid` lies inside a box."""
    rng = np.random.default_rng(12345)
    a_inv = np.linalg.inv(ellipsoid.A())
    c = ellipsoid.center()
    lo = np.array([b[0] for b in boxes])
    hi = np.array([b[1] for b in boxes])
    u = rng.normal(size=(samples, 3))
    u *= (rng.uniform(size=(samples, 1)) ** (1.0 / 3.0)) / np.linalg.norm(u, axis=1, keepdims=True)
    x = c + u @ a_inv.T
    y = p + rng.uniform(size=(samples, 1)) * (x - p)
    inside = np.all((y[:, None, :] > lo[None]) & (y[:, None, :] < hi[None]), axis=2)
    return bool(inside.any())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--fields", type=int, default=8)
    ap.add_argument("--boxes", type=int, default=10)
    ap.add_argument("--seeds", type=int, default=16)
    ap.add_argument("--seed", type=int, default=2026)
    args = ap.parse_args()
    rng = Lcg(args.seed)
    domain = HPolyhedron.MakeBox(np.zeros(3), np.full(3, 10.0))
    options = IrisOptions()
    contained_options = IrisOptions()
    contained_options.require_sample_point_is_contained = True
    fields = []
    for f in range(args.fields):
        boxes = field(rng, args.boxes)
        obstacles = [HPolyhedron.MakeBox(np.array(lo), np.array(hi)) for lo, hi in boxes]
        seeds, volumes, times, holds, poly_holds, contained, blocked = [], [], [], [], [], [], []
        while len(seeds) < args.seeds:
            p = [rng.uniform(0.2, 9.8) for _ in range(3)]
            if not free(p, boxes):
                continue
            t0 = time.perf_counter()
            region = Iris(obstacles, np.array(p), domain, options)
            e = region.MaximumVolumeInscribedEllipsoid()
            times.append((time.perf_counter() - t0) * 1e3)
            seeds.append(p)
            volumes.append(e.CalcVolume())
            holds.append(bool(e.PointInSet(np.array(p))))
            poly_holds.append(bool(region.PointInSet(np.array(p))))
            blocked.append(blocked_from_seed(np.array(p), e, boxes))
            kept = Iris(obstacles, np.array(p), domain, contained_options)
            contained.append(kept.MaximumVolumeInscribedEllipsoid().CalcVolume())
        fields.append({"boxes": boxes, "seeds": seeds, "drake_volume": volumes,
                       "drake_holds_seed": holds, "drake_polytope_holds_seed": poly_holds,
                       "drake_contained_volume": contained,
                       "drake_blocked_from_seed": blocked, "drake_ms": times})
        print("field %d: median Drake time %.1f ms" % (f, float(np.median(times))), file=sys.stderr)
    from importlib.metadata import version
    out = {
        "tool": "tools/iris_reference.py",
        "drake": version("drake"),
        "options": {"iteration_limit": options.iteration_limit,
                    "termination_threshold": options.termination_threshold,
                    "relative_termination_threshold": options.relative_termination_threshold},
        "fields": fields,
    }
    with open(args.out, "w") as fh:
        json.dump(out, fh, indent=1)


if __name__ == "__main__":
    main()
