//! URDF robots through the command line: a project-written robot runs; malformed robot files
//! (unexpanded xacro, a missing link, a loop, a bad mesh path, a broken mesh) each exit 2 with
//! the file and the element named, never a panic.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_safe-mra"))
}

const ROBOT: &str = r#"<robot name="mini">
  <link name="base"><collision><origin xyz="0 0 0.15"/><geometry><box size="0.4 0.4 0.3"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="fore"><collision><geometry><mesh filename="package://mini/meshes/fore.stl"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" velocity="1" effort="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
</robot>"#;

const SCENARIO: &str = r#"name = "mini"
[workspace]
min = [0.0, 0.0, -0.5]
max = [6.0, 4.0, 2.0]
[[obstacles]]
min = [2.5, 0.0, -0.5]
max = [3.0, 1.4, 2.0]
[robot]
model = "urdf"
file = "robot/mini.urdf"
base_link = "base"
tip_link = "fore"
base = "holonomic_yaw"
package_dirs = ["packages"]
[start]
base = [1.0, 2.0, 0.0, 0.0]
joints = { shoulder = 0.3 }
[goal]
base = [5.0, 2.0, 0.0, 0.0]
joints = { shoulder = -0.3, elbow = 0.5 }
"#;

/// An ASCII STL of a thin box along z (0.04 x 0.04 x 0.4).
fn stl() -> String {
    let mut s = String::from("solid fore\n");
    let (h, z) = (0.02, 0.4);
    let c = |i: usize| {
        [
            if i & 1 == 1 { h } else { -h },
            if i & 2 == 2 { h } else { -h },
            if i & 4 == 4 { z } else { 0.0 },
        ]
    };
    for tri in [
        [0, 1, 2],
        [1, 3, 2],
        [4, 6, 5],
        [5, 6, 7],
        [0, 4, 1],
        [1, 4, 5],
        [2, 3, 6],
        [3, 7, 6],
        [0, 2, 4],
        [2, 6, 4],
        [1, 5, 3],
        [3, 5, 7],
    ] {
        s.push_str(" facet normal 0 0 0\n  outer loop\n");
        for v in tri {
            let p = c(v);
            s.push_str(&format!("   vertex {} {} {}\n", p[0], p[1], p[2]));
        }
        s.push_str("  endloop\n endfacet\n");
    }
    s.push_str("endsolid fore\n");
    s
}

fn setup(name: &str, robot: &str, mesh: Option<&str>) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("safe-mra-cli-urdf-{}-{name}", std::process::id()));
    std::fs::create_dir_all(dir.join("robot")).unwrap();
    std::fs::create_dir_all(dir.join("packages/mini/meshes")).unwrap();
    std::fs::write(dir.join("robot/mini.urdf"), robot).unwrap();
    if let Some(m) = mesh {
        std::fs::write(dir.join("packages/mini/meshes/fore.stl"), m).unwrap();
    }
    std::fs::write(dir.join("s.toml"), SCENARIO).unwrap();
    dir
}

fn run(dir: &Path) -> (i32, String, String) {
    let out = bin()
        .arg("run")
        .arg(dir.join("s.toml"))
        .arg("--out")
        .arg(dir.join("out"))
        .arg("--no-figures")
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

#[test]
fn a_urdf_robot_with_an_stl_mesh_runs_and_names_its_columns() {
    let dir = setup("ok", ROBOT, Some(&stl()));
    let (code, out, err) = run(&dir);
    assert_eq!(code, 0, "{out}{err}");
    let csv = std::fs::read_to_string(dir.join("out/trajectory.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with("step,t,region,base_x,base_y,base_z,base_yaw,q_shoulder,q_elbow,"),
        "{header}"
    );
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["collisions"], 0);
    assert_eq!(s["joint_limit_steps"], 0);
    std::fs::remove_dir_all(&dir).ok();
}

fn refused(name: &str, robot: &str, mesh: Option<&str>, needles: &[&str]) {
    let dir = setup(name, robot, mesh);
    let (code, _, err) = run(&dir);
    assert_eq!(code, 2, "{name}: {err}");
    assert!(!err.contains("panicked"), "{name}: {err}");
    assert!(
        err.contains("mini.urdf"),
        "{name}: the file is not named: {err}"
    );
    for n in needles {
        assert!(err.contains(n), "{name}: {n:?} not in {err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn malformed_robot_files_exit_2_naming_file_and_element() {
    let mesh = stl();
    refused(
        "xacro",
        &ROBOT.replace("<robot name=\"mini\">", "<robot name=\"mini\" xmlns:xacro=\"http://ros.org/wiki/xacro\"><xacro:include filename=\"arm.xacro\"/>"),
        Some(&mesh),
        &["xacro"],
    );
    refused(
        "missing",
        &ROBOT.replace("<child link=\"fore\"/>", "<child link=\"forearm\"/>"),
        Some(&mesh),
        &["joint \"elbow\"", "\"forearm\""],
    );
    refused(
        "loop",
        &ROBOT.replace(
            "</robot>",
            "<joint name=\"back\" type=\"fixed\"><parent link=\"fore\"/><child link=\"upper\"/></joint></robot>",
        ),
        Some(&mesh),
        &["upper", "loop"],
    );
    refused(
        "no-mesh",
        ROBOT,
        None,
        &["link \"fore\" collision 0", "fore.stl"],
    );
    refused(
        "bad-mesh",
        ROBOT,
        Some("solid x\n facet normal"),
        &["link \"fore\" collision 0", "not a valid STL"],
    );
    refused(
        "truncated",
        &ROBOT[..200],
        Some(&mesh),
        &["not a valid URDF"],
    );
}

/// `safe-mra poses mobile_arm FILE`: exit code, stdout, stderr.
fn poses(file: &Path) -> (Option<i32>, String, String) {
    let out = bin()
        .args(["poses", "mobile_arm"])
        .arg(file)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).to_string(),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

/// `safe-mra poses`: a run's own trajectory is a poses file (one row out per row in, every
/// clearance positive for a verified run); a missing column or a bad number exits 2 naming
/// the file, the column and the row.
#[test]
fn poses_reads_a_trajectory_and_names_what_is_wrong() {
    let dir = std::env::temp_dir().join(format!("safe-mra-poses-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    crate::run_ok(
        bin()
            .args(["run", "mobile_arm", "--no-figures", "--out"])
            .arg(&dir),
    );
    let traj = dir.join("trajectory.csv");
    let (code, text, err) = poses(&traj);
    assert_eq!(code, Some(0), "{err}");
    let rows: Vec<&str> = text.lines().skip(1).collect();
    let steps = std::fs::read_to_string(&traj).unwrap().lines().count() - 1;
    assert_eq!(rows.len(), steps);
    for r in &rows {
        let c: f64 = r.split(',').nth(1).unwrap().parse().unwrap();
        assert!(c > 0.0, "{r}");
    }
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "base_x,base_y\n1,2\n").unwrap();
    let (code, _, err) = poses(&bad);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("bad.csv") && err.contains("no column \"base_z\""),
        "{err}"
    );
    let header = std::fs::read_to_string(&traj).unwrap();
    let header = header.lines().next().unwrap();
    let n = header.split(',').count();
    let mut row = vec!["0"; n];
    row[4] = "nan";
    std::fs::write(&bad, format!("{header}\n{}\n", row.join(","))).unwrap();
    let (code, _, err) = poses(&bad);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("row 1") && err.contains("not a finite number"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
