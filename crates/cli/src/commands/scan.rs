//! `safe-mra scan`: a simulated lidar in a scenario's scene, written as a PLY point cloud (what
//! `[[obstacles]] cloud = ...` reads).

use super::run::load;
use crate::io::{CliError, CliResult, write_file};
use safe_mra::geometry::Vector;
use safe_mra::scenario::{Problem, Scenario};
use safe_mra::scene::cloud::write_ply;
use safe_mra::scene::scan::{ScanSettings, scan};
use std::path::PathBuf;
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

fn go<const D: usize>(
    p: &Problem<D>,
    out: PathBuf,
    poses: &[String],
    settings: &ScanSettings,
) -> CliResult<ExitCode> {
    let poses: Vec<(Vector<D>, f64)> = if poses.is_empty() {
        // the start's base, in 3D at the middle of the workspace's height
        let mut b = p.start.base;
        if D == 3 {
            b[2] = 0.5 * (p.scene.lower[2] + p.scene.upper[2]);
        }
        vec![(b, 0.0)]
    } else {
        poses
            .iter()
            .map(|s| pose::<D>(s))
            .collect::<CliResult<_>>()?
    };
    for (x, _) in &poses {
        if (0..D).any(|k| x[k] < p.scene.lower[k] || x[k] > p.scene.upper[k]) {
            return Err(CliError(format!(
                "--pose {:?}: outside the workspace",
                x.as_slice()
            )));
        }
    }
    let pts = scan(&p.scene, &poses, settings).map_err(CliError)?;
    write_file(&out, &write_ply(&pts))?;
    println!(
        "{}: {} points from {} pose(s) -> {}",
        p.name,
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
    match load(Some(scenario), None)? {
        Scenario::D2(p) => go(&p, out, &poses, &settings),
        Scenario::D3(p) => go(&p, out, &poses, &settings),
    }
}
