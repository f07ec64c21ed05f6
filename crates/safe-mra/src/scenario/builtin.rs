//! The built-in scenarios, embedded from the crate's `scenarios/` folder.

use super::{Scenario, ScenarioFile, from_file};
use crate::error::{Error, Result};

/// `(name, description, TOML text)` of every built-in scenario.
pub const BUILTINS: &[(&str, &str, &str)] = &[
    (
        "maze2d",
        "the rigid rod (Sec. IV-A) through a 2D maze, lower left to upper right (Fig. 2-3)",
        include_str!("../../scenarios/maze2d.toml"),
    ),
    (
        "mra3d",
        "the 5-edge-point MRA (Sec. IV-B) through a low slot it passes only stretched (Fig. 6-7)",
        include_str!("../../scenarios/mra3d.toml"),
    ),
    (
        "chain3d",
        "a 4-joint serial chain with capsule links (r = 0.05 m) through a 3D scene",
        include_str!("../../scenarios/chain3d.toml"),
    ),
    (
        "maze2d_chain",
        "a planar 2-link chain with capsule links (r = 0.05 m) through the 2D maze",
        include_str!("../../scenarios/maze2d_chain.toml"),
    ),
    (
        "mobile_arm",
        "a URDF mobile manipulator (holonomic base, 6-joint UR5-sized arm, joint limits) through a cluttered room",
        include_str!("../../scenarios/mobile_arm.toml"),
    ),
];

/// `(file name, text)` of the robot files the built-in scenarios name.
pub const BUILTIN_FILES: &[(&str, &str)] = &[(
    "mobile_arm.urdf",
    include_str!("../../scenarios/mobile_arm.urdf"),
)];

/// The built-in scenario `name`, if there is one.
pub fn builtin(name: &str) -> Option<Result<Scenario>> {
    BUILTINS
        .iter()
        .find(|b| b.0 == name)
        .map(|b| builtin_file(b.2).and_then(from_file))
}

/// A built-in scenario's text, parsed, with the robot file it names taken from the program.
pub fn builtin_file(text: &str) -> Result<ScenarioFile> {
    let mut file: ScenarioFile =
        toml::from_str(text).map_err(|e| Error::invalid("built-in scenario", e.to_string()))?;
    if let Some(name) = &file.robot.file {
        file.robot.embedded = BUILTIN_FILES.iter().find(|f| f.0 == name).map(|f| f.1);
    }
    Ok(file)
}

/// `mra3d` with `n_ep` edge points (2 to 8): the mast `l_1 = 1.0`, then `N_ep - 2` links of
/// `min(0.6, 1.8 / (N_ep - 2))` so the stretched arm always fits the slot; the start and goal
/// angles keep the 5-point pose's first three joints and 0.2 rad for the rest.
pub fn mra3d_with(n_ep: usize) -> Result<Scenario> {
    if !(2..=8).contains(&n_ep) {
        return Err(Error::invalid(
            "--n-ep",
            format!("mra3d takes 2 to 8 edge points, got {n_ep}"),
        ));
    }
    let text = BUILTINS[1].2;
    let mut file: ScenarioFile =
        toml::from_str(text).map_err(|e| Error::invalid("mra3d", e.to_string()))?;
    let rest = if n_ep > 2 {
        (1.8 / (n_ep - 2) as f64).min(0.6)
    } else {
        0.0
    };
    file.robot.links = std::iter::once(1.0)
        .chain(std::iter::repeat_n(rest, n_ep - 2))
        .collect();
    let angles: Vec<f64> = [0.0, 0.5, 0.6]
        .into_iter()
        .chain(std::iter::repeat(0.2))
        .take(n_ep - 1)
        .collect();
    file.start.angles = angles.clone();
    file.goal.angles = angles;
    file.name = format!("mra3d_nep{n_ep}");
    from_file(file)
}
