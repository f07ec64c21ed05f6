//! Inputs that crashed a reader, ran memory out or aborted a whole batch (issue: fail closed):
//! each is now refused with a message naming the file and the problem, exit 2, and a batch
//! over them still writes every row.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_safe-mra"))
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("safe-mra-fc-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn scenarios() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../safe-mra/scenarios")
}

/// `mobile_arm` with its URDF replaced by `urdf` (written beside it).
fn arm_with_urdf(d: &Path, name: &str, urdf: &str) -> PathBuf {
    std::fs::write(d.join(format!("{name}.urdf")), urdf).unwrap();
    let toml = std::fs::read_to_string(scenarios().join("mobile_arm.toml"))
        .unwrap()
        .replace(
            "file = \"mobile_arm.urdf\"",
            &format!("file = \"{name}.urdf\""),
        )
        .replace("name = \"mobile_arm\"", &format!("name = \"{name}\""));
    let p = d.join(format!("{name}.toml"));
    std::fs::write(&p, toml).unwrap();
    p
}

/// `office2d` with its map YAML replaced by `yaml`.
fn office_with_map(d: &Path, name: &str, yaml: &str) -> PathBuf {
    std::fs::copy(scenarios().join("sensors/office.pgm"), d.join("office.pgm")).unwrap();
    std::fs::write(d.join(format!("{name}.yaml")), yaml).unwrap();
    let toml = std::fs::read_to_string(scenarios().join("sensors/office2d.toml"))
        .unwrap()
        .replace("map = \"office.yaml\"", &format!("map = \"{name}.yaml\""))
        .replace("name = \"office2d\"", &format!("name = \"{name}\""));
    let p = d.join(format!("{name}.toml"));
    std::fs::write(&p, toml).unwrap();
    p
}

fn deep_urdf() -> String {
    let urdf = std::fs::read_to_string(scenarios().join("mobile_arm.urdf")).unwrap();
    urdf.replace(
        "</robot>",
        &format!("{}{}</robot>", "<a>".repeat(30_000), "</a>".repeat(30_000)),
    )
}

fn alias_bomb() -> String {
    let mut y = String::from(
        "image: office.pgm\nresolution: 0.05\norigin: [-1.0, -1.0, 0.0]\na: &a [x, x, x, x, x, x, x, x, x, x]\n",
    );
    for k in 1..9u8 {
        let (p, t) = ((b'a' + k - 1) as char, (b'a' + k) as char);
        y += &format!("{t}: &{t} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n");
    }
    y
}

fn run(args: &[&str]) -> (i32, String) {
    let out = bin().args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr),
    )
}

#[test]
fn hostile_files_are_refused_with_exit_2_naming_the_problem() {
    let d = dir("single");
    let deep = arm_with_urdf(&d, "deep", &deep_urdf());
    let (code, msg) = run(&["run", deep.to_str().unwrap(), "--no-figures", "--no-viewer"]);
    assert_eq!(code, 2, "{msg}");
    assert!(
        msg.contains("deep.urdf") && msg.contains("nested more than"),
        "{msg}"
    );
    let bomb = office_with_map(&d, "bomb", &alias_bomb());
    let (code, msg) = run(&["run", bomb.to_str().unwrap(), "--no-figures", "--no-viewer"]);
    assert_eq!(code, 2, "{msg}");
    assert!(
        msg.contains("bomb.yaml") && msg.contains("aliases expand"),
        "{msg}"
    );
    // a device and an oversized sparse file are refused before a byte is read
    let (code, msg) = run(&["run", "/dev/zero"]);
    assert_eq!(code, 2, "{msg}");
    assert!(msg.contains("not a regular file"), "{msg}");
    let big = d.join("big.toml");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(20 << 30)
        .unwrap();
    let (code, msg) = run(&["run", big.to_str().unwrap()]);
    assert_eq!(code, 2, "{msg}");
    assert!(msg.contains("more than the 16 MiB"), "{msg}");
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn a_batch_with_files_that_crashed_readers_still_writes_every_row() {
    let d = dir("batch");
    let deep = arm_with_urdf(&d, "deep", &deep_urdf());
    let bomb = office_with_map(&d, "bomb", &alias_bomb());
    let good = scenarios().join("maze2d.toml");
    let out = d.join("out");
    let (code, msg) = run(&[
        "batch",
        deep.to_str().unwrap(),
        good.to_str().unwrap(),
        bomb.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{msg}");
    let rows: Vec<serde_json::Value> = std::fs::read_to_string(out.join("batch.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(rows.len(), 3, "{rows:?}");
    assert!(
        rows[0]["error"]
            .as_str()
            .unwrap()
            .contains("nested more than")
    );
    assert!(rows[1]["error"].is_null(), "{:?}", rows[1]);
    assert!(
        rows[2]["error"]
            .as_str()
            .unwrap()
            .contains("aliases expand")
    );
    std::fs::remove_dir_all(&d).ok();
}

/// A joint given by name was reported as `start.angles[1]`.
#[test]
fn a_joint_outside_its_limits_is_named_as_the_file_names_it() {
    let d = dir("joint");
    std::fs::copy(
        scenarios().join("mobile_arm.urdf"),
        d.join("mobile_arm.urdf"),
    )
    .unwrap();
    let toml = std::fs::read_to_string(scenarios().join("mobile_arm.toml"))
        .unwrap()
        .replace("elbow_joint = 1.6", "elbow_joint = 9.0");
    let p = d.join("s.toml");
    std::fs::write(&p, toml).unwrap();
    let (code, msg) = run(&["run", p.to_str().unwrap(), "--no-figures", "--no-viewer"]);
    assert_eq!(code, 2, "{msg}");
    assert!(msg.contains("start.joints.elbow_joint"), "{msg}");
    std::fs::remove_dir_all(&d).ok();
}

/// The critical case: the controller's bodies missed part of the robot (there a COLLADA side
/// arm placed by `<instance_node>`; here `[robot] radius` replaces the fitted bodies with thin
/// capsules) and a run reported 0 collisions while the real geometry cut into a counter. The
/// verifier now checks the true collision geometry with its own FK, and its verdict decides.
#[test]
fn the_true_geometry_decides_even_when_the_controllers_bodies_miss_it() {
    let d = dir("counter");
    std::fs::copy(
        scenarios().join("mobile_arm.urdf"),
        d.join("mobile_arm.urdf"),
    )
    .unwrap();
    let toml = std::fs::read_to_string(scenarios().join("mobile_arm.toml"))
        .unwrap()
        .replace(
            "[robot]",
            "[[obstacles]]\nmin = [1.25, 2.0, -0.6]\nmax = [1.6, 4.0, 0.1]\n\n[robot]",
        )
        .replace(
            "base = \"holonomic_yaw\"",
            "base = \"holonomic_yaw\"\nradius = 0.005",
        );
    let p = d.join("s.toml");
    std::fs::write(&p, toml).unwrap();
    let out = d.join("out");
    let (code, msg) = run(&[
        "run",
        p.to_str().unwrap(),
        "--no-figures",
        "--no-viewer",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{msg}");
    assert!(msg.contains("true collision geometry"), "{msg}");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(
        s["collisions"], 0,
        "the thin capsules clear the counter: {s}"
    );
    assert!(s["true_geometry_collisions"].as_u64().unwrap() > 0, "{s}");
    assert_eq!(s["verified_safe"], false);
    std::fs::remove_dir_all(&d).ok();
}
