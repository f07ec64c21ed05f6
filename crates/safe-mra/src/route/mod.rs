//! The ellipsoid graph and the route through it (paper Sec. III-A, Remark 2).
//!
//! Nodes are regions. Two regions are joined when a transition state exists in the intersection
//! of their ellipsoids: a whole-arm configuration with every edge point inside both with a margin
//! (found by [`transition`](crate::transition)); the configuration found is kept as the edge's
//! witness. The route is the shortest path (by distance between ellipsoid centers, a proxy for
//! base travel) from the region built around the start configuration to the one built around the
//! goal configuration; its transition states are then solved in order by eq. 8, each closest to
//! the previous one, and the goal configuration closes the list.
//!
//! Seeds are explicit, or automatic: along an A* grid path of the base from start to goal (lifted
//! to the arm's centroid height), one every `seed_spacing`; while no route exists, a seed is added
//! halfway between the last seed whose region the start reaches and the next one, until a route
//! exists or the two seeds are closer than a grid cell. Paths with more clearance are tried first
//! and tighter ones add to the same graph; as a last resort, seeds sampled over the free space
//! the arm can occupy are added until a route exists or `max_regions` is spent. The error then
//! names the gap that could not be bridged.

mod arm_region;
mod grid;

pub use arm_region::arm_region;
pub use grid::Grid;

use crate::error::{Error, Result};
use crate::geometry::{Ellipsoid, SafeSet, Vector};
use crate::kinematics::{Config, Kinematics};
use crate::regions::{Inflator, IrisSettings, Region};
use crate::scene::Scene;
use crate::transition::{TransitionSettings, TransitionSolver};

/// Settings of route planning.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RouteSettings {
    /// Region inflation.
    pub iris: IrisSettings,
    /// Transition states.
    pub transition: TransitionSettings,
    /// Regions at most (automatic seeding).
    pub max_regions: usize,
    /// Distance between automatic seeds along the path; `None`: half the arm's length, at least
    /// two grid cells.
    pub seed_spacing: Option<f64>,
    /// Grid cells along the longest workspace axis for the seed path.
    pub grid_cells: usize,
    /// Which safe sets the CBF keeps the edge points in.
    pub safe_set: SafeSetKind,
}

/// The safe sets of the CBF (`[regions] safe_set` in scenario files: `"auto"`, `"ellipsoid"`,
/// `"polytope"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SafeSetKind {
    /// The paper's ellipsoids `H = 1 - (x-c)^T B (x-c)` (the MVIE of each region).
    Ellipsoid,
    /// The regions' polytopes, one linear barrier per face (`H_f = b_f - a_f x`, metres): larger
    /// sets that overlap more, at the price of more constraints per step.
    Polytope,
    /// Ellipsoids; if no route exists with them, polytopes.
    Auto,
}

impl Default for RouteSettings {
    fn default() -> Self {
        RouteSettings {
            iris: IrisSettings::default(),
            transition: TransitionSettings::default(),
            max_regions: 120,
            seed_spacing: None,
            grid_cells: 0,
            safe_set: SafeSetKind::Auto,
        }
    }
}

/// Regions, the route through them and its transition states.
#[derive(Clone, Debug)]
pub struct Plan<const D: usize> {
    /// Every region built (index 0 holds the start, index 1 the goal).
    pub regions: Vec<Region<D>>,
    /// Edges of the ellipsoid graph.
    pub edges: Vec<(usize, usize)>,
    /// Region indices from start to goal.
    pub route: Vec<usize>,
    /// Transition states between consecutive route regions, then the goal.
    pub waypoints: Vec<Config<D>>,
    /// The safe sets the route was planned for (never `Auto`).
    pub safe_set: SafeSetKind,
}

struct Builder<'a, const D: usize, R: Kinematics<D>> {
    kind: SafeSetKind,
    scene: &'a Scene<D>,
    robot: &'a R,
    start: &'a Config<D>,
    goal: &'a Config<D>,
    settings: RouteSettings,
    inflator: Inflator<D>,
    solver: TransitionSolver<D>,
    regions: Vec<Region<D>>,
    adj: Vec<Vec<(usize, f64)>>,
    witness: std::collections::HashMap<(usize, usize), Config<D>>,
}

fn centroid<const D: usize>(robot: &impl Kinematics<D>, q: &Config<D>) -> Vector<D> {
    let mut pts = vec![Vector::<D>::zeros(); robot.edge_points()];
    robot.positions(q, &mut pts);
    pts.iter().fold(Vector::<D>::zeros(), |a, p| a + p) / pts.len() as f64
}

impl<const D: usize, R: Kinematics<D>> Builder<'_, D, R> {
    fn add_region(&mut self, r: Region<D>) -> usize {
        let idx = self.regions.len();
        self.regions.push(r);
        self.adj.push(Vec::new());
        for j in 0..idx {
            if let Some(w) = self.connect(j, idx) {
                let d = (self.regions[j].ellipsoid.center() - self.regions[idx].ellipsoid.center())
                    .norm();
                self.adj[j].push((idx, d));
                self.adj[idx].push((j, d));
                self.witness.insert((j, idx), w.clone());
                self.witness.insert((idx, j), w);
            }
        }
        idx
    }

    /// A transition state between regions `i` and `j`, if one is found.
    fn connect(&mut self, i: usize, j: usize) -> Option<Config<D>> {
        let (ei, ej) = (&self.regions[i].ellipsoid, &self.regions[j].ellipsoid);
        let p = match self.kind {
            SafeSetKind::Polytope => {
                let mid = (ei.center() + ej.center()) * 0.5;
                let (p, depth) = deepest_polytope_point(
                    &self.regions[i].polytope,
                    &self.regions[j].polytope,
                    &mid,
                )?;
                if depth <= self.settings.transition.margin {
                    return None;
                }
                p
            }
            _ => {
                let (lo_i, hi_i) = ei.bounding_box();
                let (lo_j, hi_j) = ej.bounding_box();
                if (0..D).any(|k| lo_i[k] > hi_j[k] || lo_j[k] > hi_i[k]) {
                    return None;
                }
                deepest_point(ei, ej)?
            }
        };
        let axes = self.robot.base_axes().to_vec();
        // shapes to try: the start and goal poses, then the witnesses of edges already found at
        // either region (poses known to fit one of the two sets)
        let mut templates: Vec<Config<D>> = vec![self.start.clone(), self.goal.clone()];
        for &r in &[i, j] {
            for &(o, _) in self.adj[r].iter().take(4) {
                if let Some(w) = self.witness.get(&(r, o)) {
                    templates.push(w.clone());
                }
            }
        }
        // and a few seeded random poses, so phase 1 is not stuck with one basin
        let mut rng = crate::rng::SplitMix::new((i * 7919 + j) as u64);
        for _ in 0..4 {
            let mut t = self.start.clone();
            for a in t.joints.iter_mut() {
                *a = rng.range(-std::f64::consts::PI, std::f64::consts::PI);
            }
            templates.push(t);
        }
        for template in &templates {
            let mut guess = template.clone();
            let c = centroid(self.robot, template);
            for &ax in &axes {
                guess.base[ax] += p[ax] - c[ax];
            }
            if let Some(q) = self.transition(i, j, &guess, &guess) {
                return Some(q);
            }
        }
        None
    }

    /// A transition state between regions `i` and `j` in the safe sets in force.
    fn transition(
        &mut self,
        i: usize,
        j: usize,
        reference: &Config<D>,
        init: &Config<D>,
    ) -> Option<Config<D>> {
        let t = self.settings.transition;
        match self.kind {
            SafeSetKind::Polytope => {
                let sets = [&self.regions[i].polytope, &self.regions[j].polytope];
                self.solver
                    .solve(self.robot, &sets, reference, init, &t)
                    .ok()
            }
            _ => {
                let sets = [&self.regions[i].ellipsoid, &self.regions[j].ellipsoid];
                self.solver
                    .solve(self.robot, &sets, reference, init, &t)
                    .ok()
            }
        }
    }

    /// Dijkstra from region 0 to region 1.
    fn shortest(&self) -> Option<Vec<usize>> {
        let n = self.regions.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut prev = vec![usize::MAX; n];
        let mut done = vec![false; n];
        dist[0] = 0.0;
        for _ in 0..n {
            let u = (0..n)
                .filter(|&i| !done[i])
                .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))?;
            if !dist[u].is_finite() {
                return None;
            }
            if u == 1 {
                break;
            }
            done[u] = true;
            for &(v, w) in &self.adj[u] {
                if dist[u] + w < dist[v] {
                    dist[v] = dist[u] + w;
                    prev[v] = u;
                }
            }
        }
        if !dist[1].is_finite() {
            return None;
        }
        let mut route = vec![1];
        while *route.last().unwrap() != 0 {
            route.push(prev[*route.last().unwrap()]);
        }
        route.reverse();
        Some(route)
    }

    fn reachable(&self) -> Vec<bool> {
        let mut seen = vec![false; self.regions.len()];
        let mut stack = vec![0];
        seen[0] = true;
        while let Some(u) = stack.pop() {
            for &(v, _) in &self.adj[u] {
                if !seen[v] {
                    seen[v] = true;
                    stack.push(v);
                }
            }
        }
        seen
    }

    fn waypoints(&mut self, route: &[usize]) -> Result<Vec<Config<D>>> {
        let mut out = Vec::with_capacity(route.len());
        let mut prev = self.start.clone();
        for k in 0..route.len().saturating_sub(1) {
            let (a, b) = (route[k], route[k + 1]);
            let w = match self.transition(a, b, &prev.clone(), &prev.clone()) {
                Some(w) => w,
                None => {
                    let init = self.witness[&(a, b)].clone();
                    self.transition(a, b, &prev.clone(), &init).ok_or_else(|| {
                        Error::planning(
                            "transition",
                            format!("no transition state between regions {a} and {b}"),
                        )
                    })?
                }
            };
            out.push(w.clone());
            prev = w;
        }
        out.push(self.goal.clone());
        Ok(out)
    }
}

/// The point of `pi ∩ pj` farthest inside both (the largest `t` with `a x + t <= b` for every
/// face, a Chebyshev centre, regularized towards `near`), and that depth; `None` if they do not
/// overlap.
pub fn deepest_polytope_point<const D: usize>(
    pi: &crate::geometry::Polytope<D>,
    pj: &crate::geometry::Polytope<D>,
    near: &Vector<D>,
) -> Option<(Vector<D>, f64)> {
    use mra_qp::{Problem, QpWorkspace, Status};
    let mut a = Vec::with_capacity((pi.len() + pj.len()) * (D + 1));
    let mut b = Vec::with_capacity(pi.len() + pj.len());
    for p in [pi, pj] {
        for (n, off) in p.normals.iter().zip(&p.offsets) {
            // off - n.(near + y) - t >= 0
            a.extend(n.iter().map(|v| -v));
            a.push(-1.0);
            b.push(n.dot(near) - off);
        }
    }
    let mut target = [0.0; 4];
    target[D] = 1e3;
    let mut w = [1e-6; 4];
    w[D] = 1.0;
    let mut x = [0.0; 4];
    let mut qp = QpWorkspace::new(D + 1, b.len());
    let st = qp
        .solve(
            &Problem::new(&target[..D + 1], &a, &b).with_weights(&w[..D + 1]),
            &mut x[..D + 1],
        )
        .ok()?;
    if st != Status::Optimal {
        return None;
    }
    let p = near + Vector::<D>::from_column_slice(&x[..D]);
    let depth = pi.min_barrier(&p).min(pj.min_barrier(&p));
    (depth > 0.0).then_some((p, depth))
}

/// The point of `ei ∩ ej` deepest in both, `argmax min(H_i, H_j)`, or `None` when they do not
/// intersect. By duality the maximizer lies on the curve `p(l) = argmax l H_i + (1-l) H_j =
/// (l B_i + (1-l) B_j)^{-1} (l B_i c_i + (1-l) B_j c_j)`, along which `H_i` grows and `H_j`
/// shrinks with `l`; bisection finds `H_i = H_j` (or an end of the curve).
pub fn deepest_point<const D: usize>(ei: &Ellipsoid<D>, ej: &Ellipsoid<D>) -> Option<Vector<D>> {
    let at = |l: f64| -> Option<Vector<D>> {
        let m = ei.matrix() * l + ej.matrix() * (1.0 - l);
        let rhs = ei.matrix() * ei.center() * l + ej.matrix() * ej.center() * (1.0 - l);
        m.try_inverse().map(|mi| mi * rhs)
    };
    let gap = |p: &Vector<D>| ei.barrier(p) - ej.barrier(p);
    let (mut a, mut b) = (0.0, 1.0);
    let p = if gap(&at(0.0)?) >= 0.0 {
        at(0.0)?
    } else if gap(&at(1.0)?) <= 0.0 {
        at(1.0)?
    } else {
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if gap(&at(m)?) < 0.0 { a = m } else { b = m }
        }
        at(0.5 * (a + b))?
    };
    (ei.barrier(&p).min(ej.barrier(&p)) > 0.0).then_some(p)
}

/// Builds regions, the graph, the route and its transition states for moving `robot` from
/// `start` to `goal` in `scene`. `seeds`: explicit region seeds (each one point or several), or
/// `None` for automatic seeding.
pub fn plan<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    start: &Config<D>,
    goal: &Config<D>,
    seeds: Option<&[Vec<Vector<D>>]>,
    settings: &RouteSettings,
) -> Result<Plan<D>> {
    let with = |kind| plan_with(scene, robot, start, goal, seeds, settings, kind);
    match settings.safe_set {
        SafeSetKind::Auto => match with(SafeSetKind::Ellipsoid) {
            Err(Error::Planning { message, .. }) => {
                with(SafeSetKind::Polytope).map_err(|e| match e {
                    Error::Planning { stage, message: m2 } => Error::planning(
                        stage,
                        format!(
                            "with ellipsoid safe sets: {message}; with polytope safe sets: {m2}"
                        ),
                    ),
                    other => other,
                })
            }
            done => done,
        },
        kind => with(kind),
    }
}

fn plan_with<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    start: &Config<D>,
    goal: &Config<D>,
    seeds: Option<&[Vec<Vector<D>>]>,
    settings: &RouteSettings,
    kind: SafeSetKind,
) -> Result<Plan<D>> {
    let mut b = Builder {
        kind,
        scene,
        robot,
        start,
        goal,
        settings: *settings,
        inflator: Inflator::new(),
        solver: TransitionSolver::new(robot),
        regions: Vec::new(),
        adj: Vec::new(),
        witness: Default::default(),
    };
    let margin = settings.transition.margin;
    let mut iris: IrisSettings = settings.iris;
    // clip the axes the base cannot drive to 1.2 times the arm's reach around the base
    let reach: f64 = robot.reach();
    if iris.bounds.is_none() && robot.base_axes().len() < D {
        let (mut lo, mut hi) = ([f64::NEG_INFINITY; 3], [f64::INFINITY; 3]);
        for k in 0..D {
            if !robot.base_axes().contains(&k) {
                lo[k] = start.base[k].min(goal.base[k]) - 1.2 * reach;
                hi[k] = start.base[k].max(goal.base[k]) + 1.2 * reach;
            }
        }
        iris.bounds = Some((lo, hi));
    }
    let polytopes = kind == SafeSetKind::Polytope;
    let r0 = arm_region(
        &mut b.inflator,
        scene,
        robot,
        start,
        &iris,
        (!polytopes).then_some(margin),
        "start",
    )?;
    b.add_region(r0);
    let r1 = arm_region(
        &mut b.inflator,
        scene,
        robot,
        goal,
        &iris,
        (!polytopes).then_some(margin),
        "goal",
    )?;
    b.add_region(r1);
    if let Some(seeds) = seeds {
        for (i, s) in seeds.iter().enumerate() {
            let r = b.inflator.inflate(scene, s, &iris).map_err(|e| match e {
                Error::Planning { message, .. } => {
                    Error::planning("regions", format!("regions.seeds[{i}]: {message}"))
                }
                other => other,
            })?;
            b.add_region(r);
        }
        let route = b.shortest().ok_or_else(|| {
            let reach = b.reachable();
            let n = reach.iter().filter(|r| **r).count();
            Error::planning(
                "route",
                format!(
                    "no route from the start region to the goal region: the start reaches {n} of {} regions; \
                     add seeds where consecutive regions cannot both hold the arm, or omit `seeds` for automatic seeding",
                    b.regions.len()
                ),
            )
        })?;
        let waypoints = b.waypoints(&route)?;
        return Ok(finish(b, route, waypoints));
    }
    // automatic seeds along a grid path of the arm's centroid
    // The seed path is planned for the base (the one edge point whose motion is fixed: it moves
    // along the driven axes only), in the slice through the base's fixed coordinates; seeds are
    // then lifted to the height of the start pose's centroid (or as high towards it as is free).
    let driven = robot.base_axes().to_vec();
    let from = centroid(robot, start);
    let mut to = centroid(robot, goal);
    let mut fixed = vec![(0.0, 0.0); D];
    for k in 0..D {
        if !driven.contains(&k) {
            fixed[k] = (start.base[k], start.base[k]);
            to[k] = from[k];
        }
    }
    let cells = if settings.grid_cells > 0 {
        settings.grid_cells
    } else if driven.len() <= 2 {
        120
    } else {
        40
    };
    let grid = Grid::new(scene, cells, &driven, &fixed);
    let min_clear = settings.iris.margin;
    let hcell = driven.iter().map(|&k| grid.cell[k]).fold(0.0, f64::max);
    let spacing = settings
        .seed_spacing
        .unwrap_or((0.5 * reach).max(2.0 * hcell));
    // Paths with room for the arm first; when the chain along one cannot be completed, the next
    // (tighter) path adds its regions to the same graph.
    let mut last_err = None;
    let mut any_path = false;
    for clearance in [0.5 * reach, 0.3 * reach, 0.15 * reach, 0.0] {
        let Some(path) = grid.path(&from, &to, min_clear + clearance + 1e-9) else {
            continue;
        };
        any_path = true;
        let path = lift(scene, &driven, start, &from, min_clear, path);
        match follow_path(&mut b, &path, spacing, hcell, &from, &iris, settings) {
            Ok(route) => {
                let waypoints = b.waypoints(&route)?;
                return Ok(finish(b, route, waypoints));
            }
            Err(e) => last_err = Some(e),
        }
        if b.regions.len() >= settings.max_regions {
            break;
        }
    }
    if !any_path {
        return Err(Error::planning(
            "route",
            format!(
                "the goal is unreachable: no collision-free path from {:?} to {:?} exists on a {}-cell grid",
                from.as_slice(),
                to.as_slice(),
                cells
            ),
        ));
    }
    // Last resort: seeds sampled over the free space the arm can occupy (seeded, so runs are
    // reproducible), until a route exists or the region budget is spent.
    let mut rng = crate::rng::SplitMix::new(0x005e_ed0f_5eed);
    let (mut lo, mut hi) = (scene.lower, scene.upper);
    for k in 0..D {
        if !driven.contains(&k) {
            lo[k] = lo[k].max(start.base[k].min(goal.base[k]));
            hi[k] = hi[k].min(start.base[k].max(goal.base[k]) + reach);
        }
    }
    let mut tries = 0;
    while b.regions.len() < settings.max_regions && tries < 20 * settings.max_regions {
        tries += 1;
        let s = Vector::<D>::from_fn(|k, _| rng.range(lo[k], hi[k]));
        if scene.point_clearance(&s, min_clear).is_err()
            || (0..b.regions.len()).any(|r| b.regions[r].ellipsoid.barrier(&s) >= 0.3)
        {
            continue;
        }
        if let Ok(r) = b.inflator.inflate(scene, &[s], &iris) {
            b.add_region(r);
            if let Some(route) = b.shortest() {
                let waypoints = b.waypoints(&route)?;
                return Ok(finish(b, route, waypoints));
            }
        }
    }
    Err(last_err.expect("a path was tried"))
}

/// Lifts path points from the base's slice towards the start pose's centroid height, as high
/// as stays free.
fn lift<const D: usize>(
    scene: &Scene<D>,
    driven: &[usize],
    start: &Config<D>,
    from: &Vector<D>,
    min_clear: f64,
    mut path: Vec<Vector<D>>,
) -> Vec<Vector<D>> {
    for p in path.iter_mut() {
        let base_pt = *p;
        for frac in [1.0, 0.75, 0.5, 0.25, 0.0] {
            let mut q = base_pt;
            for k in 0..D {
                if !driven.contains(&k) {
                    q[k] = start.base[k] + frac * (from[k] - start.base[k]);
                }
            }
            if scene.point_clearance(&q, min_clear).is_ok() || frac == 0.0 {
                *p = q;
                break;
            }
        }
    }
    path
}

/// Seeds along `path`, refined where the chain breaks; the route once one exists.
fn follow_path<const D: usize, R: Kinematics<D>>(
    b: &mut Builder<'_, D, R>,
    path: &[Vector<D>],
    spacing: f64,
    hcell: f64,
    from: &Vector<D>,
    iris: &IrisSettings,
    settings: &RouteSettings,
) -> Result<Vec<usize>> {
    let scene = b.scene;
    let margin = settings.transition.margin;
    let from = *from;
    // seeds every `spacing` of arc length
    let mut seeds_pts = vec![path[0]];
    let mut acc = 0.0;
    for w in path.windows(2) {
        acc += (w[1] - w[0]).norm();
        if acc >= spacing {
            seeds_pts.push(w[1]);
            acc = 0.0;
        }
    }
    if (seeds_pts.last().unwrap() - path.last().unwrap()).norm() > 1e-9 {
        seeds_pts.push(*path.last().unwrap());
    }
    // ordered chain: region 0, seeds..., region 1 (each seed with its region index)
    let mut chain: Vec<(Vector<D>, Option<usize>)> = Vec::new();
    for s in seeds_pts {
        // a seed deep inside an existing region adds nothing: reuse that region
        let covered = (2..b.regions.len()).find(|&r| b.regions[r].ellipsoid.barrier(&s) >= 0.3);
        let idx = match covered {
            Some(r) => Some(r),
            None => b
                .inflator
                .inflate(scene, &[s], iris)
                .ok()
                .map(|r| b.add_region(r)),
        };
        chain.push((s, idx));
        if let Some(route) = b.shortest() {
            return Ok(route);
        }
    }
    loop {
        if let Some(route) = b.shortest() {
            return Ok(route);
        }
        let reach = b.reachable();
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
            (from, chain[0].0)
        } else {
            (chain[k - 1].0, chain[k].0)
        };
        if (q - p).norm() < 0.5 * hcell || b.regions.len() >= settings.max_regions {
            return Err(Error::planning(
                "route",
                format!(
                    "no route: the arm cannot pass between {:?} and {:?} (consecutive regions there cannot both hold \
                     the whole arm with margin {margin}; {} regions built)",
                    p.as_slice(),
                    q.as_slice(),
                    b.regions.len()
                ),
            ));
        }
        let mid = (p + q) * 0.5;
        let idx = b
            .inflator
            .inflate(scene, &[mid], iris)
            .ok()
            .map(|r| b.add_region(r));
        chain.insert(k, (mid, idx));
    }
}

fn finish<const D: usize, R: Kinematics<D>>(
    b: Builder<'_, D, R>,
    route: Vec<usize>,
    waypoints: Vec<Config<D>>,
) -> Plan<D> {
    let mut edges = Vec::new();
    for (i, list) in b.adj.iter().enumerate() {
        for &(j, _) in list {
            if i < j {
                edges.push((i, j));
            }
        }
    }
    Plan {
        safe_set: b.kind,
        regions: b.regions,
        edges,
        route,
        waypoints,
    }
}
