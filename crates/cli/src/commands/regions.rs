//! `safe-mra regions`: free-space regions, the route and transition states as JSON; with
//! `--seeds`, regions alone (what IRIS users want): one region per seed, from the scene only
//! (the robot, start and goal may be missing; the robot's `radius`, or `--radius`, is the
//! margin every region keeps from the obstacles).

use super::run::load;
use crate::io::{CliError, CliResult, to_json, write_file};
use safe_mra::geometry::Vector;
use safe_mra::pipeline::plan_problem;
use safe_mra::regions::{Inflator, IrisSettings};
use safe_mra::report::{region_json, regions_json};
use safe_mra::scenario::{AnyScene, Problem, Scenario, parse_scene_file};
use safe_mra::scene::Scene;
use serde_json::json;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

fn go<const D: usize>(p: &Problem<D>, json: Option<PathBuf>) -> CliResult<ExitCode> {
    let plan = plan_problem(p)?;
    emit(&to_json(&regions_json(&plan)), json)
}

fn emit(text: &str, json: Option<PathBuf>) -> CliResult<ExitCode> {
    match json {
        Some(path) => write_file(&path, text.as_bytes())?,
        None => print!("{text}"),
    }
    Ok(ExitCode::SUCCESS)
}

/// Most seeds of one call.
const MAX_SEEDS: usize = 100_000;

/// Seeds from `arg`: a file with one seed per line (coordinates separated by spaces or
/// commas; `#` comments), or inline `x,y[,z];x,y[,z];...`.
fn seeds(arg: &str, dim: usize) -> CliResult<Vec<Vec<f64>>> {
    let (text, what) = if Path::new(arg).is_file() {
        (
            safe_mra::input::read_text(Path::new(arg), safe_mra::input::Kind::Text)
                .map_err(|e| CliError(format!("--seeds {arg}: {e}")))?,
            arg.to_string(),
        )
    } else {
        (arg.replace(';', "\n"), "--seeds".to_string())
    };
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let v: Vec<f64> = line
            .split(|c: char| c == ',' || c.is_ascii_whitespace())
            .filter(|s| !s.is_empty())
            .map(|s| s.parse::<f64>().ok().filter(|v| v.is_finite()))
            .collect::<Option<_>>()
            .ok_or_else(|| {
                CliError(format!(
                    "{what}: line {}: {line:?} is not {dim} numbers",
                    i + 1
                ))
            })?;
        if v.len() != dim {
            return Err(CliError(format!(
                "{what}: line {}: {} coordinates; the scene is {dim}D",
                i + 1,
                v.len()
            )));
        }
        out.push(v);
        if out.len() > MAX_SEEDS {
            return Err(CliError(format!("{what}: more than {MAX_SEEDS} seeds")));
        }
    }
    if out.is_empty() {
        return Err(CliError(format!(
            "{what}: no seeds (a file, or x,y[,z];...)"
        )));
    }
    Ok(out)
}

fn seeded<const D: usize>(
    name: &str,
    scene: &Scene<D>,
    seeds_arg: &str,
    radius: f64,
    json: Option<PathBuf>,
) -> CliResult<ExitCode> {
    let settings = IrisSettings {
        margin: radius,
        ..IrisSettings::default()
    };
    let mut inflator = Inflator::<D>::new();
    let mut regions = Vec::new();
    for (i, s) in seeds(seeds_arg, D)?.into_iter().enumerate() {
        let seed = Vector::<D>::from_column_slice(&s);
        let r = inflator
            .inflate(scene, &[seed], &settings)
            .map_err(|e| CliError(format!("seed {i} {s:?}: {e}")))?;
        regions.push(region_json(&r));
    }
    emit(
        &to_json(&json!({"scenario": name, "dim": D, "margin": radius, "regions": regions})),
        json,
    )
}

pub fn run(
    scenario: Option<&str>,
    json: Option<PathBuf>,
    n_ep: Option<usize>,
    seeds_arg: Option<&str>,
    radius: Option<f64>,
) -> CliResult<ExitCode> {
    let Some(seeds_arg) = seeds_arg else {
        if radius.is_some() {
            return Err(CliError("--radius: only with --seeds".into()));
        }
        return match load(scenario, n_ep)? {
            Scenario::D2(p) => go(&p, json),
            Scenario::D3(p) => go(&p, json),
        };
    };
    if let Some(r) = radius
        && !(r.is_finite() && r >= 0.0)
    {
        return Err(CliError(format!("--radius: {r}; must be >= 0")));
    }
    let file = scenario.ok_or_else(|| {
        CliError("--seeds needs a scene file or a built-in scenario's name".into())
    })?;
    if !Path::new(file).is_file() {
        // a built-in scenario: its scene, its robot's radius
        return match load(Some(file), n_ep)? {
            Scenario::D2(p) => seeded(
                &p.name,
                &p.scene,
                seeds_arg,
                radius.unwrap_or(p.radius),
                json,
            ),
            Scenario::D3(p) => seeded(
                &p.name,
                &p.scene,
                seeds_arg,
                radius.unwrap_or(p.radius),
                json,
            ),
        };
    }
    let (name, scene, file_radius) = parse_scene_file(Path::new(file))?;
    let r = radius.or(file_radius).unwrap_or(0.0);
    match scene {
        AnyScene::D2(s) => seeded(&name, &s, seeds_arg, r, json),
        AnyScene::D3(s) => seeded(&name, &s, seeds_arg, r, json),
    }
}
