//! Occupied cells of a regular grid merged into few boxes, so that a point cloud of millions of
//! points or a map of millions of cells becomes a few hundred box obstacles for the exact
//! region inflation, seeding and verification that boxes already have.
//!
//! **Clouds.** A point `p` with voxel side `v` is the cube `[p - v/2, p + v/2]`. The grid has
//! cells of side `v` from the workspace's lower corner; every cell the cube overlaps is
//! occupied (at most 2 per axis), so the occupied cells cover every cube: obstacles only grow.
//!
//! **Merging** (greedy, exact union): runs of consecutive cells along x, then runs with the same
//! x-extent in consecutive rows merged into rectangles, then rectangles with the same extent in
//! consecutive layers merged into boxes. The boxes cover exactly the occupied cells.

use crate::geometry::Vector;
use std::collections::HashMap;

/// The boxes covering every voxel of `points` (cubes of side `voxel` centred on them) inside
/// the workspace `[lo, hi]`: grid cells from `lo`, merged, clipped to the workspace. Points
/// whose cube misses the workspace add nothing; in 2D the points' third coordinate is ignored.
/// Errors: a voxel that is not a positive number, or one so small the grid would exceed
/// [`MAX_CELLS_PER_AXIS`].
pub fn cloud_boxes<const D: usize>(
    points: &[[f64; 3]],
    voxel: f64,
    lo: &Vector<D>,
    hi: &Vector<D>,
) -> Result<Vec<(Vector<D>, Vector<D>)>, String> {
    const { assert!(D == 2 || D == 3, "clouds are 2D or 3D") };
    if !(voxel.is_finite() && voxel > 0.0) {
        return Err(format!(
            "voxel {voxel}: must be a positive number of metres"
        ));
    }
    let mut n = [1u32; 3];
    let mut origin = [0.0; 3];
    for k in 0..D {
        let c = ((hi[k] - lo[k]) / voxel).ceil();
        if !(c >= 1.0 && c <= MAX_CELLS_PER_AXIS as f64) {
            return Err(format!(
                "voxel {voxel} m makes {c} cells along axis {k} of the workspace; at most {MAX_CELLS_PER_AXIS}"
            ));
        }
        n[k] = c as u32;
        origin[k] = lo[k];
    }
    let mut cells = cloud_cells(points, origin, voxel, n, D);
    let merged = merge(&mut cells);
    Ok(cell_boxes(&merged, origin, voxel, None, lo, hi))
}

/// Boxes of whole grid cells `[origin + i v, origin + (i + 1) v]` (axis 2 replaced by `z` when
/// given), clipped to the workspace `[lo, hi]`; boxes clipped away are dropped.
pub fn cell_boxes<const D: usize>(
    boxes: &[CellBox],
    origin: [f64; 3],
    v: f64,
    z: Option<(f64, f64)>,
    lo: &Vector<D>,
    hi: &Vector<D>,
) -> Vec<(Vector<D>, Vector<D>)> {
    let mut out = Vec::with_capacity(boxes.len());
    for b in boxes {
        let mut a = Vector::<D>::zeros();
        let mut c = Vector::<D>::zeros();
        for k in 0..D {
            let (s, e) = match (k, z) {
                (2, Some((z0, z1))) => (z0, z1),
                _ => (
                    origin[k] + b.lo[k] as f64 * v,
                    origin[k] + (b.hi[k] as f64 + 1.0) * v,
                ),
            };
            a[k] = s.max(lo[k]);
            c[k] = e.min(hi[k]);
        }
        if (0..D).all(|k| c[k] > a[k]) {
            out.push((a, c));
        }
    }
    out
}

/// Cells per axis at most (indices fit 21 bits).
pub const MAX_CELLS_PER_AXIS: u64 = 1 << 21;

/// A box of cells, inclusive index ranges `[lo, hi]` per axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct CellBox {
    /// Lower cell index per axis.
    pub lo: [u32; 3],
    /// Upper cell index per axis (inclusive).
    pub hi: [u32; 3],
}

fn key(c: [u32; 3]) -> u64 {
    ((c[2] as u64) << 42) | ((c[1] as u64) << 21) | c[0] as u64
}

fn unkey(k: u64) -> [u32; 3] {
    let m = (1u64 << 21) - 1;
    [(k & m) as u32, ((k >> 21) & m) as u32, (k >> 42) as u32]
}

/// Merges occupied cells (any order, duplicates allowed) into boxes.
pub fn merge(cells: &mut Vec<[u32; 3]>) -> Vec<CellBox> {
    let mut keys: Vec<u64> = cells.iter().map(|c| key(*c)).collect();
    cells.clear();
    keys.sort_unstable();
    keys.dedup();
    // runs along x: (z, y, x0, x1), in (z, y, x) order
    let mut runs: Vec<(u32, u32, u32, u32)> = Vec::new();
    for k in keys {
        let c = unkey(k);
        match runs.last_mut() {
            Some(r) if r.0 == c[2] && r.1 == c[1] && r.3 + 1 == c[0] => r.3 = c[0],
            _ => runs.push((c[2], c[1], c[0], c[0])),
        }
    }
    // rectangles in each layer: runs with the same x-extent in consecutive rows
    let mut rects: Vec<(u32, [u32; 2], [u32; 2])> = Vec::new(); // (z, [x0, x1], [y0, y1])
    let mut open: HashMap<(u32, u32), usize> = HashMap::new(); // (x0, x1) -> rect index
    let mut layer = u32::MAX;
    for (z, y, x0, x1) in runs {
        if z != layer {
            open.clear();
            layer = z;
        }
        match open.get(&(x0, x1)) {
            Some(&i) if rects[i].2[1] + 1 == y => rects[i].2[1] = y,
            _ => {
                rects.push((z, [x0, x1], [y, y]));
                open.insert((x0, x1), rects.len() - 1);
            }
        }
    }
    // boxes: rectangles with the same extent in consecutive layers
    rects.sort_unstable_by_key(|r| (r.1, r.2, r.0));
    let mut out: Vec<CellBox> = Vec::new();
    for (z, x, y) in rects {
        match out.last_mut() {
            Some(b)
                if b.lo[0] == x[0]
                    && b.hi[0] == x[1]
                    && b.lo[1] == y[0]
                    && b.hi[1] == y[1]
                    && b.hi[2] + 1 == z =>
            {
                b.hi[2] = z
            }
            _ => out.push(CellBox {
                lo: [x[0], y[0], z],
                hi: [x[1], y[1], z],
            }),
        }
    }
    out.sort_unstable();
    out
}

/// The cells of a grid (origin `lower`, side `v`, `n` cells per axis; `dim` 2 or 3) that the
/// cube of side `v` centred at each point overlaps; points whose cube misses the grid add
/// nothing.
pub fn cloud_cells(
    points: &[[f64; 3]],
    lower: [f64; 3],
    v: f64,
    n: [u32; 3],
    dim: usize,
) -> Vec<[u32; 3]> {
    let mut out = Vec::with_capacity(points.len().saturating_mul(2).min(1 << 24));
    'points: for p in points {
        let mut lo = [0u32; 3];
        let mut hi = [0u32; 3];
        for k in 0..3 {
            if k >= dim {
                continue;
            }
            let a = ((p[k] - 0.5 * v - lower[k]) / v).floor();
            let b = ((p[k] + 0.5 * v - lower[k]) / v).ceil() - 1.0;
            if b < 0.0 || a >= n[k] as f64 {
                continue 'points;
            }
            lo[k] = a.max(0.0) as u32;
            hi[k] = (b.min(n[k] as f64 - 1.0)).max(a.max(0.0)) as u32;
        }
        for z in lo[2]..=hi[2] {
            for y in lo[1]..=hi[1] {
                for x in lo[0]..=hi[0] {
                    out.push([x, y, z]);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix;

    #[test]
    fn merged_boxes_are_exactly_the_cells() {
        let mut rng = SplitMix::new(5);
        for trial in 0..40 {
            let n = 3 + trial % 9;
            let fill = rng.uniform();
            let mut cells = Vec::new();
            let mut set = std::collections::HashSet::new();
            for z in 0..n {
                for y in 0..n {
                    for x in 0..n {
                        if rng.uniform() < fill {
                            cells.push([x, y, z]);
                            set.insert([x, y, z]);
                        }
                    }
                }
            }
            let mut dup = cells.clone();
            dup.extend(cells.iter().take(5));
            let boxes = merge(&mut dup);
            let mut covered = std::collections::HashSet::new();
            for b in &boxes {
                for z in b.lo[2]..=b.hi[2] {
                    for y in b.lo[1]..=b.hi[1] {
                        for x in b.lo[0]..=b.hi[0] {
                            assert!(covered.insert([x, y, z]), "boxes overlap");
                        }
                    }
                }
            }
            assert_eq!(covered, set);
            if fill > 0.99 {
                assert_eq!(boxes.len(), 1);
            }
        }
        // a full slab is one box
        let mut slab: Vec<[u32; 3]> = (0..50)
            .flat_map(|x| (0..40).map(move |y| [x, y, 7]))
            .collect();
        assert_eq!(merge(&mut slab).len(), 1);
    }

    #[test]
    fn every_points_cube_is_covered() {
        let mut rng = SplitMix::new(9);
        let v = 0.1;
        let lower = [-1.0, 0.0, 0.5];
        let n = [30, 30, 30];
        let pts: Vec<[f64; 3]> = (0..500)
            .map(|_| {
                [
                    rng.range(-1.2, 2.2),
                    rng.range(-0.2, 3.2),
                    rng.range(0.3, 3.7),
                ]
            })
            .collect();
        let cells: std::collections::HashSet<[u32; 3]> =
            cloud_cells(&pts, lower, v, n, 3).into_iter().collect();
        for p in &pts {
            // corners of the cube, slightly inside, inside the grid
            for m in 0..8 {
                let mut c = [0u32; 3];
                let mut inside = true;
                for k in 0..3 {
                    let s = if m >> k & 1 == 1 { 0.499 } else { -0.499 };
                    let x = (p[k] + s * v - lower[k]) / v;
                    if x < 0.0 || x >= n[k] as f64 {
                        inside = false;
                    }
                    c[k] = x.max(0.0).floor() as u32;
                }
                if inside {
                    assert!(cells.contains(&c), "{p:?} corner {m}");
                }
            }
        }
    }
}
