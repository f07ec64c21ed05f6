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
    let columns = safe_mra::report::config_columns(&p);
    let rows = super::table::read_columns(poses, &columns, &columns.join(", "))?;
    let nb = p.base_names.len();
    let mut check = GeometryChecker::new(geometry, obstacles, f64::INFINITY);
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    let _ = writeln!(out, "row,clearance,self_clearance,self_pair");
    for (r, row) in rows.iter().enumerate() {
        let mut base = safe_mra::geometry::Vector::<3>::zeros();
        for k in 0..nb.min(3) {
            base[k] = row[k];
        }
        let q = &row[nb..];
        check.check(r, false, &base, q);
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
