//! `safe-mra bench`: the paper's timing table. One full control step (forward kinematics,
//! constraint evaluation, QP) per iteration, beside the same QP solved alone by Clarabel and,
//! with the bench-only `daqp` feature, by DAQP, in the same run on the same QPs.
//!
//! Random states are unrelated problems, so every timed step starts cold (no warm start); the
//! in-run numbers of `--scenario` show the closed-loop warm start. Timing is in batches of 32
//! steps (clock overhead out); ours and the peers alternate in rounds so that a noisy machine
//! slows both alike, and the table reports the median batch.
//!
//! With `--robot`, the scenario's constraint providers take part: its self-collision pairs and
//! its floor, in our step and in the dense QP the peers solve (their rows assembled from the
//! dense Jacobians, `DenseFilter::filter_with`). The random configurations are then drawn clear
//! of self-contact and of the floor, as a robot in closed loop is.

use crate::io::{CliError, CliResult, to_json, write_file};
use safe_mra::control::{ConstraintProvider, DenseFilter, FilterParams, SafetyFilter};
use safe_mra::kinematics::Kinematics;
#[cfg(feature = "clarabel")]
use safe_mra::mra_qp::{Problem, reference};
use safe_mra::pipeline::RunRows;
use safe_mra::testing::{FilterInstance, SplitMix, mra_instance, random_mra, robot_instance};
use serde::Serialize;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(Serialize)]
struct Row {
    #[serde(skip_serializing_if = "Option::is_none")]
    robot: Option<String>,
    n_ep: usize,
    step_us: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    daqp_us: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    daqp_oneshot_us: Option<f64>,
    #[serde(skip_serializing_if = "is_nan")]
    clarabel_us: f64,
    #[serde(skip_serializing_if = "is_nan")]
    ratio_clarabel: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    ratio_daqp: Option<f64>,
}

fn is_nan(v: &f64) -> bool {
    v.is_nan()
}

#[derive(Serialize)]
struct Table {
    source: &'static str,
    rows: Vec<Row>,
    #[serde(skip_serializing_if = "Option::is_none")]
    exponent_10_100: Option<f64>,
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        return f64::NAN;
    }
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

const BATCH: usize = 32;

/// Times `batches` batches of one step each over the instances, appending microseconds per
/// step to `samples`.
fn time_batches(samples: &mut Vec<f64>, batches: usize, mut step: impl FnMut(usize) -> f64) {
    let mut k = 0;
    let mut sink = 0.0;
    for _ in 0..batches {
        let t0 = Instant::now();
        for _ in 0..BATCH {
            sink += step(k);
            k += 1;
        }
        samples.push(t0.elapsed().as_secs_f64() * 1e6 / BATCH as f64);
    }
    std::hint::black_box(sink);
}

/// The constraint providers of a `--robot` bench (none for the random MRAs): the scenario's
/// rows as a run has them (self-collision pairs, the floor, moving obstacles at time 0).
#[derive(Clone, Default)]
struct Rows(RunRows<3>);

impl Rows {
    /// `f` with the providers as the filter takes them, without allocating.
    fn with<R>(&mut self, f: impl FnOnce(&mut [&mut dyn ConstraintProvider<3>]) -> R) -> R {
        f(&mut self.0.providers())
    }

    /// Whether the robot at `points` is clear of itself, of the floor and of the moving
    /// obstacles.
    fn clear(&self, points: &[safe_mra::geometry::Vector<3>]) -> bool {
        let r = &self.0;
        r.self_pairs
            .as_ref()
            .is_none_or(|s| s.min_barrier(points) > 0.0)
            && r.floor.as_ref().is_none_or(|f| f.min_barrier(points) > 0.0)
            && r.moving
                .as_ref()
                .is_none_or(|m| m.min_clearance(points, 0.0) > m.margin)
    }
}

/// One cold control step per call, cycling through `instances`.
fn step_timer<'a>(
    instances: &'a [FilterInstance<3>],
    filter: &'a mut SafetyFilter<3>,
    rows: &'a mut Rows,
) -> impl FnMut(usize) -> f64 + 'a {
    let params = FilterParams::default();
    move |k| {
        let inst = &instances[k % instances.len()];
        filter.reset_warm_start();
        rows.with(|providers| {
            let out = filter
                .filter_with(
                    &inst.robot,
                    &inst.config,
                    &inst.ellipsoid,
                    providers,
                    &inst.nominal,
                    &params,
                )
                .expect("valid instance");
            out.u[0]
        })
    }
}

/// The dense QPs of the instances: `(K, A, b)`.
fn dense_qps(
    instances: &[FilterInstance<3>],
    rows: &mut Rows,
) -> Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let mut dense = DenseFilter::new(&instances[0].robot);
    let mut qps: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = instances
        .iter()
        .map(|i| {
            rows.with(|providers| {
                dense
                    .filter_with(
                        &i.robot,
                        &i.config,
                        &i.ellipsoid,
                        providers,
                        &i.nominal,
                        &FilterParams::default(),
                    )
                    .expect("valid instance");
            });
            let (a, b) = dense.constraints();
            (i.nominal.clone(), a.to_vec(), b.to_vec())
        })
        .collect();
    pad_rows(&mut qps);
    qps
}

/// Pads the QPs to the most rows any has, with rows no input meets (`u_0 >= -1e30`, DAQP's
/// minus infinity): a DAQP workspace has one size, and the providers give each state its own
/// number of rows.
fn pad_rows(qps: &mut [(Vec<f64>, Vec<f64>, Vec<f64>)]) {
    let most = qps.iter().map(|q| q.2.len()).max().unwrap_or(0);
    for (k, a, b) in qps.iter_mut() {
        let n = k.len();
        while b.len() < most {
            let at = a.len();
            a.resize(at + n, 0.0);
            a[at] = 1.0;
            b.push(-1e30);
        }
    }
}

/// Median Clarabel time (microseconds) on the same QPs (setup included, as a per-step user
/// pays it; Clarabel's default tolerances tightened to 1e-11, see `mra_qp::reference`), with
/// the `clarabel` feature.
#[cfg(not(feature = "clarabel"))]
fn time_clarabel(_: &[(Vec<f64>, Vec<f64>, Vec<f64>)], _: usize) -> f64 {
    f64::NAN
}

#[cfg(feature = "clarabel")]
fn time_clarabel(qps: &[(Vec<f64>, Vec<f64>, Vec<f64>)], solves: usize) -> f64 {
    let mut samples = Vec::with_capacity(solves);
    for s in 0..solves {
        let (k, a, b) = &qps[s % qps.len()];
        let t0 = Instant::now();
        let r = reference::solve(&Problem::new(k, a, b));
        samples.push(t0.elapsed().as_secs_f64() * 1e6);
        std::hint::black_box(r.objective);
    }
    median(&mut samples)
}

#[cfg(feature = "daqp")]
mod peer {
    use super::*;
    use crate::daqp::{Daqp, Qp, quadprog};

    /// DAQP on the same QPs: `(workspace re-used, one-shot)` medians, alternating in rounds
    /// with our step; the solutions are checked against ours.
    pub fn time(
        instances: &[FilterInstance<3>],
        qps: &[(Vec<f64>, Vec<f64>, Vec<f64>)],
        steps: usize,
        ours: &mut Vec<f64>,
        rows: &mut Rows,
    ) -> CliResult<(f64, f64)> {
        let n = qps[0].0.len();
        let mut dq: Vec<Qp> = qps.iter().map(|(k, a, b)| Qp::from_cbf(k, a, b)).collect();
        let mut ws =
            Daqp::new(n, &mut dq[0].clone()).ok_or_else(|| CliError("DAQP setup failed".into()))?;
        let mut x = vec![0.0; n];
        // agreement with the filter on every QP
        let mut filter = SafetyFilter::new(&instances[0].robot);
        for (i, q) in dq.iter_mut().enumerate() {
            let flag = ws.solve(q, &mut x);
            let inst = &instances[i];
            let u: Vec<f64> = rows.with(|providers| {
                filter
                    .filter_with(
                        &inst.robot,
                        &inst.config,
                        &inst.ellipsoid,
                        providers,
                        &inst.nominal,
                        &FilterParams::default(),
                    )
                    .expect("valid")
                    .u
                    .to_vec()
            });
            let off = u
                .iter()
                .zip(&x)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if flag != 1 || off > 1e-6 * (1.0 + x.iter().map(|v| v.abs()).fold(0.0, f64::max)) {
                return Err(CliError(format!(
                    "DAQP and the filter disagree on QP {i}: exit flag {flag}, |du| = {off:e}"
                )));
            }
        }
        let (mut reuse, mut oneshot) = (Vec::new(), Vec::new());
        let rounds = 10;
        let per = (steps / BATCH / rounds).max(1);
        for _ in 0..rounds {
            time_batches(ours, per, step_timer(instances, &mut filter, rows));
            time_batches(&mut reuse, per, |k| {
                let q = &mut dq[k % qps.len()];
                ws.solve(q, &mut x);
                x[0]
            });
            time_batches(&mut oneshot, (per / 4).max(1), |k| {
                let q = &mut dq[k % qps.len()];
                quadprog(q, &mut x);
                x[0]
            });
        }
        Ok((median(&mut reuse), median(&mut oneshot)))
    }
}

#[cfg(not(feature = "daqp"))]
mod peer {
    use super::*;
    pub fn time(
        _: &[FilterInstance<3>],
        _: &[(Vec<f64>, Vec<f64>, Vec<f64>)],
        _: usize,
        _: &mut Vec<f64>,
        _: &mut Rows,
    ) -> CliResult<(f64, f64)> {
        Err(CliError(
            "--vs-daqp: this binary was built without DAQP; run tools/fetch_daqp.sh, then \
             cargo build --release --features daqp"
                .into(),
        ))
    }
}

/// The least-squares slope of `log t` against `log N_ep`.
fn exponent(rows: &[(f64, f64)]) -> Option<f64> {
    if rows.len() < 2 {
        return None;
    }
    let n = rows.len() as f64;
    let (xs, ys): (Vec<f64>, Vec<f64>) = rows.iter().map(|(a, b)| (a.ln(), b.ln())).unzip();
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// Largest `--steps`.
pub const MAX_STEPS: usize = 10_000_000;

/// The robot of scenario `name` (a file or built-in name), its label, base height and
/// constraint providers (self-collision pairs, the floor).
fn scenario_robot(name: &str) -> CliResult<(String, safe_mra::kinematics::Robot<3>, f64, Rows)> {
    match super::run::load(Some(name), None)? {
        safe_mra::scenario::Scenario::D3(p) => Ok((
            p.name.clone(),
            p.robot.clone(),
            p.start.base[2],
            Rows(RunRows {
                self_pairs: p.self_collision.clone(),
                floor: p.floor.clone(),
                per_body: None,
                moving: safe_mra::pipeline::moving_rows(&p),
            }),
        )),
        safe_mra::scenario::Scenario::D2(_) => {
            Err(CliError(format!("--robot {name}: a 3D scenario is needed")))
        }
    }
}

/// Times one table row: our step (and DAQP on the same QPs with `vs_daqp`), Clarabel.
fn time_row(
    instances: &[FilterInstance<3>],
    steps: usize,
    vs_daqp: bool,
    rows: &mut Rows,
) -> CliResult<Row> {
    let robot = &instances[0].robot;
    let n = robot.edge_points();
    let qps = dense_qps(instances, rows);
    let mut ours = Vec::new();
    let daqp = if vs_daqp {
        Some(peer::time(instances, &qps, steps, &mut ours, rows)?)
    } else {
        let mut filter = SafetyFilter::new(robot);
        time_batches(
            &mut ours,
            steps / BATCH,
            step_timer(instances, &mut filter, rows),
        );
        None
    };
    let step = median(&mut ours);
    let clar = time_clarabel(&qps, (steps / 20).clamp(200, 2000));
    let ratio_daqp = daqp.map(|(d, _)| d / step);
    println!(
        "{:>5} {:>10.3} {:>10} {:>12} {:>10.2} {:>9} {:>9.1}",
        n,
        step,
        daqp.map_or("-".into(), |(d, _)| format!("{d:.3}")),
        daqp.map_or("-".into(), |(_, o)| format!("{o:.3}")),
        clar,
        ratio_daqp.map_or("-".into(), |r| format!("{r:.2}")),
        clar / step
    );
    Ok(Row {
        robot: None,
        n_ep: n,
        step_us: step,
        daqp_us: daqp.map(|d| d.0),
        daqp_oneshot_us: daqp.map(|d| d.1),
        clarabel_us: clar,
        ratio_clarabel: clar / step,
        ratio_daqp,
    })
}

pub fn run(
    n_ep: Option<Vec<usize>>,
    json: Option<PathBuf>,
    steps: usize,
    scenario: bool,
    vs_daqp: bool,
    robot: Option<String>,
    without_providers: bool,
) -> CliResult<ExitCode> {
    let counts = n_ep.unwrap_or_else(|| vec![2, 3, 4, 5, 6, 10, 20, 50, 100]);
    let max = safe_mra::scenario::MAX_EDGE_POINTS;
    if let Some(bad) = counts.iter().find(|&&n| !(2..=max).contains(&n)) {
        return Err(CliError(format!("--n-ep: {bad} is outside 2..={max}")));
    }
    if !(BATCH..=MAX_STEPS).contains(&steps) {
        return Err(CliError(format!(
            "--steps: {steps} is outside {BATCH}..={MAX_STEPS}"
        )));
    }
    if scenario {
        return super::run::bench_scenarios(&counts, json);
    }
    let mut rows = Vec::new();
    println!(
        "MRA CBF-QP, one full control step (FK + constraints + QP) beside the QP alone, median"
    );
    println!(
        "{:>5} {:>10} {:>10} {:>12} {:>10} {:>9} {:>9}",
        "N_ep", "step [us]", "DAQP [us]", "DAQP 1x [us]", "Clar. [us]", "DAQP/us", "Clar./us"
    );
    let mut fit = Vec::new();
    if let Some(name) = robot {
        let (label, robot, height, mut providers) = scenario_robot(&name)?;
        if without_providers {
            providers = Rows::default();
        }
        let mut rng = SplitMix::new(77);
        // configurations clear of self-contact and of the floor, as in closed loop
        let mut pts = vec![safe_mra::geometry::Vector::<3>::zeros(); robot.edge_points()];
        let mut instances = Vec::new();
        for _ in 0..100_000 {
            if instances.len() == 64 {
                break;
            }
            let inst = robot_instance(&mut rng, &robot, height);
            robot.positions(&inst.config, &mut pts);
            if providers.clear(&pts) {
                instances.push(inst);
            }
        }
        if instances.len() < 64 {
            return Err(CliError(format!(
                "--robot {name}: found only {} random configurations clear of self-contact and the floor",
                instances.len()
            )));
        }
        println!(
            "robot {label}: {} edge points, {} inputs, {} joints with position limits, {} self pairs{}",
            robot.edge_points(),
            robot.inputs(),
            (0..robot.joint_count())
                .filter(|&j| robot.joint_limits(j)[0].is_finite())
                .count(),
            providers
                .0
                .self_pairs
                .as_ref()
                .map_or(0, |s| s.pairs().len()),
            match (providers.0.floor.is_some(), &providers.0.moving) {
                (true, Some(m)) => format!(", the floor, {} moving obstacles", m.obstacles().len()),
                (false, Some(m)) => format!(", {} moving obstacles", m.obstacles().len()),
                (true, None) => ", the floor".to_string(),
                (false, None) => String::new(),
            }
        );
        let mut row = time_row(&instances, steps, vs_daqp, &mut providers)?;
        row.robot = Some(label);
        rows.push(row);
    } else {
        for &n in &counts {
            let mut rng = SplitMix::new(1000 + n as u64);
            let robot = random_mra(&mut rng, n);
            let instances: Vec<_> = (0..64).map(|_| mra_instance(&mut rng, &robot)).collect();
            let row = time_row(&instances, steps, vs_daqp, &mut Rows::default())?;
            if n >= 10 {
                fit.push((n as f64, row.step_us));
            }
            rows.push(row);
        }
    }
    let exponent = exponent(&fit);
    if let Some(e) = exponent {
        println!("step time ~ N_ep^{e:.2} from N_ep = 10 to 100 (least squares on log-log)");
    }
    println!("(paper, CVXGEN inside MATLAB: 23000 us at N_ep = 2 to 28200 us at N_ep = 6)");
    if let Some(path) = json {
        write_file(
            &path,
            to_json(&Table {
                source: "random",
                rows,
                exponent_10_100: exponent,
            })
            .as_bytes(),
        )?;
    }
    Ok(ExitCode::SUCCESS)
}
