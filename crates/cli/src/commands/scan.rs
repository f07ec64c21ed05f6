//! `safe-mra scan`: a simulated lidar in a scenario's scene, written as a PLY point cloud (what
//! `[[obstacles]] cloud = ...` reads).

use super::run::load;
use crate::io::{CliError, CliResult, write_file};
use safe_mra::geometry::Vector;
use safe_mra::scenario::{AnyScene, Scenario, parse_scene_file};
use safe_mra::scene::Scene;
use safe_mra::scene::cloud::write_ply;
use safe_mra::scene::scan::{ScanSettings, scan};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// A pose `x,y[,z][,yaw]` (2D: `x,y[,yaw]`).
fn pose<const D: usize>(s: &str) -> CliResult<(Vector<D>, f64)> {
    let v: Vec<f64> = s
        .split(',')
        .map(|t| t.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| CliError(format!("--pose {s:?}: not numbers")))?;
    match v.len() {
        n if n == D => Ok((Vector::<D>::from_column_slice(&v), 0.0)),
        n if n == D + 1 => Ok((Vector::<D>::from_column_slice(&v[..D]), v[D])),
        n => Err(CliError(format!(
            "--pose {s:?}: {n} numbers; a {D}D pose is {D} coordinates and an optional yaw"
        ))),
    }
}

/// The sensor pose without `--pose`: the start's base if there is one (else the workspace's
/// centre), in 3D at the middle of the workspace's height.
fn default_pose<const D: usize>(scene: &Scene<D>, start: Option<&Vector<D>>) -> Vector<D> {
    let mut b = match start {
        Some(b) => *b,
        None => (scene.lower + scene.upper) * 0.5,
    };
    if D == 3 {
        b[2] = 0.5 * (scene.lower[2] + scene.upper[2]);
    }
    b
}

fn go<const D: usize>(
    name: &str,
    scene: &Scene<D>,
    start: Option<&Vector<D>>,
    out: PathBuf,
    poses: &[String],
    settings: &ScanSettings,
) -> CliResult<ExitCode> {
    let poses: Vec<(Vector<D>, f64)> = if poses.is_empty() {
        vec![(default_pose(scene, start), 0.0)]
    } else {
        poses
            .iter()
            .map(|s| pose::<D>(s))
            .collect::<CliResult<_>>()?
    };
    for (x, _) in &poses {
        if (0..D).any(|k| x[k] < scene.lower[k] || x[k] > scene.upper[k]) {
            return Err(CliError(format!(
                "--pose {:?}: outside the workspace",
                x.as_slice()
            )));
        }
    }
    let pts = scan(scene, &poses, settings).map_err(CliError)?;
    write_file(&out, &write_ply(&pts))?;
    println!(
        "{}: {} points from {} pose(s) -> {}",
        name,
        pts.len(),
        poses.len(),
        out.display()
    );
    Ok(ExitCode::SUCCESS)
}

pub fn run(
    scenario: &str,
    out: PathBuf,
    poses: Vec<String>,
    settings: ScanSettings,
) -> CliResult<ExitCode> {
    // a scenario (the default pose is its start), else a scene file (robot, start and goal
    // optional; the robot plays no part in a scan)
    let full = load(Some(scenario), None);
    if full.is_err() && Path::new(scenario).is_file() {
        let (name, scene, _) = parse_scene_file(Path::new(scenario))?;
        return match scene {
            AnyScene::D2(s) => go(&name, &s, None, out, &poses, &settings),
            AnyScene::D3(s) => go(&name, &s, None, out, &poses, &settings),
        };
    }
    match full? {
        Scenario::D2(p) => go(
            &p.name,
            &p.scene,
            Some(&p.start.base),
            out,
            &poses,
            &settings,
        ),
        Scenario::D3(p) => go(
            &p.name,
            &p.scene,
            Some(&p.start.base),
            out,
            &poses,
            &settings,
        ),
    }
}
