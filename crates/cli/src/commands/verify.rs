//! `safe-mra verify SCENARIO MOTION.csv`: the independent verifier on a recorded motion (a
//! real robot's, or a simulator's driven by the ROS 2 node), as on a run of its own: every
//! sample's bodies against the obstacles, the floor and each other (a URDF robot's true
//! geometry by the verifier's own kinematics), the joint limits, and the motion between
//! consecutive samples under the input held over it. `MOTION.csv` has `trajectory.csv`'s
//! columns: `t`, the configuration's (`base_x ..`, the joints'), and the inputs `u_0 ..`
//! (others are ignored, so a run's own `trajectory.csv` verifies). Prints the verdict as JSON;
//! exit 1 when the motion is unsafe.

use super::run::load;
use crate::io::{CliError, CliResult};
use safe_mra::geometry::Vector;
use safe_mra::kinematics::{Config, Kinematics};
use safe_mra::pipeline::{Sample, verify_motion};
use safe_mra::scenario::{Problem, Scenario};
use serde_json::json;
use std::path::Path;
use std::process::ExitCode;

pub fn run(scenario: &str, motion: &Path) -> CliResult<ExitCode> {
    match load(Some(scenario), None)? {
        Scenario::D2(p) => verify(&p, motion),
        Scenario::D3(p) => verify(&p, motion),
    }
}

fn verify<const D: usize>(p: &Problem<D>, motion: &Path) -> CliResult<ExitCode> {
    let m = p.robot.inputs();
    let mut columns = vec!["t".to_string()];
    columns.extend(safe_mra::report::config_columns(p));
    columns.extend((0..m).map(|j| format!("u_{j}")));
    let rows = super::table::read_columns(motion, &columns, &columns.join(", "))?;
    let nj = p.joint_names.len();
    let samples: Vec<Sample<D>> = rows
        .iter()
        .map(|r| Sample {
            t: r[0],
            q: Config::new(
                Vector::<D>::from_column_slice(&r[1..1 + D]),
                r[1 + D..1 + D + nj].to_vec(),
            ),
            u: r[1 + D + nj..].to_vec(),
        })
        .collect();
    if samples.is_empty() {
        return Err(CliError(format!("{}: no samples", motion.display())));
    }
    let v =
        verify_motion(p, &samples).map_err(|e| CliError(format!("{}: {e}", motion.display())))?;
    let g = v.geometry.as_ref();
    let finite = |x: f64| x.is_finite().then_some(x);
    let out = json!({
        "samples": samples.len(),
        "duration_s": samples[samples.len() - 1].t - samples[0].t,
        "verified_safe": v.is_safe(),
        "collisions": v.colliding_steps,
        "min_clearance": finite(v.min_clearance_continuous),
        "min_clearance_at_samples": finite(v.min_clearance),
        "joint_limit_steps": v.joint_limit_steps,
        "true_geometry_collisions": g.map_or(0, |g| g.colliding_steps),
        "true_geometry_min_clearance": g.and_then(|g| finite(g.min_clearance)),
        "true_geometry_min_clearance_continuous": g.and_then(|g| finite(g.min_clearance_continuous)),
        "self_collision_steps": g.map_or(0, |g| g.self_collision_steps),
        "min_self_clearance": g.and_then(|g| finite(g.min_self_clearance)),
        "sideways_steps": g.map_or(0, |g| g.sideways_steps),
    });
    println!("{out}");
    Ok(if v.is_safe() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
