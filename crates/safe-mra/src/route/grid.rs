//! A collision-free path for a reference point on a uniform grid (A*, 8- or 26-connected), used
//! to place region seeds automatically. Cells are scored by a lower bound on their clearance
//! (the largest facet violation of each obstacle, which never exceeds the true distance), and the
//! path cost favours clearance so seeds sit in the middle of corridors.

use crate::geometry::Vector;
use crate::scene::Scene;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

mod cache;

/// The grid over the workspace.
pub struct Grid<const D: usize> {
    /// Cells per axis.
    pub dims: [usize; 3],
    /// Cell size per axis.
    pub cell: Vector<D>,
    /// Lower corner.
    pub origin: Vector<D>,
    /// Clearance lower bound of each cell center (to obstacles and workspace faces).
    pub clearance: Vec<f64>,
}

/// Most samples along one collapsed axis of a grid column.
const MAX_COLUMN_SAMPLES: usize = 256;

/// The points of a cell's column about its centre, their bounding box and the clearance the
/// sampling's spacing costs.
struct Columns<const D: usize> {
    samples: Vec<Vector<D>>,
    lo: Vector<D>,
    hi: Vector<D>,
    slack: f64,
}

impl<const D: usize> Columns<D> {
    /// Every cell's column clearance from the workspace faces and all of `scene`'s obstacles
    /// (before the slack).
    fn every_cell(&self, g: &Grid<D>, scene: &Scene<D>) -> Vec<f64> {
        (0..g.clearance.len())
            .map(|idx| self.clearance(g, scene, idx, f64::INFINITY, &scene.obstacles, true))
            .collect()
    }

    /// Cell `idx`'s column clearance from `obstacles` (and the workspace faces when `faces`),
    /// or `start` where that is smaller.
    fn clearance(
        &self,
        g: &Grid<D>,
        scene: &Scene<D>,
        idx: usize,
        start: f64,
        obstacles: &[crate::scene::Obstacle<D>],
        faces: bool,
    ) -> f64 {
        let c0 = g.center(idx);
        let mut c = start;
        if faces {
            c = c.min(g.faces_clearance(scene, &c0));
        }
        Grid::obstacles_clearance(
            obstacles,
            &c0,
            &self.samples,
            &(c0 + self.lo),
            &(c0 + self.hi),
            &mut c,
        );
        c
    }
}

impl<const D: usize> Grid<D> {
    /// A grid of about `cells` cells per axis over the axes in `free`; every other axis `k` is
    /// collapsed to the span `fixed[k] = (lo, hi)`, and a cell's clearance is then that of the
    /// whole column over the span (sampled, less half the sample spacing, since distance is
    /// 1-Lipschitz). This is how a robot whose base moves only along some axes plans its path.
    pub fn new(scene: &Scene<D>, cells: usize, free: &[usize], fixed: &[(f64, f64)]) -> Self {
        let (mut g, columns) = Self::layout(scene, cells, free, fixed);
        let raw = columns.every_cell(&g, scene);
        g.set_clearance(&raw, columns.slack);
        g
    }

    /// [`Grid::new`], taken from a grid of the same layout made earlier in this process for
    /// the same scene or for one with fewer obstacles (the scene's first ones, as a scene
    /// that gains obstacles has them: a box seen on the way, a regrowth): each cell's clearance
    /// is then the smaller of the earlier one and that to the new obstacles alone, the same
    /// numbers as [`Grid::new`] (a minimum over obstacles, in any order). A regrowth's grid
    /// then costs its new obstacles, not every cell against every obstacle again (2 ms of the
    /// 6 ms of a regrowth in `mra3d_cloud`).
    pub fn cached(scene: &Scene<D>, cells: usize, free: &[usize], fixed: &[(f64, f64)]) -> Self {
        let (mut g, columns) = Self::layout(scene, cells, free, fixed);
        let mut key = cache::Key::of(scene, cells, free, fixed);
        let (known, earlier) = cache::lookup(&mut key);
        let raw: Vec<f64> = match earlier {
            Some(mut raw) => {
                let new = &scene.obstacles[known..];
                if !new.is_empty() {
                    for (idx, c) in raw.iter_mut().enumerate() {
                        *c = columns.clearance(&g, scene, idx, *c, new, false);
                    }
                }
                raw
            }
            None => columns.every_cell(&g, scene),
        };
        if key.is_new() {
            cache::store(key, &raw);
        }
        g.set_clearance(&raw, columns.slack);
        g
    }

    /// The cells of a grid (their clearances still 0) and the columns they are scored over.
    fn layout(
        scene: &Scene<D>,
        cells: usize,
        free: &[usize],
        fixed: &[(f64, f64)],
    ) -> (Self, Columns<D>) {
        let size = scene.upper - scene.lower;
        let cells = cells.max(1);
        // the cell side along the free axes; with none free (a fixed base) the columns' own
        // spans set the sampling, and a degenerate span samples once
        let free_span = free.iter().map(|&k| size[k]).fold(0.0, f64::max);
        let fixed_span = (0..D)
            .filter(|k| !free.contains(k))
            .map(|k| fixed[k].1 - fixed[k].0)
            .fold(0.0, f64::max);
        let h = if free_span > 0.0 {
            free_span
        } else {
            fixed_span
        } / cells as f64;
        let h = if h > 0.0 && h.is_finite() { h } else { 1.0 };
        let mut dims = [1usize; 3];
        for &k in free {
            dims[k] = ((size[k] / h).round() as usize).max(2);
        }
        let mut origin = scene.lower;
        let mut cell = Vector::<D>::from_fn(|k, _| size[k] / dims[k] as f64);
        // collapsed axes: one cell centered at the middle of the span, sampled along it
        let mut samples: Vec<Vector<D>> = vec![Vector::<D>::zeros()];
        let mut slack = 0.0f64;
        for k in 0..D {
            if free.contains(&k) {
                continue;
            }
            let (lo, hi) = fixed[k];
            origin[k] = lo;
            cell[k] = (hi - lo).max(1e-9);
            // at most MAX_COLUMN_SAMPLES along a collapsed axis (a span far longer than the
            // free axes' cells is sampled coarser, with the larger slack that implies)
            let n = ((hi - lo) / h).ceil().clamp(1.0, MAX_COLUMN_SAMPLES as f64) as usize;
            let step = (hi - lo) / n as f64;
            slack = slack.max(0.5 * step);
            let mut next = Vec::new();
            for s in &samples {
                for i in 0..=n {
                    let mut v = *s;
                    v[k] = lo + i as f64 * step - (lo + 0.5 * (hi - lo));
                    next.push(v);
                }
            }
            samples = next;
        }
        let total: usize = dims.iter().product();
        let g = Grid {
            dims,
            cell,
            origin,
            clearance: vec![0.0; total],
        };
        // the samples' bounding box (a column's extent about its centre)
        let (lo, hi) = samples.iter().fold(
            (
                Vector::<D>::repeat(f64::INFINITY),
                Vector::<D>::repeat(f64::NEG_INFINITY),
            ),
            |(lo, hi), o| (lo.inf(o), hi.sup(o)),
        );
        (
            g,
            Columns {
                samples,
                lo,
                hi,
                slack,
            },
        )
    }

    /// Each cell's clearance: its column's, less the sampling's slack.
    fn set_clearance(&mut self, raw: &[f64], slack: f64) {
        for (c, r) in self.clearance.iter_mut().zip(raw) {
            *c = r - slack;
        }
    }

    /// The smallest lower bound on the distance to every obstacle and workspace face over
    /// the column of points `c0 + samples` (whose bounding box is `[lo, hi]`): for each
    /// obstacle, the largest facet violation, never less than the gap to its bounding box.
    /// Obstacles whose bounding box is no nearer the column's box than the clearance found so
    /// far are passed for the whole column at once (the same minimum as asking every point
    /// about every obstacle: 20 obstacles a point had their facets asked in
    /// `mra3d_cloud`, a third of planning there).
    #[cfg(test)]
    fn column_clearance(
        &self,
        scene: &Scene<D>,
        c0: &Vector<D>,
        samples: &[Vector<D>],
        lo: &Vector<D>,
        hi: &Vector<D>,
    ) -> f64 {
        let mut c = self.faces_clearance(scene, c0);
        Self::obstacles_clearance(&scene.obstacles, c0, samples, lo, hi, &mut c);
        c
    }

    /// The distance from `c0` to the workspace faces across the axes the path moves along (a
    /// collapsed axis is the base's fixed coordinate: its distance to the floor is not room
    /// to move in); the samples differ only along collapsed axes, so this is the column's.
    fn faces_clearance(&self, scene: &Scene<D>, c0: &Vector<D>) -> f64 {
        let mut c = f64::INFINITY;
        for k in 0..D {
            if self.dims[k] > 1 {
                c = c.min(c0[k] - scene.lower[k]).min(scene.upper[k] - c0[k]);
            }
        }
        c
    }

    /// Lowers `c` to the column's clearance bound from `obstacles` where that is smaller
    /// (see [`Self::column_clearance`]; an obstacle is passed when it cannot lower `c`, so the
    /// result does not depend on where `c` started from above it).
    fn obstacles_clearance(
        obstacles: &[crate::scene::Obstacle<D>],
        c0: &Vector<D>,
        samples: &[Vector<D>],
        lo: &Vector<D>,
        hi: &Vector<D>,
        c: &mut f64,
    ) {
        for ob in obstacles {
            let mut gap: f64 = 0.0;
            for k in 0..D {
                gap = gap.max(ob.lower[k] - hi[k]).max(lo[k] - ob.upper[k]);
            }
            if gap >= *c {
                continue;
            }
            for o in samples {
                let p = c0 + o;
                // quick bound from the bounding box first
                let mut bb: f64 = 0.0;
                for k in 0..D {
                    bb = bb.max(ob.lower[k] - p[k]).max(p[k] - ob.upper[k]);
                }
                if bb >= *c {
                    continue;
                }
                *c = c.min(ob.polytope.max_violation(&p).max(bb));
            }
        }
    }

    fn coords(&self, idx: usize) -> [usize; 3] {
        [
            idx % self.dims[0],
            (idx / self.dims[0]) % self.dims[1],
            idx / (self.dims[0] * self.dims[1]),
        ]
    }

    /// The center of cell `idx`.
    pub fn center(&self, idx: usize) -> Vector<D> {
        let c = self.coords(idx);
        Vector::<D>::from_fn(|k, _| self.origin[k] + (c[k] as f64 + 0.5) * self.cell[k])
    }

    /// The cell containing `p` (clamped).
    pub fn cell_of(&self, p: &Vector<D>) -> usize {
        let mut c = [0usize; 3];
        for k in 0..D {
            let f = ((p[k] - self.origin[k]) / self.cell[k]).floor();
            c[k] = (f.max(0.0) as usize).min(self.dims[k] - 1);
        }
        c[0] + self.dims[0] * (c[1] + self.dims[1] * c[2])
    }

    /// A* from `from` to `to` through cells with clearance >= `min_clear` plus half the step, so
    /// that every step of the path is itself clear; the path runs from `from` through cell
    /// centers to `to`.
    pub fn path(&self, from: &Vector<D>, to: &Vector<D>, min_clear: f64) -> Option<Vec<Vector<D>>> {
        let s = self.cell_of(from);
        let t = self.cell_of(to);
        let n = self.clearance.len();
        let mut cost = vec![f64::INFINITY; n];
        let mut prev = vec![usize::MAX; n];
        let mut heap = BinaryHeap::new();
        cost[s] = 0.0;
        let goal = self.center(t);
        heap.push(Node {
            f: (self.center(s) - goal).norm(),
            idx: s,
        });
        let hmin = self.cell.min();
        while let Some(Node { idx, .. }) = heap.pop() {
            if idx == t {
                break;
            }
            let here = self.center(idx);
            for ni in self.neighbours(idx) {
                let clear = self.clearance[ni];
                let there = self.center(ni);
                let len = (there - here).norm();
                // both ends with clearance >= len/2 make the whole step free (every
                // point of it is within len/2 of an end), so the path never cuts a
                // corner between touching obstacles
                let need = min_clear + 0.5 * len;
                if ni != t && (clear < need || (idx != s && self.clearance[idx] < need)) {
                    continue;
                }
                let step = len * (1.0 + hmin / clear.max(0.1 * hmin));
                let nc_cost = cost[idx] + step;
                if nc_cost < cost[ni] {
                    cost[ni] = nc_cost;
                    prev[ni] = idx;
                    heap.push(Node {
                        f: nc_cost + (there - goal).norm(),
                        idx: ni,
                    });
                }
            }
        }
        if !cost[t].is_finite() {
            return None;
        }
        let mut cells = vec![t];
        while let Some(&last) = cells.last() {
            if last == s {
                break;
            }
            cells.push(prev[last]);
        }
        cells.reverse();
        let mut pts = vec![*from];
        pts.extend(
            cells
                .iter()
                .skip(1)
                .take(cells.len().saturating_sub(2))
                .map(|&i| self.center(i)),
        );
        pts.push(*to);
        Some(pts)
    }
}

impl<const D: usize> Grid<D> {
    /// The cells adjacent to `idx` (Chebyshev distance 1 along the grid's real axes).
    fn neighbours(&self, idx: usize) -> impl Iterator<Item = usize> + '_ {
        let c = self.coords(idx);
        let span = |k: usize| if self.dims[k] > 1 { -1i64..=1 } else { 0..=0 };
        span(2).flat_map(move |dz| {
            span(1).flat_map(move |dy| {
                span(0).filter_map(move |dx| {
                    if dx == 0 && dy == 0 && dz == 0 {
                        return None;
                    }
                    let nc = [c[0] as i64 + dx, c[1] as i64 + dy, c[2] as i64 + dz];
                    if (0..3).any(|k| nc[k] < 0 || nc[k] >= self.dims[k] as i64) {
                        return None;
                    }
                    Some(
                        nc[0] as usize
                            + self.dims[0] * (nc[1] as usize + self.dims[1] * nc[2] as usize),
                    )
                })
            })
        })
    }

    /// The widest corridor from `from` to `to`: the path maximizing its smallest cell
    /// clearance (a bottleneck Dijkstra). Returns that clearance and the cell centre where it
    /// is reached, or `None` if no path exists even through cells of zero clearance.
    pub fn narrowest_on_widest_path(
        &self,
        from: &Vector<D>,
        to: &Vector<D>,
    ) -> Option<(f64, Vector<D>)> {
        let s = self.cell_of(from);
        let t = self.cell_of(to);
        let n = self.clearance.len();
        let mut best = vec![f64::NEG_INFINITY; n];
        let mut prev = vec![usize::MAX; n];
        let mut heap = BinaryHeap::new();
        best[s] = f64::INFINITY;
        heap.push(Node {
            f: -f64::INFINITY,
            idx: s,
        });
        while let Some(Node { idx, .. }) = heap.pop() {
            if idx == t {
                break;
            }
            for ni in self.neighbours(idx) {
                let w = best[idx].min(self.clearance[ni]);
                if w > best[ni] && self.clearance[ni] > 0.0 {
                    best[ni] = w;
                    prev[ni] = idx;
                    heap.push(Node { f: -w, idx: ni });
                }
            }
        }
        if prev[t] == usize::MAX && s != t {
            return None;
        }
        // the cell where the bottleneck is reached
        let mut at = t;
        let mut worst = (f64::INFINITY, t);
        while at != s && at != usize::MAX {
            if self.clearance[at] < worst.0 {
                worst = (self.clearance[at], at);
            }
            at = prev[at];
        }
        Some((worst.0, self.center(worst.1)))
    }
}

#[derive(PartialEq)]
struct Node {
    f: f64,
    idx: usize,
}
impl Eq for Node {}
impl Ord for Node {
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.total_cmp(&self.f)
    }
}
impl PartialOrd for Node {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fixed base (no driven axis) gave a cell size of 0 and sampled its column without
    /// bound (killed at 24 GB); a tall span over a narrow floor sampled it far too finely.
    #[test]
    fn grids_without_driven_axes_or_with_long_columns_stay_small() {
        let s = Scene::<3>::new(Vector::<3>::zeros(), Vector::<3>::new(1e-3, 1e-3, 100.0)).unwrap();
        let spans = [(0.0, 1e-3), (0.0, 1e-3), (0.0, 100.0)];
        let g = Grid::new(&s, 40, &[], &spans);
        assert_eq!(g.clearance.len(), 1);
        let g = Grid::new(&s, 40, &[0, 1], &spans);
        assert!(g.clearance.len() <= 41 * 41);
        assert!(g.clearance.iter().all(|c| !c.is_nan()));
        let flat = [(0.5e-3, 0.5e-3), (0.5e-3, 0.5e-3), (50.0, 50.0)];
        assert_eq!(Grid::new(&s, 40, &[], &flat).clearance.len(), 1);
    }

    /// A scene that gains boxes (one at a time, then three at once, then one moved: not an
    /// extension) gets from the cache the very grid [`Grid::new`] makes, bit for bit, on a
    /// driven plane with a collapsed height (mra3d's layout) and in 2D.
    #[test]
    fn a_cached_grid_is_the_grid_made_afresh() {
        let mut rng = crate::rng::SplitMix::new(7);
        let (lo, hi) = (Vector::<3>::zeros(), Vector::<3>::new(8.0, 5.0, 3.0));
        let mut s = Scene::<3>::new(lo, hi).unwrap();
        let add = |s: &mut Scene<3>, rng: &mut crate::rng::SplitMix| {
            let c = Vector::<3>::from_fn(|k, _| rng.range(0.5, hi[k] - 0.5));
            let h = Vector::<3>::from_fn(|_, _| rng.range(0.05, 0.4));
            s.add_box(c - h, c + h, "box").unwrap();
        };
        for _ in 0..15 {
            add(&mut s, &mut rng);
        }
        let spans = [(0.0, 8.0), (0.0, 5.0), (0.3, 1.9)];
        let same = |s: &Scene<3>| {
            let fresh = Grid::new(s, 33, &[0, 1], &spans);
            let cached = Grid::cached(s, 33, &[0, 1], &spans);
            assert_eq!(cached.dims, fresh.dims);
            assert_eq!(cached.clearance, fresh.clearance);
        };
        same(&s);
        for _ in 0..3 {
            add(&mut s, &mut rng);
            same(&s);
        }
        for _ in 0..3 {
            add(&mut s, &mut rng);
        }
        same(&s);
        // the last box replaced by another: as many obstacles, not the same ones
        s.obstacles.pop();
        add(&mut s, &mut rng);
        same(&s);
        let mut flat = Scene::<2>::new(Vector::<2>::zeros(), Vector::<2>::new(6.0, 4.0)).unwrap();
        for k in 0..6 {
            let c = Vector::<2>::new(0.8 + 0.8 * k as f64, 2.0);
            flat.add_box(c.add_scalar(-0.2), c.add_scalar(0.2), "box")
                .unwrap();
            let fresh = Grid::new(&flat, 50, &[0, 1], &[(0.0, 6.0), (0.0, 4.0)]);
            let cached = Grid::cached(&flat, 50, &[0, 1], &[(0.0, 6.0), (0.0, 4.0)]);
            assert_eq!(cached.clearance, fresh.clearance);
        }
    }

    /// Random box fields and columns of points: the column's clearance, with whole obstacles
    /// passed on their bounding boxes, is exactly the smallest over every point and obstacle
    /// of the facet violation (never below the box gap) and the free axes' workspace faces.
    #[test]
    fn column_clearance_is_the_smallest_over_every_point_and_obstacle() {
        let mut rng = crate::rng::SplitMix::new(31);
        let (lo, hi) = (Vector::<3>::zeros(), Vector::<3>::new(10.0, 6.0, 4.0));
        for case in 0..20 {
            let mut s = Scene::<3>::new(lo, hi).unwrap();
            for _ in 0..(case * 5) {
                let c = Vector::<3>::from_fn(|k, _| rng.range(0.0, hi[k]));
                let h = Vector::<3>::from_fn(|_, _| rng.range(0.05, 1.0));
                let (a, b) = ((c - h).sup(&lo), (c + h).inf(&hi));
                if (0..3).all(|k| a[k] < b[k]) {
                    s.add_box(a, b, "box").unwrap();
                }
            }
            let spans = [(0.0, 10.0), (0.0, 6.0), (0.2, 1.4)];
            let g = Grid::new(&s, 20, &[0, 1], &spans);
            for _ in 0..200 {
                let c0 = Vector::<3>::new(rng.range(0.0, 10.0), rng.range(0.0, 6.0), 0.8);
                let samples: Vec<Vector<3>> = (0..7)
                    .map(|i| Vector::<3>::new(0.0, 0.0, -0.6 + 0.2 * i as f64))
                    .collect();
                let (slo, shi) = (c0 + samples[0], c0 + samples[6]);
                let got = g.column_clearance(&s, &c0, &samples, &slo, &shi);
                let mut want = (c0[0] - lo[0])
                    .min(hi[0] - c0[0])
                    .min(c0[1] - lo[1])
                    .min(hi[1] - c0[1]);
                for o in &samples {
                    let p = c0 + o;
                    for ob in &s.obstacles {
                        let bb = (0..3)
                            .map(|k| (ob.lower[k] - p[k]).max(p[k] - ob.upper[k]))
                            .fold(0.0f64, f64::max);
                        want = want.min(ob.polytope.max_violation(&p).max(bb));
                    }
                }
                assert_eq!(got, want, "case {case} at {c0:?}");
            }
        }
    }
}
