//! The whole pipeline on a validated scenario: plan (regions, route, transition states),
//! simulate (Algorithm 1), verify independently — every step, at the samples and over the
//! continuous motion between them.
//!
//! # Example
//! ```
//! use safe_mra::scenario::{Scenario, builtin};
//! let Some(Ok(Scenario::D2(p))) = builtin("maze2d") else { unreachable!() };
//! let o = safe_mra::pipeline::execute(&p, &mut |_, _| {}).unwrap();
//! assert!(o.report.reached_goal());
//! assert_eq!(o.verdict.colliding_steps, 0);
//! ```

pub mod regrowth;

use crate::error::Result;
use crate::geometry::Vector;
use crate::kinematics::Kinematics;
use crate::route::Plan;
use crate::scenario::Problem;
use crate::sim::{Observer, SimReport, StepView, Trajectory};
use crate::verify::geometry::GeometryChecker;
use crate::verify::paper_fk::PaperFk;
use crate::verify::{Body, Verdict, Verifier};

/// Clearances of the true geometry beyond this (m) are taken from the broad phase, a lower
/// bound, without the exact distance.
const GEOMETRY_CUTOFF: f64 = 0.25;
use std::time::Instant;

/// Everything one run produced.
#[derive(Clone, Debug)]
pub struct Outcome<const D: usize> {
    /// Regions, graph, route and transition states.
    pub plan: Plan<D>,
    /// The recorded steps (every step, or an even spread of them for very long runs).
    pub trajectory: Trajectory<D>,
    /// What the simulation did.
    pub report: SimReport,
    /// The independent collision check of every body at every step and between steps.
    pub verdict: Verdict,
    /// Wall time of planning (s).
    pub plan_time_s: f64,
    /// Wall time of the simulation and verification (s).
    pub sim_time_s: f64,
}

/// Regions, route and transition states for `p` (the planning half of [`execute`]). A
/// unicycle is planned for as its omnidirectional twin
/// ([`Robot::holonomic_twin`](crate::kinematics::Robot::holonomic_twin)): the
/// waypoints are configurations, which the controller then drives to forward, backward and
/// turning ([`proportional`](crate::control::proportional)), the filter checking every step.
pub fn plan_problem<const D: usize>(p: &Problem<D>) -> Result<Plan<D>> {
    use crate::route::SetScope;
    match p.route.scope {
        SetScope::Whole => plan_whole(p),
        SetScope::PerBody => plan_per_body(p),
        SetScope::Auto => match plan_whole(p) {
            Err(crate::error::Error::Plan(whole)) => {
                let mut plan = plan_per_body(p)?;
                plan.fallback = Some(whole);
                Ok(plan)
            }
            other => other,
        },
    }
}

/// The paper's plan: the whole robot in one convex set at a time.
fn plan_whole<const D: usize>(p: &Problem<D>) -> Result<Plan<D>> {
    let keep = crate::route::KeepRows {
        self_pairs: p.self_collision.clone(),
        floor: p.floor.clone(),
    };
    crate::route::plan_keeping(
        &p.scene,
        &p.robot.holonomic_twin(),
        &p.start,
        &p.goal,
        p.seeds.as_deref(),
        p.regions.as_deref(),
        &p.route,
        &keep,
    )
}

/// A per-body plan (issue 20): a configuration-space path with the controller's bodies
/// ([`crate::route::cspace`]), then each link's group of bodies gets a set of its own on every
/// segment ([`crate::route::per_body`]). The plan's one region is the workspace box, named once
/// per segment; the waypoints are the path's configurations after the start.
pub fn plan_per_body<const D: usize>(p: &Problem<D>) -> Result<Plan<D>> {
    use crate::route::{cspace, per_body};
    let robot = p.robot.holonomic_twin();
    let mut check = cspace::BodyChecker::new(
        &robot,
        &p.bodies,
        &p.verify_obstacles,
        (p.scene.lower, p.scene.upper),
        p.route.cspace.clearance,
    )
    .with_self_pairs(p.self_collision.as_ref())
    .with_floor(p.floor.as_ref());
    let path = cspace::plan_path(&mut check, &p.start, &p.goal, &p.route.cspace)?;
    // a URDF robot's bodies of one link form a group (not those of one chain frame: links
    // on fixed joints share a frame, and a gripper's palm and two fingers together wrap the
    // object they hold); a paper model's bodies each alone
    let frames: Option<Vec<usize>> = (!p.body_links.is_empty()).then(|| {
        let mut names: Vec<&[String]> = Vec::new();
        p.body_links
            .iter()
            .map(
                |(_, links)| match names.iter().position(|n| *n == links.as_slice()) {
                    Some(k) => k,
                    None => {
                        names.push(links);
                        names.len() - 1
                    }
                },
            )
            .collect()
    });
    let (grown, regions_ms) = per_body::timed(|| {
        per_body::grow_sets_splitting(
            &p.scene,
            &robot,
            &p.bodies,
            frames.as_deref(),
            &path.waypoints,
            &p.route.per_body,
        )
    });
    let (members, (waypoints, sets)) = grown?;
    let segments = sets.len();
    let workspace = workspace_region(&p.scene)?;
    Ok(Plan {
        regions: vec![workspace],
        edges: Vec::new(),
        route: vec![0; segments],
        waypoints: waypoints[1..].to_vec(),
        safe_set: crate::route::SafeSetKind::Polytope,
        fallback: None,
        per_body: Some(per_body::PerBodyPlan {
            waypoints,
            members,
            sets,
            path_length: path.length,
            path_ms: path.time_ms,
            path_nodes: path.nodes,
            regions_ms,
        }),
    })
}

/// The workspace box as a region: its polytope and its inscribed axis-aligned ellipsoid.
fn workspace_region<const D: usize>(
    scene: &crate::scene::Scene<D>,
) -> Result<crate::regions::Region<D>> {
    let center = (scene.lower + scene.upper) / 2.0;
    let half = (scene.upper - scene.lower) / 2.0;
    let l = crate::geometry::Matrix::<D>::from_diagonal(&half);
    Ok(crate::regions::Region {
        seed: vec![center],
        polytope: crate::geometry::Polytope::from_box(&scene.lower, &scene.upper),
        ellipsoid: crate::geometry::Ellipsoid::from_shape(&l, center)?,
        shape: (l, center),
        mvie_gap: 0.0,
        iterations: 0,
        time_ms: 0.0,
    })
}

/// Feeds every simulated step to the independent verifier.
struct Checking<'a, 'p, const D: usize> {
    verifier: Verifier<'a, D>,
    /// the true geometry with the verifier's own FK (URDF robots)
    geometry: Option<GeometryChecker<'a>>,
    /// the verifier's own FK of the paper's models (the bodies placed from the recorded
    /// configuration, not from the simulator's edge points), with its two pose buffers
    own: Option<(PaperFk, Vec<Vector<D>>, Vec<Vector<D>>)>,
    problem: &'a Problem<D>,
    /// moving obstacles, checked at each step's time
    moving: Option<crate::verify::moving::MovingCheck<'a, D>>,
    accel: Vec<f64>,
    eps: Vec<f64>,
    limits: Vec<[f64; 2]>,
    progress: &'p mut dyn FnMut(usize, usize),
}

impl<'a, 'p, const D: usize> Checking<'a, 'p, D> {
    /// The verifier of `p`'s obstacles and bodies, its true geometry and own FK.
    fn new(p: &'a Problem<D>, progress: &'p mut dyn FnMut(usize, usize)) -> Self {
        let n = p.robot.edge_points();
        Checking {
            verifier: Verifier::new(&p.verify_obstacles, bodies(p)),
            geometry: p
                .geometry
                .as_ref()
                .map(|(g, obstacles)| GeometryChecker::new(g, obstacles, GEOMETRY_CUTOFF)),
            own: PaperFk::of(&p.file.robot)
                .map(|fk| (fk, Vec::with_capacity(n), Vec::with_capacity(n))),
            problem: p,
            moving: (!p.moving.is_empty()).then(|| {
                crate::verify::moving::MovingCheck::new(
                    &p.moving,
                    p.bodies.iter().map(|b| (b.a, b.b, b.radius)).collect(),
                    p.sim.max_base_speed.unwrap_or(f64::INFINITY),
                )
            }),
            accel: vec![0.0; n],
            eps: vec![0.0; n],
            limits: (0..p.robot.joint_count())
                .map(|j| p.robot.joint_limits(j))
                .collect(),
            progress,
        }
    }

    fn verdict(self) -> Verdict {
        let mut verdict = self.verifier.verdict();
        verdict.geometry = self.geometry.map(|g| g.verdict());
        verdict.moving = self.moving.map(|m| m.verdict());
        verdict
    }
}

impl<const D: usize> Observer<D> for Checking<'_, '_, D> {
    fn on_region(&mut self, k: usize, n: usize) {
        (self.progress)(k, n);
    }
    fn on_step(&mut self, s: &StepView<'_, D>) {
        if let Some(g) = self.geometry.as_mut() {
            let three = |c: &crate::kinematics::Config<D>| {
                nalgebra::Vector3::from_fn(|k, _| if k < D { c.base[k] } else { 0.0 })
            };
            g.check(s.step, s.dt > 0.0, &three(s.after), &s.after.joints);
        }
        let (before, after) = match self.own.as_mut() {
            Some((fk, before, after)) => {
                fk.positions(&s.before.base, &s.before.joints, before);
                fk.positions(&s.after.base, &s.after.joints, after);
                (before.as_slice(), after.as_slice())
            }
            None => (s.points_before, s.points_after),
        };
        self.verifier.check_pose(s.step, after);
        self.verifier.check_joints(&s.after.joints, &self.limits);
        if s.dt > 0.0 {
            self.problem
                .robot
                .acceleration_bounds(s.before, s.u, s.dt, &mut self.accel);
            for (e, a) in self.eps.iter_mut().zip(&self.accel) {
                *e = a * s.dt * s.dt / 8.0;
            }
            self.verifier.check_motion(before, after, &self.eps);
        } else {
            self.eps.iter_mut().for_each(|e| *e = 0.0);
        }
        if let Some(m) = self.moving.as_mut() {
            m.check(s.t, s.dt, before, after, &self.eps);
        }
    }
}

/// The robot's collision bodies as the verifier sees them.
pub fn bodies<const D: usize>(p: &Problem<D>) -> Vec<Body> {
    p.bodies.clone()
}

/// Runs Algorithm 1 on an existing plan and verifies every step. With moving obstacles the
/// route ahead is regrown online ([`regrowth`]): the run goes on from where the robot stands
/// along each new route, the verifier checking the whole motion against the real world.
pub fn simulate_and_verify<const D: usize>(
    p: &Problem<D>,
    plan: &Plan<D>,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(Trajectory<D>, SimReport, Verdict)> {
    let mut obs = Checking::new(p, progress);
    if p.moving.is_empty() {
        let (trajectory, report) = simulate_segment(p, plan, &p.start, &p.sim, &mut obs)?;
        return Ok((trajectory, report, obs.verdict()));
    }
    let mut watch = regrowth::Watch::new(p, plan, &mut obs);
    let (mut trajectory, mut report) = simulate_segment(p, plan, &p.start, &p.sim, &mut watch)?;
    report.regrow_ms.append(&mut watch.regrow_ms);
    report.regrow_failed += std::mem::take(&mut watch.failed);
    while let (crate::sim::StopReason::Interrupted, Some((p2, plan2, q))) =
        (&report.stop, watch.regrown.take())
    {
        let mut sim = p.sim;
        sim.start_time = report.sim_time_s;
        sim.start_step = report.steps;
        let (more, mut rep) = simulate_segment(&p2, &plan2, &q, &sim, &mut watch)?;
        rep.regrow_ms.append(&mut watch.regrow_ms);
        rep.regrow_failed += std::mem::take(&mut watch.failed);
        trajectory.append(more);
        report.append(rep);
    }
    drop(watch);
    Ok((trajectory, report, obs.verdict()))
}

/// One stretch of Algorithm 1 along `plan` from `start`, with `p`'s rows.
fn simulate_segment<const D: usize>(
    p: &Problem<D>,
    plan: &Plan<D>,
    start: &crate::kinematics::Config<D>,
    sim: &crate::sim::SimSettings,
    observer: &mut dyn Observer<D>,
) -> Result<(Trajectory<D>, SimReport)> {
    let mut rows = run_rows(p, plan)?;
    let mut providers = rows.providers();
    // per-body sets: the nominal drives the path's straight segments, scaled into the input
    // box as a whole
    let mut sim = *sim;
    sim.nominal_in_box |= plan.per_body.is_some();
    crate::sim::simulate_plan_with(&p.robot, plan, &mut providers, start, &sim, observer)
}

/// One sample of a recorded motion (a real robot's, or a simulator's driven by the ROS 2
/// node): its time, configuration, and the input held from it to the next sample.
#[derive(Clone, Debug)]
pub struct Sample<const D: usize> {
    /// Time (s), increasing from sample to sample.
    pub t: f64,
    /// The configuration.
    pub q: crate::kinematics::Config<D>,
    /// The input `u = (base inputs, joint rates)` held until the next sample.
    pub u: Vec<f64>,
}

/// Verifies a recorded motion of `p`'s robot as a simulated run is verified
/// ([`simulate_and_verify`]): every sample's bodies and joint limits, and the motion between
/// consecutive samples with the model's acceleration bound of the input held over it
/// (`|x''| <= A`: within `A dt^2 / 8` of the chord). A motion that did not follow the held
/// input (a real robot's lag) is checked along its chords all the same; the bound then is the
/// model's, not the hardware's. Times that do not increase, wrong lengths and non-finite values
/// are errors naming the sample.
pub fn verify_motion<const D: usize>(p: &Problem<D>, samples: &[Sample<D>]) -> Result<Verdict> {
    let (nj, m) = (p.robot.joint_count(), p.robot.inputs());
    for (k, s) in samples.iter().enumerate() {
        let what = format!("sample {k}");
        crate::error::check_len(&format!("{what}.joints"), s.q.joints.len(), nj)?;
        crate::error::check_len(&format!("{what}.u"), s.u.len(), m)?;
        if !(s.q.is_finite() && s.t.is_finite() && s.u.iter().all(|v| v.is_finite())) {
            return Err(crate::error::Error::invalid(what, "must be finite"));
        }
        if k > 0 && !(s.t > samples[k - 1].t) {
            return Err(crate::error::Error::invalid(
                what,
                format!("time {} does not follow {}", s.t, samples[k - 1].t),
            ));
        }
    }
    let mut progress = |_: usize, _: usize| {};
    let mut obs = Checking::new(p, &mut progress);
    let n = p.robot.edge_points();
    let (mut before, mut after) = (vec![Vector::<D>::zeros(); n], vec![Vector::<D>::zeros(); n]);
    for (k, s) in samples.iter().enumerate() {
        let prev = &samples[k.saturating_sub(1)];
        p.robot.positions(&prev.q, &mut before);
        p.robot.positions(&s.q, &mut after);
        obs.on_step(&StepView {
            step: k,
            t: s.t,
            region: 0,
            before: &prev.q,
            after: &s.q,
            points_before: &before,
            points_after: &after,
            u: &prev.u,
            dt: s.t - prev.t,
        });
    }
    Ok(obs.verdict())
}

/// The rows a run adds to every control step beyond its safe set, each a copy of the
/// problem's own (a provider keeps per-step state): the self-collision pairs and the floor of a
/// URDF robot, and a per-body plan's sets.
#[derive(Clone, Debug, Default)]
pub struct RunRows<const D: usize> {
    /// The self-collision rows ([`Problem::self_collision`]).
    pub self_pairs: Option<crate::control::SelfCollision<D>>,
    /// The floor the base stands on ([`Problem::floor`]).
    pub floor: Option<crate::control::Floor<D>>,
    /// Each group's set on every segment of a per-body plan.
    pub per_body: Option<crate::control::PerBodySets<D>>,
    /// The moving obstacles' time-varying rows ([`Problem::moving`]).
    pub moving: Option<crate::control::MovingObstacles<D>>,
}

/// Most providers a run has ([`RunRows`]).
pub const MAX_PROVIDERS: usize = 4;

impl<const D: usize> RunRows<D> {
    /// The providers as the filter and the step guard take them (on the stack: no
    /// allocation, so a control loop may call this every step).
    pub fn providers(
        &mut self,
    ) -> arrayvec::ArrayVec<&mut dyn crate::control::ConstraintProvider<D>, MAX_PROVIDERS> {
        let mut out = arrayvec::ArrayVec::new();
        if let Some(sc) = self.self_pairs.as_mut() {
            out.push(sc as &mut dyn crate::control::ConstraintProvider<D>);
        }
        if let Some(f) = self.floor.as_mut() {
            out.push(f as &mut dyn crate::control::ConstraintProvider<D>);
        }
        if let Some(s) = self.per_body.as_mut() {
            out.push(s as &mut dyn crate::control::ConstraintProvider<D>);
        }
        if let Some(m) = self.moving.as_mut() {
            out.push(m as &mut dyn crate::control::ConstraintProvider<D>);
        }
        out
    }
}

/// The rows of a run of `plan` for `p` ([`RunRows`]). A per-body plan's rows keep a quarter of
/// the barrier margin ([`PerBodySets::margin`](crate::control::PerBodySets::margin), where the
/// measurements are): without one a body pressed against its set's face creeps to zero
/// clearance, where the verifier cannot certify the motion between samples.
pub fn run_rows<const D: usize>(p: &Problem<D>, plan: &Plan<D>) -> Result<RunRows<D>> {
    let per_body = match &plan.per_body {
        Some(pb) => {
            let mut sets = crate::control::PerBodySets::new(pb.members.clone(), pb.sets.clone())?;
            sets.margin = p.sim.barrier_margin / 4.0;
            Some(sets)
        }
        None => None,
    };
    Ok(RunRows {
        self_pairs: p.self_collision.clone(),
        floor: p.floor.clone(),
        per_body,
        moving: moving_rows(p),
    })
}

/// The rows of `p`'s moving obstacles, if it has any: every body against every obstacle,
/// keeping the barrier margin, with the robust term `controller.moving_speed_error`.
pub fn moving_rows<const D: usize>(p: &Problem<D>) -> Option<crate::control::MovingObstacles<D>> {
    (!p.moving.is_empty()).then(|| {
        let bodies = p
            .bodies
            .iter()
            .map(|b| crate::control::Capsule {
                a: b.a,
                b: b.b,
                radius: b.radius,
            })
            .collect();
        let mut m = crate::control::MovingObstacles::new(bodies, p.moving.clone(), p.sim.alpha);
        m.margin = p.sim.barrier_margin;
        m.speed_error = p.sim.moving_speed_error;
        m
    })
}

/// Plans, simulates and verifies `p`; `progress(k, n)` is called on entering route region `k`.
pub fn execute<const D: usize>(
    p: &Problem<D>,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Outcome<D>> {
    let t0 = Instant::now();
    let plan = plan_problem(p)?;
    let plan_time_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let (trajectory, report, verdict) = simulate_and_verify(p, &plan, progress)?;
    let sim_time_s = t1.elapsed().as_secs_f64();
    Ok(Outcome {
        plan,
        trajectory,
        report,
        verdict,
        plan_time_s,
        sim_time_s,
    })
}
