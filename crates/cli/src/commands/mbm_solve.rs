//! `safe-mra mbm DIR --robot ROBOT.toml`: every MotionBenchMaker problem solved as a user
//! would, through a scenario of its own (see [`super::mbm`]).
//!
//! Each problem's scenario is [`benchmark_scenario`]'s; the robot's paths are relative to the
//! robot file.

use super::mbm::ProblemFiles;
use crate::io::{CliError, CliResult};
use safe_mra::scenario::moveit::benchmark_scenario;
use safe_mra::scenario::{RobotSpec, ScenarioFile};
use serde::Deserialize;
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotFile {
    robot: RobotSpec,
}

/// One problem's result.
struct Outcome {
    class: String,
    id: String,
    /// Planned (`Err`: why not).
    plan: Result<(), String>,
    reached: bool,
    verified: bool,
    plan_s: f64,
    run_s: f64,
    steps: usize,
    path_length: Option<f64>,
    /// path and region wall times (ms)
    path_ms: Option<f64>,
    regions_ms: Option<f64>,
    min_clearance: Option<f64>,
    /// the verifier's reasons, when it did not certify the run
    why: Option<String>,
    /// the verifier found contact at a sample (not only an uncertified bound between them)
    contact: bool,
    /// the start or goal itself has two of the robot's bodies overlapping (VAMP counts such a
    /// problem invalid), and the only contact the verifier found is the robot's with itself
    given_self_contact: bool,
}

pub fn solve(
    problems: &[ProblemFiles],
    robot_file: &Path,
    jobs: usize,
    out: Option<&Path>,
) -> CliResult<ExitCode> {
    let text = safe_mra::input::read_text(robot_file, safe_mra::input::Kind::Scenario)
        .map_err(|e| CliError(format!("--robot {}: {e}", robot_file.display())))?;
    let spec: RobotFile = toml::from_str(&text)
        .map_err(|e| CliError(format!("--robot {}: {e}", robot_file.display())))?;
    let robot_dir = robot_file
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Outcome>> = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, problems.len().max(1)) {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(pf) = problems.get(k) else { break };
                    let o = solve_one(pf, &spec.robot, &robot_dir, out);
                    if let Ok(mut r) = results.lock() {
                        r.push(o);
                    }
                }
            });
        }
    });
    let mut results = results
        .into_inner()
        .map_err(|_| CliError("a worker panicked".into()))?;
    results.sort_by(|a, b| (&a.class, &a.id).cmp(&(&b.class, &b.id)));
    if let Some(dir) = out {
        write_jsonl(dir, &results)?;
    }
    Ok(report(&results))
}

/// The scenario of one problem (see the module docs), planned, simulated and verified.
/// With `out`, the scenario is also written to `OUT/scenarios/<class>_<id>.toml` (its robot
/// paths made absolute), for `safe-mra run` on that one problem.
fn solve_one(
    pf: &ProblemFiles,
    robot: &RobotSpec,
    robot_dir: &Path,
    out: Option<&Path>,
) -> Outcome {
    let mut o = Outcome {
        class: pf.class.clone(),
        id: pf.id.clone(),
        plan: Ok(()),
        reached: false,
        verified: false,
        plan_s: f64::NAN,
        run_s: f64::NAN,
        steps: 0,
        path_length: None,
        path_ms: None,
        regions_ms: None,
        min_clearance: None,
        why: None,
        contact: false,
        given_self_contact: false,
    };
    let file = scenario_of(pf, robot);
    if let (Some(dir), Ok(f)) = (out, &file) {
        save_scenario(dir, f, robot_dir);
    }
    let problem = match file.and_then(|f| {
        safe_mra::scenario::from_file_in(f, Some(robot_dir)).map_err(|e| e.to_string())
    }) {
        Ok(safe_mra::scenario::Scenario::D3(p)) => p,
        Ok(_) => {
            o.plan = Err("not a 3D scenario".into());
            return o;
        }
        Err(e) => {
            o.plan = Err(e);
            return o;
        }
    };
    let t0 = std::time::Instant::now();
    let plan = match safe_mra::pipeline::plan_problem(&problem) {
        Ok(p) => p,
        Err(e) => {
            o.plan_s = t0.elapsed().as_secs_f64();
            o.plan = Err(e.to_string());
            return o;
        }
    };
    o.plan_s = t0.elapsed().as_secs_f64();
    o.path_length = plan.per_body.as_ref().map(|pb| pb.path_length);
    o.path_ms = plan.per_body.as_ref().map(|pb| pb.path_ms);
    o.regions_ms = plan.per_body.as_ref().map(|pb| pb.regions_ms);
    let t1 = std::time::Instant::now();
    match safe_mra::pipeline::simulate_and_verify(&problem, &plan, &mut |_, _| {}) {
        Ok((trajectory, report, verdict)) => {
            o.run_s = t1.elapsed().as_secs_f64();
            if let Some(dir) = out {
                save_joints(dir, &problem, &trajectory);
            }
            o.reached = report.reached_goal();
            o.verified = verdict.is_safe();
            o.steps = report.steps;
            o.min_clearance = verdict
                .geometry
                .as_ref()
                .map(|g| g.min_clearance_continuous)
                .filter(|c| c.is_finite());
            let g = verdict.geometry.as_ref();
            let obstacle_contact =
                verdict.colliding_steps > 0 || g.is_some_and(|g| g.colliding_steps > 0);
            let self_contact = g.is_some_and(|g| g.self_collision_steps > 0);
            o.contact = obstacle_contact || self_contact;
            o.given_self_contact = self_contact
                && !obstacle_contact
                && problem.warnings.iter().any(|w| w.contains("overlap"));
            if !o.verified {
                let run = safe_mra::pipeline::Outcome {
                    plan,
                    trajectory,
                    report,
                    verdict,
                    plan_time_s: o.plan_s,
                    sim_time_s: o.run_s,
                };
                let summary = safe_mra::report::summary_of(&problem, &run, o.plan_s + o.run_s);
                o.why = summary.failure().map(|w| w.replace('\n', "; "));
            }
        }
        Err(e) => o.plan = Err(format!("simulation: {e}")),
    }
    o
}

/// The scenario of one problem ([`benchmark_scenario`]), its files by absolute path.
fn scenario_of(pf: &ProblemFiles, robot: &RobotSpec) -> Result<ScenarioFile, String> {
    let abs = |p: &Path| std::fs::canonicalize(p).map_err(|e| format!("{}: {e}", p.display()));
    benchmark_scenario(
        &format!("{}_{}", pf.class, pf.id),
        &abs(&pf.scene)?,
        &abs(&pf.request)?,
        robot,
    )
}

/// Writes `f` to `dir/scenarios/<name>.toml` with the robot's relative paths resolved against
/// `robot_dir` (best effort: a failure to write loses only the copy).
fn save_scenario(dir: &Path, f: &ScenarioFile, robot_dir: &Path) {
    let mut f = f.clone();
    let abs = |p: &str| {
        std::fs::canonicalize(robot_dir.join(p))
            .map_or_else(|_| p.to_string(), |p| p.to_string_lossy().to_string())
    };
    let r = &mut f.robot;
    r.file = r.file.as_deref().map(abs);
    r.srdf = r.srdf.as_deref().map(abs);
    r.package_dirs = r.package_dirs.iter().map(|d| abs(d)).collect();
    let dir = dir.join("scenarios");
    if std::fs::create_dir_all(&dir).is_ok()
        && let Ok(text) = toml::to_string(&f)
    {
        let _ = std::fs::write(dir.join(format!("{}.toml", f.name)), text);
    }
}

/// Writes the recorded configurations to `dir/trajectories/<name>.csv` (`step` and one column
/// per joint, URDF names), for an independent replay (`tools/mbm_replay.py`; best effort).
fn save_joints(dir: &Path, p: &safe_mra::scenario::Problem<3>, t: &safe_mra::sim::Trajectory<3>) {
    let dir = dir.join("trajectories");
    if std::fs::create_dir_all(&dir).is_err() {
        return;
    }
    let mut text = String::from("step");
    for n in &p.joint_names {
        text.push(',');
        text.push_str(n.strip_prefix("q_").unwrap_or(n));
    }
    text.push('\n');
    for s in 0..t.len() {
        text.push_str(&(s * t.stride()).to_string());
        for v in t.joints_at(s) {
            text.push_str(&format!(",{v:.17e}"));
        }
        text.push('\n');
    }
    let _ = std::fs::write(dir.join(format!("{}.csv", p.name)), text);
}

/// The median of the finite values of `v` (NaN when there are none).
pub(crate) fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The per-class table, every failure with its reason, and the closing line.
fn report(results: &[Outcome]) -> ExitCode {
    let mut classes: Vec<&str> = results.iter().map(|r| r.class.as_str()).collect();
    classes.dedup();
    println!(
        "class                      tried  planned  reached  verified  plan_ms(median)  run_s(median)"
    );
    for c in &classes {
        let of: Vec<&Outcome> = results.iter().filter(|r| r.class == *c).collect();
        let planned = of.iter().filter(|r| r.plan.is_ok()).count();
        let reached = of.iter().filter(|r| r.reached).count();
        let verified = of.iter().filter(|r| r.plan.is_ok() && r.verified).count();
        println!(
            "{c:26} {:5}  {planned:7}  {reached:7}  {verified:8}  {:15.1}  {:13.2}",
            of.len(),
            1e3 * median(of.iter().map(|r| r.plan_s).collect()),
            median(of.iter().map(|r| r.run_s).collect()),
        );
    }
    for r in results {
        let why = r.why.as_deref().unwrap_or("");
        match &r.plan {
            Err(e) => println!("failed: {} {}: {e}", r.class, r.id),
            Ok(()) if r.given_self_contact => println!(
                "self-contact given: {} {}: the start or goal itself has two of the robot's bodies overlapping; {why}",
                r.class, r.id
            ),
            Ok(()) if r.contact => println!("UNSAFE: {} {}: {why}", r.class, r.id),
            Ok(()) if !r.verified => println!("not certified: {} {}: {why}", r.class, r.id),
            Ok(()) if !r.reached => println!(
                "failed: {} {}: did not reach the goal in {} steps",
                r.class, r.id, r.steps
            ),
            Ok(()) => {}
        }
    }
    let count =
        |f: &dyn Fn(&Outcome) -> bool| results.iter().filter(|r| r.plan.is_ok() && f(r)).count();
    let unsafe_runs = count(&|r| r.contact && !r.given_self_contact);
    let uncertified = count(&|r| !r.verified && !r.contact);
    let given = count(&|r| r.given_self_contact);
    let passed = results.iter().filter(|r| r.reached && r.verified).count();
    println!(
        "median planning {:.1} ms, median whole run {:.2} s; {uncertified} not certified, \
         {given} with self-contact given at the start or goal; {unsafe_runs} unsafe",
        1e3 * median(results.iter().map(|r| r.plan_s).collect()),
        median(results.iter().map(|r| r.plan_s + r.run_s).collect()),
    );
    println!("{passed} passed, {} failed", results.len() - passed);
    if passed == results.len() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

fn write_jsonl(dir: &Path, results: &[Outcome]) -> CliResult<()> {
    std::fs::create_dir_all(dir).map_err(|e| CliError(format!("{}: {e}", dir.display())))?;
    let path = dir.join("mbm.jsonl");
    let mut f = std::io::BufWriter::new(
        std::fs::File::create(&path).map_err(|e| CliError(format!("{}: {e}", path.display())))?,
    );
    let fin = |v: f64| v.is_finite().then_some(v);
    for r in results {
        let line = serde_json::json!({
            "class": r.class, "problem": r.id,
            "planned": r.plan.is_ok(), "error": r.plan.as_ref().err(),
            "reached_goal": r.reached, "verified_safe": r.verified,
            "plan_time_s": fin(r.plan_s), "run_time_s": fin(r.run_s), "steps": r.steps,
            "path_length": r.path_length, "path_ms": r.path_ms, "regions_ms": r.regions_ms,
            "min_true_clearance_continuous": r.min_clearance, "verifier": r.why,
            "contact": r.contact, "self_contact_given": r.given_self_contact,
        });
        writeln!(f, "{line}").map_err(|e| CliError(format!("{}: {e}", path.display())))?;
    }
    Ok(())
}
