//! `safe-mra mbm --check` on the committed MotionBenchMaker slice (`data/mbm/fetch/slice`, 3
//! problems per class): VAMP's sphere model accepts all 21, the fitted mesh model accepts the
//! tucked start with its self overlap named (torso and forearm capsules), refuses goals whose
//! fitted capsules meet the table, and planning is refused as not built.

use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn mbm(robot: &str, extra: &[&str]) -> (i32, String) {
    let r = root();
    let out = Command::new(env!("CARGO_BIN_EXE_safe-mra"))
        .arg("mbm")
        .arg(r.join("data/mbm/fetch/slice"))
        .arg("--robot")
        .arg(r.join(format!("examples/robots/{robot}.toml")))
        .args(extra)
        .output()
        .unwrap();
    let text =
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    (out.status.code().unwrap_or(-1), text)
}

#[test]
fn the_sphere_model_accepts_every_start_and_goal_of_the_slice() {
    let (code, text) = mbm("fetch_spheres", &["--check"]);
    assert_eq!(code, 0, "{text}");
    assert!(text.contains("21 accepted, 0 refused"), "{text}");
    assert!(text.contains("table_pick_fetch"), "{text}");
}

#[test]
fn refusals_name_the_bodies_that_meet() {
    let (code, text) = mbm("fetch_meshes", &["--check", "--classes", "table_pick"]);
    assert_eq!(code, 1, "{text}");
    assert!(
        text.contains(
            "self-overlap (accepted, kept from deepening): table_pick_fetch 0001 start: \
             torso_lift_link meets forearm_roll_link"
        ),
        "{text}"
    );
    assert!(
        text.contains("0001 goal: forearm_roll_link meets table_top"),
        "{text}"
    );
    assert!(text.contains("1 accepted, 2 refused"), "{text}");
}

#[test]
fn planning_is_refused_as_not_built() {
    let (code, text) = mbm("fetch_spheres", &[]);
    assert_eq!(code, 2, "{text}");
    assert!(text.contains("not built yet"), "{text}");
}
