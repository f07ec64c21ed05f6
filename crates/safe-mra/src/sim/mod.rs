//! Algorithm 1 of the paper, as written, plus the sampled-data guard and deadlock recovery.
//!
//! For each region `C_k` on the route: the nominal `K = gain (X_(k+1) - q)` towards the next
//! waypoint, the MRA CBF-QP against `C_k`, the step guard, integrate over `dt`; switch to the next
//! region when every edge point is within `delta_2` of the waypoint's edge points (and inside
//! `C_{k+1}`); stop when every edge point is within `delta_1` of the goal's, or after `I` steps in
//! one region. Distances `|X - Y|` are the largest edge-point distance, in metres.
//!
//! Deadlock: when the distance to the current aim has not improved for a window of steps, the
//! arm is stalled (the filter blocks the nominal motion). Recovery aims at an intermediate
//! configuration inside `C_k`, a few feasible sequential-QP steps from the current configuration
//! towards the waypoint (solved like eq. 8 with `C_k` alone); each stall and recovery is counted.

use crate::control::{FilterParams, SafetyFilter, StepGuard, StepOutcome, proportional};
use crate::geometry::{SafeSet, Vector};
use crate::kinematics::{Config, Kinematics};
use crate::transition::{TransitionSettings, TransitionSolver};
use mra_qp::Status;
use std::time::Instant;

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
    /// Bound on each joint rate (rad/s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_joint_rate: Option<f64>,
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
            max_joint_rate: None,
        }
    }
}

/// Everything recorded, one entry per step (step 0 is the start), stored flat.
#[derive(Clone, Debug, Default)]
pub struct Trajectory<const D: usize> {
    /// Edge points per step.
    pub n_ep: usize,
    /// Inputs per step.
    pub m: usize,
    /// Time of each step (s).
    pub t: Vec<f64>,
    /// Index into the route of the region in force.
    pub region: Vec<usize>,
    /// Base positions.
    pub base: Vec<Vector<D>>,
    /// Joint angles (`n_ep - 1` per step).
    pub angles: Vec<f64>,
    /// Edge points (`n_ep` per step).
    pub points: Vec<Vector<D>>,
    /// Applied input (`m` per step; the input that led to this step, zero at step 0).
    pub u: Vec<f64>,
    /// Nominal input (`m` per step).
    pub nominal: Vec<f64>,
    /// `H_k` of every edge point against the region in force (`n_ep` per step).
    pub barrier: Vec<f64>,
    /// Signed Euclidean distance of every edge point to that region's boundary (`n_ep` per step).
    pub distance: Vec<f64>,
    /// QP solve time of the step (microseconds).
    pub qp_us: Vec<f64>,
    /// Whether each edge point's CBF constraint was active (`n_ep` per step).
    pub active: Vec<bool>,
}

impl<const D: usize> Trajectory<D> {
    /// Number of recorded steps.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// No steps recorded.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Edge points of step `s`.
    pub fn points_at(&self, s: usize) -> &[Vector<D>] {
        &self.points[s * self.n_ep..(s + 1) * self.n_ep]
    }
}

/// What happened in a simulation.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SimReport {
    /// Every edge point ended within delta_1 of the goal.
    pub reached_goal: bool,
    /// Control steps taken.
    pub steps: usize,
    /// Simulated time (s).
    pub sim_time_s: f64,
    /// Smallest barrier value over every edge point and step, against the region in force.
    pub min_barrier: f64,
    /// Median QP time (microseconds).
    pub qp_median_us: f64,
    /// Largest QP time (microseconds).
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
    /// What happened, in words.
    pub message: String,
}

/// Runs Algorithm 1 for `robot` from `start` along `ellipsoids` (the route's safe sets, in
/// order) and `waypoints` (transition states, then the goal; as many as ellipsoids).
/// `progress(k, n)` is called on entering route region `k` of `n`.
pub fn simulate<const D: usize, R: Kinematics<D>, S: SafeSet<D>>(
    robot: &R,
    ellipsoids: &[S],
    waypoints: &[Config<D>],
    start: &Config<D>,
    settings: &SimSettings,
    progress: &mut dyn FnMut(usize, usize),
) -> (Trajectory<D>, SimReport) {
    let n = robot.edge_points();
    let m = robot.inputs();
    let n1 = robot.base_axes().len();
    let axes = robot.base_axes().to_vec();
    let mut filter = SafetyFilter::new(robot);
    let mut guard = StepGuard::new(robot);
    let mut detour_solver = TransitionSolver::new(robot);
    let (mut lo, mut hi) = (vec![f64::NEG_INFINITY; m], vec![f64::INFINITY; m]);
    let limits = settings.max_base_speed.is_some() || settings.max_joint_rate.is_some();
    for j in 0..m {
        let lim = if j < n1 {
            settings.max_base_speed
        } else {
            settings.max_joint_rate
        };
        if let Some(v) = lim {
            lo[j] = -v;
            hi[j] = v;
        }
    }
    let params = FilterParams {
        alpha: settings.alpha,
        weights: None,
        lower: limits.then_some(&lo[..]),
        upper: limits.then_some(&hi[..]),
    };
    let mut traj = Trajectory::<D> {
        n_ep: n,
        m,
        ..Default::default()
    };
    let mut rep = SimReport {
        min_barrier: f64::INFINITY,
        ..Default::default()
    };
    let targets: Vec<Vec<Vector<D>>> = waypoints
        .iter()
        .map(|w| {
            let mut p = vec![Vector::<D>::zeros(); n];
            robot.positions(w, &mut p);
            p
        })
        .collect();
    let far = |pts: &[Vector<D>], tgt: &[Vector<D>]| -> f64 {
        pts.iter()
            .zip(tgt)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max)
    };
    let mut q = start.clone();
    let mut pts = vec![Vector::<D>::zeros(); n];
    let mut nominal = vec![0.0; m];
    let mut u = vec![0.0; m];
    let mut qp_times = Vec::new();
    // per-step scratch, allocated once
    let mut aim_pts = vec![Vector::<D>::zeros(); n];
    let mut active: Vec<usize> = Vec::with_capacity(n);
    let nreg = ellipsoids.len();
    let record = |traj: &mut Trajectory<D>,
                  t: f64,
                  k: usize,
                  q: &Config<D>,
                  pts: &[Vector<D>],
                  u: &[f64],
                  nom: &[f64],
                  ell: &S,
                  qp_us: f64,
                  active: &[usize]| {
        traj.t.push(t);
        traj.region.push(k);
        traj.base.push(q.base);
        traj.angles.extend_from_slice(&q.angles);
        traj.points.extend_from_slice(pts);
        traj.u.extend_from_slice(u);
        traj.nominal.extend_from_slice(nom);
        for p in pts {
            traj.barrier.push(ell.min_barrier(p));
            traj.distance.push(ell.boundary_distance(p));
        }
        traj.qp_us.push(qp_us);
        let base = traj.active.len();
        traj.active.resize(base + pts.len(), false);
        for &i in active {
            traj.active[base + i] = true;
        }
    };
    robot.positions(&q, &mut pts);
    record(
        &mut traj,
        0.0,
        0,
        &q,
        &pts,
        &u,
        &nominal,
        &ellipsoids[0],
        0.0,
        &[],
    );
    let mut t = 0.0;
    let window = ((1.0 / settings.dt).round() as usize).max(50);
    let detour_settings = TransitionSettings {
        margin: 0.01,
        max_iterations: 6,
        trust: 0.3,
    };
    'regions: for k in 0..nreg {
        progress(k, nreg);
        rep.regions_visited = k + 1;
        let ell = &ellipsoids[k];
        let last = k + 1 == nreg;
        let target = &waypoints[k];
        let mut aim: Option<Config<D>> = None; // a detour, when recovering from a stall
        let mut best = f64::INFINITY;
        let mut since_best = 0;
        let mut steps_here = 0;
        loop {
            robot.positions(&q, &mut pts);
            let d_target = far(&pts, &targets[k]);
            if last && d_target <= settings.goal_tolerance {
                rep.reached_goal = true;
                rep.message = "reached the goal".into();
                break 'regions;
            }
            if !last
                && d_target <= settings.waypoint_tolerance
                && pts.iter().all(|p| ellipsoids[k + 1].min_barrier(p) >= 0.0)
            {
                break;
            }
            if steps_here >= settings.max_steps_per_region {
                rep.message = format!(
                    "did not reach waypoint {} of {nreg} within {} steps (I); {:.4} m away",
                    k + 1,
                    settings.max_steps_per_region,
                    d_target
                );
                break 'regions;
            }
            // deadlock detection and recovery
            let d_aim = match &aim {
                Some(a) => {
                    robot.positions(a, &mut aim_pts);
                    far(&pts, &aim_pts)
                }
                None => d_target,
            };
            if aim.is_some() && d_aim <= 5.0 * settings.waypoint_tolerance {
                aim = None;
                best = f64::INFINITY;
                since_best = 0;
                rep.recoveries += 1;
            }
            if d_aim < best * (1.0 - 1e-4) - 1e-9 {
                best = d_aim;
                since_best = 0;
            } else {
                since_best += 1;
            }
            if since_best >= window {
                rep.stalls += 1;
                since_best = 0;
                best = f64::INFINITY;
                let ells = [ell];
                match detour_solver.solve(robot, &ells, target, &q, &detour_settings) {
                    Ok(d)
                        if (0..n1).any(|j| (d.base[axes[j]] - q.base[axes[j]]).abs() > 1e-3)
                            || d.angles
                                .iter()
                                .zip(&q.angles)
                                .any(|(a, b)| (a - b).abs() > 1e-3) =>
                    {
                        aim = Some(d);
                    }
                    _ => {
                        rep.message = format!(
                            "deadlock in route region {} of {nreg}: no detour found",
                            k + 1
                        );
                        break 'regions;
                    }
                }
            }
            let goal_of_step = aim.as_ref().unwrap_or(target);
            proportional(&q, goal_of_step, &axes, settings.gain, &mut nominal);
            let t0 = Instant::now();
            let out = match filter.filter(robot, &q, ell, &nominal, &params) {
                Ok(out) => out,
                Err(e) => {
                    rep.message = format!("stopped: the safety filter rejected its input ({e})");
                    break 'regions;
                }
            };
            let qp_us = t0.elapsed().as_secs_f64() * 1e6;
            qp_times.push(qp_us);
            if out.status == Status::Optimal {
                u.copy_from_slice(out.u);
            } else {
                rep.qp_infeasible += 1;
                u.fill(0.0);
            }
            active.clear();
            active.extend_from_slice(out.active);
            match guard.certify(
                robot,
                &q,
                &filter.kinematics().points,
                &mut u,
                ell,
                settings.dt,
            ) {
                StepOutcome::Full => {}
                StepOutcome::Scaled(_) => rep.guard_scaled += 1,
                StepOutcome::Stopped => rep.guard_stopped += 1,
            }
            q.copy_from(guard.next());
            t += settings.dt;
            steps_here += 1;
            rep.steps += 1;
            pts.copy_from_slice(guard.next_points());
            record(&mut traj, t, k, &q, &pts, &u, &nominal, ell, qp_us, &active);
        }
    }
    rep.sim_time_s = t;
    rep.min_barrier = traj.barrier.iter().copied().fold(f64::INFINITY, f64::min);
    if !qp_times.is_empty() {
        rep.qp_max_us = qp_times.iter().copied().fold(0.0, f64::max);
        qp_times.sort_by(f64::total_cmp);
        rep.qp_median_us = qp_times[qp_times.len() / 2];
    }
    (traj, rep)
}

/// Runs Algorithm 1 along a planned route, in the safe sets it was planned for (the regions'
/// ellipsoids, or their polytopes).
pub fn simulate_plan<const D: usize, R: Kinematics<D>>(
    robot: &R,
    plan: &crate::route::Plan<D>,
    start: &Config<D>,
    settings: &SimSettings,
    progress: &mut dyn FnMut(usize, usize),
) -> (Trajectory<D>, SimReport) {
    use crate::route::SafeSetKind;
    match plan.safe_set {
        SafeSetKind::Polytope => {
            let sets: Vec<_> = plan
                .route
                .iter()
                .map(|&i| plan.regions[i].polytope.clone())
                .collect();
            simulate(robot, &sets, &plan.waypoints, start, settings, progress)
        }
        _ => {
            let sets: Vec<_> = plan
                .route
                .iter()
                .map(|&i| plan.regions[i].ellipsoid.clone())
                .collect();
            simulate(robot, &sets, &plan.waypoints, start, settings, progress)
        }
    }
}
