//! `safe-mra bench --regrow SCENARIO`: how long regrowing the route ahead takes when an
//! obstacle appears (issue 24). The scenario is run once; then at 20 points of its motion a
//! 0.2 m box is placed where the robot's middle edge point will be 1.5 s later (the way
//! ahead; skipped where it would touch the robot already), and the route is regrown from
//! there: repaired through the regions the box leaves alone
//! ([`safe_mra::pipeline::regrowth::regrow_plan`]), beside planning anew from scratch (what the
//! ROS 2 node and the simulator did before), both timed on the same inputs.

use super::mbm_solve::median;
use crate::io::{CliError, CliResult};
use safe_mra::geometry::Vector;
use safe_mra::kinematics::Config;
use safe_mra::pipeline::regrowth::{Regrown, regrow_plan};
use safe_mra::scenario::{Problem, Scenario};
use std::process::ExitCode;
use std::time::Instant;

/// Boxes placed per scenario.
const TRIES: usize = 20;
/// How far ahead along the motion the box goes (s).
const AHEAD_S: f64 = 1.5;
/// Half the box's side (m).
const HALF: f64 = 0.1;

/// Runs the measurement on `name` and prints one line per scenario.
pub fn run(name: &str) -> CliResult<ExitCode> {
    match super::run::load(Some(name), None)? {
        Scenario::D2(p) => measure(&p),
        Scenario::D3(p) => measure(&p),
    }
}

fn measure<const D: usize>(p: &Problem<D>) -> CliResult<ExitCode> {
    let o = safe_mra::pipeline::execute(p, &mut |_, _| {}).map_err(|e| CliError(e.to_string()))?;
    let tr = &o.trajectory;
    if tr.len() < 3 {
        return Err(CliError(format!("{}: the run has too few steps", p.name)));
    }
    let ahead = ((AHEAD_S / p.sim.dt) as usize / tr.stride()).max(1);
    let mid = tr.n_ep / 2;
    let (mut repaired, mut replanned, mut failed, mut skipped) = (0, 0, 0, 0);
    let (mut regrow_ms, mut found_ms, mut fresh_ms) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..TRIES {
        let s = (k + 1) * tr.len().saturating_sub(ahead) / (TRIES + 1);
        let q = Config::new(tr.base[s], tr.joints_at(s).to_vec());
        let c = tr.points_at((s + ahead).min(tr.len() - 1))[mid];
        let (lo, hi) = (c.add_scalar(-HALF), c.add_scalar(HALF));
        let touches = p.bodies.iter().any(|b| {
            let pts = tr.points_at(s);
            let grow = b.radius + p.route.iris.margin + 0.05;
            let (blo, bhi) = (
                pts[b.a].inf(&pts[b.b]).add_scalar(-grow),
                pts[b.a].sup(&pts[b.b]).add_scalar(grow),
            );
            (0..D).all(|i| blo[i] < hi[i] && lo[i] < bhi[i])
        });
        if touches || !inside(&lo, &hi, p) {
            skipped += 1;
            continue;
        }
        let boxes = [(lo, hi)];
        let t0 = Instant::now();
        let got = regrow_plan(p, &o.plan, &boxes, &q);
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        let t1 = Instant::now();
        let fresh = p
            .with_boxes(&boxes, q.clone())
            .and_then(|p2| safe_mra::pipeline::plan_problem(&p2));
        let fresh_time = t1.elapsed().as_secs_f64() * 1e3;
        match got {
            Ok((_, _, Regrown::Repaired { .. })) => repaired += 1,
            Ok((_, _, Regrown::Replanned)) => replanned += 1,
            Err(_) => failed += 1,
        }
        if got.is_ok() {
            found_ms.push(ms);
        }
        regrow_ms.push(ms);
        if fresh.is_ok() {
            fresh_ms.push(fresh_time);
        }
    }
    let tried = regrow_ms.len();
    let (m_all, m_found, m_fresh) = (median(regrow_ms), median(found_ms), median(fresh_ms));
    println!(
        "{}: {tried} boxes ahead ({skipped} skipped at the robot): {repaired} repaired, {replanned} planned anew, {failed} without a route; regrowth median {m_found:.2} ms where a route was found ({m_all:.2} ms over all), planning from scratch median {m_fresh:.2} ms ({:.1}x)",
        p.name,
        m_fresh / m_found
    );
    Ok(ExitCode::SUCCESS)
}

/// Whether the box lies inside the workspace.
fn inside<const D: usize>(lo: &Vector<D>, hi: &Vector<D>, p: &Problem<D>) -> bool {
    (0..D).all(|i| lo[i] > p.scene.lower[i] && hi[i] < p.scene.upper[i])
}
