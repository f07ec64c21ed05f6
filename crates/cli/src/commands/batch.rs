//! `safe-mra batch` and `safe-mra suite`: many scenarios on every core.
//!
//! Each scenario is planned, simulated and verified on one of `--jobs` worker threads, which take
//! the next scenario from a shared queue when free (a long scenario never holds back the ones
//! queued behind it, as a static split of the list into halves would); one progress bar counts
//! them; `DIR/batch.jsonl` gets one row per scenario (its summary, the file name, and the error
//! if any) in the order given; a table closes the run. A scenario that fails does not stop the
//! others, and the exit code is 1 if any failed (did not reach the goal safely, or could not be
//! planned or loaded).
//!
//! The suite generates its scenes (random mazes with a rod and random 3D box fields with an
//! MRA of 2 to 6 edge points, `safe_mra::testing`), seeded, and runs them the same way.

use super::run::{load, outcome, write_outputs};
use crate::io::{CliError, CliResult, write_file};
use safe_mra::report::{Summary, dir_name, summary_of};
use safe_mra::route::SafeSetKind;
use safe_mra::scenario::{Problem, Scenario, ScenarioFile, from_file};
use safe_mra::testing::{random_field_3d, random_maze_2d};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// One row of `batch.jsonl`.
#[derive(Serialize)]
struct Row {
    file: String,
    #[serde(flatten)]
    summary: Option<Summary>,
    error: Option<String>,
}

impl Row {
    fn ok(&self) -> bool {
        self.error.is_none() && self.summary.as_ref().is_some_and(|s| s.ok())
    }
}

/// A scenario to run: where it came from and how to get it.
pub enum Job {
    /// A file (or built-in name).
    File(String),
    /// A generated scene.
    Generated(Box<ScenarioFile>),
}

impl Job {
    fn label(&self) -> String {
        match self {
            Job::File(f) => f.clone(),
            Job::Generated(f) => f.name.clone(),
        }
    }
}

fn run_problem<const D: usize>(p: &Problem<D>, out: Option<&Path>) -> CliResult<Summary> {
    let t0 = Instant::now();
    let o = outcome(p, false)?;
    let summary = summary_of(p, &o, t0.elapsed().as_secs_f64());
    if let Some(dir) = out {
        write_outputs(p, &o, &dir.join(dir_name(&p.name)), false, false, &summary)?;
    }
    Ok(summary)
}

/// Stack of each batch worker (bytes).
const WORKER_STACK: usize = 64 << 20;

/// The message of a caught panic.
fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".into())
}

fn run_job(job: &Job, out: Option<&Path>) -> Row {
    let scenario = match job {
        Job::File(f) => load(Some(f), None),
        Job::Generated(file) => from_file((**file).clone()).map_err(CliError::from),
    };
    let result = scenario.and_then(|s| match s {
        Scenario::D2(p) => run_problem(&p, out),
        Scenario::D3(p) => run_problem(&p, out),
    });
    match result {
        Ok(s) => {
            let error = s.failure().map(|why| why.replace('\n', "; "));
            Row {
                file: job.label(),
                summary: Some(s),
                error,
            }
        }
        Err(e) => Row {
            file: job.label(),
            summary: None,
            error: Some(e.0),
        },
    }
}

/// Runs `jobs` on `threads` workers; writes `out/batch.jsonl`; prints the table.
pub fn run_jobs(jobs: Vec<Job>, threads: usize, out: &Path, outputs: bool) -> CliResult<ExitCode> {
    if jobs.is_empty() {
        return Err(CliError("no scenarios given".into()));
    }
    if threads == 0 {
        return Err(CliError("--jobs: must be at least 1".into()));
    }
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(jobs.len() as u64),
        indicatif::ProgressDrawTarget::stderr(),
    );
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{bar:30}] {pos}/{len} scenarios ({elapsed})",
        )
        .expect("template"),
    );
    bar.set_message("running");
    let t0 = Instant::now();
    let per_scene = outputs.then_some(out);
    // a shared queue: each worker takes the next scenario when it is free, so one long
    // scenario never holds back others queued behind it on the same worker
    let next = std::sync::atomic::AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<Row>>> =
        jobs.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|scope| -> CliResult<()> {
        for _ in 0..threads.min(jobs.len()) {
            // a roomy stack and a caught panic: one scenario that trips a bug in a reader
            // costs its own row, never the others'
            std::thread::Builder::new()
                .stack_size(WORKER_STACK)
                .spawn_scoped(scope, || {
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(j) = jobs.get(i) else { break };
                        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                            run_job(j, per_scene)
                        }))
                        .unwrap_or_else(|p| Row {
                            file: j.label(),
                            summary: None,
                            error: Some(format!(
                                "internal error (a bug in safe-mra; please report it): {}",
                                panic_text(&*p)
                            )),
                        });
                        *slots[i].lock().unwrap_or_else(|e| e.into_inner()) = Some(r);
                        bar.inc(1);
                    }
                })
                .map_err(|e| CliError(format!("cannot start a worker thread: {e}")))?;
        }
        Ok(())
    })?;
    let rows: Vec<Row> = slots
        .into_iter()
        .map(|m| {
            m.into_inner()
                .unwrap_or_else(|e| e.into_inner())
                .expect("every job ran")
        })
        .collect();
    bar.finish_and_clear();
    let wall = t0.elapsed().as_secs_f64();
    let mut text = String::new();
    for r in &rows {
        text.push_str(&serde_json::to_string(r).map_err(|e| CliError(e.to_string()))?);
        text.push('\n');
    }
    let path = out.join("batch.jsonl");
    write_file(&path, text.as_bytes())?;
    println!(
        "{:32} {:>9} {:>7} {:>10} {:>9} {:>9}  result",
        "scenario", "safe set", "steps", "clear. [m]", "plan [s]", "wall [s]"
    );
    for r in &rows {
        let name: String = r.file.chars().take(32).collect();
        match &r.summary {
            Some(s) => println!(
                "{name:32} {:>9} {:>7} {:>10} {:>9.3} {:>9.3}  {}",
                s.safe_set,
                s.steps,
                s.min_clearance.map_or("n/a".into(), |c| format!("{c:.4}")),
                s.plan_time_s,
                s.wall_time_s,
                r.error.as_deref().unwrap_or("ok")
            ),
            None => println!(
                "{name:32} {:>9} {:>7} {:>10} {:>9} {:>9}  FAILED: {}",
                "-",
                "-",
                "-",
                "-",
                "-",
                r.error.as_deref().unwrap_or("")
            ),
        }
    }
    let passed = rows.iter().filter(|r| r.ok()).count();
    let unsafe_runs = rows
        .iter()
        .filter(|r| r.summary.as_ref().is_some_and(|s| s.collisions > 0))
        .count();
    println!(
        "{} scenarios on {threads} threads in {wall:.2} s; {unsafe_runs} unsafe; rows in {}",
        rows.len(),
        path.display()
    );
    println!("{passed} passed, {} failed", rows.len() - passed);
    Ok(if passed == rows.len() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// The number of worker threads: `--jobs`, or every core.
pub fn threads(jobs: Option<usize>) -> CliResult<usize> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    match jobs {
        None => Ok(cores),
        Some(j) if (1..=1024).contains(&j) => Ok(j),
        Some(j) => Err(CliError(format!("--jobs: {j} is outside 1..=1024"))),
    }
}

/// `safe-mra batch FILES...`.
pub fn batch(files: Vec<String>, jobs: Option<usize>, out: Option<PathBuf>) -> CliResult<ExitCode> {
    let out = out.unwrap_or_else(|| PathBuf::from("out/batch"));
    run_jobs(
        files.into_iter().map(Job::File).collect(),
        threads(jobs)?,
        &out,
        true,
    )
}

/// Which generated scenes the suite runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SuiteKind {
    /// Mazes and box fields alternating (the 50-scene suite).
    Mixed,
    /// Random 2D mazes only.
    Mazes,
    /// Random 3D box fields only.
    Fields,
}

/// The suite's scenes: scene `i` of the mixed suite is maze `seed + 100 + i` (even `i`) or box
/// field `seed + 200 + i` with `2 + (i / 2) % 5` edge points (odd `i`).
pub fn suite_files(
    scenes: usize,
    seed: u64,
    boxes: usize,
    kind: SuiteKind,
    safe_set: Option<SafeSetKind>,
) -> Vec<ScenarioFile> {
    (0..scenes)
        .map(|i| {
            let maze = match kind {
                SuiteKind::Mixed => i % 2 == 0,
                SuiteKind::Mazes => true,
                SuiteKind::Fields => false,
            };
            let mut f = if maze {
                random_maze_2d(seed + 100 + i as u64, 5)
            } else {
                let k = if kind == SuiteKind::Mixed { i / 2 } else { i };
                random_field_3d(seed + 200 + i as u64, 2 + k % 5, boxes)
            };
            f.regions.safe_set = safe_set;
            f
        })
        .collect()
}

/// `safe-mra suite`.
#[allow(clippy::too_many_arguments)]
pub fn suite(
    scenes: usize,
    seed: u64,
    boxes: usize,
    kind: SuiteKind,
    safe_set: Option<SafeSetKind>,
    jobs: Option<usize>,
    out: Option<PathBuf>,
) -> CliResult<ExitCode> {
    if !(1..=100_000).contains(&scenes) {
        return Err(CliError(format!(
            "--scenes: {scenes} is outside 1..=100000"
        )));
    }
    if boxes > 1000 {
        return Err(CliError(format!("--boxes: {boxes} is more than 1000")));
    }
    let out = out.unwrap_or_else(|| PathBuf::from("out/suite"));
    let jobs_list = suite_files(scenes, seed, boxes, kind, safe_set)
        .into_iter()
        .map(|f| Job::Generated(Box::new(f)))
        .collect();
    run_jobs(jobs_list, threads(jobs)?, &out, false)
}
