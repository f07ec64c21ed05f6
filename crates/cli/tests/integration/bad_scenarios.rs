//! Every error a user can cause in a scenario file: exit code 2, a message naming the problem,
//! never a panic.

use std::process::Command;

const GOOD: &str = r#"
name = "small"
[workspace]
min = [0.0, 0.0]
max = [10.0, 10.0]
[[obstacles]]
min = [4.0, 0.0]
max = [5.0, 6.0]
[robot]
model = "rod"
links = [1.0]
[start]
base = [1.0, 1.0]
angles = [1.5708]
[goal]
base = [8.0, 8.0]
angles = [1.5708]
"#;

fn run(text: &str) -> (i32, String) {
    let dir = std::env::temp_dir().join(format!(
        "safe-mra-bad-{}-{}",
        std::process::id(),
        fastrand()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("s.toml");
    std::fs::write(&file, text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_safe-mra"))
        .args([
            "run",
            file.to_str().unwrap(),
            "--no-figures",
            "--out",
            dir.join("out").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn fastrand() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static N: AtomicU64 = AtomicU64::new(0);
    N.fetch_add(1, Ordering::Relaxed)
}

fn bad(text: &str, needle: &str) {
    let (code, err) = run(text);
    assert_eq!(code, 2, "expected exit 2 for `{needle}`, got {code}: {err}");
    assert!(err.contains(needle), "expected `{needle}` in: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn the_good_scenario_runs() {
    let (code, err) = run(GOOD);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn malformed_toml() {
    bad("name = \"x\"\n[workspace\nmin = [0.0]", "line");
}

#[test]
fn unknown_keys() {
    bad(
        &GOOD.replace("name = \"small\"", "name = \"small\"\ncolour = 3"),
        "unknown field `colour`",
    );
    bad(
        &GOOD.replace("links = [1.0]", "links = [1.0]\nlength = 2.0"),
        "unknown field `length`",
    );
}

#[test]
fn wrong_vector_lengths() {
    bad(
        &GOOD.replace("base = [1.0, 1.0]", "base = [1.0, 1.0, 0.0]"),
        "start.base",
    );
    bad(
        &GOOD.replace(
            "angles = [1.5708]\n[goal]",
            "angles = [1.5708, 0.0]\n[goal]",
        ),
        "start.angles",
    );
    bad(
        &GOOD.replace("max = [10.0, 10.0]", "max = [10.0, 10.0, 10.0]"),
        "workspace.max",
    );
    bad(
        &GOOD.replace("min = [4.0, 0.0]", "min = [4.0]"),
        "obstacles[0].min",
    );
}

#[test]
fn non_finite_numbers() {
    bad(
        &GOOD.replace("base = [8.0, 8.0]", "base = [nan, 8.0]"),
        "goal.base[0]",
    );
    bad(
        &GOOD.replace("max = [5.0, 6.0]", "max = [inf, 6.0]"),
        "obstacles[0]",
    );
    bad(
        &GOOD.replace("links = [1.0]", "links = [inf]"),
        "robot.links[0]",
    );
}

#[test]
fn bad_links() {
    bad(
        &GOOD.replace("links = [1.0]", "links = [0.0]"),
        "robot.links[0]",
    );
    bad(
        &GOOD.replace("links = [1.0]", "links = [-1.0]"),
        "robot.links[0]",
    );
    bad(&GOOD.replace("links = [1.0]", "links = []"), "robot.links");
    bad(
        &GOOD.replace("model = \"rod\"", "model = \"mra\""),
        "3D workspace",
    );
}

#[test]
fn bad_workspace() {
    bad(
        &GOOD.replace("max = [10.0, 10.0]", "max = [10.0, 0.0]"),
        "workspace.max[1]",
    );
    bad(
        &GOOD.replace("min = [0.0, 0.0]\nmax = [10.0, 10.0]", "min = []\nmax = []"),
        "workspace",
    );
    bad(
        &GOOD.replace("max = [5.0, 6.0]", "max = [3.0, 6.0]"),
        "obstacles[0].max[0]",
    );
}

#[test]
fn obstacle_outside_the_workspace() {
    bad(
        &GOOD.replace("max = [5.0, 6.0]", "max = [5.0, 16.0]"),
        "outside the workspace",
    );
}

#[test]
fn start_or_goal_in_collision_or_outside() {
    bad(
        &GOOD.replace("base = [1.0, 1.0]", "base = [3.5, 1.0]"),
        "in collision",
    );
    bad(
        &GOOD.replace("base = [8.0, 8.0]", "base = [9.5, 8.0]"),
        "outside the workspace",
    );
    bad(
        &GOOD.replace("base = [1.0, 1.0]", "base = [-1.0, 1.0]"),
        "outside the workspace",
    );
}

#[test]
fn unreachable_goal() {
    // a wall across the whole workspace
    bad(
        &GOOD.replace("max = [5.0, 6.0]", "max = [5.0, 10.0]"),
        "unreachable",
    );
}

#[test]
fn bad_controller_values() {
    bad(&format!("{GOOD}[controller]\ndt = 0.0\n"), "controller.dt");
    bad(
        &format!("{GOOD}[controller]\ngain = -1.0\n"),
        "controller.gain",
    );
    bad(
        &format!("{GOOD}[controller]\nmax_base_speed = 0.0\n"),
        "controller.max_base_speed",
    );
}

#[test]
fn seeds_in_obstacles() {
    bad(
        &format!("{GOOD}[regions]\nseeds = [[4.5, 1.0]]\n"),
        "regions.seeds[0]",
    );
}

#[test]
fn missing_file() {
    let out = Command::new(env!("CARGO_BIN_EXE_safe-mra"))
        .args(["run", "/nonexistent/x.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read"));
}
