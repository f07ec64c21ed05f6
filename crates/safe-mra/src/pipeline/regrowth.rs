//! Online regrowth in a world that moves (issue 24).
//!
//! The regions hold the static obstacles; the moving ones are kept away by the controller's
//! time-varying rows. That keeps the robot safe, but a moving obstacle that comes to stand in
//! the route (a cart left in a doorway) would hold it there for ever. So the run is watched:
//! when the robot has come no closer to its goal (by [`PROGRESS`]) and has not gone
//! elsewhere either (no edge point [`MOVED`] from where it was) for `controller.regrow_after`
//! seconds, while a moving obstacle is within [`HOLD`] of one of its bodies, the route ahead
//! is regrown from where the robot stands, around the static
//! obstacles and the boxes each moving obstacle sweeps over the next `regrow_after` seconds
//! (cut back from the robot's bodies where they reach them, by what the regions keep from an
//! obstacle: that part is left to the rows), repaired where it can be ([`regrow_plan`]), with
//! `auto` safe sets (a robot held at an obstacle may have no whole-robot region from where it
//! stands). A route found takes
//! over at once; none found leaves the robot on the one it has, and the watch tries again
//! after another `regrow_after` seconds. The filter keeps the robot safe throughout, the
//! verifier checks the whole motion against the real world (the boxes only shape the new
//! regions), and each regrowth's wall time goes into the report (`regrow_ms`).

use crate::geometry::Vector;
use crate::kinematics::{Config, Kinematics};
use crate::route::Plan;
use crate::scenario::Problem;
use crate::sim::{Observer, StepView};
use std::time::Instant;

/// Coming this much closer to the goal (m, the largest edge-point distance) is progress.
pub const PROGRESS: f64 = 0.01;
/// An edge point this far from where it was has moved on (m): a detour away from the goal
/// is not a robot held.
pub const MOVED: f64 = 0.1;
/// A moving obstacle this close to a body (m, beyond both radii) is holding the robot.
pub const HOLD: f64 = 0.5;
/// Regrowths at most in one run.
pub const MAX_REGROWTHS: usize = 50;

/// Watches a run for a robot held by a moving obstacle and regrows its route (module docs).
pub(crate) struct Watch<'o, 'a, const D: usize> {
    p: &'a Problem<D>,
    /// `p` with `auto` safe sets: a robot held at an obstacle may have no whole-robot region
    /// from where it stands
    base: Problem<D>,
    /// the plan in force
    in_force: Plan<D>,
    inner: &'o mut dyn Observer<D>,
    /// the goal's edge points
    goal: Vec<Vector<D>>,
    /// the closest the robot has come to the goal, where it was then, and when
    best: f64,
    anchor: Vec<Vector<D>>,
    since: f64,
    /// the last step passed on to `inner` (a continued run starts with the state it stopped at)
    seen: Option<usize>,
    due: bool,
    count: usize,
    /// the regrown problem, its plan and the state it starts from
    pub(crate) regrown: Option<(Problem<D>, Plan<D>, Config<D>)>,
    /// wall time of each regrowth since last taken (ms)
    pub(crate) regrow_ms: Vec<f64>,
    /// regrowths that found no route, since last taken
    pub(crate) failed: usize,
}

impl<'o, 'a, const D: usize> Watch<'o, 'a, D> {
    /// A watch over runs of `p` along `plan`, passing every step on to `inner`.
    pub(crate) fn new(p: &'a Problem<D>, plan: &Plan<D>, inner: &'o mut dyn Observer<D>) -> Self {
        let mut base = p.clone();
        if base.route.scope == crate::route::SetScope::Whole {
            base.route.scope = crate::route::SetScope::Auto;
        }
        let mut goal = vec![Vector::<D>::zeros(); p.robot.edge_points()];
        p.robot.positions(&p.goal, &mut goal);
        let goal_pts = goal.clone();
        Watch {
            p,
            base,
            in_force: plan.clone(),
            inner,
            goal: goal_pts,
            best: f64::INFINITY,
            anchor: goal.clone(),
            since: 0.0,
            seen: None,
            due: false,
            count: 0,
            regrown: None,
            regrow_ms: Vec::new(),
            failed: 0,
        }
    }

    /// Whether a moving obstacle is within [`HOLD`] of a body at `pts` and time `t`.
    fn held(&self, pts: &[Vector<D>], t: f64) -> bool {
        self.p.bodies.iter().any(|b| {
            self.p.moving.iter().any(|ob| {
                let d = crate::verify::moving::core_distance(&pts[b.a], &pts[b.b], ob, t).0;
                d - b.radius - ob.radius() < HOLD
            })
        })
    }

    /// The boxes the moving obstacles sweep over `[t, t + horizon]`, each cut back from the
    /// robot's bodies at `pts` (their boxes grown by their radius and the regions' margin, on
    /// the face that takes least off): the robot must stand in the new regions, and what is
    /// cut off is still kept away by the rows.
    fn swept_boxes(&self, pts: &[Vector<D>], t: f64, horizon: f64) -> Vec<(Vector<D>, Vector<D>)> {
        // what the regions keep a body's edge points from an obstacle: the larger of its
        // radius and their own inflation, the regions' margin, the transitions' margin
        let margin = self.p.route.iris.margin + self.p.route.transition.margin + 0.01;
        let robot = &self.p.robot;
        let mut out = Vec::new();
        for ob in &self.p.moving {
            // the motion's corners inside the horizon bound its sweep with both ends
            let mut times = vec![t, t + horizon];
            if let crate::control::Motion::Path(path) = &ob.motion {
                times.extend(
                    path.iter()
                        .map(|k| k.0)
                        .filter(|&tk| tk > t && tk < t + horizon),
                );
            }
            let r = Vector::<D>::repeat(ob.radius());
            let mut lo = Vector::<D>::repeat(f64::INFINITY);
            let mut hi = Vector::<D>::repeat(f64::NEG_INFINITY);
            for tk in times {
                let (a, b) = ob.core_at(tk);
                lo = lo.inf(&a.inf(&b));
                hi = hi.sup(&a.sup(&b));
            }
            let (mut lo, mut hi) = (lo - r, hi + r);
            for b in &self.p.bodies {
                let keep = b
                    .radius
                    .max(robot.point_radius(b.a))
                    .max(robot.point_radius(b.b));
                let grow = Vector::<D>::repeat(keep + margin);
                let blo = pts[b.a].inf(&pts[b.b]) - grow;
                let bhi = pts[b.a].sup(&pts[b.b]) + grow;
                if !(0..D).all(|k| blo[k] < hi[k] && lo[k] < bhi[k]) {
                    continue;
                }
                // the face to move: the axis and side with the smallest cut
                let mut best = (f64::INFINITY, 0, false);
                for k in 0..D {
                    let below = bhi[k] - lo[k]; // raise lo above the body
                    let above = hi[k] - blo[k]; // lower hi below it
                    if below < best.0 {
                        best = (below, k, false);
                    }
                    if above < best.0 {
                        best = (above, k, true);
                    }
                }
                let (_, k, upper) = best;
                if upper {
                    hi[k] = blo[k];
                } else {
                    lo[k] = bhi[k];
                }
            }
            if (0..D).all(|k| lo[k] < hi[k]) {
                out.push((lo, hi));
            }
        }
        out
    }

    /// Regrows the route from `q` (edge points `pts`) at time `t`.
    fn regrow(&mut self, q: &Config<D>, pts: &[Vector<D>], t: f64) {
        self.count += 1;
        let t0 = Instant::now();
        let boxes = self.swept_boxes(pts, t, self.p.sim.regrow_after);
        let found = regrow_plan(&self.base, &self.in_force, &boxes, q);
        self.regrow_ms.push(t0.elapsed().as_secs_f64() * 1e3);
        match found {
            Ok((p2, plan, _)) => {
                self.in_force = plan.clone();
                self.regrown = Some((p2, plan, q.clone()));
                self.due = true;
                self.best = f64::INFINITY;
            }
            Err(_) => self.failed += 1,
        }
        self.since = t;
    }
}

/// The largest distance between corresponding points of `a` and `b` (the paper's `|X - Y|`).
fn largest_distance<const D: usize>(a: &[Vector<D>], b: &[Vector<D>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
}

impl<const D: usize> Observer<D> for Watch<'_, '_, D> {
    fn on_region(&mut self, k: usize, n: usize) {
        self.inner.on_region(k, n);
    }

    fn on_step(&mut self, s: &StepView<'_, D>) {
        if self.seen.is_none_or(|last| s.step > last) {
            self.inner.on_step(s);
            self.seen = Some(s.step);
        }
        let d = largest_distance(s.points_after, &self.goal);
        let moved = largest_distance(s.points_after, &self.anchor);
        if d < self.best - PROGRESS || moved > MOVED || !(self.best.is_finite()) {
            self.best = self.best.min(d);
            self.anchor.copy_from_slice(s.points_after);
            self.since = s.t;
            return;
        }
        if s.t - self.since >= self.p.sim.regrow_after
            && self.count < MAX_REGROWTHS
            && self.held(s.points_after, s.t)
        {
            self.regrow(s.after, s.points_after, s.t);
        }
    }

    fn interrupt(&mut self) -> bool {
        std::mem::take(&mut self.due)
    }
}

/// How a route was regrown ([`regrow_plan`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Regrown {
    /// Repaired: the old plan's regions that no new box meets kept as they are, those it meets
    /// regrown from their own seeds around it, the start's and goal's grown as always, and the
    /// route searched among them, automatic seeding filling only the gaps
    /// ([`crate::route::plan_warm`]).
    Repaired {
        /// Old regions kept as they were.
        kept: usize,
        /// Old regions a new box met, regrown from their seeds (those whose seed it covers
        /// are dropped).
        regrown: usize,
    },
    /// Planned from scratch: a per-body plan, or no whole-robot route from the repair.
    Replanned,
}

/// The problem and plan after `boxes` appear in `p`'s scene with the robot at `q`, `plan`
/// being the route in force: repaired where it can be ([`Regrown::Repaired`]; a region is
/// kept when [`crate::regions::saved::check_region`] finds it the regions' margin from every
/// new box: it already kept the scene's own obstacles), else planned anew from scratch.
pub fn regrow_plan<const D: usize>(
    p: &Problem<D>,
    plan: &Plan<D>,
    boxes: &[(Vector<D>, Vector<D>)],
    q: &Config<D>,
) -> crate::error::Result<(Problem<D>, Plan<D>, Regrown)> {
    let fresh = p.with_boxes(boxes, q.clone())?;
    if plan.per_body.is_none() && !plan.regions.is_empty() {
        let mut only_new = crate::scene::Scene::new(p.scene.lower, p.scene.upper)?;
        for (k, (a, b)) in boxes.iter().enumerate() {
            only_new.add_box(*a, *b, &format!("boxes[{k}]"))?;
        }
        let mut qp = mra_qp::QpWorkspace::new(2 * D, 64);
        let mut inflator = crate::regions::Inflator::new();
        let iris = p.route.iris;
        // the route's own regions (each one once): the rest of the old graph would only cost
        // transition checks
        let mut route = plan.route.clone();
        route.sort_unstable();
        route.dedup();
        let (mut warm, mut regrown) = (Vec::new(), 0);
        // where each old region went among the warm ones, if it was kept as it was
        let mut kept_as = vec![None; plan.regions.len()];
        for &i in &route {
            let r = &plan.regions[i];
            if crate::regions::saved::check_region(r, &only_new, iris.margin, "region", &mut qp)
                .is_ok()
            {
                kept_as[i] = Some(warm.len());
                warm.push(r.clone());
                continue;
            }
            // a region a box meets: regrown from its own seed (seeds moved off the box as
            // well made the search slower, not surer: the ROS 2 test's regrowth went from
            // 15 ms to 1.5 s)
            if let Ok(r2) = inflator.inflate(&fresh.scene, &r.seed, &iris) {
                warm.push(r2);
                regrown += 1;
            }
        }
        // the old route's transition states between two kept regions (the planner checks
        // each against both sets again before it takes it)
        let witnesses: Vec<(usize, usize, Config<D>)> = plan
            .route
            .windows(2)
            .zip(&plan.waypoints)
            .filter_map(|(w, q)| Some((kept_as[w[0]]?, kept_as[w[1]]?, q.clone())))
            .collect();
        let kept = warm.len() - regrown;
        let keep = crate::route::KeepRows {
            self_pairs: fresh.self_collision.clone(),
            floor: fresh.floor.clone(),
        };
        let mut settings = fresh.route;
        // the old plan's safe-set kind: its regions were grown for it
        settings.safe_set = plan.safe_set;
        if let Ok(repaired) = crate::route::plan_warm(
            &fresh.scene,
            &fresh.robot.holonomic_twin(),
            &fresh.start,
            &fresh.goal,
            &warm,
            &witnesses,
            &settings,
            &keep,
        ) {
            return Ok((fresh, repaired, Regrown::Repaired { kept, regrown }));
        }
    }
    let plan = super::plan_problem(&fresh)?;
    Ok((fresh, plan, Regrown::Replanned))
}
