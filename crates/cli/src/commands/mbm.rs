//! `safe-mra mbm DIR --robot ROBOT.toml --check`: a MotionBenchMaker problem folder
//! (`<class>/sceneNNNN.yaml` + `requestNNNN.yaml`) under the robot's body model: how many
//! starts and goals the controller's bodies accept (clear of every obstacle), per class, why
//! each refused one is refused, and which ones start or end with two of the robot's fitted
//! bodies overlapping (accepted as the scenario loader accepts them: that pair is kept from
//! overlapping deeper).
//!
//! Without `--check` every problem is solved as a user would: a scenario with the robot, the
//! scene (`[[obstacles]] moveit`), the request's start and goal (`[start] moveit`,
//! `[goal] moveit`) and per-body safe sets (`[regions] safe_sets = "per_body"`) is planned,
//! simulated and verified (the pipeline of `safe-mra run`), and the command prints, per class:
//! tried, reached, verified, median planning and execution time, and `N passed, M failed` (a
//! problem passes when it reaches its goal, every joint within tolerance, verified safe).

use crate::io::{CliError, CliResult};
use safe_mra::scenario::RobotSpec;
use safe_mra::scenario::moveit::{
    PoseCheck, check_pose, configuration, read_request, read_scene, true_clearance,
};
use safe_mra::verify::VerifyObstacle;
use serde::Deserialize;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotFile {
    robot: RobotSpec,
}

/// One problem's verdict.
struct Row {
    class: String,
    problem: String,
    start: PoseCheck,
    goal: PoseCheck,
}

/// What `safe-mra mbm` was asked to do.
pub struct MbmArgs {
    /// The problem folder.
    pub dir: PathBuf,
    /// The robot's TOML.
    pub robot: PathBuf,
    /// Only these classes.
    pub classes: Option<Vec<String>>,
    /// At most this many problems per class.
    pub count: Option<usize>,
    /// Only check the starts and goals.
    pub check: bool,
    /// Worker threads (solving).
    pub jobs: usize,
    /// Where to write one JSON line per problem.
    pub out: Option<PathBuf>,
}

pub fn run(args: MbmArgs) -> CliResult<ExitCode> {
    let problems = list_problems(&args.dir, args.classes.as_deref(), args.count)?;
    if args.check {
        check(&problems, &args.robot, args.out.as_deref())
    } else {
        super::mbm_solve::solve(&problems, &args.robot, args.jobs, args.out.as_deref())
    }
}

/// One MotionBenchMaker problem: its class, number, scene and request files.
pub struct ProblemFiles {
    pub class: String,
    pub id: String,
    pub scene: PathBuf,
    pub request: PathBuf,
}

/// The problems of `dir` (`<class>/sceneNNNN.yaml` with `requestNNNN.yaml`), classes and
/// problems in name order.
fn list_problems(
    dir: &Path,
    classes: Option<&[String]>,
    count: Option<usize>,
) -> CliResult<Vec<ProblemFiles>> {
    let mut class_dirs: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| CliError(format!("{}: {e}", dir.display())))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    class_dirs.sort();
    if let Some(c) = classes {
        class_dirs.retain(|d| {
            d.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| c.iter().any(|w| n == w || n.starts_with(&format!("{w}_"))))
        });
    }
    if class_dirs.is_empty() {
        return Err(CliError(format!(
            "{}: no problem classes (folders of sceneNNNN.yaml and requestNNNN.yaml)",
            dir.display()
        )));
    }
    let mut out = Vec::new();
    for cd in &class_dirs {
        let class = cd
            .file_name()
            .unwrap_or_default()
            .to_string_lossy()
            .to_string();
        let mut scenes: Vec<PathBuf> = std::fs::read_dir(cd)
            .map_err(|e| CliError(format!("{}: {e}", cd.display())))?
            .flatten()
            .map(|e| e.path())
            .filter(|p| {
                p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.starts_with("scene") && n.ends_with(".yaml"))
            })
            .collect();
        scenes.sort();
        if let Some(n) = count {
            scenes.truncate(n);
        }
        for scene in scenes {
            let name = scene.file_name().unwrap_or_default().to_string_lossy();
            let id = name
                .trim_start_matches("scene")
                .trim_end_matches(".yaml")
                .to_string();
            let request = cd.join(format!("request{id}.yaml"));
            out.push(ProblemFiles {
                class: class.clone(),
                id,
                scene,
                request,
            });
        }
    }
    Ok(out)
}

/// `--check`: the starts and goals under the body model.
fn check(problems: &[ProblemFiles], robot_file: &Path, out: Option<&Path>) -> CliResult<ExitCode> {
    let text = safe_mra::input::read_text(robot_file, safe_mra::input::Kind::Scenario)
        .map_err(|e| CliError(format!("--robot {}: {e}", robot_file.display())))?;
    let spec: RobotFile = toml::from_str(&text)
        .map_err(|e| CliError(format!("--robot {}: {e}", robot_file.display())))?;
    let built = spec
        .robot
        .build_robot::<3>(robot_file.parent())
        .map_err(|e| CliError(format!("--robot {}: {e}", robot_file.display())))?;
    // every pair the SRDF (or adjacency) does not exempt: nothing is exempted for touching
    let (pairs, _) = safe_mra::scenario::self_pairs(
        &built.bodies,
        &built.body_links,
        built
            .disabled_pairs
            .as_deref()
            .unwrap_or(&built.joined_links),
        &built.robot,
        &[],
    );
    let mut rows = Vec::new();
    for pf in problems {
        let scene_obstacles = read_scene(&pf.scene).map_err(CliError)?;
        let true_obstacles: Vec<safe_mra::verify::geometry::GeometryObstacle> = scene_obstacles
            .iter()
            .map(|o| safe_mra::verify::geometry::GeometryObstacle::new(o.vertices.clone()))
            .collect();
        let obstacles: Vec<(String, VerifyObstacle<3>)> = scene_obstacles
            .into_iter()
            .map(|o| (o.name, VerifyObstacle::new(o.vertices)))
            .collect();
        let req = read_request(&pf.request).map_err(CliError)?;
        let mut goal_values = req.start.clone();
        for (n, v, _, _) in &req.goal {
            goal_values.retain(|(g, _)| g != n);
            goal_values.push((n.clone(), *v));
        }
        let pose =
            |given: &[(String, f64)]| match configuration(&built.robot, &built.urdf_names, given) {
                Ok(q) => {
                    let mut p = check_pose(&built.robot, &built.bodies, &pairs, &obstacles, &q);
                    // beside a refusal, what the links' true geometry says
                    if !p.accepted()
                        && let Some(g) = &built.geometry
                    {
                        p.true_clearance = Some(true_clearance(g, &true_obstacles, &q));
                    }
                    p
                }
                Err(e) => PoseCheck {
                    clearance: f64::NAN,
                    closest: None,
                    self_clearance: f64::NAN,
                    self_closest: None,
                    refused: Some(e),
                    true_clearance: None,
                },
            };
        rows.push(Row {
            class: pf.class.clone(),
            problem: pf.id.clone(),
            start: pose(&req.start),
            goal: pose(&goal_values),
        });
    }
    report(&rows, &built.body_links, out)
}

fn report(rows: &[Row], links: &[(usize, Vec<String>)], out: Option<&Path>) -> CliResult<ExitCode> {
    let mut classes: Vec<&str> = rows.iter().map(|r| r.class.as_str()).collect();
    classes.dedup();
    println!("class                      tried  starts  goals  both  self-overlap");
    for c in &classes {
        let of: Vec<&Row> = rows.iter().filter(|r| r.class == *c).collect();
        let s = of.iter().filter(|r| r.start.accepted()).count();
        let g = of.iter().filter(|r| r.goal.accepted()).count();
        let b = of
            .iter()
            .filter(|r| r.start.accepted() && r.goal.accepted())
            .count();
        let o = of
            .iter()
            .filter(|r| r.start.self_overlap() || r.goal.self_overlap())
            .count();
        println!("{c:26} {:5}  {s:6}  {g:5}  {b:4}  {o:12}", of.len());
    }
    let name = |k: usize| {
        links
            .get(k)
            .map_or_else(|| format!("body {}", k + 1), |(_, l)| l.join("+"))
    };
    let why = |p: &PoseCheck| -> String {
        if let Some(r) = &p.refused {
            return r.clone();
        }
        let mut w = Vec::new();
        if !(p.clearance > 0.0) {
            let (b, o) = p.closest.clone().unwrap_or((0, "?".into()));
            let truth = p.true_clearance.map_or(String::new(), |t| {
                format!("; the true geometry's {t:+.4} m")
            });
            w.push(format!(
                "{} meets {o} (clearance {:.4} m{truth})",
                name(b),
                p.clearance
            ));
        }
        if !(p.self_clearance > 0.0) {
            let (a, b) = p.self_closest.unwrap_or((0, 0));
            w.push(format!(
                "{} meets {} (self clearance {:.4} m)",
                name(a),
                name(b),
                p.self_clearance
            ));
        }
        w.join("; ")
    };
    if let Some(dir) = out {
        std::fs::create_dir_all(dir).map_err(|e| CliError(format!("{}: {e}", dir.display())))?;
        let path = dir.join("mbm_check.jsonl");
        let mut f = std::io::BufWriter::new(
            std::fs::File::create(&path)
                .map_err(|e| CliError(format!("{}: {e}", path.display())))?,
        );
        for r in rows {
            let line = serde_json::json!({
                "class": r.class, "problem": r.problem,
                "start_accepted": r.start.accepted(), "goal_accepted": r.goal.accepted(),
                "start_clearance": finite(r.start.clearance), "goal_clearance": finite(r.goal.clearance),
                "start_true_clearance": r.start.true_clearance.and_then(finite),
                "goal_true_clearance": r.goal.true_clearance.and_then(finite),
                "start_self_clearance": finite(r.start.self_clearance),
                "goal_self_clearance": finite(r.goal.self_clearance),
                "start_self_overlap": r.start.self_overlap(), "goal_self_overlap": r.goal.self_overlap(),
                "start_why": why(&r.start), "goal_why": why(&r.goal),
            });
            writeln!(f, "{line}").map_err(|e| CliError(format!("{}: {e}", path.display())))?;
        }
    }
    for r in rows {
        for (which, p) in [("start", &r.start), ("goal", &r.goal)] {
            if !p.accepted() {
                println!("refused: {} {} {which}: {}", r.class, r.problem, why(p));
            } else if p.self_overlap() {
                println!(
                    "self-overlap (accepted, kept from deepening): {} {} {which}: {}",
                    r.class,
                    r.problem,
                    why(p)
                );
            }
        }
    }
    let accepted = rows
        .iter()
        .filter(|r| r.start.accepted() && r.goal.accepted())
        .count();
    println!("{accepted} accepted, {} refused", rows.len() - accepted);
    Ok(if accepted == rows.len() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}
