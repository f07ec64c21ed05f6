//! `safe-mra run`: Algorithm 1 end to end — plan, simulate, verify independently, report.

use crate::figures;
use crate::io::{CliError, CliResult, read_input, to_json, write_file};
use safe_mra::geometry::Vector;
use safe_mra::kinematics::Config;
use safe_mra::pipeline::execute;
use safe_mra::route::Plan;
use safe_mra::scenario::{Problem, Scenario, builtin, mra3d_with, parse};
use safe_mra::sim::Trajectory;
use serde::Serialize;
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Loads a scenario: a built-in name or a file.
pub fn load(scenario: Option<&str>, n_ep: Option<usize>) -> CliResult<Scenario> {
    let name = scenario.unwrap_or("maze2d");
    if let Some(n) = n_ep {
        if name != "mra3d" {
            return Err(CliError(format!(
                "--n-ep applies to the built-in mra3d only, not to {name}"
            )));
        }
        return Ok(mra3d_with(n)?);
    }
    if let Some(s) = builtin(name) {
        return s.map_err(|e| CliError(format!("built-in {name}: {e}")));
    }
    let text = read_input(name)?;
    parse(&text).map_err(|e| CliError(format!("{name}: {e}")))
}

fn vec_json<const D: usize>(v: &Vector<D>) -> Value {
    json!(v.as_slice())
}

fn config_json<const D: usize>(c: &Config<D>) -> Value {
    json!({"base": c.base.as_slice(), "angles": c.joints})
}

/// The `regions.json` document.
pub fn regions_json<const D: usize>(plan: &Plan<D>) -> Value {
    let regions: Vec<Value> = plan
        .regions
        .iter()
        .map(|r| {
            let m = r.ellipsoid.matrix();
            json!({
                "seed": r.seed.iter().map(vec_json).collect::<Vec<_>>(),
                "halfspaces": {
                    "a": r.polytope.normals.iter().map(vec_json).collect::<Vec<_>>(),
                    "b": r.polytope.offsets,
                },
                "ellipsoid": {
                    "center": r.ellipsoid.center().as_slice(),
                    "matrix": (0..D).map(|i| (0..D).map(|j| m[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
                },
                "time_ms": r.time_ms,
                "iterations": r.iterations,
                "mvie_gap": r.mvie_gap,
            })
        })
        .collect();
    json!({
        "dim": D,
        "safe_set": match plan.safe_set {
            safe_mra::route::SafeSetKind::Polytope => "polytope",
            _ => "ellipsoid",
        },
        "regions": regions,
        "edges": plan.edges,
        "route": plan.route,
        "waypoints": plan.waypoints.iter().map(config_json).collect::<Vec<_>>(),
    })
}

#[derive(Serialize)]
struct Qp {
    median_us: f64,
    max_us: f64,
    infeasible: usize,
}

#[derive(Serialize)]
struct Summary {
    scenario: String,
    safe_set: &'static str,
    reached_goal: bool,
    steps: usize,
    sim_time_s: f64,
    regions: usize,
    regions_built: usize,
    min_barrier: f64,
    min_clearance: f64,
    collisions: usize,
    qp: Qp,
    guard_scaled_steps: usize,
    guard_stopped_steps: usize,
    stalls: usize,
    recoveries: usize,
    plan_time_s: f64,
    sim_wall_time_s: f64,
    wall_time_s: f64,
    message: String,
}

fn trajectory_csv<const D: usize>(traj: &Trajectory<D>) -> String {
    let (n, m) = (traj.n_ep, traj.m);
    let mut s = String::with_capacity(traj.len() * (n * 40 + 100));
    s.push_str("step,t,region");
    for k in 0..D {
        let _ = write!(s, ",base_{k}");
    }
    for j in 1..n {
        let _ = write!(s, ",theta_{j}");
    }
    for i in 1..=n {
        for k in 0..D {
            let _ = write!(s, ",x{i}_{k}");
        }
    }
    for j in 0..m {
        let _ = write!(s, ",u_{j}");
    }
    for j in 0..m {
        let _ = write!(s, ",nominal_{j}");
    }
    for i in 1..=n {
        let _ = write!(s, ",H_{i}");
    }
    for i in 1..=n {
        let _ = write!(s, ",dist_{i}");
    }
    s.push_str(",qp_us,active\n");
    for st in 0..traj.len() {
        let _ = write!(s, "{st},{:.6},{}", traj.t[st], traj.region[st]);
        for k in 0..D {
            let _ = write!(s, ",{:.9}", traj.base[st][k]);
        }
        for v in traj.joints_at(st) {
            let _ = write!(s, ",{v:.9}");
        }
        for p in traj.points_at(st) {
            for k in 0..D {
                let _ = write!(s, ",{:.9}", p[k]);
            }
        }
        for v in &traj.u[st * m..(st + 1) * m] {
            let _ = write!(s, ",{v:.9}");
        }
        for v in &traj.nominal[st * m..(st + 1) * m] {
            let _ = write!(s, ",{v:.9}");
        }
        for v in &traj.barrier[st * n..(st + 1) * n] {
            let _ = write!(s, ",{v:.9}");
        }
        for v in &traj.distance[st * n..(st + 1) * n] {
            let _ = write!(s, ",{v:.9}");
        }
        let act: Vec<String> = (0..n)
            .filter(|&i| traj.active[st * n + i])
            .map(|i| (i + 1).to_string())
            .collect();
        let _ = writeln!(s, ",{:.3},{}", traj.qp_us[st], act.join(" "));
    }
    s
}

fn go<const D: usize>(
    p: &Problem<D>,
    out: Option<PathBuf>,
    no_figures: bool,
) -> CliResult<ExitCode> {
    let t0 = Instant::now();
    let bar =
        indicatif::ProgressBar::with_draw_target(None, indicatif::ProgressDrawTarget::stderr());
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} regions")
            .expect("template"),
    );
    bar.set_message(format!("simulating {}", p.name));
    let mut progress = |k: usize, n: usize| {
        bar.set_length(n as u64);
        bar.set_position(k as u64);
    };
    let o = execute(p, &mut progress)?;
    let traj = &o.trajectory;
    bar.finish_and_clear();
    // the scenario's name becomes one directory name, never a path
    let safe_name: String = p
        .name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    let safe_name = if safe_name.is_empty() || safe_name.chars().all(|c| c == '.') {
        "scenario".to_string()
    } else {
        safe_name
    };
    let dir = out.unwrap_or_else(|| PathBuf::from("out").join(safe_name));
    write_file(
        &dir.join("regions.json"),
        to_json(&regions_json(&o.plan)).as_bytes(),
    )?;
    write_file(&dir.join("trajectory.csv"), trajectory_csv(traj).as_bytes())?;
    if !no_figures {
        let route_regions: Vec<usize> = o.plan.route.clone();
        figures::write_all(
            &dir,
            p,
            &o.plan.regions,
            &route_regions,
            &o.plan.waypoints,
            traj,
            o.plan.safe_set == safe_mra::route::SafeSetKind::Polytope,
        )?;
    }
    let safe = o.verdict.colliding_steps == 0;
    let summary = Summary {
        scenario: p.name.clone(),
        safe_set: match o.plan.safe_set {
            safe_mra::route::SafeSetKind::Polytope => "polytope",
            _ => "ellipsoid",
        },
        reached_goal: o.report.reached_goal(),
        steps: o.report.steps,
        sim_time_s: o.report.sim_time_s,
        regions: o.plan.route.len(),
        regions_built: o.plan.regions.len(),
        min_barrier: o.report.min_barrier,
        min_clearance: o.verdict.min_clearance,
        collisions: o.verdict.colliding_steps,
        qp: Qp {
            median_us: o.report.qp_median_us,
            max_us: o.report.qp_max_us,
            infeasible: o.report.qp_infeasible,
        },
        guard_scaled_steps: o.report.guard_scaled,
        guard_stopped_steps: o.report.guard_stopped,
        stalls: o.report.stalls,
        recoveries: o.report.recoveries,
        plan_time_s: o.plan_time_s,
        sim_wall_time_s: o.sim_time_s,
        wall_time_s: t0.elapsed().as_secs_f64(),
        message: o.report.message(),
    };
    write_file(&dir.join("summary.json"), to_json(&summary).as_bytes())?;
    println!(
        "{}: {} in {} steps ({:.2} s simulated) through {} {} regions; min barrier {:.4}, min clearance {:.4} m, {} colliding steps; QP median {:.2} us; wall {:.2} s -> {}",
        p.name,
        if o.report.reached_goal() {
            "reached the goal"
        } else {
            "did NOT reach the goal"
        },
        o.report.steps,
        o.report.sim_time_s,
        o.plan.route.len(),
        summary.safe_set,
        o.report.min_barrier,
        o.verdict.min_clearance,
        o.verdict.colliding_steps,
        o.report.qp_median_us,
        summary.wall_time_s,
        dir.display()
    );
    if o.report.reached_goal() && safe {
        Ok(ExitCode::SUCCESS)
    } else {
        if !safe {
            eprintln!(
                "error: the independent check found {} colliding steps (min clearance {:.4} m)",
                o.verdict.colliding_steps, o.verdict.min_clearance
            );
        }
        if !o.report.reached_goal() {
            eprintln!("error: {}", o.report.message());
        }
        Ok(ExitCode::from(1))
    }
}

pub fn run(
    scenario: Option<&str>,
    out: Option<PathBuf>,
    n_ep: Option<usize>,
    no_figures: bool,
) -> CliResult<ExitCode> {
    match load(scenario, n_ep)? {
        Scenario::D2(p) => go(&p, out, no_figures),
        Scenario::D3(p) => go(&p, out, no_figures),
    }
}

/// `bench --scenario`: the per-iteration QP time inside real `mra3d` runs.
pub fn bench_scenarios(counts: &[usize], json_out: Option<PathBuf>) -> CliResult<ExitCode> {
    println!("MRA CBF-QP inside mra3d runs: per-iteration filter time (FK + constraints + QP)");
    println!(
        "{:>5} {:>8} {:>12} {:>12} {:>8}",
        "N_ep", "steps", "median [us]", "max [us]", "goal"
    );
    let mut rows = Vec::new();
    for &n in counts {
        let Scenario::D3(p) = mra3d_with(n)? else {
            unreachable!("mra3d is 3D")
        };
        let o = execute(&p, &mut |_, _| {})?;
        println!(
            "{:>5} {:>8} {:>12.3} {:>12.2} {:>8}",
            n,
            o.report.steps,
            o.report.qp_median_us,
            o.report.qp_max_us,
            o.report.reached_goal()
        );
        rows.push(json!({"n_ep": n, "steps": o.report.steps, "step_us": o.report.qp_median_us, "max_us": o.report.qp_max_us, "reached_goal": o.report.reached_goal()}));
    }
    if let Some(path) = json_out {
        write_file(
            &path,
            to_json(&json!({"source": "mra3d", "rows": rows})).as_bytes(),
        )?;
    }
    Ok(ExitCode::SUCCESS)
}
