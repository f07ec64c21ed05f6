//! The ellipsoid graph: regions as nodes, an edge wherever a transition state (a whole-arm
//! configuration inside both safe sets with a margin) exists, kept as the edge's witness, and
//! the shortest route by distance between ellipsoid centres (a proxy for base travel).

use super::intersect::{deepest_point, deepest_polytope_point};
use super::{Plan, RouteSettings, SafeSetKind};
use crate::error::{PlanError, Result};
use crate::geometry::Vector;
use crate::kinematics::{Config, Kinematics};
use crate::regions::{Inflator, Region};
use crate::rng::SplitMix;
use crate::scene::Scene;
use crate::transition::TransitionSolver;
use std::collections::HashMap;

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
    adj: Vec<Vec<(usize, f64)>>,
    witness: HashMap<(usize, usize), Config<D>>,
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
            witness: HashMap::new(),
        }
    }

    /// Adds a region and every edge it has to the regions before it; returns its index.
    pub fn add_region(&mut self, r: Region<D>) -> usize {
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

    /// The deepest point of the two regions' safe sets, if they overlap with room to spare.
    fn overlap(&self, i: usize, j: usize) -> Option<Vector<D>> {
        let (ri, rj) = (&self.regions[i], &self.regions[j]);
        match self.kind {
            SafeSetKind::Polytope => {
                let mid = (ri.ellipsoid.center() + rj.ellipsoid.center()) * 0.5;
                let (p, depth) = deepest_polytope_point(&ri.polytope, &rj.polytope, &mid)?;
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
    /// pose templates moved to the deepest point of the overlap (the start and goal poses, the
    /// witnesses of edges already found at either region, and a few seeded random poses so the
    /// first phase is not stuck in one basin).
    fn connect(&mut self, i: usize, j: usize) -> Option<Config<D>> {
        let p = self.overlap(i, j)?;
        let s = &self.settings;
        let mut templates: Vec<Config<D>> = vec![self.start.clone(), self.goal.clone()];
        for &r in &[i, j] {
            for &(o, _) in self.adj[r].iter().take(s.witness_templates) {
                if let Some(w) = self.witness.get(&(r, o)) {
                    templates.push(w.clone());
                }
            }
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
        for template in &templates {
            let mut guess = template.clone();
            let c = centroid(self.robot, template);
            for &ax in self.robot.base_axes() {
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
            SafeSetKind::Ellipsoid | SafeSetKind::Auto => {
                let sets = [&self.regions[i].ellipsoid, &self.regions[j].ellipsoid];
                self.solver
                    .solve(self.robot, &sets, reference, init, &t)
                    .ok()
            }
        }
    }

    /// Whether `p` lies deep inside region `r`'s ellipsoid (a seed there adds nothing).
    pub fn covers(&self, r: usize, p: &Vector<D>) -> bool {
        self.regions[r].ellipsoid.barrier(p) >= self.settings.covered_barrier
    }

    /// Dijkstra from region 0 (the start's) to region 1 (the goal's).
    pub fn shortest(&self) -> Option<Vec<usize>> {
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
        let mut at = 1;
        while at != 0 {
            at = prev[at];
            route.push(at);
        }
        route.reverse();
        Some(route)
    }

    /// Which regions the start's region reaches.
    pub fn reachable(&self) -> Vec<bool> {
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
                    let init = self.witness[&(a, b)].clone();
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

    /// The shortest route, if one exists.
    pub fn found(&mut self) -> Option<Vec<usize>> {
        self.shortest()
    }

    /// The plan along `route`, which [`found`](Self::found) returned.
    pub fn finish(mut self, route: Vec<usize>) -> Result<Plan<D>> {
        let waypoints = self.waypoints(&route)?;
        let mut edges = Vec::new();
        for (i, list) in self.adj.iter().enumerate() {
            for &(j, _) in list {
                if i < j {
                    edges.push((i, j));
                }
            }
        }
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
