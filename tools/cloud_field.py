"""A 3D box field seen as a point cloud, for measuring regions built from clouds (issue 13).

    python3 tools/cloud_field.py OUT_DIR [--boxes 10] [--spacing 0.1] [--points N] [--seed S]
        [--seeds 32]

Writes into OUT_DIR:
  field.ply    binary little-endian PLY: the surfaces of `--boxes` random axis-aligned boxes
               (sides 0.5-2.5 m) in a 10 m cube, sampled on a regular grid of `--spacing` m
               per face; with `--points N` the spacing is chosen so the cloud has about N points
  field.toml   the scene: the 10 m cube workspace and the cloud with voxel = the spacing
  boxes.toml   the same scene with the boxes themselves (the ground truth)
  seeds.txt    `--seeds` random points at least 0.3 m from every box (one per line)

Then `safe-mra regions OUT_DIR/field.toml --seeds OUT_DIR/seeds.txt --json regions.json` gives
each region's `time_ms`, and tools/cloud_check.py (or the test) checks no region holds a point.
Pure Python (no numpy), deterministic for a given seed.
"""
import argparse
import math
import os
import random
import struct

SIDE = 10.0


def boxes(n, rng):
    out = []
    for _ in range(n):
        size = [rng.uniform(0.5, 2.5) for _ in range(3)]
        lo = [rng.uniform(0.0, SIDE - s) for s in size]
        out.append((lo, [a + s for a, s in zip(lo, size)]))
    return out


def area(bs):
    return sum(
        2 * ((b[1][0] - b[0][0]) * (b[1][1] - b[0][1])
             + (b[1][1] - b[0][1]) * (b[1][2] - b[0][2])
             + (b[1][0] - b[0][0]) * (b[1][2] - b[0][2]))
        for b in bs)


def face_points(lo, hi, h):
    """Points on the six faces of [lo, hi] on a grid of step <= h (edges included)."""
    n = [max(1, math.ceil((hi[k] - lo[k]) / h)) for k in range(3)]
    axis = [[lo[k] + (hi[k] - lo[k]) * i / n[k] for i in range(n[k] + 1)] for k in range(3)]
    for k in range(3):  # the face normal axis
        a, b = [j for j in range(3) if j != k]
        for side in (lo[k], hi[k]):
            for u in axis[a]:
                for v in axis[b]:
                    p = [0.0, 0.0, 0.0]
                    p[k], p[a], p[b] = side, u, v
                    yield p


def free(p, bs, clearance):
    for lo, hi in bs:
        d2 = sum(max(lo[k] - p[k], 0.0, p[k] - hi[k]) ** 2 for k in range(3))
        if d2 < clearance * clearance:
            return False
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--boxes", type=int, default=10)
    ap.add_argument("--spacing", type=float, default=0.1)
    ap.add_argument("--points", type=int, default=0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--seeds", type=int, default=32)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    bs = boxes(args.boxes, rng)
    h = args.spacing
    if args.points:
        h = math.sqrt(area(bs) / args.points)
    os.makedirs(args.out, exist_ok=True)
    pts = [p for lo, hi in bs for p in face_points(lo, hi, h)]
    with open(os.path.join(args.out, "field.ply"), "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\n"
                 "property float x\nproperty float y\nproperty float z\nend_header\n"
                 % len(pts)).encode())
        f.write(b"".join(struct.pack("<3f", *p) for p in pts))
    head = "[workspace]\nmin = [0.0, 0.0, 0.0]\nmax = [%g, %g, %g]\n\n" % (SIDE, SIDE, SIDE)
    with open(os.path.join(args.out, "field.toml"), "w") as f:
        f.write('name = "cloud_field"\n' + head)
        f.write('[[obstacles]]\ncloud = "field.ply"\nvoxel = %r\n' % h)
    with open(os.path.join(args.out, "boxes.toml"), "w") as f:
        f.write('name = "box_field"\n' + head)
        for lo, hi in bs:
            f.write("[[obstacles]]\nmin = %r\nmax = %r\n\n" % (lo, hi))
    seeds = []
    while len(seeds) < args.seeds:
        p = [rng.uniform(0.3, SIDE - 0.3) for _ in range(3)]
        if free(p, bs, 0.3):
            seeds.append(p)
    with open(os.path.join(args.out, "seeds.txt"), "w") as f:
        f.write("".join("%.6f %.6f %.6f\n" % tuple(p) for p in seeds))
    print("%d points (spacing %.4f m), %d boxes, %d seeds -> %s"
          % (len(pts), h, len(bs), len(seeds), args.out))


if __name__ == "__main__":
    main()
