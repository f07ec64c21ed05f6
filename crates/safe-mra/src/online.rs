//! The filter in a real robot's control loop: a plan's safe sets and rows, one filtered
//! command per measured state (Algorithm 1 with the state measured rather than simulated). The
//! ROS 2 node (`crates/ros2`) is a thin layer over this; the module does no I/O and, after
//! [`OnlineFilter::new`], does not allocate per step.
//!
//! # What one step does, and where it fails closed
//! 1. The measured configuration's edge points. A non-finite configuration is refused.
//! 2. The safe set: the route's next set as soon as the robot is inside it (every body, with
//!    its radius, and every provider's rows of that region: Algorithm 1's switching rule), else
//!    the current one, else any set of the route that holds the robot (it was pushed back, or
//!    started elsewhere). In no set: refused ([`Refusal::OutsideEverySet`]).
//! 3. The MRA CBF-QP (eq. 12) on the nominal, scaled into the input box along its direction
//!    first, with the barrier margin and, where that is infeasible, without it (as the
//!    simulator does). Anything but an optimal solution is refused.
//! 4. The step guard certifies the command for the time it may stay in force, `hold` (the
//!    node's watchdog zeroes a command two periods after the state that caused it), halving it
//!    until it does, stopping where nothing does.
//!
//! A refused step's command is zero: every barrier row holds at `u = 0` (the robot stays where
//! it is), so stopping is always safe for a static world.

use crate::control::{FilterParams, FilterStatus, SafetyFilter, StepGuard, StepOutcome};
use crate::error::{Error, Result};
use crate::geometry::{Ellipsoid, Polytope, SafeSet, Vector};
use crate::kinematics::{Config, Kinematics, Robot};
use crate::pipeline::{RunRows, run_rows};
use crate::route::{Plan, SafeSetKind};
use crate::scenario::Problem;
use std::fmt;

/// One safe set of the route, as the plan keeps it.
#[derive(Clone, Debug)]
pub enum RouteSet<const D: usize> {
    /// A region's polytope.
    Polytope(Polytope<D>),
    /// A region's inscribed ellipsoid (the paper's safe set).
    Ellipsoid(Ellipsoid<D>),
}

macro_rules! either {
    ($s:expr, $x:ident => $e:expr) => {
        match $s {
            RouteSet::Polytope($x) => $e,
            RouteSet::Ellipsoid($x) => $e,
        }
    };
}

impl<const D: usize> SafeSet<D> for RouteSet<D> {
    fn barriers(&self) -> usize {
        either!(self, s => s.barriers())
    }
    fn barrier_at(&self, j: usize, x: &Vector<D>) -> f64 {
        either!(self, s => s.barrier_at(j, x))
    }
    fn gradient_at(&self, j: usize, x: &Vector<D>) -> Vector<D> {
        either!(self, s => s.gradient_at(j, x))
    }
    fn barrier_and_gradient(&self, j: usize, x: &Vector<D>) -> (f64, Vector<D>) {
        either!(self, s => s.barrier_and_gradient(j, x))
    }
    fn min_barrier(&self, x: &Vector<D>) -> f64 {
        either!(self, s => s.min_barrier(x))
    }
    fn barrier_margin(&self, r: f64) -> f64 {
        either!(self, s => s.barrier_margin(r))
    }
    fn clearance_bound(&self, x: &Vector<D>) -> f64 {
        either!(self, s => s.clearance_bound(x))
    }
    fn boundary_distance(&self, x: &Vector<D>) -> f64 {
        either!(self, s => s.boundary_distance(x))
    }
}

impl<const D: usize> RouteSet<D> {
    /// Whether the box `[lo, hi]` may meet the set: `false` only when it certainly does not (a
    /// polytope: every corner of the box beyond one face; an ellipsoid: their bounding boxes
    /// apart). A set this says `false` of for every new obstacle is still obstacle-free.
    pub fn may_touch_box(&self, lo: &Vector<D>, hi: &Vector<D>) -> bool {
        match self {
            RouteSet::Polytope(p) => !p.normals.iter().zip(&p.offsets).any(|(a, b)| {
                // the box's corner least beyond the face: the smallest a . v over the box
                let least: f64 = (0..D)
                    .map(|k| a[k] * if a[k] > 0.0 { lo[k] } else { hi[k] })
                    .sum();
                least > *b
            }),
            RouteSet::Ellipsoid(e) => {
                let (elo, ehi) = e.bounding_box();
                (0..D).all(|k| lo[k] <= ehi[k] && elo[k] <= hi[k])
            }
        }
    }
}

/// Why a step's command is zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Refusal {
    /// The configuration was not finite, or had the wrong number of joints.
    BadState,
    /// No safe set of the route holds the robot.
    OutsideEverySet,
    /// The QP ended otherwise than optimal, with and without the barrier margin.
    NotOptimal(FilterStatus),
    /// The filter refused its input (a non-finite nominal, a row it could not evaluate).
    Rejected,
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Refusal::BadState => write!(f, "the configuration is not finite or incomplete"),
            Refusal::OutsideEverySet => write!(f, "the robot is outside every safe set"),
            Refusal::NotOptimal(s) => write!(f, "the QP is not optimal ({s:?})"),
            Refusal::Rejected => write!(f, "the filter refused the nominal or a row"),
        }
    }
}

/// What one step did.
#[derive(Clone, Copy, Debug)]
pub struct StepReport {
    /// Why the command is zero, if it was refused.
    pub refusal: Option<Refusal>,
    /// How the QP ended (`Optimal` when refused before solving).
    pub status: FilterStatus,
    /// The route's safe set in force.
    pub region: usize,
    /// The smallest barrier `H(x_i)` less each body's radius, over the edge points, in the set
    /// in force (`>= 0`: every body inside); NaN when refused before it was evaluated.
    pub min_barrier: f64,
    /// CBF rows active at the solution.
    pub active: usize,
    /// What the step guard did with the QP's command.
    pub guard: StepOutcome,
}

/// A plan's safe sets and rows around one filter, stepped with measured states (see the
/// module docs).
pub struct OnlineFilter<const D: usize> {
    robot: Robot<D>,
    sets: Vec<RouteSet<D>>,
    waypoints: Vec<Config<D>>,
    rows: RunRows<D>,
    filter: SafetyFilter<D>,
    guard: StepGuard<D>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    alpha: f64,
    margin: f64,
    gain: f64,
    hold: f64,
    region: usize,
    points: Vec<Vector<D>>,
    nominal: Vec<f64>,
    u: Vec<f64>,
}

impl<const D: usize> OnlineFilter<D> {
    /// The filter for `p` along `plan` (its route's sets and waypoints, the scenario's rows,
    /// input box, CBF gain and margin), each command certified for `hold` seconds.
    pub fn new(p: &Problem<D>, plan: &Plan<D>, hold: f64) -> Result<Self> {
        if !(hold > 0.0 && hold.is_finite()) {
            return Err(Error::invalid("hold", format!("must be > 0 s, got {hold}")));
        }
        let sets: Vec<RouteSet<D>> = plan
            .route
            .iter()
            .map(|&i| {
                let r = plan.regions.get(i).ok_or_else(|| {
                    Error::invalid("route", format!("names region {i}, but there are fewer"))
                })?;
                Ok(match plan.safe_set {
                    SafeSetKind::Polytope => RouteSet::Polytope(r.polytope.clone()),
                    SafeSetKind::Ellipsoid | SafeSetKind::Auto => {
                        RouteSet::Ellipsoid(r.ellipsoid.clone())
                    }
                })
            })
            .collect::<Result<_>>()?;
        if sets.is_empty() || plan.waypoints.len() != sets.len() {
            return Err(Error::invalid(
                "route",
                format!(
                    "{} sets and {} waypoints: one waypoint per set is needed",
                    sets.len(),
                    plan.waypoints.len()
                ),
            ));
        }
        let robot = p.robot.clone();
        let (lo, hi) = crate::sim::input_box(&robot, &p.sim);
        let n = robot.edge_points();
        let m = robot.inputs();
        let mut rows = run_rows(p, plan)?;
        for pr in rows.providers().iter_mut() {
            pr.enter(0);
        }
        Ok(OnlineFilter {
            filter: SafetyFilter::new(&robot),
            guard: StepGuard::new(&robot),
            sets,
            waypoints: plan.waypoints.clone(),
            rows,
            lo,
            hi,
            alpha: p.sim.alpha,
            margin: p.sim.barrier_margin,
            gain: p.sim.gain,
            hold,
            region: 0,
            points: vec![Vector::<D>::zeros(); n],
            nominal: vec![0.0; m],
            u: vec![0.0; m],
            robot,
        })
    }

    /// The scenario time of the coming steps (s): where its moving obstacles are.
    pub fn set_time(&mut self, t: f64) {
        for pr in self.rows.providers().iter_mut() {
            pr.at_time(t);
        }
    }

    /// The robot.
    pub fn robot(&self) -> &Robot<D> {
        &self.robot
    }

    /// The route's safe sets, in order.
    pub fn sets(&self) -> &[RouteSet<D>] {
        &self.sets
    }

    /// The route's set in force.
    pub fn region(&self) -> usize {
        self.region
    }

    /// The command of the last step (zero before the first, and after a refusal).
    pub fn command(&self) -> &[f64] {
        &self.u
    }

    /// The scenario's own nominal along the route: proportional (gain `controller.gain`) to
    /// the waypoint of the set in force, as the simulator drives it
    /// ([`crate::control::proportional`]). For a loop without a planner of its own.
    pub fn route_nominal(&self, q: &Config<D>, out: &mut [f64]) {
        let target = &self.waypoints[self.region];
        crate::control::proportional(&self.robot, q, target, self.gain, out);
    }

    /// Whether the robot at `self.points` is inside route set `k`: every body in the set and
    /// every provider's rows of region `k` satisfied.
    fn holds(&mut self, k: usize) -> bool {
        let set = &self.sets[k];
        let inside = self
            .points
            .iter()
            .enumerate()
            .all(|(i, p)| set.slack(p, self.robot.point_radius(i)) >= 0.0);
        inside
            && self
                .rows
                .providers()
                .iter()
                .all(|pr| pr.admits(k, &self.points))
    }

    fn enter(&mut self, k: usize) {
        self.region = k;
        for pr in self.rows.providers().iter_mut() {
            pr.enter(k);
        }
    }

    /// Algorithm 1's switching rule on a measured state: onwards while the next set holds the
    /// robot; else the set in force; else the nearest set of the route (by index, later ones
    /// first) that holds it. `false` when none does.
    fn choose_region(&mut self) -> bool {
        let n = self.sets.len();
        while self.region + 1 < n && self.holds(self.region + 1) {
            self.enter(self.region + 1);
        }
        if self.holds(self.region) {
            return true;
        }
        let here = self.region;
        let found = (1..n)
            .flat_map(|d| [here.checked_add(d), here.checked_sub(d)])
            .flatten()
            .find(|&k| k < n && self.holds(k));
        match found {
            Some(k) => {
                self.enter(k);
                true
            }
            None => false,
        }
    }

    fn refuse(&mut self, refusal: Refusal, status: FilterStatus, min_barrier: f64) -> StepReport {
        self.u.iter_mut().for_each(|v| *v = 0.0);
        StepReport {
            refusal: Some(refusal),
            status,
            region: self.region,
            min_barrier,
            active: 0,
            guard: StepOutcome::Stopped,
        }
    }

    /// One control step at the measured configuration `q` with the nominal input `nominal`
    /// (`u = (base inputs, joint rates)`, [`Kinematics::inputs`] long): the command is
    /// [`command`](Self::command) afterwards (see the module docs for what is refused).
    pub fn step(&mut self, q: &Config<D>, nominal: &[f64]) -> StepReport {
        let ok_state = q.joints.len() == self.robot.joint_count() && q.is_finite();
        if !ok_state || nominal.len() != self.u.len() {
            return self.refuse(Refusal::BadState, FilterStatus::Optimal, f64::NAN);
        }
        self.robot.positions(q, &mut self.points);
        if !self.choose_region() {
            return self.refuse(Refusal::OutsideEverySet, FilterStatus::Optimal, f64::NAN);
        }
        let set = &self.sets[self.region];
        let min_barrier = self
            .points
            .iter()
            .enumerate()
            .map(|(i, p)| set.slack(p, self.robot.point_radius(i)))
            .fold(f64::INFINITY, f64::min);
        self.nominal.copy_from_slice(nominal);
        crate::sim::scale_into_box(&mut self.nominal, &self.lo, &self.hi);
        let limits = self.lo.iter().any(|v| v.is_finite());
        let params = FilterParams {
            alpha: self.alpha,
            weights: None,
            lower: limits.then_some(&self.lo[..]),
            upper: limits.then_some(&self.hi[..]),
            margin: self.margin,
        };
        let mut providers = self.rows.providers();
        let solved = solve(
            &mut self.filter,
            &self.robot,
            q,
            set,
            &mut providers,
            &self.nominal,
            &params,
            &mut self.u,
        );
        let (status, active) = match solved {
            Ok((FilterStatus::Optimal, active)) => (FilterStatus::Optimal, active),
            Ok((s, _)) => {
                drop(providers);
                return self.refuse(Refusal::NotOptimal(s), s, min_barrier);
            }
            Err(_) => {
                drop(providers);
                return self.refuse(Refusal::Rejected, FilterStatus::Optimal, min_barrier);
            }
        };
        let guard = self.guard.certify_with(
            &self.robot,
            q,
            &self.filter.kinematics().points,
            &mut self.u,
            set,
            &mut providers,
            self.hold,
        );
        StepReport {
            refusal: None,
            status,
            region: self.region,
            min_barrier,
            active,
            guard,
        }
    }
}

/// The QP with the barrier margin and, where that is not optimal, without it (the simulator's
/// rule): its status and active rows, the solution in `u`.
#[allow(clippy::too_many_arguments)]
fn solve<const D: usize>(
    filter: &mut SafetyFilter<D>,
    robot: &Robot<D>,
    q: &Config<D>,
    set: &RouteSet<D>,
    providers: &mut [&mut dyn crate::control::ConstraintProvider<D>],
    nominal: &[f64],
    params: &FilterParams<'_>,
    u: &mut [f64],
) -> Result<(FilterStatus, usize)> {
    let out = filter.filter_with(robot, q, set, providers, nominal, params)?;
    if out.status != FilterStatus::Optimal && params.margin > 0.0 {
        let plain = FilterParams {
            margin: 0.0,
            ..*params
        };
        let out = filter.filter_with(robot, q, set, providers, nominal, &plain)?;
        u.copy_from_slice(out.u);
        return Ok((out.status, out.active.len()));
    }
    u.copy_from_slice(out.u);
    Ok((out.status, out.active.len()))
}
