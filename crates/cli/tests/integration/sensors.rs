//! Bad sensor files: exit 2 with the file and the problem named, never a panic; and the sensor
//! commands (`scan`, `regions --seeds`) on good input.

use std::path::{Path, PathBuf};
use std::process::Command;

fn fresh_dir(tag: &str) -> PathBuf {
    use std::sync::atomic::{AtomicU64, Ordering};
    static N: AtomicU64 = AtomicU64::new(0);
    let dir = std::env::temp_dir().join(format!(
        "safe-mra-cli-sensors-{tag}-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn safe_mra(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_safe-mra"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

const CLOUD_SCENE: &str = r#"
name = "cloud"
[workspace]
min = [0.0, 0.0, 0.0]
max = [10.0, 6.0, 4.0]
[[obstacles]]
cloud = "scan.ply"
voxel = 0.2
[robot]
model = "mra"
links = [1.0, 0.6]
[start]
base = [2.0, 3.0, 0.2]
angles = [0.0, 0.5]
[goal]
base = [8.0, 3.0, 0.2]
angles = [0.0, 0.5]
"#;

const MAP_SCENE: &str = r#"
name = "map"
[workspace]
min = [0.0, 0.0]
max = [10.0, 10.0]
[[obstacles]]
map = "room.yaml"
[robot]
model = "rod"
links = [0.5]
[start]
base = [1.0, 1.0]
angles = [0.0]
[goal]
base = [8.0, 8.0]
angles = [0.0]
"#;

/// Writes `scene` and the data `files` into a fresh folder, runs `run` and `regions --seeds`
/// on it, and checks both exit 2 naming `file` and `problem`.
fn refused(scene: &str, files: &[(&str, &[u8])], file: &str, problem: &str) {
    let dir = fresh_dir("bad");
    std::fs::write(dir.join("s.toml"), scene).unwrap();
    for (name, bytes) in files {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    let s = dir.join("s.toml");
    let out = dir.join("out");
    let seeds = if scene.contains("0.0, 0.0, 0.0") {
        "1,1,1"
    } else {
        "1,1"
    };
    for args in [
        vec![
            "run",
            s.to_str().unwrap(),
            "--no-figures",
            "--out",
            out.to_str().unwrap(),
        ],
        vec!["regions", s.to_str().unwrap(), "--seeds", seeds],
    ] {
        let (code, _, err) = safe_mra(&args);
        assert_eq!(code, 2, "{args:?}: exit {code}: {err}");
        assert!(err.contains(file), "{args:?}: `{file}` not named in: {err}");
        assert!(err.contains(problem), "{args:?}: `{problem}` not in: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

fn ply_header(n: usize, format: &str) -> String {
    format!(
        "ply\nformat {format} 1.0\nelement vertex {n}\nproperty float x\nproperty float y\n\
         property float z\nend_header\n"
    )
}

#[test]
fn a_truncated_binary_ply_is_refused() {
    let mut bytes = ply_header(10, "binary_little_endian").into_bytes();
    for v in [1.0f32, 2.0, 3.0, 4.0, 5.0] {
        bytes.extend(v.to_le_bytes());
    }
    refused(
        CLOUD_SCENE,
        &[("scan.ply", &bytes)],
        "scan.ply",
        "truncated",
    );
}

#[test]
fn a_truncated_ascii_ply_is_refused() {
    let text = ply_header(3, "ascii") + "1 1 1\n2 2 2\n";
    refused(
        CLOUD_SCENE,
        &[("scan.ply", text.as_bytes())],
        "scan.ply",
        "truncated",
    );
}

#[test]
fn a_wrong_header_is_refused() {
    refused(
        CLOUD_SCENE,
        &[("scan.ply", b"plx\nformat ascii 1.0\nend_header\n")],
        "scan.ply",
        "not a PLY file",
    );
    let no_end = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n1\n";
    refused(
        CLOUD_SCENE,
        &[("scan.ply", no_end.as_bytes())],
        "scan.ply",
        "header",
    );
    let no_z = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n";
    refused(
        CLOUD_SCENE,
        &[("scan.ply", no_z.as_bytes())],
        "scan.ply",
        "no `z` property",
    );
    let scene = CLOUD_SCENE.replace("scan.ply", "scan.pcd");
    refused(
        &scene,
        &[("scan.pcd", b"VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1\nPOINTS 1\nDATA ascii\n1 2 3\n")],
        "scan.pcd",
        "different lengths",
    );
}

#[test]
fn nan_points_are_refused() {
    let text = ply_header(2, "ascii") + "1 1 1\nnan 2 2\n";
    refused(
        CLOUD_SCENE,
        &[("scan.ply", text.as_bytes())],
        "scan.ply",
        "point 1 is not finite",
    );
    let mut bytes = ply_header(1, "binary_little_endian").into_bytes();
    for v in [1.0f32, f32::INFINITY, 3.0] {
        bytes.extend(v.to_le_bytes());
    }
    refused(
        CLOUD_SCENE,
        &[("scan.ply", &bytes)],
        "scan.ply",
        "not finite",
    );
}

#[test]
fn a_missing_cloud_or_a_missing_voxel_is_refused() {
    refused(CLOUD_SCENE, &[], "scan.ply", "cannot read");
    let text = ply_header(1, "ascii") + "1 1 1\n";
    let scene = CLOUD_SCENE.replace("voxel = 0.2\n", "");
    refused(
        &scene,
        &[("scan.ply", text.as_bytes())],
        "voxel",
        "needs `voxel`",
    );
    let scene = CLOUD_SCENE.replace("voxel = 0.2", "voxel = 0.0");
    refused(
        &scene,
        &[("scan.ply", text.as_bytes())],
        "voxel",
        "positive",
    );
}

fn pgm(w: usize, h: usize, value: u8) -> Vec<u8> {
    let mut b = format!("P5\n{w} {h}\n255\n").into_bytes();
    b.extend(std::iter::repeat_n(value, w * h));
    b
}

#[test]
fn a_map_pointing_at_a_missing_image_is_refused() {
    let yaml = "image: nowhere.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
    refused(
        MAP_SCENE,
        &[("room.yaml", yaml.as_bytes())],
        "nowhere.pgm",
        "cannot read",
    );
}

#[test]
fn a_map_with_resolution_zero_is_refused() {
    let yaml = "image: room.pgm\nresolution: 0.0\norigin: [0.0, 0.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
    refused(
        MAP_SCENE,
        &[
            ("room.yaml", yaml.as_bytes()),
            ("room.pgm", &pgm(10, 10, 254)),
        ],
        "room.yaml",
        "resolution",
    );
}

#[test]
fn a_map_with_a_truncated_image_or_bad_yaml_is_refused() {
    let yaml = "image: room.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
    let mut img = pgm(10, 10, 254);
    img.truncate(40);
    refused(
        MAP_SCENE,
        &[("room.yaml", yaml.as_bytes()), ("room.pgm", &img)],
        "room.pgm",
        "truncated",
    );
    refused(
        MAP_SCENE,
        &[
            ("room.yaml", b"image: [unclosed\n"),
            ("room.pgm", &pgm(10, 10, 254)),
        ],
        "room.yaml",
        "YAML",
    );
}

fn write_scene(dir: &Path) -> PathBuf {
    let text = "[workspace]\nmin = [0.0, 0.0, 0.0]\nmax = [4.0, 4.0, 3.0]\n\
                [[obstacles]]\nmin = [2.0, 0.0, 0.0]\nmax = [2.5, 4.0, 1.0]\n";
    let s = dir.join("box.toml");
    std::fs::write(&s, text).unwrap();
    s
}

#[test]
fn scan_then_regions_from_the_cloud_exclude_the_obstacle() {
    let dir = fresh_dir("scan");
    let scene = write_scene(&dir);
    let ply = dir.join("scan.ply");
    let (code, _, err) = safe_mra(&[
        "scan",
        scene.to_str().unwrap(),
        "--out",
        ply.to_str().unwrap(),
        "--pose",
        "1,2,1.5",
    ]);
    assert_eq!(code, 0, "{err}");
    let cloud_scene = dir.join("cloud.toml");
    std::fs::write(
        &cloud_scene,
        "[workspace]\nmin = [0.0, 0.0, 0.0]\nmax = [4.0, 4.0, 3.0]\n\
         [[obstacles]]\ncloud = \"scan.ply\"\nvoxel = 0.05\n",
    )
    .unwrap();
    let json = dir.join("regions.json");
    let (code, _, err) = safe_mra(&[
        "regions",
        cloud_scene.to_str().unwrap(),
        "--seeds",
        "1,2,1.5;3.5,2,2.5",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let regions = v["regions"].as_array().unwrap();
    assert_eq!(regions.len(), 2);
    // the first region (seen side of the wall, x < 2) stays left of the scanned face
    let h = &regions[0]["halfspaces"];
    let (a, b) = (h["a"].as_array().unwrap(), h["b"].as_array().unwrap());
    let inside = |p: [f64; 3]| {
        a.iter().zip(b).all(|(ai, bi)| {
            let ai: Vec<f64> = ai
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            ai.iter().zip(p).map(|(x, y)| x * y).sum::<f64>() <= bi.as_f64().unwrap()
        })
    };
    assert!(inside([1.0, 2.0, 1.5]));
    assert!(
        !inside([2.0, 2.0, 0.5]),
        "the scanned face of the wall is excluded"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `safe-mra run SCENARIO --no-figures --no-viewer --out OUT [--regions FILE]`.
fn run_quietly(scenario: &str, out: &Path, regions: Option<&Path>) -> (i32, String, String) {
    let mut args = vec![
        "run",
        scenario,
        "--no-figures",
        "--no-viewer",
        "--out",
        out.to_str().unwrap(),
    ];
    if let Some(r) = regions {
        args.extend(["--regions", r.to_str().unwrap()]);
    }
    safe_mra(&args)
}

#[test]
fn run_reuses_saved_regions_and_refuses_regions_of_another_scene() {
    let dir = fresh_dir("saved");
    let office = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../safe-mra/scenarios/sensors/office2d.toml"
    );
    let first = dir.join("first");
    let (code, _, err) = run_quietly(office, &first, None);
    assert_eq!(code, 0, "{err}");
    let saved = first.join("regions.json");
    let again = dir.join("again");
    let (code, out, err) = run_quietly(office, &again, Some(&saved));
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("reached the goal") && out.contains("0 colliding steps"),
        "{out}"
    );
    // the maze's regions cross the office's walls
    let maze = dir.join("maze");
    let (code, _, err) = run_quietly("maze2d", &maze, None);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = run_quietly(office, &again, Some(&maze.join("regions.json")));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("maze/regions.json") && err.contains("regions[") && err.contains("obstacle"),
        "{err}"
    );
    // a 2D file for a 3D scene, and a file that is not JSON
    let (code, _, err) = run_quietly("mra3d", &again, Some(&saved));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("the regions are 2D"), "{err}");
    let (code, _, err) = run_quietly(office, &again, Some(Path::new(office)));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("malformed JSON"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn regions_with_seeds_take_a_built_in_scenario_too() {
    let (code, out, err) = safe_mra(&["regions", "maze2d", "--seeds", "1,1;9,9"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["scenario"], "maze2d");
    assert_eq!(v["regions"].as_array().unwrap().len(), 2);
    let (code, _, err) = safe_mra(&["regions", "nope", "--seeds", "1,1"]);
    assert_eq!(code, 2);
    assert!(err.contains("no such file and no such built-in"), "{err}");
}
