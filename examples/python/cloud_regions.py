"""Free-space regions straight from a point cloud, as FIRI / DecompUtil users build them.

    python examples/python/cloud_regions.py [--points N] [--voxel V]

Samples the faces of a few boxes in a 10 m cube as a lidar would see them (numpy), then asks
safe_mra.regions_from_cloud for one region per seed: each point is an occupied cube of side
`voxel`, the cubes are merged into boxes once, and every region is an exact obstacle-free
polytope {x : A x <= b} with its maximum-volume inscribed ellipsoid (x - c)^T B (x - c) <= 1.
Checks that no region holds a cloud point and prints sizes and times.
"""

import argparse
import time

import numpy as np

import safe_mra


def box_surface(lo, hi, h):
    axes = [np.linspace(lo[k], hi[k], int(np.ceil((hi[k] - lo[k]) / h)) + 1) for k in range(3)]
    faces = []
    for k in range(3):
        a, b = [j for j in range(3) if j != k]
        u, v = np.meshgrid(axes[a], axes[b], indexing="ij")
        for side in (lo[k], hi[k]):
            p = np.empty((u.size, 3))
            p[:, k], p[:, a], p[:, b] = side, u.ravel(), v.ravel()
            faces.append(p)
    return np.vstack(faces)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=0, help="about this many points (default: 0.1 m spacing)")
    ap.add_argument("--voxel", type=float, default=0.0, help="voxel side (default: the spacing)")
    args = ap.parse_args()
    rng = np.random.default_rng(3)
    boxes = []
    for _ in range(10):
        size = rng.uniform(0.5, 2.5, 3)
        lo = rng.uniform(0, 10 - size)
        boxes.append((lo, lo + size))
    area = sum(2 * ((hi - lo)[0] * (hi - lo)[1] + (hi - lo)[1] * (hi - lo)[2] + (hi - lo)[0] * (hi - lo)[2])
               for lo, hi in boxes)
    h = np.sqrt(area / args.points) if args.points else 0.1
    cloud = np.vstack([box_surface(lo, hi, h) for lo, hi in boxes])
    seeds = []
    while len(seeds) < 16:
        p = rng.uniform(0.3, 9.7, 3)
        if all(np.linalg.norm(np.maximum(0, np.maximum(lo - p, p - hi))) > 0.3 for lo, hi in boxes):
            seeds.append(p)
    seeds = np.array(seeds)
    t0 = time.perf_counter()
    regions = safe_mra.regions_from_cloud(cloud, args.voxel or h, seeds, np.zeros(3), np.full(3, 10.0))
    dt = time.perf_counter() - t0
    for r in regions:
        assert np.all((cloud @ r.A.T - r.b).max(axis=1) >= -1e-9), "a region holds a cloud point"
    vol = [4 / 3 * np.pi / np.sqrt(np.linalg.det(r.matrix)) for r in regions]
    print(f"{len(cloud)} points (spacing {h:.3f} m) -> {len(regions)} regions in {dt * 1e3:.1f} ms "
          f"(merging included); faces {min(len(r.b) for r in regions)}-{max(len(r.b) for r in regions)}, "
          f"ellipsoid volume median {np.median(vol):.2f} m^3; no region holds a point")


if __name__ == "__main__":
    main()
