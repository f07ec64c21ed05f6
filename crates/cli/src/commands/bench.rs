//! `safe-mra bench`: the paper's timing table. One full control step (forward kinematics,
//! Jacobians, constraint assembly, QP) per iteration, beside the same QP solved by Clarabel.

use crate::io::{CliResult, to_json, write_file};
use safe_mra::control::{DenseFilter, FilterParams, SafetyFilter};
use safe_mra::mra_qp::{Problem, reference};
use safe_mra::testing::{FilterInstance, SplitMix, mra_instance, random_mra};
use serde::Serialize;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(Serialize)]
struct Row {
    n_ep: usize,
    step_us: f64,
    clarabel_us: f64,
    ratio: f64,
}

#[derive(Serialize)]
struct Table {
    source: &'static str,
    rows: Vec<Row>,
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Median time of one control step in microseconds over `steps` steps cycling through
/// `instances`, timed in batches of 32 steps to keep clock overhead out.
pub fn time_steps(instances: &[FilterInstance<3>], steps: usize) -> f64 {
    let robot = &instances[0].robot;
    let mut filter = SafetyFilter::new(robot);
    let params = FilterParams::default();
    let batch = 32;
    let mut samples = Vec::with_capacity(steps / batch + 1);
    let mut k = 0;
    let mut sink = 0.0;
    for _ in 0..(steps / batch).max(1) {
        let t0 = Instant::now();
        for _ in 0..batch {
            let inst = &instances[k % instances.len()];
            k += 1;
            let out = filter
                .filter(robot, &inst.config, &inst.ellipsoid, &inst.nominal, &params)
                .expect("valid instance");
            sink += out.u[0];
        }
        samples.push(t0.elapsed().as_secs_f64() * 1e6 / batch as f64);
    }
    std::hint::black_box(sink);
    median(&mut samples)
}

/// Median Clarabel time (microseconds) on the same QPs.
fn time_clarabel(instances: &[FilterInstance<3>], solves: usize) -> f64 {
    let robot = &instances[0].robot;
    let mut filter = DenseFilter::new(robot);
    let params = FilterParams::default();
    let mut samples = Vec::with_capacity(solves);
    for s in 0..solves {
        let inst = &instances[s % instances.len()];
        filter
            .filter(robot, &inst.config, &inst.ellipsoid, &inst.nominal, &params)
            .expect("valid");
        let (a, b) = filter.constraints();
        let problem = Problem::new(&inst.nominal, a, b);
        let t0 = Instant::now();
        let r = reference::solve(&problem);
        samples.push(t0.elapsed().as_secs_f64() * 1e6);
        std::hint::black_box(r.objective);
    }
    median(&mut samples)
}

pub fn run(
    n_ep: Option<Vec<usize>>,
    json: Option<PathBuf>,
    steps: usize,
    scenario: bool,
) -> CliResult<ExitCode> {
    let counts = n_ep.unwrap_or_else(|| vec![2, 3, 4, 5, 6]);
    if let Some(bad) = counts.iter().find(|&&n| !(2..=200).contains(&n)) {
        return Err(crate::io::CliError(format!(
            "--n-ep: {bad} is outside 2..=200"
        )));
    }
    if scenario {
        return super::run::bench_scenarios(&counts, json);
    }
    let mut rows = Vec::new();
    println!("MRA CBF-QP, one full control step (FK + Jacobians + constraints + QP), median");
    println!(
        "{:>5} {:>12} {:>14} {:>8}",
        "N_ep", "step [us]", "Clarabel [us]", "ratio"
    );
    for &n in &counts {
        let mut rng = SplitMix::new(1000 + n as u64);
        let robot = random_mra(&mut rng, n);
        let instances: Vec<_> = (0..64).map(|_| mra_instance(&mut rng, &robot)).collect();
        let step = time_steps(&instances, steps);
        let clar = time_clarabel(&instances, (steps / 20).clamp(200, 2000));
        println!(
            "{:>5} {:>12.3} {:>14.2} {:>8.1}",
            n,
            step,
            clar,
            clar / step
        );
        rows.push(Row {
            n_ep: n,
            step_us: step,
            clarabel_us: clar,
            ratio: clar / step,
        });
    }
    println!("(paper, CVXGEN inside MATLAB: 23000 us at N_ep = 2 to 28200 us at N_ep = 6)");
    if let Some(path) = json {
        write_file(
            &path,
            to_json(&Table {
                source: "random",
                rows,
            })
            .as_bytes(),
        )?;
    }
    Ok(ExitCode::SUCCESS)
}
