//! The whole pipeline on a validated scenario: plan (regions, route, transition states),
//! simulate (Algorithm 1), verify independently.
//!
//! # Example
//! ```
//! use safe_mra::scenario::{Scenario, builtin};
//! let Some(Ok(Scenario::D2(p))) = builtin("maze2d") else { unreachable!() };
//! let o = safe_mra::pipeline::execute(&p, &mut |_, _| {}).unwrap();
//! assert!(o.report.reached_goal);
//! assert_eq!(o.verdict.colliding_steps, 0);
//! ```

use crate::error::Result;
use crate::route::{Plan, plan};
use crate::scenario::Problem;
use crate::sim::{SimReport, Trajectory, simulate_plan};
use crate::verify::{Verdict, verify};
use std::time::Instant;

/// Everything one run produced.
#[derive(Clone, Debug)]
pub struct Outcome<const D: usize> {
    /// Regions, graph, route and transition states.
    pub plan: Plan<D>,
    /// Every recorded step.
    pub trajectory: Trajectory<D>,
    /// What the simulation did.
    pub report: SimReport,
    /// The independent collision check of every link at every step.
    pub verdict: Verdict,
    /// Wall time of planning (s).
    pub plan_time_s: f64,
    /// Wall time of the simulation (s).
    pub sim_time_s: f64,
}

/// Regions, route and transition states for `p` (the planning half of [`execute`]).
pub fn plan_problem<const D: usize>(p: &Problem<D>) -> Result<Plan<D>> {
    plan(
        &p.scene,
        &p.robot,
        &p.start,
        &p.goal,
        p.seeds.as_deref(),
        &p.route,
    )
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
    let (trajectory, report) = simulate_plan(&p.robot, &plan, &p.start, &p.sim, progress);
    let sim_time_s = t1.elapsed().as_secs_f64();
    let verdict = verify(
        &p.verify_obstacles,
        p.radius,
        (0..trajectory.len()).map(|s| trajectory.points_at(s)),
    );
    Ok(Outcome {
        plan,
        trajectory,
        report,
        verdict,
        plan_time_s,
        sim_time_s,
    })
}
