//! A configuration-space route (issue 20): a collision-free path of configurations from start
//! to goal, for any robot model (the paper's rod, MRA and chains, URDF robots, the base fixed
//! or driving), checked with the controller's own bodies (each capsule and sphere with its own
//! radius) against the scene's obstacles, the workspace, the floor and self-collision.
//!
//! # Algorithm
//! 1. The straight segment from start to goal, if it is free.
//! 2. Otherwise RRT-Connect (Kuffner and LaValle 2000): two trees, from the start and from the
//!    goal, the smaller extended by at most [`CspaceSettings::step`] toward a seeded random
//!    configuration, the other then greedily connected toward the new node. Samples use
//!    dynamic domains (Yershova et al. 2005, as VAMP's and pRRTC's RRT-Connect do, with their
//!    radii): a node whose extensions keep hitting something is only extended toward samples
//!    near it. A goal between a shelf's boards is the root of such a tree: plain RRT-Connect
//!    spends its 20,000 nodes elsewhere (21 of the 700 Fetch MotionBenchMaker problems, three
//!    searches each), these two rules and a step of 0.5 found all 21 (`tests/integration/per_body.rs`).
//! 3. Shortcutting: random pairs of path configurations joined by a straight segment where it
//!    is free, the configurations between them dropped.
//!
//! Coordinates are the driven base axes and then the joints; an unbounded angle
//! ([`Kinematics::joint_wraps`]) is interpolated the short way round. Distances weigh a
//! radian and a metre alike.
//!
//! # Checking a segment
//! A segment is free when every configuration checked on it is: the ends, then midpoints,
//! bisected until no edge point moves more between two checked neighbours than their mean
//! clearance (capped at [`CspaceSettings::resolution`]): coarse in the open, fine beside an
//! obstacle ([`BodyChecker::segment_free`]). The midpoints are checked coarse to fine, so a
//! blocked segment is usually found so at its first few. This is a planner's check, not a certificate: the guarantee comes after
//! it, from the per-body safe sets grown around each body's sweep ([`super::per_body`]), the
//! filter that keeps every body in its set, and the verifier's exact check of the motion.
//!
//! Runs are reproducible: the sampler is seeded ([`CspaceSettings::seed`]).

use super::nearest::NearestIndex;
use crate::error::{Error, PlanError, Result};
use crate::geometry::Vector;
use crate::kinematics::{Config, Kinematics, wrap_angle};
use crate::rng::SplitMix;
use crate::verify::{Body, VerifyObstacle, segment_clearance};
use std::time::Instant;

/// Consecutive bodies (neighbours on the chain) that [`BodyChecker::clearance`] first tests
/// against the obstacles' boxes together: the meshed Panda's 106 bodies made 1,000-1,600 box
/// tests a configuration one by one.
const BROAD_PHASE_CHUNK: usize = 8;

/// Settings of the configuration-space planner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CspaceSettings {
    /// Seed of the sampler.
    pub seed: u64,
    /// Tree nodes at most (both trees together) before giving up.
    pub max_nodes: usize,
    /// Random samples at most before giving up: a sample whose extension is blocked adds no
    /// node, so without this cap a start boxed in on every side would be sampled forever.
    pub max_samples: usize,
    /// Searches started afresh (another seed) after one reaches a cap; each has the caps above.
    pub restarts: usize,
    /// Longest extension of a tree per sample (configuration-space distance). 0.5, VAMP's and
    /// pRRTC's range: plain RRT-Connect at 1.0 found no path for 21 of the 700 Fetch
    /// MotionBenchMaker problems; with dynamic domains 4 of 5 of them tried at 1.0, and all 21
    /// at 0.5, found one.
    pub step: f64,
    /// Largest motion of an edge point between two checked configurations of a segment (m):
    /// clearances are capped at it, so far from everything a segment is checked this finely.
    pub resolution: f64,
    /// Clearance every body keeps from obstacles on the path, beyond its radius (m).
    pub clearance: f64,
    /// Shortcut attempts.
    pub shortcuts: usize,
    /// Clearance (m) a start or goal is first moved out to before the trees grow (see
    /// [`escape`]); 0: off.
    pub escape_clearance: f64,
    /// Steps of that move at most.
    pub escape_steps: usize,
    /// Dynamic-domain sampling (Yershova, Jaillet, Simeon and LaValle 2005), `None` off: a
    /// random sample whose nearest node is farther than that node's radius is skipped. A node's
    /// radius starts unbounded, is set to [`DynamicDomain::radius`] when an extension from it
    /// is first blocked, then shrinks by the factor `1 - alpha` (down to `min_radius`) on each
    /// blocked extension and grows by `1 + alpha` on each free one. A node deep in a shelf,
    /// whose far extensions all hit the shelf, is then only extended toward samples near it.
    pub dynamic_domain: Option<DynamicDomain>,
    /// Extend the smaller tree first (its node count at most the other's), rather than the two
    /// in turn: a tree rooted in a tight spot grows slowly and would otherwise fall behind.
    /// A tree that cannot grow at all then gets every sample until the sample cap ends the
    /// search (the meshed Fetch's bookshelf_small 0002: 50 nodes from 1.2 million samples);
    /// letting the other tree grow after each failed extension did not solve that one and lost
    /// another, so it is not done.
    pub balance: bool,
}

/// The radii of [`CspaceSettings::dynamic_domain`] (configuration-space distance).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DynamicDomain {
    /// A node's radius after its first blocked extension.
    pub radius: f64,
    /// The smallest radius.
    pub min_radius: f64,
    /// The factor of growth and shrinkage per extension.
    pub alpha: f64,
}

impl Default for CspaceSettings {
    fn default() -> Self {
        CspaceSettings {
            seed: 0x5eed_c5ace,
            max_nodes: 20_000,
            max_samples: 400_000,
            restarts: 2,
            step: 0.5,
            resolution: 0.05,
            clearance: 0.0,
            shortcuts: 200,
            escape_clearance: 0.05,
            escape_steps: 200,
            dynamic_domain: Some(DynamicDomain {
                radius: 4.0,
                min_radius: 1.0,
                alpha: 1e-4,
            }),
            balance: true,
        }
    }
}

/// A planned configuration-space path.
#[derive(Clone, Debug)]
pub struct CspacePath<const D: usize> {
    /// From the start to the goal.
    pub waypoints: Vec<Config<D>>,
    /// Its length (configuration-space distance).
    pub length: f64,
    /// Tree nodes the planner grew (0: the straight segment was free).
    pub nodes: usize,
    /// Wall time (ms).
    pub time_ms: f64,
}

/// What a configuration must keep clear of: the scene's obstacles (as the verifier's hulls),
/// the workspace box, and optionally the robot's self pairs and the floor.
pub struct BodyChecker<'a, const D: usize, R: Kinematics<D>> {
    robot: &'a R,
    bodies: &'a [Body],
    obstacles: &'a [VerifyObstacle<D>],
    /// every obstacle's bounding box, the broad phase
    boxes: Vec<(Vector<D>, Vector<D>)>,
    lower: Vector<D>,
    upper: Vector<D>,
    self_pairs: Option<&'a crate::control::SelfCollision<D>>,
    floor: Option<&'a crate::control::Floor<D>>,
    clearance: f64,
    /// largest edge-point motion between checked configurations of a segment (m)
    resolution: f64,
    pts: Vec<Vector<D>>,
    /// the self pairs' bounding balls (scratch)
    balls: crate::control::PairScratch<D>,
    /// per flat coordinate (base, then joints): an unbounded angle
    wraps: Vec<bool>,
    /// configurations checked
    pub checks: usize,
    /// the obstacles near a chunk of bodies (scratch)
    near: Vec<usize>,
    /// the intervals of a segment still to check (scratch)
    intervals: std::collections::VecDeque<(f64, f64, f64, f64)>,
    /// the edge points at an interval's two ends (scratch)
    ends: (Vec<Vector<D>>, Vec<Vector<D>>),
}

impl<'a, const D: usize, R: Kinematics<D>> BodyChecker<'a, D, R> {
    /// A checker of `robot`'s `bodies` against `obstacles` inside the box `[lower, upper]`,
    /// each body keeping `clearance` beyond its radius from the obstacles.
    pub fn new(
        robot: &'a R,
        bodies: &'a [Body],
        obstacles: &'a [VerifyObstacle<D>],
        (lower, upper): (Vector<D>, Vector<D>),
        clearance: f64,
    ) -> Self {
        let boxes = obstacles
            .iter()
            .map(|o| {
                let v = o.vertices();
                let lo = v
                    .iter()
                    .fold(Vector::<D>::repeat(f64::INFINITY), |a, p| a.inf(p));
                let hi = v
                    .iter()
                    .fold(Vector::<D>::repeat(f64::NEG_INFINITY), |a, p| a.sup(p));
                (lo, hi)
            })
            .collect();
        BodyChecker {
            robot,
            bodies,
            obstacles,
            boxes,
            lower,
            upper,
            self_pairs: None,
            floor: None,
            clearance,
            resolution: CspaceSettings::default().resolution,
            pts: vec![Vector::<D>::zeros(); robot.edge_points()],
            balls: Default::default(),
            wraps: Vec::new(),
            checks: 0,
            intervals: Default::default(),
            near: Vec::new(),
            ends: (
                vec![Vector::<D>::zeros(); robot.edge_points()],
                vec![Vector::<D>::zeros(); robot.edge_points()],
            ),
        }
    }

    /// Also keeps the self pairs of `pairs` apart.
    pub fn with_self_pairs(mut self, pairs: Option<&'a crate::control::SelfCollision<D>>) -> Self {
        self.self_pairs = pairs;
        self
    }

    /// Also keeps the points `floor` watches above it.
    pub fn with_floor(mut self, floor: Option<&'a crate::control::Floor<D>>) -> Self {
        self.floor = floor;
        self
    }

    /// The edge points of the last configuration checked.
    pub fn points(&self) -> &[Vector<D>] {
        &self.pts
    }

    /// Whether `q` is free: its [`clearance`](Self::clearance) is positive.
    pub fn free(&mut self, q: &Config<D>) -> bool {
        self.clearance(q, 0.0) > 0.0
    }

    /// The clearance of `q`, capped at `cap` (m): the smallest of every body's clearance to
    /// every obstacle beyond [`CspaceSettings::clearance`], to the workspace's faces, the floor's
    /// barrier and the self pairs' barriers. Positive exactly when `q` is free; a joint outside
    /// its limits or a non-finite value gives `-inf`. With `cap = 0` it stops at the first
    /// contact (a yes/no test).
    pub fn clearance(&mut self, q: &Config<D>, cap: f64) -> f64 {
        self.checks += 1;
        if !q.is_finite() {
            return f64::NEG_INFINITY;
        }
        for j in 0..q.joints.len() {
            let [lo, hi] = self.robot.joint_limits(j);
            if !(q.joints[j] >= lo - 1e-12 && q.joints[j] <= hi + 1e-12) {
                return f64::NEG_INFINITY;
            }
        }
        self.robot.positions(q, &mut self.pts);
        // with cap 0, a tiny positive level: every test below is then "clear of contact"
        let mut c = cap.max(f64::MIN_POSITIVE);
        let mut near = std::mem::take(&mut self.near);
        for chunk in self.bodies.chunks(BROAD_PHASE_CHUNK) {
            // the obstacles whose boxes meet the chunk's box grown by its largest radius and
            // the level sought (the bodies of a chunk are neighbours on the chain); the level
            // only falls below, so the others stay out of reach of every body of the chunk
            let (mut lo, mut hi, mut widest) = (
                Vector::<D>::repeat(f64::INFINITY),
                Vector::<D>::repeat(f64::NEG_INFINITY),
                0.0f64,
            );
            for b in chunk {
                lo = lo.inf(&self.pts[b.a]).inf(&self.pts[b.b]);
                hi = hi.sup(&self.pts[b.a]).sup(&self.pts[b.b]);
                widest = widest.max(b.radius);
            }
            let reach = widest + self.clearance + c;
            near.clear();
            near.extend(
                self.boxes
                    .iter()
                    .enumerate()
                    .filter(|(_, (olo, ohi))| {
                        !(0..D).any(|k| hi[k] + reach < olo[k] || lo[k] - reach > ohi[k])
                    })
                    .map(|(k, _)| k),
            );
            for b in chunk {
                c = self.body_clearance(b, &near, c);
                if !(c > 0.0) {
                    self.near = near;
                    return c;
                }
            }
        }
        self.near = near;
        // NaN stays NaN (`f64::min` would drop it): a state without a barrier is not clear
        if let Some(f) = self.floor {
            c = crate::geometry::min_or_nan(c, f.min_barrier(&self.pts));
            if !(c > 0.0) {
                return c;
            }
        }
        if let Some(sc) = self.self_pairs {
            c = crate::geometry::min_or_nan(
                c,
                sc.min_barrier_capped(&self.pts, c, &mut self.balls),
            );
        }
        c
    }

    /// The level `c` lowered to body `b`'s clearance from the workspace's faces and from the
    /// obstacles `near` (indices), where below it.
    fn body_clearance(&self, b: &Body, near: &[usize], mut c: f64) -> f64 {
        let (p, r) = ((self.pts[b.a], self.pts[b.b]), b.radius);
        // the workspace box (below a floor, the scene's box reaches down to hold the
        // bodies the base carries; the floor's own rows are checked after)
        for k in 0..D {
            let room = (p.0[k].min(p.1[k]) - r - self.lower[k])
                .min(self.upper[k] - p.0[k].max(p.1[k]) - r);
            if !(room >= c) {
                c = room;
            }
        }
        let reach = r + self.clearance + c;
        let lo = p.0.inf(&p.1).add_scalar(-reach);
        let hi = p.0.sup(&p.1).add_scalar(reach);
        for &k in near {
            let (o, (olo, ohi)) = (&self.obstacles[k], &self.boxes[k]);
            if (0..D).any(|k| hi[k] < olo[k] || lo[k] > ohi[k])
                || o.beyond_a_facet(&p.0, &p.1, r + self.clearance + c)
            {
                continue;
            }
            let d = segment_clearance(&p.0, &p.1, r, o) - self.clearance;
            if !(d >= c) {
                c = d;
            }
        }
        c
    }

    /// `sum (tau - c)^2` over every body and obstacle closer than `tau` (`c` the body's
    /// clearance): 0 exactly when every body is at least `tau` from every obstacle.
    pub fn penalty(&mut self, q: &Config<D>, tau: f64) -> f64 {
        self.penalty_of(q, tau, None)
    }

    /// [`penalty`](Self::penalty) over the bodies `only` (every body when `None`).
    fn penalty_of(&mut self, q: &Config<D>, tau: f64, only: Option<&[usize]>) -> f64 {
        self.robot.positions(q, &mut self.pts);
        let mut sum = 0.0;
        let all = 0..self.bodies.len();
        let mut each = |k: usize| {
            let b = &self.bodies[k];
            let (p, r) = ((self.pts[b.a], self.pts[b.b]), b.radius);
            let lo = p.0.inf(&p.1).add_scalar(-(r + tau));
            let hi = p.0.sup(&p.1).add_scalar(r + tau);
            for (o, (olo, ohi)) in self.obstacles.iter().zip(&self.boxes) {
                if (0..D).any(|k| hi[k] < olo[k] || lo[k] > ohi[k])
                    || o.beyond_a_facet(&p.0, &p.1, r + tau)
                {
                    continue;
                }
                let c = segment_clearance(&p.0, &p.1, r, o);
                if c < tau {
                    sum += (tau - c) * (tau - c);
                }
            }
        };
        match only {
            Some(ks) => ks.iter().for_each(|&k| each(k)),
            None => all.for_each(each),
        }
        sum
    }

    /// The bodies within `reach` of an obstacle at `q` (bounding boxes and facets: a superset).
    fn bodies_near(&mut self, q: &Config<D>, reach: f64) -> Vec<usize> {
        self.robot.positions(q, &mut self.pts);
        (0..self.bodies.len())
            .filter(|&k| {
                let b = &self.bodies[k];
                let (p, r) = ((self.pts[b.a], self.pts[b.b]), b.radius);
                let lo = p.0.inf(&p.1).add_scalar(-(r + reach));
                let hi = p.0.sup(&p.1).add_scalar(r + reach);
                self.obstacles
                    .iter()
                    .zip(&self.boxes)
                    .any(|(o, (olo, ohi))| {
                        !((0..D).any(|k| hi[k] < olo[k] || lo[k] > ohi[k])
                            || o.beyond_a_facet(&p.0, &p.1, r + reach))
                    })
            })
            .collect()
    }

    /// Whether the straight segment from `a` to `b` is free (see the module docs): an
    /// interval whose ends have clearances `c_s`, `c_t` (capped at [`CspaceSettings::resolution`]) is passed
    /// when no edge point moves more than `(c_s + c_t) / 2` between them (a point that must
    /// travel that far from either end's clear ball cannot reach an obstacle; the chord stands
    /// for the arc, a planner's approximation); otherwise it is halved. Far from everything
    /// that is every `resolution` of motion, near an obstacle finer.
    pub fn segment_free(&mut self, a: &Config<D>, b: &Config<D>) -> bool {
        self.segment_free_known(a, &mut None, b, &mut None)
    }

    /// [`segment_free`](Self::segment_free) with the ends' clearances (capped at the
    /// resolution) where they are known already (a tree node's, a waypoint's: computed once,
    /// not again for each segment from it); an end's clearance computed here is filled in.
    fn segment_free_known(
        &mut self,
        a: &Config<D>,
        ca: &mut Option<f64>,
        b: &Config<D>,
        cb: &mut Option<f64>,
    ) -> bool {
        let ca = *ca.get_or_insert_with(|| self.clearance(a, self.resolution));
        if !(ca > 0.0) {
            return false;
        }
        let cb = *cb.get_or_insert_with(|| self.clearance(b, self.resolution));
        if !(cb > 0.0) {
            return false;
        }
        // coarse to fine (breadth first): a segment through an obstacle is found blocked by a
        // few midpoints instead of after the fine intervals near its start. A free segment
        // checks the same intervals in either order (each one's split depends only on its
        // ends), so the answer and the budget are as they were depth first
        let mut queue = std::mem::take(&mut self.intervals);
        queue.clear();
        queue.push_back((0.0, 1.0, ca, cb));
        let mut budget = 1usize << 14;
        let free = loop {
            let Some((s, t, cs, ct)) = queue.pop_front() else {
                break true;
            };
            if self.moved_between(a, b, s, t) <= 0.5 * (cs + ct) {
                continue;
            }
            budget -= 1;
            if budget == 0 {
                break false; // fail closed: a segment too fine to check
            }
            let m = 0.5 * (s + t);
            let cm = self.clearance(&interpolate(self.robot, a, b, m), self.resolution);
            if !(cm > 0.0) {
                break false;
            }
            queue.push_back((s, m, cs, cm));
            queue.push_back((m, t, cm, ct));
        };
        self.intervals = queue;
        free
    }

    /// The farthest any edge point moves between fractions `s` and `t` of the segment from `a`
    /// to `b` (its positions at both ends, by the forward kinematics: far cheaper than a
    /// clearance, so they are computed again rather than kept per interval).
    fn moved_between(&mut self, a: &Config<D>, b: &Config<D>, s: f64, t: f64) -> f64 {
        self.robot
            .positions(&interpolate(self.robot, a, b, s), &mut self.ends.0);
        self.robot
            .positions(&interpolate(self.robot, a, b, t), &mut self.ends.1);
        self.ends
            .0
            .iter()
            .zip(&self.ends.1)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max)
    }
}

/// The configuration at fraction `t` of the straight segment from `a` to `b` (an unbounded
/// angle the short way round).
pub fn interpolate<const D: usize>(
    robot: &impl Kinematics<D>,
    a: &Config<D>,
    b: &Config<D>,
    t: f64,
) -> Config<D> {
    let base = a.base + (b.base - a.base) * t;
    let joints = (0..a.joints.len())
        .map(|j| a.joints[j] + joint_delta(robot, j, a.joints[j], b.joints[j]) * t)
        .collect();
    Config::new(base, joints)
}

fn joint_delta<const D: usize>(robot: &impl Kinematics<D>, j: usize, a: f64, b: f64) -> f64 {
    if robot.joint_wraps(j) {
        wrap_angle(b - a)
    } else {
        b - a
    }
}

/// The configuration-space distance from `a` to `b`.
pub fn distance<const D: usize>(robot: &impl Kinematics<D>, a: &Config<D>, b: &Config<D>) -> f64 {
    let base = (b.base - a.base).norm_squared();
    let joints: f64 = (0..a.joints.len())
        .map(|j| joint_delta(robot, j, a.joints[j], b.joints[j]).powi(2))
        .sum();
    (base + joints).sqrt()
}

/// A tree of configurations, each with its parent.
struct Tree<const D: usize> {
    nodes: Vec<Config<D>>,
    parent: Vec<usize>,
    /// every node's dynamic-domain radius ([`CspaceSettings::dynamic_domain`])
    radius: Vec<f64>,
    /// every node's clearance, capped at the checker's resolution
    clear: Vec<f64>,
    /// every node's coordinates (the base's, then the joints'), for the nearest search
    index: NearestIndex,
}

impl<const D: usize> Tree<D> {
    /// A tree of `root`, whose clearance (capped at the checker's resolution) is `clear`;
    /// `wraps[k]`: flat coordinate `k` is an unbounded angle.
    fn new(root: Config<D>, clear: f64, wraps: &[bool]) -> Self {
        let mut t = Tree {
            nodes: Vec::new(),
            parent: Vec::new(),
            radius: Vec::new(),
            clear: Vec::new(),
            index: NearestIndex::new(wraps),
        };
        t.push(root, 0, clear);
        t
    }

    fn push(&mut self, q: Config<D>, parent: usize, clear: f64) {
        self.index.insert(q.base.iter().chain(&q.joints).copied());
        self.nodes.push(q);
        self.parent.push(parent);
        self.radius.push(f64::INFINITY);
        self.clear.push(clear);
    }

    /// The node nearest `q` ([`distance`]).
    fn nearest(&mut self, q: &Config<D>) -> usize {
        self.index
            .nearest(q.base.iter().chain(&q.joints).copied())
            .map_or(0, |(i, _)| i)
    }

    /// The path from the root to node `i`.
    fn path_to(&self, mut i: usize) -> Vec<Config<D>> {
        let mut out = vec![self.nodes[i].clone()];
        while i != 0 {
            i = self.parent[i];
            out.push(self.nodes[i].clone());
        }
        out.reverse();
        out
    }
}

/// Outcome of extending a tree toward a configuration.
enum Extend {
    Reached(usize),
    Advanced(usize),
    Trapped,
    /// the target lies outside its nearest node's dynamic domain: nothing checked
    Outside,
}

/// Extends `tree` by at most `step` toward `target` from its nearest node, or from `from`: the
/// node the previous extension toward the same target added, which is then the nearest (it is
/// `step` nearer the target than its parent, the nearest before, along a straight segment).
/// With `domain`, a target outside the nearest node's radius is [`Extend::Outside`], and the
/// radius is updated by the extension's outcome ([`CspaceSettings::dynamic_domain`]).
fn extend<const D: usize, R: Kinematics<D>>(
    check: &mut BodyChecker<'_, D, R>,
    tree: &mut Tree<D>,
    target: &Config<D>,
    step: f64,
    from: Option<usize>,
    domain: Option<&DynamicDomain>,
) -> Extend {
    let robot = check.robot;
    let near = from.unwrap_or_else(|| tree.nearest(target));
    let d = distance(robot, &tree.nodes[near], target);
    if domain.is_some() && !(d <= tree.radius[near]) {
        return Extend::Outside;
    }
    let (q, reached) = if d <= step {
        (target.clone(), true)
    } else {
        (
            interpolate(robot, &tree.nodes[near], target, step / d),
            false,
        )
    };
    let mut clear = None;
    let free = check.segment_free_known(
        &tree.nodes[near],
        &mut Some(tree.clear[near]),
        &q,
        &mut clear,
    );
    if let Some(dd) = domain {
        let r = &mut tree.radius[near];
        *r = match (free, r.is_finite()) {
            (true, true) => *r * (1.0 + dd.alpha),
            (true, false) => *r,
            (false, false) => dd.radius,
            (false, true) => (*r * (1.0 - dd.alpha)).max(dd.min_radius),
        };
    }
    let Some(clear) = clear.filter(|_| free) else {
        return Extend::Trapped;
    };
    tree.push(q, near, clear);
    let i = tree.nodes.len() - 1;
    if reached {
        Extend::Reached(i)
    } else {
        Extend::Advanced(i)
    }
}

/// A random configuration: joints uniform in their limits (an unbounded angle in
/// `(-pi, pi]`), driven base axes uniform in the box `[lower, upper]`, the others as `start`.
fn sample<const D: usize>(
    robot: &impl Kinematics<D>,
    start: &Config<D>,
    (lower, upper): (&Vector<D>, &Vector<D>),
    rng: &mut SplitMix,
) -> Config<D> {
    let mut q = start.clone();
    for &k in robot.base_axes() {
        q.base[k] = rng.range(lower[k], upper[k]);
    }
    for j in 0..q.joints.len() {
        let [lo, hi] = robot.joint_limits(j);
        let (lo, hi) = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
        q.joints[j] = if hi > lo { rng.range(lo, hi) } else { lo };
    }
    q
}

/// Moves `from` out of a tight spot (a gripper around an object, a forearm in a shelf): down
/// the gradient (forward differences over the driven base axes and the joints) of
/// [`BodyChecker::penalty`], in free steps of at most 0.02 (halved until one is free and lowers
/// the penalty), until every body is `tau` from every obstacle or no step helps. Random trees
/// grown from such a spot almost never get out (nearly every direction hits something); the
/// clearance's gradient points the way out. Returns the configurations visited, `from` first.
pub fn escape<const D: usize, R: Kinematics<D>>(
    check: &mut BodyChecker<'_, D, R>,
    from: &Config<D>,
    tau: f64,
    max_steps: usize,
) -> Vec<Config<D>> {
    const STEP: f64 = 0.02;
    const H: f64 = 1e-4;
    let robot = check.robot;
    let axes: Vec<usize> = robot.base_axes().to_vec();
    let n = axes.len() + from.joints.len();
    let nudge = |q: &Config<D>, k: usize, by: f64| {
        let mut out = q.clone();
        if k < axes.len() {
            out.base[axes[k]] += by;
        } else {
            let j = k - axes.len();
            let [lo, hi] = robot.joint_limits(j);
            out.joints[j] = (out.joints[j] + by).clamp(lo, hi);
        }
        out
    };
    let mut path = vec![from.clone()];
    let mut q = from.clone();
    let mut p = check.penalty(&q, tau);
    let mut grad = vec![0.0; n];
    for _ in 0..max_steps {
        if !(p > 0.0) {
            break;
        }
        // only the bodies near an obstacle can change the penalty: a body more than
        // `tau + moved` from every obstacle at `q`, where no edge point moves more than `moved`
        // to the next configuration, is still beyond `tau` there (a capsule's points move no
        // more than its ends), so its term stays 0. The nudges move points by about H
        let near = check.bodies_near(&q, 3.0 * tau);
        for (k, g) in grad.iter_mut().enumerate() {
            *g = (check.penalty_of(&nudge(&q, k, H), tau, Some(&near)) - p) / H;
        }
        let norm = grad.iter().map(|g| g * g).sum::<f64>().sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            break;
        }
        let mut step = STEP;
        let next = loop {
            let mut cand = q.clone();
            for (k, g) in grad.iter().enumerate() {
                cand = nudge(&cand, k, -step * g / norm);
            }
            // (segment_free below uses the same scratch, so both ends afresh each time)
            check.robot.positions(&q, &mut check.ends.0);
            check.robot.positions(&cand, &mut check.ends.1);
            let moved = check
                .ends
                .0
                .iter()
                .zip(&check.ends.1)
                .map(|(x, y)| (x - y).norm())
                .fold(0.0, f64::max);
            let pc = if moved <= 2.0 * tau {
                check.penalty_of(&cand, tau, Some(&near))
            } else {
                check.penalty(&cand, tau)
            };
            if pc < p && check.segment_free(&q, &cand) {
                break Some((cand, pc));
            }
            step /= 2.0;
            if step < 1e-4 {
                break None;
            }
        };
        let Some((cand, pc)) = next else { break };
        q = cand;
        p = pc;
        path.push(q.clone());
    }
    path
}

/// Plans a free path from `start` to `goal` (see the module docs): errors when either is not
/// free (naming which), or no path is found within [`CspaceSettings::max_nodes`].
pub fn plan_path<const D: usize, R: Kinematics<D>>(
    check: &mut BodyChecker<'_, D, R>,
    start: &Config<D>,
    goal: &Config<D>,
    settings: &CspaceSettings,
) -> Result<CspacePath<D>> {
    let t0 = Instant::now();
    if !(settings.resolution > 0.0 && settings.step > 0.0) {
        return Err(Error::invalid(
            "cspace",
            "step and resolution must be positive",
        ));
    }
    check.resolution = settings.resolution;
    let robot = check.robot;
    for (q, what) in [(start, "start"), (goal, "goal")] {
        if !check.free(q) {
            return Err(Error::Plan(PlanError::Cspace(format!(
                "the {what} configuration is not free for the configuration-space planner \
                 (a body within {} m of an obstacle, outside the workspace, below the floor or \
                 touching another)",
                settings.clearance
            ))));
        }
    }
    let (lower, upper) = (check.lower, check.upper);
    let mut nodes = 0;
    let mut path = if check.segment_free(start, goal) {
        vec![start.clone(), goal.clone()]
    } else {
        // out of tight spots first; the trees join the escaped ends
        let (head, mut tail) = if settings.escape_clearance > 0.0 {
            (
                escape(
                    check,
                    start,
                    settings.escape_clearance,
                    settings.escape_steps,
                ),
                escape(
                    check,
                    goal,
                    settings.escape_clearance,
                    settings.escape_steps,
                ),
            )
        } else {
            (vec![start.clone()], vec![goal.clone()])
        };
        tail.reverse();
        let (start, goal) = (head.last().expect("start"), tail.first().expect("goal"));
        check.wraps = (0..D)
            .map(|_| false)
            .chain((0..start.joints.len()).map(|j| robot.joint_wraps(j)))
            .collect();
        // fresh trees from another seed after a failed attempt: RRT's time to a path is
        // heavy-tailed (trees grown into a dead end rarely get out), and restarts cut the tail
        let (mut joined, mut samples) = (None, 0);
        for attempt in 0..=settings.restarts {
            let seed = if attempt == 0 {
                settings.seed
            } else {
                SplitMix::new(settings.seed ^ attempt as u64).next_u64()
            };
            let (path, grown) = rrt_connect(check, start, goal, settings, seed, (&lower, &upper));
            nodes += grown.0;
            samples += grown.1;
            if path.is_some() {
                joined = path;
                break;
            }
        }
        let Some(trees) = joined else {
            return Err(Error::Plan(PlanError::Cspace(format!(
                "no configuration-space path from start to goal within {} tree nodes and {} \
                 samples in each of {} attempts ({nodes} nodes grown from {samples} samples; \
                 RRT-Connect, seed {})",
                settings.max_nodes,
                settings.max_samples,
                settings.restarts + 1,
                settings.seed
            ))));
        };
        let mut p = head[..head.len() - 1].to_vec();
        // the escaped start and goal are the trees' roots, also in the head and the tail
        p.extend(trees);
        p.extend(tail.into_iter().skip(1));
        shortcut(check, &mut p, settings);
        p
    };
    path.dedup_by(|x, y| distance(robot, x, y) < 1e-12);
    let length = path.windows(2).map(|w| distance(robot, &w[0], &w[1])).sum();
    Ok(CspacePath {
        waypoints: path,
        length,
        nodes,
        time_ms: t0.elapsed().as_secs_f64() * 1e3,
    })
}

/// One RRT-Connect search from `start` to `goal` with the sampler seeded by `seed`: the path
/// through the two trees (start first), or `None` at the node or sample cap; and the nodes
/// grown and the samples drawn.
fn rrt_connect<const D: usize, R: Kinematics<D>>(
    check: &mut BodyChecker<'_, D, R>,
    start: &Config<D>,
    goal: &Config<D>,
    settings: &CspaceSettings,
    seed: u64,
    bounds: (&Vector<D>, &Vector<D>),
) -> (Option<Vec<Config<D>>>, (usize, usize)) {
    let robot = check.robot;
    let mut rng = SplitMix::new(seed);
    let (cs, cg) = (
        check.clearance(start, check.resolution),
        check.clearance(goal, check.resolution),
    );
    let mut a = Tree::new(start.clone(), cs, &check.wraps);
    let mut b = Tree::new(goal.clone(), cg, &check.wraps);
    let mut a_is_start = true;
    let direct = check.segment_free_known(start, &mut Some(cs), goal, &mut Some(cg));
    if direct {
        a.push(goal.clone(), 0, cg);
    }
    let mut samples = 0usize;
    let domain = settings.dynamic_domain.as_ref();
    let found = loop {
        if direct {
            break Some((1, 0));
        }
        if a.nodes.len() + b.nodes.len() >= settings.max_nodes || samples >= settings.max_samples {
            break None;
        }
        samples += 1;
        if settings.balance && a.nodes.len() > b.nodes.len() {
            std::mem::swap(&mut a, &mut b);
            a_is_start = !a_is_start;
        }
        let target = sample(robot, start, bounds, &mut rng);
        if let Extend::Advanced(i) | Extend::Reached(i) =
            extend(check, &mut a, &target, settings.step, None, domain)
        {
            let q = a.nodes[i].clone();
            let mut last = None;
            let joined = loop {
                match extend(check, &mut b, &q, settings.step, last, None) {
                    Extend::Reached(j) => break Some(j),
                    Extend::Advanced(j) => last = Some(j),
                    Extend::Trapped | Extend::Outside => break None,
                }
            };
            if let Some(j) = joined {
                break Some(if a_is_start { (i, j) } else { (j, i) });
            }
        }
        std::mem::swap(&mut a, &mut b);
        a_is_start = !a_is_start;
    };
    let grown = (a.nodes.len() + b.nodes.len(), samples);
    let (s_tree, g_tree) = if a_is_start { (&a, &b) } else { (&b, &a) };
    let path = found.map(|(i, j)| {
        let mut p = s_tree.path_to(i);
        let mut back = g_tree.path_to(j);
        back.reverse();
        // the connecting node is in both halves
        p.extend(back.into_iter().skip(1));
        p
    });
    (path, grown)
}

/// Random shortcuts: configurations `i < j - 1` joined straight where that is free.
fn shortcut<const D: usize, R: Kinematics<D>>(
    check: &mut BodyChecker<'_, D, R>,
    path: &mut Vec<Config<D>>,
    settings: &CspaceSettings,
) {
    let mut rng = SplitMix::new(settings.seed ^ 0x5409_7c07);
    // each waypoint's clearance once it is known (capped at the resolution)
    let mut clear: Vec<Option<f64>> = vec![None; path.len()];
    for _ in 0..settings.shortcuts {
        if path.len() < 3 {
            break;
        }
        let i = rng.int(0, path.len() - 2);
        let j = rng.int(i + 2, path.len());
        let (mut ci, mut cj) = (clear[i], clear[j]);
        let free = check.segment_free_known(&path[i], &mut ci, &path[j], &mut cj);
        (clear[i], clear[j]) = (ci, cj);
        if free {
            path.drain(i + 1..j);
            clear.drain(i + 1..j);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Robot, Rod};
    use nalgebra::Vector2;

    /// The chunked broad phase loses nothing: a 3D arm of 20 bodies of different radii (three
    /// chunks) among random boxes, at random configurations, has the clearance of the brute
    /// force over every body and obstacle (capped as asked, the workspace's faces included).
    #[test]
    fn the_broad_phase_gives_the_clearance_of_every_body_against_every_obstacle() {
        let mut rng = SplitMix::new(8);
        let robot = crate::testing::random_mra(&mut rng, 21);
        let bodies: Vec<Body> = (0..20)
            .map(|i| Body {
                a: i,
                b: i + 1,
                radius: rng.range(0.01, 0.2),
            })
            .collect();
        let obstacles: Vec<VerifyObstacle<3>> = (0..12)
            .map(|_| {
                let c = nalgebra::Vector3::new(
                    rng.range(-6.0, 6.0),
                    rng.range(-6.0, 6.0),
                    rng.range(-6.0, 6.0),
                );
                let h = nalgebra::Vector3::new(
                    rng.range(0.1, 1.0),
                    rng.range(0.1, 1.0),
                    rng.range(0.1, 1.0),
                );
                VerifyObstacle::from_box(c - h, c + h)
            })
            .collect();
        let bounds = (
            nalgebra::Vector3::repeat(-100.0),
            nalgebra::Vector3::repeat(100.0),
        );
        let margin = 0.3;
        let mut check = BodyChecker::new(&robot, &bodies, &obstacles, bounds, margin);
        let mut pts = vec![nalgebra::Vector3::zeros(); robot.edge_points()];
        let mut low = 0;
        for _ in 0..400 {
            let q = Config::new(
                nalgebra::Vector3::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), 0.0),
                (0..robot.joint_count())
                    .map(|j| {
                        let [lo, hi] = robot.joint_limits(j);
                        rng.range(lo.max(-3.0), hi.min(3.0))
                    })
                    .collect(),
            );
            robot.positions(&q, &mut pts);
            let brute = bodies
                .iter()
                .flat_map(|b| obstacles.iter().map(move |o| (b, o)))
                .map(|(b, o)| segment_clearance(&pts[b.a], &pts[b.b], b.radius, o) - margin)
                .fold(f64::INFINITY, f64::min);
            for cap in [0.05, 0.5, 5.0] {
                let c = check.clearance(&q, cap);
                let want = brute.min(cap);
                low += usize::from(brute < cap);
                assert!(
                    (c - want).abs() < 1e-12 || (c <= 0.0 && want <= 0.0),
                    "cap {cap}: {c} against the brute force's {want}"
                );
            }
        }
        assert!(low > 300, "only {low} of 1,200 checks were below their cap");
    }

    /// A rod (a capsule of radius 0.1) through a wall with a gap: the path exists, every
    /// configuration on it is free by an exact check at a fine resolution, and the straight
    /// segment is not.
    #[test]
    fn rrt_connect_finds_a_free_path_through_a_gap_and_it_is_free_everywhere() {
        let rod = Robot::rod(Rod::new(1.0).unwrap());
        let bodies = Body::chain(2, 0.1);
        let wall = |y0: f64, y1: f64| {
            VerifyObstacle::from_box(Vector2::new(2.9, y0), Vector2::new(3.1, y1))
        };
        let obstacles = vec![wall(-5.0, -0.7), wall(0.7, 5.0)];
        let bounds = (Vector2::new(-1.0, -5.0), Vector2::new(7.0, 5.0));
        let mut check = BodyChecker::new(&rod, &bodies, &obstacles, bounds, 0.0);
        let start = Config::new(Vector2::new(0.0, -2.0), vec![0.3]);
        let goal = Config::new(Vector2::new(5.0, 2.0), vec![0.0]);
        assert!(!check.segment_free(&start, &goal));
        let path = plan_path(&mut check, &start, &goal, &CspaceSettings::default()).unwrap();
        assert!(path.waypoints.len() >= 3);
        assert_eq!(path.waypoints[0].base, start.base);
        assert_eq!(path.waypoints.last().unwrap().base, goal.base);
        let mut pts = vec![Vector2::zeros(); 2];
        for w in path.waypoints.windows(2) {
            for k in 0..=400 {
                let q = interpolate(&rod, &w[0], &w[1], k as f64 / 400.0);
                rod.positions(&q, &mut pts);
                for o in &obstacles {
                    let c = segment_clearance(&pts[0], &pts[1], 0.1, o);
                    assert!(c > -0.01, "a body 1 cm into a wall at {q:?}: {c}");
                }
            }
        }
        // reproducible
        let again = plan_path(&mut check, &start, &goal, &CspaceSettings::default()).unwrap();
        assert_eq!(again.waypoints.len(), path.waypoints.len());
        assert!((again.length - path.length).abs() < 1e-12);
    }

    #[test]
    fn a_start_in_collision_is_refused() {
        let rod = Robot::rod(Rod::new(1.0).unwrap());
        let bodies = Body::chain(2, 0.1);
        let obstacles = vec![VerifyObstacle::from_box(
            Vector2::new(-0.5, -0.5),
            Vector2::new(0.5, 0.5),
        )];
        let bounds = (Vector2::new(-5.0, -5.0), Vector2::new(5.0, 5.0));
        let mut check = BodyChecker::new(&rod, &bodies, &obstacles, bounds, 0.0);
        let start = Config::new(Vector2::new(0.0, 0.0), vec![0.0]);
        let goal = Config::new(Vector2::new(3.0, 3.0), vec![0.0]);
        let e = plan_path(&mut check, &start, &goal, &CspaceSettings::default()).unwrap_err();
        assert!(e.to_string().contains("start"), "{e}");
    }

    /// Boxes walling in the cell `x in [cx - 0.15, cx + 0.15]`, `y in [-0.2, 1.2]`: the rod
    /// standing in it (radius 0.1) can move by millimetres only.
    fn cell(cx: f64) -> Vec<VerifyObstacle<2>> {
        let b = |x0: f64, y0: f64, x1: f64, y1: f64| {
            VerifyObstacle::from_box(Vector2::new(cx + x0, y0), Vector2::new(cx + x1, y1))
        };
        vec![
            b(-0.5, -0.5, -0.15, 1.5),
            b(0.15, -0.5, 0.5, 1.5),
            b(-0.5, -0.5, 0.5, -0.2),
            b(-0.5, 1.2, 0.5, 1.5),
        ]
    }

    #[test]
    fn start_and_goal_walled_in_end_at_the_sample_cap_not_never() {
        // every extension of both trees is blocked, so no node is ever added: only the sample
        // cap ends the search (it looped forever before the cap)
        let rod = Robot::rod(Rod::new(1.0).unwrap());
        let bodies = Body::chain(2, 0.1);
        let mut obstacles = cell(0.0);
        obstacles.extend(cell(3.0));
        let bounds = (Vector2::new(-5.0, -5.0), Vector2::new(5.0, 5.0));
        let mut check = BodyChecker::new(&rod, &bodies, &obstacles, bounds, 0.0);
        let start = Config::new(Vector2::new(0.0, 0.0), vec![0.0]);
        let goal = Config::new(Vector2::new(3.0, 0.0), vec![0.0]);
        assert!(check.free(&start) && check.free(&goal));
        let settings = CspaceSettings {
            max_samples: 3_000,
            ..CspaceSettings::default()
        };
        let e = plan_path(&mut check, &start, &goal, &settings).unwrap_err();
        // each of the three searches (two restarts) has the cap to itself
        assert!(
            e.to_string().contains("3000 samples in each of 3 attempts"),
            "{e}"
        );
        assert!(e.to_string().contains("from 9000 samples"), "{e}");
    }
}
