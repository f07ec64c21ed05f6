//! Algorithm 1 of the paper, as written, plus the sampled-data guard and deadlock recovery.
//!
//! For each region `C_k` on the route: the nominal `K = gain (X_(k+1) - q)` towards the next
//! waypoint, the MRA CBF-QP against `C_k`, the step guard, integrate over `dt`; switch to the next
//! region when every edge point is within `delta_2` of the waypoint's edge points (and inside
//! `C_{k+1}`); stop when every edge point is within `delta_1` of the goal's, or after `I` steps in
//! one region. Distances `|X - Y|` are the largest edge-point distance, in metres.
//!
//! The step loop ([`simulate`]) is split from region switching (`Route` keeps the targets)
//! and deadlock recovery (`recovery.rs`). Every step is handed to an [`Observer`] (the
//! independent verifier in [`pipeline`](crate::pipeline)) before the bounded
//! [`Trajectory`] decides whether to keep it, so safety checks see every step of a run of any
//! length.

mod record;
mod recovery;

pub use record::{RECORD_BUDGET_BYTES, Trajectory};

use crate::control::{
    ConstraintProvider, FilterParams, FilterStatus, SafetyFilter, StepGuard, StepOutcome,
    proportional,
};
use crate::error::{Error, Result};
use crate::geometry::{SafeSet, Vector};
use crate::kinematics::{Config, Kinematics};
use crate::transition::TransitionSolver;
use record::{StepRecord, TimeHistogram};
use recovery::{Stall, detour};
use std::fmt;
use std::time::Instant;

/// Steps at most in one region (`controller.max_steps_per_region`).
pub const MAX_STEPS_PER_REGION: usize = 10_000_000;
/// Steps at most in one run, whatever the route's length: at about a microsecond per step a
/// run stays within a minute.
pub const MAX_TOTAL_STEPS: usize = 50_000_000;

/// Settings of Algorithm 1: the scenario's `[controller]` table (every key optional, unknown keys
/// are errors).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimSettings {
    /// Proportional gain of the nominal controller.
    pub gain: f64,
    /// `alpha(h) = alpha h`.
    pub alpha: f64,
    /// Sample time (s).
    pub dt: f64,
    /// delta_1 (m).
    pub goal_tolerance: f64,
    /// delta_2 (m).
    pub waypoint_tolerance: f64,
    /// I: steps at most in one region.
    pub max_steps_per_region: usize,
    /// Bound on each base velocity component (m/s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_base_speed: Option<f64>,
    /// Moving obstacles' speeds are known to within this (m/s): the robust term of their
    /// rows (default 0).
    #[serde(skip_serializing_if = "is_zero")]
    pub moving_speed_error: f64,
    /// Bound on each joint rate (rad/s or m/s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_joint_rate: Option<f64>,
    /// Barrier margin `h0` of the CBF rows ([`FilterParams::margin`]): the arm settles at
    /// `H = h0` rather than on the boundary, where the step guard would have to stop it. Must be
    /// below the transition margin (`[regions] margin`, 0.02).
    pub barrier_margin: f64,
    /// The goal is reached only when every joint is also within this of its goal value (rad,
    /// or m for a prismatic joint): a goal given as joints (MoveIt's joint constraints) is met
    /// joint by joint, not only by the edge points (a turn about the tool axis moves none of
    /// them). `None`: the edge points alone, as the paper.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goal_joint_tolerance: Option<f64>,
    /// The nominal moves at least this fraction of the input box's speed (its fastest input at
    /// that fraction of its bound, the direction kept) until it would land on the waypoint
    /// within one step: a proportional controller's exponential tail near each waypoint is
    /// most of a run with many waypoints (MotionBenchMaker's: a third of the steps below 0.1
    /// rad/s). `0` (the default): the paper's proportional controller. The inputs with a
    /// finite bound set how far (all are scaled alike; with none bounded the nominal stays as
    /// it is); the filter and the step guard still have the last word.
    #[serde(skip_serializing_if = "is_zero")]
    pub min_speed_fraction: f64,
    /// Scale the nominal input uniformly into the input box (instead of leaving the clipping
    /// to the QP, which clips each component on its own and so bends a straight joint-space
    /// path): set for a configuration-space route, whose per-body sets hold its straight
    /// segments. Not a file key.
    #[serde(skip)]
    pub nominal_in_box: bool,
    /// With moving obstacles (issue 24): when the robot has made no progress toward the goal
    /// for this long (s) while a moving obstacle holds it, the route ahead is regrown around
    /// the moving obstacles from where it stands ([`crate::pipeline::execute`]). Default 1 s;
    /// a value beyond the run's length waits for the way to clear instead.
    pub regrow_after: f64,
    /// The time of step 0 (s): a run continued from another's last state, as after a
    /// regrowth. Not a file key.
    #[serde(skip)]
    pub start_time: f64,
    /// The index of step 0. Not a file key.
    #[serde(skip)]
    pub start_step: usize,
}

impl Default for SimSettings {
    fn default() -> Self {
        SimSettings {
            gain: 1.0,
            alpha: 1.0,
            dt: 0.01,
            goal_tolerance: 0.01,
            waypoint_tolerance: 0.01,
            max_steps_per_region: 5000,
            max_base_speed: None,
            moving_speed_error: 0.0,
            max_joint_rate: None,
            barrier_margin: 0.002,
            goal_joint_tolerance: None,
            nominal_in_box: false,
            min_speed_fraction: 0.0,
            regrow_after: 1.0,
            start_time: 0.0,
            start_step: 0,
        }
    }
}

fn positive(v: f64, field: &str) -> Result<()> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            format!("must be a positive finite number, got {v}"),
        ))
    }
}

impl SimSettings {
    /// Checks every value (`field` prefix: `controller`).
    pub fn validate(&self) -> Result<()> {
        positive(self.gain, "controller.gain")?;
        positive(self.alpha, "controller.alpha")?;
        positive(self.dt, "controller.dt")?;
        positive(self.goal_tolerance, "controller.goal_tolerance")?;
        positive(self.waypoint_tolerance, "controller.waypoint_tolerance")?;
        if !(1..=MAX_STEPS_PER_REGION).contains(&self.max_steps_per_region) {
            return Err(Error::invalid(
                "controller.max_steps_per_region",
                format!(
                    "must be between 1 and {MAX_STEPS_PER_REGION}, got {}",
                    self.max_steps_per_region
                ),
            ));
        }
        if let Some(v) = self.max_base_speed {
            positive(v, "controller.max_base_speed")?;
        }
        if let Some(v) = self.max_joint_rate {
            positive(v, "controller.max_joint_rate")?;
        }
        if !(self.moving_speed_error >= 0.0 && self.moving_speed_error.is_finite()) {
            return Err(Error::invalid(
                "controller.moving_speed_error",
                format!("must be >= 0 m/s, got {}", self.moving_speed_error),
            ));
        }
        if let Some(v) = self.goal_joint_tolerance {
            positive(v, "controller.goal_joint_tolerance")?;
        }
        if !(0.0..=1.0).contains(&self.min_speed_fraction) {
            return Err(Error::invalid(
                "controller.min_speed_fraction",
                format!("must be within [0, 1], got {}", self.min_speed_fraction),
            ));
        }
        positive(self.regrow_after, "controller.regrow_after")?;
        if !self.start_time.is_finite() {
            return Err(Error::invalid(
                "controller.start_time",
                format!("must be finite, got {}", self.start_time),
            ));
        }
        if !(0.0..0.02).contains(&self.barrier_margin) {
            return Err(Error::invalid(
                "controller.barrier_margin",
                format!(
                    "must be in [0, 0.02) (below the transition margin), got {}",
                    self.barrier_margin
                ),
            ));
        }
        Ok(())
    }
}

/// Why a simulation stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum StopReason {
    /// Every edge point ended within delta_1 of the goal's.
    ReachedGoal,
    /// `I` steps in one region without reaching its waypoint.
    StepBudget {
        /// The waypoint aimed at (1-based).
        waypoint: usize,
        /// Route regions.
        regions: usize,
        /// `I`.
        budget: usize,
        /// Largest edge-point distance to the waypoint at the end (m).
        distance: f64,
    },
    /// The run used [`MAX_TOTAL_STEPS`].
    TotalStepBudget {
        /// Steps taken.
        steps: usize,
    },
    /// Stalled, and no detour moves the arm.
    Deadlock {
        /// The route region (1-based).
        region: usize,
        /// Route regions.
        regions: usize,
    },
    /// The safety filter rejected its input (for instance a configuration that is not finite).
    FilterRejected(Error),
    /// The observer asked to stop ([`Observer::interrupt`]): a new route is to take over
    /// from here.
    Interrupted,
}

impl fmt::Display for StopReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StopReason::ReachedGoal => write!(f, "reached the goal"),
            StopReason::StepBudget {
                waypoint,
                regions,
                budget,
                distance,
            } => write!(
                f,
                "did not reach waypoint {waypoint} of {regions} within {budget} steps (I); {distance:.4} m away"
            ),
            StopReason::TotalStepBudget { steps } => write!(
                f,
                "stopped after {steps} steps, the most one run may take ({MAX_TOTAL_STEPS})"
            ),
            StopReason::Deadlock { region, regions } => write!(
                f,
                "deadlock in route region {region} of {regions}: no detour found"
            ),
            StopReason::FilterRejected(e) => {
                write!(f, "stopped: the safety filter rejected its input ({e})")
            }
            StopReason::Interrupted => write!(f, "interrupted for a new route"),
        }
    }
}

/// What happened in a simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct SimReport {
    /// Why it stopped.
    pub stop: StopReason,
    /// Control steps taken.
    pub steps: usize,
    /// Simulated time at the end (s; counted from 0 also for a run continued from another's
    /// state, [`SimSettings::start_time`]).
    pub sim_time_s: f64,
    /// Smallest barrier value over every edge point and step, against the region in force.
    pub min_barrier: f64,
    /// Median filter time per step (microseconds; exact to 1 %).
    pub qp_median_us: f64,
    /// Largest filter time (microseconds).
    pub qp_max_us: f64,
    /// QPs that were not solved to optimality (the arm was stopped for that step).
    pub qp_infeasible: usize,
    /// Steps whose input the sampled-data guard scaled down.
    pub guard_scaled: usize,
    /// Steps the guard stopped.
    pub guard_stopped: usize,
    /// Stalls detected.
    pub stalls: usize,
    /// Stalls recovered from.
    pub recoveries: usize,
    /// Route regions entered.
    pub regions_visited: usize,
    /// With moving obstacles: the wall time of each regrowth of the route ahead (ms), in
    /// order, those that found no route too ([`crate::pipeline::execute`]).
    pub regrow_ms: Vec<f64>,
    /// Regrowths that found no route (the robot went on with the one it had).
    pub regrow_failed: usize,
}

impl SimReport {
    /// Adds `next`, the report of a run continued from this one's last state: counts add up,
    /// the stop and the end time are `next`'s. The median step time is the two medians'
    /// mean weighted by their steps (an estimate: the histograms are not kept).
    pub fn append(&mut self, next: SimReport) {
        let (a, b) = (self.steps as f64, next.steps as f64);
        if a + b > 0.0 {
            self.qp_median_us = (self.qp_median_us * a + next.qp_median_us * b) / (a + b);
        }
        self.stop = next.stop;
        self.steps += next.steps;
        self.sim_time_s = next.sim_time_s;
        self.min_barrier = self.min_barrier.min(next.min_barrier);
        self.qp_max_us = self.qp_max_us.max(next.qp_max_us);
        self.qp_infeasible += next.qp_infeasible;
        self.guard_scaled += next.guard_scaled;
        self.guard_stopped += next.guard_stopped;
        self.stalls += next.stalls;
        self.recoveries += next.recoveries;
        self.regions_visited += next.regions_visited;
        self.regrow_ms.extend(next.regrow_ms);
        self.regrow_failed += next.regrow_failed;
    }

    /// Whether the goal was reached.
    pub fn reached_goal(&self) -> bool {
        self.stop == StopReason::ReachedGoal
    }

    /// What happened, in words.
    pub fn message(&self) -> String {
        self.stop.to_string()
    }
}

/// One simulated step, as an [`Observer`] sees it.
#[derive(Debug)]
pub struct StepView<'a, const D: usize> {
    /// Step index (0 is the start).
    pub step: usize,
    /// Time after the step (s).
    pub t: f64,
    /// Route region in force.
    pub region: usize,
    /// Configuration before the step.
    pub before: &'a Config<D>,
    /// Configuration after the step.
    pub after: &'a Config<D>,
    /// Edge points before the step.
    pub points_before: &'a [Vector<D>],
    /// Edge points after the step.
    pub points_after: &'a [Vector<D>],
    /// The input held over the step.
    pub u: &'a [f64],
    /// The step's length (s).
    pub dt: f64,
}

/// Receives a simulation's progress and every step.
pub trait Observer<const D: usize> {
    /// Entering route region `k` of `n`.
    fn on_region(&mut self, k: usize, n: usize) {
        let _ = (k, n);
    }
    /// A step was taken (also called once for step 0, with `before == after`).
    fn on_step(&mut self, step: &StepView<'_, D>) {
        let _ = step;
    }
    /// Asked after every step seen: `true` stops the run at the state just seen
    /// ([`StopReason::Interrupted`]).
    fn interrupt(&mut self) -> bool {
        false
    }
}

/// Observes nothing.
impl<const D: usize> Observer<D> for () {}

/// The route's targets: each waypoint's edge points.
struct Route<const D: usize> {
    targets: Vec<Vec<Vector<D>>>,
}

impl<const D: usize> Route<D> {
    fn new(robot: &impl Kinematics<D>, waypoints: &[Config<D>]) -> Self {
        let n = robot.edge_points();
        let targets = waypoints
            .iter()
            .map(|w| {
                let mut p = vec![Vector::<D>::zeros(); n];
                robot.positions(w, &mut p);
                p
            })
            .collect();
        Route { targets }
    }

    /// The largest edge-point distance `|X - Y|` (paper's metric).
    fn distance(a: &[Vector<D>], b: &[Vector<D>]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max)
    }
}

/// Checks the inputs of [`simulate`].
fn check_inputs<const D: usize, S>(
    robot: &impl Kinematics<D>,
    sets: &[S],
    waypoints: &[Config<D>],
    start: &Config<D>,
    settings: &SimSettings,
) -> Result<()> {
    if sets.is_empty() {
        return Err(Error::invalid(
            "route",
            "is empty: at least one safe set is needed",
        ));
    }
    if waypoints.len() != sets.len() {
        return Err(Error::invalid(
            "waypoints",
            format!(
                "has {} entries, expected one per safe set ({})",
                waypoints.len(),
                sets.len()
            ),
        ));
    }
    let nj = robot.joint_count();
    for (i, w) in std::iter::once(start).chain(waypoints).enumerate() {
        let what = if i == 0 {
            "start".to_string()
        } else {
            format!("waypoints[{}]", i - 1)
        };
        crate::error::check_len(&format!("{what}.joints"), w.joints.len(), nj)?;
        if !w.is_finite() {
            return Err(Error::invalid(what, "must be finite"));
        }
    }
    settings.validate()
}

/// Runs Algorithm 1 for `robot` from `start` through `sets` (the route's safe sets, in order)
/// and `waypoints` (transition states, then the goal; one per set). Every step goes to
/// `observer`. Inconsistent inputs (no sets, a waypoint count that does not match, wrong
/// lengths, bad settings) are errors.
pub fn simulate<const D: usize, R: Kinematics<D>, S: SafeSet<D>>(
    robot: &R,
    sets: &[S],
    waypoints: &[Config<D>],
    start: &Config<D>,
    settings: &SimSettings,
    observer: &mut dyn Observer<D>,
) -> Result<(Trajectory<D>, SimReport)> {
    simulate_with(robot, sets, &mut [], waypoints, start, settings, observer)
}

/// [`simulate`] with the rows of constraint `providers` (self-collision pairs, ...) in every
/// control step's filter and step guard.
pub fn simulate_with<const D: usize, R: Kinematics<D>, S: SafeSet<D>>(
    robot: &R,
    sets: &[S],
    providers: &mut [&mut dyn ConstraintProvider<D>],
    waypoints: &[Config<D>],
    start: &Config<D>,
    settings: &SimSettings,
    observer: &mut dyn Observer<D>,
) -> Result<(Trajectory<D>, SimReport)> {
    check_inputs(robot, sets, waypoints, start, settings)?;
    let n = robot.edge_points();
    let m = robot.inputs();
    let nj = robot.joint_count();
    let mut filter = SafetyFilter::new(robot);
    let mut guard = StepGuard::new(robot);
    let mut detour_solver = TransitionSolver::new(robot);
    let unicycle = robot.base_drive() == crate::kinematics::BaseDrive::Unicycle;
    let (lo, hi) = input_box(robot, settings);
    let limits = lo.iter().any(|v| v.is_finite());
    let params = FilterParams {
        alpha: settings.alpha,
        weights: None,
        lower: limits.then_some(&lo[..]),
        upper: limits.then_some(&hi[..]),
        margin: settings.barrier_margin,
    };
    // where the margin makes the QP infeasible (a point already inside it with no room to
    // move in), the paper's rows without it
    let plain = FilterParams {
        margin: 0.0,
        ..params
    };
    let route = Route::new(robot, waypoints);
    let mut traj = Trajectory::<D>::new(n, nj, m, RECORD_BUDGET_BYTES);
    let mut rep = SimReport {
        stop: StopReason::ReachedGoal,
        steps: 0,
        sim_time_s: 0.0,
        min_barrier: f64::INFINITY,
        qp_median_us: 0.0,
        qp_max_us: 0.0,
        qp_infeasible: 0,
        guard_scaled: 0,
        guard_stopped: 0,
        stalls: 0,
        recoveries: 0,
        regions_visited: 0,
        regrow_ms: Vec::new(),
        regrow_failed: 0,
    };
    let mut q = start.clone();
    let mut prev_q = start.clone();
    let mut pts = vec![Vector::<D>::zeros(); n];
    let mut prev_pts = vec![Vector::<D>::zeros(); n];
    let mut nominal = vec![0.0; m];
    let mut u = vec![0.0; m];
    let mut times = TimeHistogram::new();
    // per-step scratch, allocated once
    let mut aim_pts = vec![Vector::<D>::zeros(); n];
    let mut active: Vec<usize> = Vec::with_capacity(n);
    let mut barrier = vec![0.0; n];
    let mut distance = vec![0.0; n];
    let nreg = sets.len();
    let mut t = settings.start_time;
    let mut qp_us = 0.0;
    let window = ((1.0 / settings.dt).round() as usize).clamp(50, 1_000_000);
    robot.positions(&q, &mut pts);
    prev_pts.copy_from_slice(&pts);
    let mut region = 0;
    let mut stall = Stall::new(window);
    // a detour, when recovering from a stall: the configurations still to visit, the next last
    let mut aims: Vec<Config<D>> = Vec::new();
    let mut steps_here = 0;
    observer.on_region(0, nreg);
    rep.regions_visited = 1;
    let mut fresh = true; // the state reached has not been recorded yet
    loop {
        let set = &sets[region];
        let last = region + 1 == nreg;
        let d_target = Route::distance(&pts, &route.targets[region]);
        let at_goal = last
            && d_target <= settings.goal_tolerance
            && settings
                .goal_joint_tolerance
                .is_none_or(|tol| joints_within(robot, &q, &waypoints[region], tol));
        let stop = if at_goal {
            Some(StopReason::ReachedGoal)
        } else if rep.steps >= MAX_TOTAL_STEPS {
            Some(StopReason::TotalStepBudget { steps: rep.steps })
        } else if steps_here >= settings.max_steps_per_region {
            Some(StopReason::StepBudget {
                waypoint: region + 1,
                regions: nreg,
                budget: settings.max_steps_per_region,
                distance: d_target,
            })
        } else {
            None
        };
        if fresh {
            // the state reached (step 0: the start), against the region in force
            for (i, p) in pts.iter().enumerate() {
                barrier[i] = set.slack(p, robot.point_radius(i));
                distance[i] = set.boundary_distance(p);
                rep.min_barrier = rep.min_barrier.min(barrier[i]);
            }
            observer.on_step(&StepView {
                step: settings.start_step + rep.steps,
                t,
                region,
                before: &prev_q,
                after: &q,
                points_before: &prev_pts,
                points_after: &pts,
                u: &u,
                dt: if rep.steps == 0 { 0.0 } else { settings.dt },
            });
        }
        let stop = match stop {
            None if fresh && observer.interrupt() => Some(StopReason::Interrupted),
            s => s,
        };
        if fresh || stop.is_some() {
            fresh = false;
            let record = StepRecord {
                step: settings.start_step + rep.steps,
                t,
                region,
                base: &q.base,
                joints: &q.joints,
                points: &pts,
                u: &u,
                nominal: &nominal,
                barrier: &barrier,
                distance: &distance,
                qp_us,
                active: &active,
            };
            traj.offer(&record, stop.is_some());
        }
        if let Some(s) = stop {
            rep.stop = s;
            break;
        }
        // Algorithm 1's switching test. A unicycle switches as soon as every point is inside
        // the next set: the waypoint (planned for its omnidirectional twin) guides it there,
        // but a pose it may only reach by a long manoeuvre is not needed to be safe in the
        // next set, only being inside it is
        if !last
            && (d_target <= settings.waypoint_tolerance || unicycle)
            && pts
                .iter()
                .enumerate()
                .all(|(i, p)| sets[region + 1].slack(p, robot.point_radius(i)) >= 0.0)
            && providers.iter().all(|pr| pr.admits(region + 1, &pts))
        {
            region += 1;
            for pr in providers.iter_mut() {
                pr.enter(region);
            }
            rep.regions_visited = region + 1;
            observer.on_region(region, nreg);
            aims.clear();
            stall.reset();
            steps_here = 0;
            continue;
        }
        // deadlock detection and recovery
        let d_aim = match aims.last() {
            Some(a) => {
                robot.positions(a, &mut aim_pts);
                Route::distance(&pts, &aim_pts)
            }
            None => d_target,
        };
        if !aims.is_empty() && d_aim <= 5.0 * settings.waypoint_tolerance {
            aims.pop();
            stall.reset();
            if aims.is_empty() {
                rep.recoveries += 1;
            }
        } else if stall.update(d_aim) {
            rep.stalls += 1;
            match detour(&mut detour_solver, robot, set, &waypoints[region], &q) {
                Some(mut d) => {
                    d.reverse();
                    aims = d;
                }
                None => {
                    rep.stop = StopReason::Deadlock {
                        region: region + 1,
                        regions: nreg,
                    };
                    break;
                }
            }
        }
        // one control step: nominal, CBF-QP, step guard, integrate
        let goal_of_step = aims.last().unwrap_or(&waypoints[region]);
        proportional(robot, &q, goal_of_step, settings.gain, &mut nominal);
        if settings.nominal_in_box {
            scale_into_box(&mut nominal, &lo, &hi);
        }
        if settings.min_speed_fraction > 0.0 {
            // at most landing on the aim in one step: `gain * s * dt <= 1`
            let landing = 1.0 / (settings.gain * settings.dt);
            raise_toward_box(&mut nominal, &lo, &hi, settings.min_speed_fraction, landing);
        }
        for pr in providers.iter_mut() {
            pr.at_time(t);
        }
        let t0 = Instant::now();
        let mut out = filter.filter_with(robot, &q, set, providers, &nominal, &params);
        if matches!(&out, Ok(o) if o.status != FilterStatus::Optimal) && params.margin > 0.0 {
            out = filter.filter_with(robot, &q, set, providers, &nominal, &plain);
        }
        let out = match out {
            Ok(out) => out,
            Err(e) => {
                rep.stop = StopReason::FilterRejected(e);
                break;
            }
        };
        qp_us = t0.elapsed().as_secs_f64() * 1e6;
        times.add(qp_us);
        if out.status != FilterStatus::Optimal {
            rep.qp_infeasible += 1;
        }
        u.copy_from_slice(out.u);
        active.clear();
        active.extend_from_slice(out.active);
        match guard.certify_with(
            robot,
            &q,
            &filter.kinematics().points,
            &mut u,
            set,
            providers,
            settings.dt,
        ) {
            StepOutcome::Full => {}
            StepOutcome::Scaled(_) => rep.guard_scaled += 1,
            StepOutcome::Stopped => rep.guard_stopped += 1,
        }
        prev_q.copy_from(&q);
        prev_pts.copy_from_slice(&pts);
        q.copy_from(guard.next());
        pts.copy_from_slice(guard.next_points());
        t += settings.dt;
        steps_here += 1;
        rep.steps += 1;
        fresh = true;
    }
    rep.sim_time_s = t;
    rep.qp_median_us = times.median();
    rep.qp_max_us = times.max();
    Ok((traj, rep))
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// The input box `[lo, hi]` of every control step: the settings' base speed and joint rate,
/// and the robot's own joint rate limits (`+-inf` where none applies).
pub fn input_box<const D: usize>(
    robot: &impl Kinematics<D>,
    settings: &SimSettings,
) -> (Vec<f64>, Vec<f64>) {
    let m = robot.inputs();
    let n1 = m - robot.joint_count();
    let (mut lo, mut hi) = (vec![f64::NEG_INFINITY; m], vec![f64::INFINITY; m]);
    for j in 0..m {
        let lim = if j < n1 {
            settings.max_base_speed.unwrap_or(f64::INFINITY)
        } else {
            settings
                .max_joint_rate
                .unwrap_or(f64::INFINITY)
                .min(robot.joint_rate_limit(j - n1))
        };
        lo[j] = -lim;
        hi[j] = lim;
    }
    (lo, hi)
}

/// Every joint of `q` within `tol` of `goal`'s (an unbounded angle by its wrapped difference).
fn joints_within<const D: usize, R: Kinematics<D>>(
    robot: &R,
    q: &Config<D>,
    goal: &Config<D>,
    tol: f64,
) -> bool {
    (0..q.joints.len()).all(|j| {
        let d = goal.joints[j] - q.joints[j];
        let d = if robot.joint_wraps(j) {
            crate::kinematics::wrap_angle(d)
        } else {
            d
        };
        d.abs() <= tol
    })
}

/// Scales `u` up by one factor, at most `cap`, so that its fastest component (relative to its
/// bound in the box `[lo, hi]` around 0) is at `fraction` of its bound; never down. Inputs
/// whose bound on their side is infinite do not count; if all are, `u` is left as it is.
pub fn raise_toward_box(u: &mut [f64], lo: &[f64], hi: &[f64], fraction: f64, cap: f64) {
    let room = box_room(u, lo, hi);
    if !room.is_finite() {
        return;
    }
    let s = (fraction * room).min(cap);
    if s > 1.0 {
        u.iter_mut().for_each(|v| *v *= s);
    }
}

/// Scales `u` by one factor in `(0, 1]` so that it lies in the box `[lo, hi]` (a box around
/// 0): its direction is kept.
pub fn scale_into_box(u: &mut [f64], lo: &[f64], hi: &[f64]) {
    let s = box_room(u, lo, hi);
    if s < 1.0 {
        u.iter_mut().for_each(|v| *v *= s);
    }
}

/// The factor that puts `u`'s fastest component (relative to its bound in the box `[lo, hi]`
/// around 0) on its bound; components whose bound on their side is infinite or not beyond 0
/// do not count (infinite when none does).
fn box_room(u: &[f64], lo: &[f64], hi: &[f64]) -> f64 {
    let mut room = f64::INFINITY;
    for ((v, l), h) in u.iter().zip(lo).zip(hi) {
        let bound = if *v > 0.0 { *h } else { -*l };
        if *v != 0.0 && bound.is_finite() && bound > 0.0 {
            room = room.min(bound / v.abs());
        }
    }
    room
}

/// Runs Algorithm 1 along a planned route, in the safe sets it was planned for (the regions'
/// ellipsoids, or their polytopes).
pub fn simulate_plan<const D: usize, R: Kinematics<D>>(
    robot: &R,
    plan: &crate::route::Plan<D>,
    start: &Config<D>,
    settings: &SimSettings,
    observer: &mut dyn Observer<D>,
) -> Result<(Trajectory<D>, SimReport)> {
    simulate_plan_with(robot, plan, &mut [], start, settings, observer)
}

/// [`simulate_plan`] with the rows of constraint `providers` ([`simulate_with`]).
pub fn simulate_plan_with<const D: usize, R: Kinematics<D>>(
    robot: &R,
    plan: &crate::route::Plan<D>,
    providers: &mut [&mut dyn ConstraintProvider<D>],
    start: &Config<D>,
    settings: &SimSettings,
    observer: &mut dyn Observer<D>,
) -> Result<(Trajectory<D>, SimReport)> {
    use crate::route::SafeSetKind;
    if let Some(&bad) = plan.route.iter().find(|&&i| i >= plan.regions.len()) {
        return Err(Error::invalid(
            "route",
            format!("names region {bad}, but there are {}", plan.regions.len()),
        ));
    }
    let regions = plan.route.iter().map(|&i| &plan.regions[i]);
    match plan.safe_set {
        SafeSetKind::Polytope => {
            let sets: Vec<_> = regions.map(|r| r.polytope.clone()).collect();
            simulate_with(
                robot,
                &sets,
                providers,
                &plan.waypoints,
                start,
                settings,
                observer,
            )
        }
        SafeSetKind::Ellipsoid | SafeSetKind::Auto => {
            let sets: Vec<_> = regions.map(|r| r.ellipsoid.clone()).collect();
            simulate_with(
                robot,
                &sets,
                providers,
                &plan.waypoints,
                start,
                settings,
                observer,
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::raise_toward_box;

    /// The fastest component relative to its bound lands on `fraction` of it, the direction
    /// kept; the landing cap wins when it is lower; a nominal already as fast is left alone;
    /// unbounded inputs do not count.
    #[test]
    fn the_nominal_is_raised_toward_the_box_and_never_lowered() {
        let (lo, hi) = ([-1.0, -2.0, f64::NEG_INFINITY], [1.0, 2.0, f64::INFINITY]);
        let mut u = [0.1, -0.1, 5.0];
        raise_toward_box(&mut u, &lo, &hi, 0.5, 1e9);
        // the first component is the fastest relative to its bound: 0.1 of 1 -> 0.5
        assert!(
            (u[0] - 0.5).abs() < 1e-12 && (u[1] + 0.5).abs() < 1e-12,
            "{u:?}"
        );
        assert!((u[2] - 25.0).abs() < 1e-12, "{u:?}");
        let mut capped = [0.1, 0.0, 0.0];
        raise_toward_box(&mut capped, &lo, &hi, 1.0, 2.0);
        assert!((capped[0] - 0.2).abs() < 1e-12, "{capped:?}");
        let mut fast = [0.9, 0.0, 0.0];
        raise_toward_box(&mut fast, &lo, &hi, 0.5, 1e9);
        assert_eq!(fast, [0.9, 0.0, 0.0]);
        let mut free = [0.0, 0.0, 1.0];
        raise_toward_box(&mut free, &lo, &hi, 1.0, 1e9);
        assert_eq!(free, [0.0, 0.0, 1.0]);
    }
}
