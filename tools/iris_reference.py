"""Reference regions from Drake's IRIS (pydrake.geometry.optimization.Iris) on random 3D box
fields, for the region-volume test (crates/safe-mra/tests/integration/iris_volume.rs) and BENCHMARKS.md.

    python3 -m venv /tmp/dv && /tmp/dv/bin/pip install drake numpy
    /tmp/dv/bin/python tools/iris_reference.py crates/safe-mra/tests/data/iris_reference.json

Each field: `--boxes` random axis-aligned boxes (sides 0.4-1.6 m, clipped) in the 10 m cube,
`--seeds` free seeds (at least 0.05 m from every box). For each seed, Drake's IRIS with its
default options (domain: the cube) and the volume of its final ellipsoid
(`MaximumVolumeInscribedEllipsoid` of the returned polytope), whether that ellipsoid holds the
seed (Drake does not keep it: its region may grow away from the seed), and the wall time.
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
    fields = []
    for f in range(args.fields):
        boxes = field(rng, args.boxes)
        obstacles = [HPolyhedron.MakeBox(np.array(lo), np.array(hi)) for lo, hi in boxes]
        seeds, volumes, times, holds = [], [], [], []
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
        fields.append({"boxes": boxes, "seeds": seeds, "drake_volume": volumes,
                       "drake_holds_seed": holds, "drake_ms": times})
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
