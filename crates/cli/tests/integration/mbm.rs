//! `safe-mra mbm --check` on the committed MotionBenchMaker slice (`data/mbm/fetch/slice`, 3
//! problems per class): VAMP's sphere model accepts all 21, the fitted mesh model accepts the
//! tucked start with its self overlap named (torso and palm capsules), refuses goals whose
//! fitted capsules meet the table; without `--check` the problems are solved (per-body sets).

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
             torso_lift_link meets gripper_link"
        ),
        "{text}"
    );
    assert!(
        text.contains("0001 goal: forearm_roll_link meets table_top"),
        "{text}"
    );
    assert!(text.contains("2 accepted, 1 refused"), "{text}");
}

/// Without `--check` the problems are solved: planned with per-body sets, executed and
/// verified; `--out` keeps each problem's line, its scenario (which `safe-mra run` runs on its
/// own) and its recorded joints.
#[test]
fn problems_are_solved_and_their_scenarios_run_on_their_own() {
    let out = std::env::temp_dir().join(format!("safe-mra-mbm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let (code, text) = mbm(
        "fetch_spheres",
        &[
            "--classes",
            "table_pick",
            "--count",
            "1",
            "--jobs",
            "1",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(code, 0, "{text}");
    assert!(text.contains("1 passed, 0 failed"), "{text}");
    assert!(text.contains("; 0 unsafe"), "{text}");
    let line = std::fs::read_to_string(out.join("mbm.jsonl")).unwrap();
    let row: serde_json::Value = serde_json::from_str(line.lines().next().unwrap()).unwrap();
    assert_eq!(row["reached_goal"], true, "{row}");
    assert_eq!(row["verified_safe"], true, "{row}");
    assert!(row["path_length"].as_f64().unwrap() > 0.0, "{row}");
    let joints =
        std::fs::read_to_string(out.join("trajectories/table_pick_fetch_0001.csv")).unwrap();
    assert!(
        joints.starts_with("step,torso_lift_joint,shoulder_pan_joint"),
        "{}",
        &joints[..80]
    );
    let run = Command::new(env!("CARGO_BIN_EXE_safe-mra"))
        .arg("run")
        .arg(out.join("scenarios/table_pick_fetch_0001.toml"))
        .arg("--out")
        .arg(out.join("run"))
        .output()
        .unwrap();
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["safe_sets"], "per_body");
    assert!(summary["per_body"]["segments"].as_u64().unwrap() >= 1);
    let _ = std::fs::remove_dir_all(&out);
}
