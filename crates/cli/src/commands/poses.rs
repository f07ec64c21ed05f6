//! `safe-mra poses SCENARIO POSES.csv`: the verifier's view of given poses of a URDF robot.
//! Each row of `POSES.csv` is a configuration in `trajectory.csv`'s columns (`base_x`,
//! `base_y`, `base_z`, then the joint columns: `base_yaw` if the base turns, `q_<joint>`;
//! other columns are ignored, so a `trajectory.csv` is itself a poses file). For each row the
//! command prints, by the verifier's own forward kinematics and the links' true collision
//! geometry: the smallest clearance to an obstacle (the floor included when it is in force),
//! the smallest clearance between two parts of the robot that may not touch, and which pair
//! that is. It is what an independent checker (coal through pinocchio in
//! `crates/py/tests/test_independent_geometry.py`) compares against.
//!
//! Rows are checked as separate samples (no motion between them). Without an SRDF, pairs that
//! touch in the first row are exempt from then on, as in a run.

use super::run::load;
use crate::io::{CliError, CliResult};
use safe_mra::scenario::Scenario;
use safe_mra::verify::geometry::GeometryChecker;
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

/// Most rows read (a trajectory of a long run is about this size).
const MAX_ROWS: usize = 1_000_000;

pub fn run(scenario: &str, poses: &Path) -> CliResult<ExitCode> {
    let Scenario::D3(p) = load(Some(scenario), None)? else {
        return Err(CliError(format!(
            "{scenario}: poses are checked for a URDF robot in 3D"
        )));
    };
    let Some((geometry, obstacles)) = p.geometry.as_ref() else {
        return Err(CliError(format!(
            "{scenario}: poses are checked for a URDF robot (its true collision geometry)"
        )));
    };
    let text = safe_mra::input::read_text(poses, safe_mra::input::Kind::Table)
        .map_err(|e| CliError(format!("{}: {e}", poses.display())))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines
        .next()
        .ok_or_else(|| CliError(format!("{}: empty (no header)", poses.display())))?
        .split(',')
        .map(str::trim)
        .collect();
    let column = |name: &str| {
        header.iter().position(|h| *h == name).ok_or_else(|| {
            CliError(format!(
                "{}: no column {name:?} (the columns of trajectory.csv: {})",
                poses.display(),
                safe_mra::report::config_columns(&p).join(", ")
            ))
        })
    };
    let base_cols: Vec<usize> = p
        .base_names
        .iter()
        .map(|n| column(n))
        .collect::<CliResult<_>>()?;
    let joint_cols: Vec<usize> = p
        .joint_names
        .iter()
        .map(|n| column(n))
        .collect::<CliResult<_>>()?;
    let mut check = GeometryChecker::new(geometry, obstacles, f64::INFINITY);
    let mut q = vec![0.0; joint_cols.len()];
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    let _ = writeln!(out, "row,clearance,self_clearance,self_pair");
    for (r, line) in lines.enumerate() {
        if r >= MAX_ROWS {
            return Err(CliError(format!(
                "{}: more than {MAX_ROWS} rows",
                poses.display()
            )));
        }
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let value = |c: usize| -> CliResult<f64> {
            let f = fields.get(c).ok_or_else(|| {
                CliError(format!(
                    "{}: row {}: no value for column {:?}",
                    poses.display(),
                    r + 1,
                    header[c]
                ))
            })?;
            f.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    CliError(format!(
                        "{}: row {}, column {:?}: {f:?} is not a finite number",
                        poses.display(),
                        r + 1,
                        header[c]
                    ))
                })
        };
        let mut base = safe_mra::geometry::Vector::<3>::zeros();
        for (k, &c) in base_cols.iter().enumerate() {
            base[k] = value(c)?;
        }
        for (j, &c) in joint_cols.iter().enumerate() {
            q[j] = value(c)?;
        }
        check.check(r, false, &base, &q);
        let (clearance, self_clearance, pair) = check.sample();
        let pair = pair
            .map(|(a, b)| {
                format!(
                    "{} | {}",
                    geometry.element_name(a),
                    geometry.element_name(b)
                )
            })
            .unwrap_or_default();
        if writeln!(
            out,
            "{},{clearance:.9},{self_clearance:.9},\"{}\"",
            r + 1,
            pair.replace('"', "'")
        )
        .is_err()
        {
            // a closed pipe ends the listing quietly
            break;
        }
    }
    Ok(ExitCode::SUCCESS)
}
