//! The generated scene suite: random 2D mazes with a rod and random 3D box fields with an MRA of
//! 2 to 6 edge points, each planned, simulated (Algorithm 1) and verified independently.
//!
//! `cargo run --release -p safe-mra --example suite [-- COUNT [BOXES [SAFE_SET]]]` (default 50
//! scenes, 18 boxes per 3D field, safe sets `auto`; or `ellipsoid`, `polytope`).

use safe_mra::pipeline::execute;
use safe_mra::scenario::{Problem, Scenario, from_file};
use safe_mra::testing::{random_field_3d, random_maze_2d};

fn run<const D: usize>(
    p: &Problem<D>,
) -> Result<(bool, usize, f64, usize, usize, usize, f64), String> {
    let o = execute(p, &mut |_, _| {}).map_err(|e| e.to_string())?;
    let (rep, v) = (o.report, o.verdict);
    if !rep.reached_goal() {
        return Err(rep.message());
    }
    Ok((
        rep.reached_goal(),
        v.colliding_steps,
        v.min_clearance,
        rep.steps,
        rep.stalls,
        rep.recoveries,
        o.plan_time_s,
    ))
}

fn main() {
    let count: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(50);
    let boxes: usize = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(18);
    let (mut ok, mut failed, mut stalls, mut recoveries) = (0, 0, 0, 0);
    for i in 0..count {
        let file = if i % 2 == 0 {
            random_maze_2d(100 + i as u64, 5)
        } else {
            random_field_3d(200 + i as u64, 2 + (i / 2) % 5, boxes)
        };
        let mut file = file;
        file.regions.safe_set = std::env::args().nth(3).map(|s| {
            serde_json::from_value(serde_json::Value::String(s))
                .expect("auto, ellipsoid or polytope")
        });
        let name = file.name.clone();
        let res = match from_file(file) {
            Err(e) => Err(format!("invalid scene: {e}")),
            Ok(Scenario::D2(p)) => run(&p),
            Ok(Scenario::D3(p)) => run(&p),
        };
        match res {
            Ok((true, 0, c, steps, st, rc, plan_s)) => {
                ok += 1;
                stalls += st;
                recoveries += rc;
                println!(
                    "{name:24} ok      {steps:6} steps, min clearance {c:.4} m, planned in {plan_s:.3} s"
                );
            }
            Ok((_, col, c, ..)) => {
                failed += 1;
                println!("{name:24} UNSAFE  {col} colliding steps, min clearance {c:.4}");
            }
            Err(e) => {
                failed += 1;
                println!("{name:24} FAILED  {e}");
            }
        }
    }
    println!("stalls {stalls}, recoveries {recoveries}");
    println!("{ok} passed, {failed} failed");
}
