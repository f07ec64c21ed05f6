//! `safe-mra run`: Algorithm 1 end to end — plan, simulate, verify independently, report.

use crate::io::{CliError, CliResult, read_input, to_json, write_file};
use safe_mra::figures;
use safe_mra::pipeline::{Outcome, execute};
use safe_mra::regions::saved::read_regions;
use safe_mra::report::{Summary, dir_name, regions_json, summary_of, trajectory_csv};
use safe_mra::scenario::{Problem, Scenario, mra3d_with, parse};
use serde_json::json;
use std::path::{Path, PathBuf};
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
    if name == "-" {
        let text = read_input(name, safe_mra::input::Kind::Scenario)?;
        return parse(&text).map_err(|e| CliError(format!("<stdin>: {e}")));
    }
    safe_mra::scenario::load(name).map_err(|e| CliError(e.to_string()))
}

/// Plans, simulates and verifies `p`, with a progress bar on stderr when `progress`.
pub fn outcome<const D: usize>(p: &Problem<D>, progress: bool) -> CliResult<Outcome<D>> {
    let bar = if progress {
        indicatif::ProgressBar::with_draw_target(None, indicatif::ProgressDrawTarget::stderr())
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} regions")
            .expect("template"),
    );
    bar.set_message(format!(
        "simulating {}",
        safe_mra::report::display_name(&p.name)
    ));
    let mut on_region = |k: usize, n: usize| {
        bar.set_length(n as u64);
        bar.set_position(k as u64);
    };
    let o = execute(p, &mut on_region);
    bar.finish_and_clear();
    Ok(o?)
}

/// Writes `regions.json`, `trajectory.csv`, the figures and `summary.json` into `dir`.
pub fn write_outputs<const D: usize>(
    p: &Problem<D>,
    o: &Outcome<D>,
    dir: &Path,
    figures_too: bool,
    viewer_too: bool,
    summary: &Summary,
) -> CliResult<()> {
    write_file(
        &dir.join("regions.json"),
        to_json(&regions_json(&o.plan)).as_bytes(),
    )?;
    write_file(
        &dir.join("trajectory.csv"),
        trajectory_csv(p, &o.trajectory).as_bytes(),
    )?;
    if figures_too {
        figures::write_all(dir, p, &o.plan, &o.trajectory)?;
    }
    if viewer_too {
        write_file(
            &dir.join("view.html"),
            safe_mra::viewer::html(p, &o.plan, &o.trajectory).as_bytes(),
        )?;
    }
    write_file(&dir.join("summary.json"), to_json(summary).as_bytes())
}

fn go<const D: usize>(
    p: &Problem<D>,
    out: Option<PathBuf>,
    no_figures: bool,
    no_viewer: bool,
) -> CliResult<ExitCode> {
    let t0 = Instant::now();
    let o = outcome(p, true)?;
    let dir = out.unwrap_or_else(|| PathBuf::from("out").join(dir_name(&p.name)));
    let summary = summary_of(p, &o, t0.elapsed().as_secs_f64());
    for w in &summary.warnings {
        eprintln!("warning: {w}");
    }
    write_outputs(p, &o, &dir, !no_figures, !no_viewer, &summary)?;
    let num = |v: Option<f64>| v.map_or("n/a".to_string(), |v| format!("{v:.4}"));
    println!(
        "{}: {} in {} steps ({:.2} s simulated) through {} {} regions; min barrier {}, min clearance {} m, {} colliding steps; QP median {:.2} us; wall {:.2} s -> {}",
        summary.scenario,
        if summary.reached_goal {
            "reached the goal"
        } else {
            "did NOT reach the goal"
        },
        summary.steps,
        summary.sim_time_s,
        summary.regions,
        summary.safe_set,
        num(summary.min_barrier),
        num(summary.min_clearance),
        summary.collisions,
        summary.qp.median_us,
        summary.wall_time_s,
        dir.display()
    );
    match summary.failure() {
        None => Ok(ExitCode::SUCCESS),
        Some(why) => {
            for line in why.lines() {
                eprintln!("error: {line}");
            }
            Ok(ExitCode::from(1))
        }
    }
}

/// Puts the saved regions of `file` into `p` (each checked against its scene with the link
/// radius as clearance).
fn with_saved_regions<const D: usize>(p: &mut Problem<D>, file: &Path) -> CliResult<()> {
    if p.seeds.is_some() {
        return Err(CliError(format!(
            "--regions {}: the scenario gives [regions] seeds too; use one or the other",
            file.display()
        )));
    }
    let text = safe_mra::input::read_text(file, safe_mra::input::Kind::Regions)
        .map_err(|e| CliError(format!("--regions {}: {e}", file.display())))?;
    let regions = read_regions::<D>(&text, &p.scene, p.radius)
        .map_err(|e| CliError(format!("--regions {}: {e}", file.display())))?;
    p.regions = Some(regions);
    Ok(())
}

pub fn run(
    scenario: Option<&str>,
    out: Option<PathBuf>,
    n_ep: Option<usize>,
    no_figures: bool,
    no_viewer: bool,
    regions: Option<&Path>,
) -> CliResult<ExitCode> {
    match load(scenario, n_ep)? {
        Scenario::D2(mut p) => {
            if let Some(f) = regions {
                with_saved_regions(&mut p, f)?;
            }
            go(&p, out, no_figures, no_viewer)
        }
        Scenario::D3(mut p) => {
            if let Some(f) = regions {
                with_saved_regions(&mut p, f)?;
            }
            go(&p, out, no_figures, no_viewer)
        }
    }
}

/// `bench --scenario`: the per-iteration filter time inside real `mra3d` runs (warm started,
/// as in a control loop).
pub fn bench_scenarios(counts: &[usize], json_out: Option<PathBuf>) -> CliResult<ExitCode> {
    println!("MRA CBF-QP inside mra3d runs: per-iteration filter time (FK + constraints + QP)");
    println!(
        "{:>5} {:>8} {:>12} {:>12} {:>8}",
        "N_ep", "steps", "median [us]", "max [us]", "goal"
    );
    let mut rows = Vec::new();
    for &n in counts.iter().filter(|&&n| n <= 8) {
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
