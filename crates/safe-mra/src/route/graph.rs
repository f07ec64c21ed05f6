//! The ellipsoid graph: regions as nodes, an edge wherever a transition state (a whole-arm
//! configuration inside both safe sets with a margin) exists, kept as the edge's witness, and
//! the shortest route by distance between ellipsoid centres (a proxy for base travel).
//!
//! **Edges are checked lazily** (as lazy PRM does with its collision checks): a region added
//! only finds which regions its safe set overlaps with room to spare (a deepest point, cheap),
//! and the transition state of such a candidate edge, an SQP solve that was 91 % of planning
//! in 3D, is sought only when a route search needs the edge: [`Graph::found`] takes the
//! shortest route over the edges not known to fail, solves the unknown ones along it (failed
//! ones drop out and it searches again), and [`Graph::reachable`] solves only the edges that
//! reach a region not reached yet. Both give what the eager graph gave (the shortest route
//! over edges with a transition state; the regions those edges reach), with fewer solves.

use super::intersect::{OverlapWorkspace, deepest_point, deepest_polytope_point_with};
use super::rigid_fit::RigidFit;
use super::{Plan, RouteSettings, SafeSetKind};
use crate::error::{PlanError, Result};
use crate::geometry::Vector;
use crate::kinematics::{Config, Kinematics};
use crate::regions::{Inflator, Region};
use crate::rng::SplitMix;
use crate::scene::Scene;
use crate::transition::TransitionSolver;
/// Edges keyed by two indices: a fast non-cryptographic hash (SipHash's was 4 % of a
/// regrowth in `mra3d_cloud`).
type EdgeMap<V> = rustc_hash::FxHashMap<(usize, usize), V>;

/// The edge points' mean, the point a template pose is moved to an intersection by.
pub(crate) fn centroid<const D: usize>(robot: &impl Kinematics<D>, q: &Config<D>) -> Vector<D> {
    let mut pts = vec![Vector::<D>::zeros(); robot.edge_points()];
    robot.positions(q, &mut pts);
    pts.iter().fold(Vector::<D>::zeros(), |a, p| a + p) / pts.len() as f64
}

/// Regions and the edges between them, built incrementally.
pub(crate) struct Graph<'a, const D: usize, R: Kinematics<D>> {
    pub kind: SafeSetKind,
    pub scene: &'a Scene<D>,
    pub robot: &'a R,
    pub start: &'a Config<D>,
    pub goal: &'a Config<D>,
    pub settings: RouteSettings,
    pub inflator: Inflator<D>,
    pub(crate) solver: TransitionSolver<D>,
    pub regions: Vec<Region<D>>,
    /// candidate edges: regions whose safe sets overlap with room to spare, and the distance
    /// between their ellipsoid centres
    adj: Vec<Vec<(usize, f64)>>,
    /// each candidate edge's state, keyed by `(smaller, larger)` index
    edges: EdgeMap<Edge<D>>,
    /// whether the robot's rigid part fits where two regions overlap, asked before the SQP
    rigid: RigidFit<D>,
    /// the overlap search's buffers
    overlap_ws: OverlapWorkspace,
}

/// `$body` with `$sets` the safe sets in force of regions `$i` and `$j` (their polytopes or
/// their ellipsoids: one generic call for either kind).
macro_rules! with_sets {
    ($g:ident, $i:expr, $j:expr, |$sets:ident| $body:expr) => {
        match $g.kind {
            SafeSetKind::Polytope => {
                let $sets = [&$g.regions[$i].polytope, &$g.regions[$j].polytope];
                $body
            }
            SafeSetKind::Ellipsoid | SafeSetKind::Auto => {
                let $sets = [&$g.regions[$i].ellipsoid, &$g.regions[$j].ellipsoid];
                $body
            }
        }
    };
}

/// What is known about a candidate edge.
enum Edge<const D: usize> {
    /// Not solved yet: the deepest point of the overlap, where the search starts.
    Unknown(Vector<D>),
    /// A transition state exists: one found.
    Valid(Config<D>),
    /// No transition state was found.
    Failed,
}

/// Whether two configurations are the same (every coordinate equal).
fn same_config<const D: usize>(a: &Config<D>, b: &Config<D>) -> bool {
    a.base == b.base && a.joints == b.joints
}

fn key(i: usize, j: usize) -> (usize, usize) {
    (i.min(j), i.max(j))
}

impl<'a, const D: usize, R: Kinematics<D>> Graph<'a, D, R> {
    pub fn new(
        kind: SafeSetKind,
        scene: &'a Scene<D>,
        robot: &'a R,
        start: &'a Config<D>,
        goal: &'a Config<D>,
        settings: &RouteSettings,
    ) -> Self {
        Graph {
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
            edges: EdgeMap::default(),
            rigid: RigidFit::new(robot, start, &scene.lower, &scene.upper),
            overlap_ws: OverlapWorkspace::default(),
        }
    }

    /// Adds a region and a candidate edge to every region before it whose safe set overlaps
    /// its own with room to spare (solved when a search needs it, module docs); returns its
    /// index.
    pub fn add_region(&mut self, r: Region<D>) -> usize {
        let idx = self.regions.len();
        self.regions.push(r);
        self.adj.push(Vec::new());
        for j in 0..idx {
            if let Some(p) = self.overlap(j, idx) {
                let d = (self.regions[j].ellipsoid.center() - self.regions[idx].ellipsoid.center())
                    .norm();
                self.adj[j].push((idx, d));
                self.adj[idx].push((j, d));
                self.edges.insert(key(j, idx), Edge::Unknown(p));
            }
        }
        idx
    }

    /// Makes `w` the transition state of the edge `(i, j)` if it is one: every edge point in
    /// both safe sets by the margin, the self pairs and the floor kept (the solver's own
    /// test). Returns whether it was.
    pub fn add_witness(&mut self, i: usize, j: usize, w: &Config<D>) -> bool {
        let n = self.regions.len();
        if i == j || i >= n || j >= n || w.joints.len() != self.robot.joint_count() {
            return false;
        }
        let margin = self.settings.transition.margin;
        let h = with_sets!(self, i, j, |sets| self
            .solver
            .min_barrier(self.robot, w, &sets));
        if !(h >= margin) {
            return false;
        }
        if !self.edges.contains_key(&key(i, j)) {
            let d =
                (self.regions[i].ellipsoid.center() - self.regions[j].ellipsoid.center()).norm();
            self.adj[i].push((j, d));
            self.adj[j].push((i, d));
        }
        self.edges.insert(key(i, j), Edge::Valid(w.clone()));
        true
    }

    /// Whether the candidate edge `(i, j)` has a transition state, solving it the first time
    /// it is asked.
    fn valid(&mut self, i: usize, j: usize) -> bool {
        match self.edges.get(&key(i, j)) {
            Some(Edge::Valid(_)) => true,
            Some(Edge::Failed) | None => false,
            Some(Edge::Unknown(p)) => {
                let p = *p;
                let c = self.connect(i, j, &p);
                let state = match c {
                    Some(w) => Edge::Valid(w),
                    None => Edge::Failed,
                };
                let ok = matches!(state, Edge::Valid(_));
                self.edges.insert(key(i, j), state);
                ok
            }
        }
    }

    /// An edge's transition state, if it was found.
    fn witness(&self, i: usize, j: usize) -> Option<&Config<D>> {
        match self.edges.get(&key(i, j)) {
            Some(Edge::Valid(w)) => Some(w),
            _ => None,
        }
    }

    /// The deepest point of the two regions' safe sets, if they overlap with room to spare.
    fn overlap(&mut self, i: usize, j: usize) -> Option<Vector<D>> {
        let (ri, rj) = (&self.regions[i], &self.regions[j]);
        match self.kind {
            SafeSetKind::Polytope => {
                let mid = (ri.ellipsoid.center() + rj.ellipsoid.center()) * 0.5;
                let (p, depth) = deepest_polytope_point_with(
                    &ri.polytope,
                    &rj.polytope,
                    &mid,
                    &mut self.overlap_ws,
                )?;
                (depth > self.settings.transition.margin).then_some(p)
            }
            SafeSetKind::Ellipsoid | SafeSetKind::Auto => {
                let (lo_i, hi_i) = ri.ellipsoid.bounding_box();
                let (lo_j, hi_j) = rj.ellipsoid.bounding_box();
                if (0..D).any(|k| lo_i[k] > hi_j[k] || lo_j[k] > hi_i[k]) {
                    return None;
                }
                deepest_point(&ri.ellipsoid, &rj.ellipsoid)
            }
        }
    }

    /// A transition state between regions `i` and `j`, if one is found: the solver starts from
    /// pose templates moved to `p`, the deepest point of the overlap (the start and goal poses,
    /// the witnesses of edges already found at either region, and a few seeded random poses so
    /// the first phase is not stuck in one basin).
    fn connect(&mut self, i: usize, j: usize, p: &Vector<D>) -> Option<Config<D>> {
        let margin = self.settings.transition.margin;
        let fits = with_sets!(self, i, j, |sets| self.rigid.fits(&sets, margin));
        if !fits {
            return None;
        }
        let s = &self.settings;
        let mut templates: Vec<Config<D>> = vec![self.start.clone(), self.goal.clone()];
        for &r in &[i, j] {
            let found = self.adj[r].iter().filter_map(|&(o, _)| self.witness(r, o));
            templates.extend(found.take(s.witness_templates).cloned());
        }
        let mut rng = SplitMix::new((i * 7919 + j) as u64);
        for _ in 0..s.random_templates {
            let mut t = self.start.clone();
            for (k, a) in t.joints.iter_mut().enumerate() {
                let [lo, hi] = self.robot.joint_limits(k);
                let (lo, hi) = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
                *a = rng.range(lo, hi.max(lo));
            }
            templates.push(t);
        }
        let mut tried: Vec<Config<D>> = Vec::with_capacity(templates.len());
        for template in &templates {
            let mut guess = template.clone();
            let c = centroid(self.robot, template);
            for &ax in self.robot.base_axes() {
                guess.base[ax] += p[ax] - c[ax];
            }
            // the solver is deterministic: a guess tried already fails the same way (the start
            // and goal poses moved to the overlap are one guess when they differ only by the
            // base)
            if tried.iter().any(|t| same_config(t, &guess)) {
                continue;
            }
            if let Some(q) = self.transition(i, j, &guess, &guess) {
                return Some(q);
            }
            tried.push(guess);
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
        with_sets!(self, i, j, |sets| self
            .solver
            .solve(self.robot, &sets, reference, init, &t)
            .ok())
    }

    /// Whether `p` lies deep inside region `r`'s ellipsoid (a seed there adds nothing).
    pub fn covers(&self, r: usize, p: &Vector<D>) -> bool {
        self.regions[r].ellipsoid.barrier(p) >= self.settings.covered_barrier
    }

    /// Dijkstra from region 0 (the start's) to region 1 (the goal's) over the candidate edges
    /// not known to fail.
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
                if matches!(self.edges.get(&key(u, v)), Some(Edge::Failed)) {
                    continue;
                }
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
        let mut at = 1;
        while at != 0 {
            at = prev[at];
            route.push(at);
        }
        route.reverse();
        Some(route)
    }

    /// Which regions the start's region reaches over edges with a transition state (an edge
    /// is solved only when it would reach a region not reached yet).
    pub fn reachable(&mut self) -> Vec<bool> {
        let mut seen = vec![false; self.regions.len()];
        let mut stack = vec![0];
        seen[0] = true;
        while let Some(u) = stack.pop() {
            for k in 0..self.adj[u].len() {
                let v = self.adj[u][k].0;
                if !seen[v] && self.valid(u, v) {
                    seen[v] = true;
                    stack.push(v);
                }
            }
        }
        seen
    }

    /// The route's transition states by eq. 8, each closest to the previous one (falling back
    /// to the edge's witness as the starting guess), then the goal.
    fn waypoints(&mut self, route: &[usize]) -> Result<Vec<Config<D>>> {
        let mut out = Vec::with_capacity(route.len());
        let mut prev = self.start.clone();
        for k in 0..route.len().saturating_sub(1) {
            let (a, b) = (route[k], route[k + 1]);
            let w = match self.transition(a, b, &prev.clone(), &prev.clone()) {
                Some(w) => w,
                None => {
                    let init = self
                        .witness(a, b)
                        .ok_or(PlanError::NoTransition { from: a, to: b })?
                        .clone();
                    self.transition(a, b, &prev.clone(), &init)
                        .ok_or(PlanError::NoTransition { from: a, to: b })?
                }
            };
            out.push(w.clone());
            prev = w;
        }
        out.push(self.goal.clone());
        Ok(out)
    }

    /// The shortest route over edges with a transition state, if one exists: the shortest
    /// over the edges not known to fail, its unknown edges solved in order, again without
    /// any that failed, until every edge of the route has its state (each edge is solved at
    /// most once, so this ends).
    pub fn found(&mut self) -> Option<Vec<usize>> {
        'search: loop {
            let route = self.shortest()?;
            for w in route.windows(2) {
                if !self.valid(w[0], w[1]) {
                    continue 'search;
                }
            }
            return Some(route);
        }
    }

    /// The plan along `route`, which [`found`](Self::found) returned.
    pub fn finish(mut self, route: Vec<usize>) -> Result<Plan<D>> {
        let waypoints = self.waypoints(&route)?;
        // the edges whose transition state was found (the others were not needed)
        let mut edges: Vec<(usize, usize)> = self
            .edges
            .iter()
            .filter(|(_, e)| matches!(e, Edge::Valid(_)))
            .map(|(k, _)| *k)
            .collect();
        edges.sort_unstable();
        Ok(Plan {
            safe_set: self.kind,
            regions: self.regions,
            edges,
            route,
            waypoints,
            fallback: None,
            per_body: None,
        })
    }
}
