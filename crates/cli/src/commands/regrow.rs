//! `safe-mra bench --regrow SCENARIO`: how long regrowing the route ahead takes when an
//! obstacle appears (issue 24). The scenario is run once; then at up to 20 points of its motion
//! a 0.2 m box is placed where the robot's middle edge point will be 1.5 s later (the way
//! ahead; a point where it would touch the robot already, or the robot at its goal, is passed
//! over, and the points are spread over the motion more finely until 20 boxes are placed or
//! 200 points tried), and the route is regrown from there: repaired through the regions the box leaves alone
//! ([`safe_mra::pipeline::regrowth::regrow_plan`]), beside planning anew from scratch (what the
//! ROS 2 node and the simulator did before), both timed on the same inputs. Each is timed
//! [`REPEATS`] times and its median kept (the machine's clock wanders by half between runs);
//! the repeats after the first find the scene's clearance grid kept
//! ([`safe_mra::route::Grid::cached`]), which the first made from the grid of the scene
//! before the box: 0.1-0.2 ms of difference.

use super::mbm_solve::median;
use crate::io::{CliError, CliResult};
use safe_mra::geometry::Vector;
use safe_mra::kinematics::{Config, Kinematics};
use safe_mra::pipeline::regrowth::{Regrown, regrow_plan};
use safe_mra::scenario::{Problem, Scenario};
use std::process::ExitCode;
use std::time::Instant;

/// Boxes placed per scenario.
const BOXES: usize = 20;
/// Points of the motion tried at most (a long arm sweeps most of the way ahead: in 3D two
/// points in three would put the box into the robot).
const TRIES: usize = 200;
/// How far ahead along the motion the box goes (s).
const AHEAD_S: f64 = 1.5;
/// Half the box's side (m).
const HALF: f64 = 0.1;
/// Timings per regrowth and per plan from scratch (their median is kept).
const REPEATS: usize = 5;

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
    let mut at_goal = vec![Vector::<D>::zeros(); p.robot.edge_points()];
    p.robot.positions(&p.goal, &mut at_goal);
    // whether the box meets a body at `pts` (grown by its radius, the regions' margin and 5 cm)
    let meets = |pts: &[Vector<D>], lo: &Vector<D>, hi: &Vector<D>| {
        p.bodies.iter().any(|b| {
            let grow = b.radius + p.route.iris.margin + 0.05;
            let (blo, bhi) = (
                pts[b.a].inf(&pts[b.b]).add_scalar(-grow),
                pts[b.a].sup(&pts[b.b]).add_scalar(grow),
            );
            (0..D).all(|i| blo[i] < hi[i] && lo[i] < bhi[i])
        })
    };
    for s in spread_points(tr.len().saturating_sub(ahead), TRIES) {
        if regrow_ms.len() == BOXES {
            break;
        }
        let q = Config::new(tr.base[s], tr.joints_at(s).to_vec());
        let c = tr.points_at((s + ahead).min(tr.len() - 1))[mid];
        let (lo, hi) = (c.add_scalar(-HALF), c.add_scalar(HALF));
        if meets(tr.points_at(s), &lo, &hi) || meets(&at_goal, &lo, &hi) || !inside(&lo, &hi, p) {
            skipped += 1;
            continue;
        }
        let boxes = [(lo, hi)];
        let (got, ms) = timed(|| regrow_plan(p, &o.plan, &boxes, &q));
        let (fresh, fresh_time) = timed(|| {
            p.with_boxes(&boxes, q.clone())
                .and_then(|p2| safe_mra::pipeline::plan_problem(&p2))
        });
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
        "{}: {tried} boxes ahead ({skipped} skipped at the robot or its goal): {repaired} repaired, {replanned} planned anew, {failed} without a route; regrowth median {m_found:.2} ms where a route was found ({m_all:.2} ms over all), planning from scratch median {m_fresh:.2} ms ({:.1}x)",
        p.name,
        m_fresh / m_found
    );
    Ok(ExitCode::SUCCESS)
}

/// `f`'s answer and its median time over [`REPEATS`] calls (ms).
fn timed<T>(mut f: impl FnMut() -> T) -> (T, f64) {
    let mut times = Vec::with_capacity(REPEATS);
    let mut out = None;
    for _ in 0..REPEATS {
        let t0 = Instant::now();
        out = Some(f());
        times.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    (out.expect("REPEATS > 0"), median(times))
}

/// Up to `tries` distinct step indices in `1..len`, coarse to fine: 20 evenly spaced first,
/// then the points halfway between those tried, and so on (so the first boxes are spread over
/// the whole motion whatever the count placed).
fn spread_points(len: usize, tries: usize) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let mut parts = BOXES + 1;
    while out.len() < tries && parts / 2 < len.max(1) {
        for k in 1..parts {
            let s = k * len / parts;
            if s > 0 && out.len() < tries && seen.insert(s) {
                out.push(s);
            }
        }
        parts *= 2;
    }
    out
}

/// Whether the box lies inside the workspace.
fn inside<const D: usize>(lo: &Vector<D>, hi: &Vector<D>, p: &Problem<D>) -> bool {
    (0..D).all(|i| lo[i] > p.scene.lower[i] && hi[i] < p.scene.upper[i])
}
