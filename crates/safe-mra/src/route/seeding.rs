//! Automatic region seeds.
//!
//! **Where.** Along a grid path of the base from start to goal (A* on a clearance grid over the
//! axes the base drives), one seed every `seed_spacing`. Paths with room for the arm come
//! first; when the chain of regions along one breaks, a seed is added halfway across the gap
//! until the two sides connect or the seeds are closer than half a grid cell; then the next,
//! tighter path adds its regions to the same graph. If no path exists on the grid, the grid is
//! refined (twice as many cells per axis, up to `max_grid_cells`). As a last resort, seeds
//! sampled over the free space the arm can occupy are added until a route exists or the region
//! budget is spent.
//!
//! **What.** A seed is not a point but the arm's *body seed* at that base position: the edge
//! points whose position relative to the base no joint can change (found from the model by
//! moving every joint, see [`body_offsets`]). For the paper's MRA that is the mast, the segment
//! from the base to the top of link 1; for a rod, the base alone. IRIS keeps the whole seed
//! inside the region, so every region is grown around the part of the arm that is always there,
//! and its ellipsoid cannot end above the base (the cause of 5 of the 6 ellipsoid failures of
//! the 50-scene suite before this rule: seeds lifted to the arm's centroid height gave
//! ellipsoids whose bottom was up to 0.3 m above the base).
//!
//! **Height cap and lift.** When the base cannot move along an axis (the MRA's fixed height),
//! the intermediate regions are clipped along it to the body seed's span plus `body_cap` of the
//! span (and the link radius) above and below, and the body seeds are raised by `body_lift` of
//! the span: the regions are then centred on the upper mast, where the arm's links join and
//! spend their time, while the cap keeps every ellipsoid low enough to hold the base. Where a
//! capped chain breaks, uncapped regions are added on both sides of the gap (for arms that
//! cannot fold under the cap). The start and goal regions are not capped (they must hold the
//! given poses).
//!
//! Measured with `safe-mra suite --safe-set ellipsoid` (ellipsoids only) on the 50-scene suite
//! and on fresh seeded sets of dense box fields (`--kind fields --seed 1000/2000/3000/4000`):
//! cap 0.2 and lift 0.3 reach 49/50, 24/25, 28/30, 29/30 and 30/30; without the lift 47/50,
//! 22/25, 28/30, 28/30, 29/30; with cap 0.3 and no lift 46/50 and 20/25; without any cap 40/50
//! and 16/25; the seeds of before (single points lifted to the arm's centroid height) 44/50 and
//! 17/25. Every number is reproduced by the command in BENCHMARKS.md.

use super::graph::Graph;
use super::grid::Grid;
use crate::error::{PlanError, Result};
use crate::geometry::Vector;
use crate::kinematics::{Config, Kinematics};
use crate::regions::IrisSettings;
use crate::rng::SplitMix;

/// Offsets from the base of the edge points no joint moves: each edge point's offset is
/// compared over `samples` random joint configurations (within the joint limits); those that
/// never change (to 1e-9 of the reach) are the body seed. Always contains the base's own zero
/// offset first.
pub fn body_offsets<const D: usize>(robot: &impl Kinematics<D>, q: &Config<D>) -> Vec<Vector<D>> {
    body_seed(robot, q).0
}

/// [`body_offsets`] with each offset's own body radius beyond the regions' margin
/// ([`Kinematics::point_radius`] of its edge point; the base's first).
pub fn body_seed<const D: usize>(
    robot: &impl Kinematics<D>,
    q: &Config<D>,
) -> (Vec<Vector<D>>, Vec<f64>) {
    let mut reference = vec![Vector::<D>::zeros(); robot.edge_points()];
    robot.positions(q, &mut reference);
    let tol = 1e-9 * robot.reach().max(1.0);
    let mut out = vec![Vector::<D>::zeros()];
    let mut radii = vec![robot.point_radius(0)];
    for i in super::rigid_fit::rigid_edge_points(robot, q) {
        let off = reference[i] - q.base;
        if off.norm() > tol {
            out.push(off);
            radii.push(robot.point_radius(i));
        }
    }
    (out, radii)
}

/// The automatic seeding of one plan.
pub(crate) struct Seeder<'g, 'a, const D: usize, R: Kinematics<D>> {
    pub graph: &'g mut Graph<'a, D, R>,
    /// IRIS settings of intermediate regions (with the height cap).
    pub iris: IrisSettings,
    /// Without the height cap, when there is one (tried where the capped chain breaks).
    pub uncapped: Option<IrisSettings>,
    /// How far automatic body seeds are raised above the base (along undriven axes).
    pub lift: Vector<D>,
    pub body: Vec<Vector<D>>,
    /// Each body offset's own radius beyond the regions' margin.
    pub body_radii: Vec<f64>,
    pub driven: Vec<usize>,
    pub max_regions: usize,
}

impl<const D: usize, R: Kinematics<D>> Seeder<'_, '_, D, R> {
    /// The body seed at base position `b`, shortened to its free part (the base alone if even
    /// that is not free: then `None`).
    fn seed_at(&self, b: &Vector<D>) -> Option<Vec<Vector<D>>> {
        let scene = self.graph.scene;
        let m = self.graph.settings.iris.margin;
        // raised along the axes the base cannot drive (see the module docs)
        let b = &(b + self.lift);
        // each body its own radius: the base's, then the wider of the segment's two ends
        let r0 = m + self.body_radii[0];
        scene.point_clearance(b, r0).ok()?;
        let mut seed = vec![*b];
        for (off, ri) in self.body[1..].iter().zip(&self.body_radii[1..]) {
            let r = r0.max(m + ri);
            // the longest free prefix of the segment, in eighths
            let mut best = None;
            for k in (1..=8).rev() {
                let p = b + off * (k as f64 / 8.0);
                if scene.segment_is_free(b, &p, r) {
                    best = Some(p);
                    break;
                }
            }
            match best {
                Some(p) => seed.push(p),
                None => break,
            }
        }
        Some(seed)
    }

    /// Inflates the region of the body seed at `b`, reusing a region that already covers it.
    fn region_at(&mut self, b: &Vector<D>) -> Option<usize> {
        let iris = self.iris;
        self.region_with(b, &iris, true)
    }

    /// [`region_at`](Self::region_at) with other IRIS settings.
    fn region_with(&mut self, b: &Vector<D>, iris: &IrisSettings, reuse: bool) -> Option<usize> {
        let seed = self.seed_at(b)?;
        // a region that already holds the whole body seed deep inside is reused
        if let Some(r) = (2..self.graph.regions.len())
            .find(|&r| reuse && seed.iter().all(|p| self.graph.covers(r, p)))
        {
            return Some(r);
        }
        if self.graph.regions.len() >= self.max_regions {
            return None;
        }
        let g = &mut *self.graph;
        g.inflator
            .inflate(g.scene, &seed, iris)
            .ok()
            .map(|r| g.add_region(r))
    }

    /// The whole automatic stage: grid paths, then sampling. Returns the route.
    pub fn run(&mut self, from: &Vector<D>, to: &Vector<D>) -> Result<Vec<usize>> {
        let g = &*self.graph;
        let s = g.settings;
        let reach = g.robot.reach();
        let min_clear = s.iris.margin;
        // axes the base cannot drive: the grid clears the body seed's whole span
        let mut fixed = vec![(0.0, 0.0); D];
        for k in 0..D {
            if !self.driven.contains(&k) {
                let (lo, hi) = self
                    .body
                    .iter()
                    .fold((0.0f64, 0.0f64), |(a, b), o| (a.min(o[k]), b.max(o[k])));
                fixed[k] = (from[k] + lo, from[k] + hi);
            }
        }
        let mut cells = if s.grid_cells > 0 {
            s.grid_cells
        } else if self.driven.len() <= 2 {
            120
        } else {
            40
        };
        let mut last_err = None;
        let mut any_path = false;
        let mut grid = Grid::cached(g.scene, cells, &self.driven, &fixed);
        loop {
            let hcell = self
                .driven
                .iter()
                .map(|&k| grid.cell[k])
                .fold(0.0, f64::max);
            let spacing = s.seed_spacing.unwrap_or((0.5 * reach).max(2.0 * hcell));
            // the least demanding path first: a path that needs more clearance only uses cells
            // and steps this one may use, so if none exists here, none of the others does
            // either and the grid is refined at once (without this, a goal walled off from the
            // start cost four searches of the start's whole component at every refinement)
            let loosest = s
                .path_clearances
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            let loosest_path = grid.path(from, to, min_clear + loosest * reach + 1e-9);
            // paths with room for the arm first; tighter ones add to the same graph. None at
            // all without the least demanding path
            let clearances: &[f64] = if loosest_path.is_some() {
                &s.path_clearances
            } else {
                &[]
            };
            for &frac in clearances {
                let found = if frac == loosest {
                    loosest_path.clone()
                } else {
                    grid.path(from, to, min_clear + frac * reach + 1e-9)
                };
                let Some(mut path) = found else {
                    continue;
                };
                // cell centres sit mid-span on the collapsed axes: put the base back at its height
                for p in path.iter_mut() {
                    for k in 0..D {
                        if !self.driven.contains(&k) {
                            p[k] = from[k];
                        }
                    }
                }
                any_path = true;
                match self.follow(&path, spacing, hcell, &grid) {
                    Ok(route) => return Ok(route),
                    Err(e) => last_err = Some(e),
                }
                if self.graph.regions.len() >= self.max_regions {
                    break;
                }
            }
            let total: usize = grid.dims.iter().product();
            let finer = 2 * total * (1usize << self.driven.len()) / 2;
            if any_path || s.grid_cells > 0 || finer > s.max_grid_cells {
                break;
            }
            cells *= 2;
            grid = Grid::cached(self.graph.scene, cells, &self.driven, &fixed);
        }
        if !any_path {
            return Err(PlanError::Unreachable {
                from: from.as_slice().to_vec(),
                to: to.as_slice().to_vec(),
                cells,
                narrowest: grid
                    .narrowest_on_widest_path(from, to)
                    .map(|(c, at)| (c.max(0.0), at.as_slice().to_vec())),
                needed: min_clear,
            }
            .into());
        }
        if let Some(route) = self.sample(from, to)? {
            return Ok(route);
        }
        Err(last_err.expect("a path was tried"))
    }

    /// Seeds every `spacing` of arc length along `path`, refined where the chain breaks; the
    /// route once one exists.
    fn follow(
        &mut self,
        path: &[Vector<D>],
        spacing: f64,
        hcell: f64,
        grid: &Grid<D>,
    ) -> Result<Vec<usize>> {
        let mut bases = vec![path[0]];
        let mut acc = 0.0;
        for w in path.windows(2) {
            acc += (w[1] - w[0]).norm();
            if acc >= spacing {
                bases.push(w[1]);
                acc = 0.0;
            }
        }
        let end = *path.last().expect("a path has two ends");
        if (bases.last().expect("not empty") - end).norm() > 1e-9 {
            bases.push(end);
        }
        // the ordered chain: each base position with its region
        let mut chain: Vec<(Vector<D>, Option<usize>)> = Vec::with_capacity(bases.len());
        for b in bases {
            let idx = self.region_at(&b);
            chain.push((b, idx));
            if let Some(route) = self.graph.found() {
                return Ok(route);
            }
        }
        let mut widened: Vec<usize> = Vec::new();
        loop {
            if let Some(route) = self.graph.found() {
                return Ok(route);
            }
            let reach = self.graph.reachable();
            // the first place along the chain where reachability is lost
            let mut gap = None;
            for k in 0..chain.len() {
                let here = chain[k].1.is_some_and(|i| reach[i]);
                if k == 0 && !here {
                    gap = Some(0);
                    break;
                }
                if here {
                    let next_reached = chain[k + 1..].iter().any(|c| c.1.is_some_and(|i| reach[i]));
                    if !next_reached && k + 1 < chain.len() {
                        gap = Some(k + 1);
                        break;
                    }
                }
            }
            let k = gap.unwrap_or(chain.len() - 1);
            let (p, q) = if k == 0 {
                (path[0], chain[0].0)
            } else {
                (chain[k - 1].0, chain[k].0)
            };
            let budget = self.graph.regions.len() >= self.max_regions;
            if (q - p).norm() < 0.5 * hcell
                && !budget
                && !widened.contains(&k)
                && self.uncapped.is_some()
            {
                // the capped regions at this gap cannot share a pose: add uncapped ones on both
                // sides, whose taller ellipsoids hold an arm that cannot fold under the cap
                widened.push(k);
                let wide = self.uncapped.expect("checked");
                let before = self.graph.regions.len();
                self.region_with(&p, &wide, false);
                self.region_with(&q, &wide, false);
                if self.graph.regions.len() > before {
                    continue;
                }
            }
            if (q - p).norm() < 0.5 * hcell || budget {
                let mid = (p + q) * 0.5;
                let clearance = grid.clearance.get(grid.cell_of(&mid)).copied();
                return Err(PlanError::Gap {
                    from: p.as_slice().to_vec(),
                    to: q.as_slice().to_vec(),
                    margin: self.graph.settings.transition.margin,
                    regions: self.graph.regions.len(),
                    max_regions: self.max_regions,
                    clearance,
                }
                .into());
            }
            let mid = (p + q) * 0.5;
            let idx = self.region_at(&mid);
            chain.insert(k, (mid, idx));
        }
    }

    /// The last resort: body seeds at sampled free base positions (seeded, reproducible), until
    /// a route exists or the budget is spent.
    fn sample(&mut self, from: &Vector<D>, to: &Vector<D>) -> Result<Option<Vec<usize>>> {
        let g = &*self.graph;
        let mut rng = SplitMix::new(g.settings.sample_seed);
        let (mut lo, mut hi) = (g.scene.lower, g.scene.upper);
        for k in 0..D {
            if !self.driven.contains(&k) {
                lo[k] = from[k].min(to[k]);
                hi[k] = from[k].max(to[k]);
            }
        }
        let tries = g.settings.sample_tries_per_region * self.max_regions;
        for _ in 0..tries {
            if self.graph.regions.len() >= self.max_regions {
                break;
            }
            let b = Vector::<D>::from_fn(|k, _| rng.range(lo[k], hi[k].max(lo[k])));
            let before = self.graph.regions.len();
            if self.region_at(&b).is_some()
                && self.graph.regions.len() > before
                && let Some(route) = self.graph.found()
            {
                return Ok(Some(route));
            }
        }
        Ok(None)
    }
}
