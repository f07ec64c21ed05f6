//! Free space from sensors: the shipped cloud and map scenarios reach their goals with 0
//! collisions by the verifier, and regions built from a sampled box field hold no cloud point
//! (checked point by point, independently of the voxel merge) and no merged box (Clarabel LP).

use safe_mra::geometry::Vector;
use safe_mra::pipeline;
use safe_mra::regions::{Inflator, IrisSettings, Region};
use safe_mra::scenario::{self, AnyScene, Scenario};
use safe_mra::scene::{Scene, cloud};
use safe_mra::testing::SplitMix;
use std::path::{Path, PathBuf};

fn sensors_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/sensors")
}

fn reaches_goal_safely(file: &str) {
    let path = sensors_dir().join(file);
    macro_rules! report {
        ($p:expr) => {{
            let o = pipeline::execute(&$p, &mut |_, _| {}).unwrap();
            (
                o.report.reached_goal(),
                o.report.message(),
                o.verdict.colliding_steps,
                o.verdict.min_clearance_continuous,
            )
        }};
    }
    let (reached, message, colliding, clearance) = match scenario::parse_file(&path).unwrap() {
        Scenario::D2(p) => report!(p),
        Scenario::D3(p) => report!(p),
    };
    assert!(reached, "{file}: {message}");
    assert_eq!(colliding, 0, "{file}");
    assert!(clearance > 0.0, "{file}: continuous clearance {clearance}");
}

#[test]
fn the_cloud_scenario_reaches_its_goal_with_no_collision() {
    reaches_goal_safely("mra3d_cloud.toml");
}

#[test]
fn the_map_scenario_reaches_its_goal_with_no_collision() {
    reaches_goal_safely("office2d.toml");
}

/// Random axis-aligned boxes (sides 0.5-2.5 m) in a 10 m cube.
fn box_field(rng: &mut SplitMix, n: usize) -> Vec<([f64; 3], [f64; 3])> {
    (0..n)
        .map(|_| {
            let size = [0; 3].map(|_| rng.range(0.5, 2.5));
            let mut lo = [0.0; 3];
            let mut hi = [0.0; 3];
            for k in 0..3 {
                lo[k] = rng.range(0.0, 10.0 - size[k]);
                hi[k] = lo[k] + size[k];
            }
            (lo, hi)
        })
        .collect()
}

/// The boxes' faces sampled on a grid of step at most `h` (edges included), as a lidar sees
/// a solid.
fn surface_points(boxes: &[([f64; 3], [f64; 3])], h: f64) -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    for (lo, hi) in boxes {
        let n = [0, 1, 2].map(|k| ((hi[k] - lo[k]) / h).ceil().max(1.0) as usize);
        let at = |k: usize, i: usize| lo[k] + (hi[k] - lo[k]) * i as f64 / n[k] as f64;
        for k in 0..3 {
            let (a, b) = ((k + 1) % 3, (k + 2) % 3);
            for side in [lo[k], hi[k]] {
                for i in 0..=n[a] {
                    for j in 0..=n[b] {
                        let mut p = [0.0; 3];
                        p[k] = side;
                        p[a] = at(a, i);
                        p[b] = at(b, j);
                        out.push(p);
                    }
                }
            }
        }
    }
    out
}

/// A scene file holding `points` as a cloud with voxel side `voxel`, in a fresh folder.
fn cloud_scene(points: &[[f64; 3]], voxel: f64, tag: &str) -> Scene<3> {
    let dir = std::env::temp_dir().join(format!("safe-mra-sensors-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("field.ply"), cloud::write_ply(points)).unwrap();
    let toml = format!(
        "[workspace]\nmin = [0.0, 0.0, 0.0]\nmax = [10.0, 10.0, 10.0]\n\n\
         [[obstacles]]\ncloud = \"field.ply\"\nvoxel = {voxel}\n"
    );
    std::fs::write(dir.join("field.toml"), toml).unwrap();
    let (_, scene, _) = scenario::parse_scene_file(&dir.join("field.toml")).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    match scene {
        AnyScene::D3(s) => s,
        AnyScene::D2(_) => panic!("a 3D scene expected"),
    }
}

/// Seeds at least `clearance` from every box.
fn free_seeds(
    rng: &mut SplitMix,
    boxes: &[([f64; 3], [f64; 3])],
    n: usize,
    clearance: f64,
) -> Vec<Vector<3>> {
    let mut out = Vec::new();
    while out.len() < n {
        let p = [0; 3].map(|_| rng.range(0.3, 9.7));
        let far = boxes.iter().all(|(lo, hi)| {
            (0..3)
                .map(|k| (lo[k] - p[k]).max(p[k] - hi[k]).max(0.0).powi(2))
                .sum::<f64>()
                >= clearance * clearance
        });
        if far {
            out.push(Vector::<3>::from(p));
        }
    }
    out
}

/// No cloud point is inside the region's polytope (some face has it on or beyond).
fn assert_no_point_inside(r: &Region<3>, points: &[[f64; 3]], what: &str) {
    for (j, p) in points.iter().enumerate() {
        let v = r.polytope.max_violation(&Vector::<3>::from(*p));
        assert!(
            v >= -1e-9,
            "{what}: point {j} {p:?} is inside a region by {}",
            -v
        );
    }
}

/// Every point's voxel cube is covered by the scene's merged boxes: its 8 corners (moved 1e-9
/// inwards) each lie in some box, and since the cube spans at most 2 grid cells per axis, one
/// corner per cell, every cell it touches is a box's.
fn assert_voxels_covered(scene: &Scene<3>, points: &[[f64; 3]], voxel: f64) {
    let h = 0.5 * voxel - 1e-9;
    for (j, p) in points.iter().enumerate() {
        for mask in 0..8 {
            let c = Vector::<3>::from_fn(|k, _| p[k] + if mask >> k & 1 == 1 { h } else { -h });
            let inside = |x: &Vector<3>| (0..3).all(|k| (0.0..=10.0).contains(&x[k]));
            if !inside(&c) {
                continue; // clipped to the workspace
            }
            let covered = scene
                .obstacles
                .iter()
                .any(|o| (0..3).all(|k| o.lower[k] <= c[k] && c[k] <= o.upper[k]));
            assert!(
                covered,
                "point {j} {p:?}: voxel corner {c:?} is in no obstacle"
            );
        }
    }
}

fn check_regions(scene: &Scene<3>, points: &[[f64; 3]], seeds: &[Vector<3>], what: &str) {
    let mut inflator = Inflator::<3>::new();
    let settings = IrisSettings::default();
    for (i, s) in seeds.iter().enumerate() {
        let r = inflator.inflate(scene, &[*s], &settings).unwrap();
        assert!(
            r.polytope.contains(s, 1e-12),
            "{what}: seed {i} not in its polytope"
        );
        let (l, d) = &r.shape;
        for (a, b) in r.polytope.normals.iter().zip(&r.polytope.offsets) {
            assert!(
                (l.transpose() * a).norm() + a.dot(d) <= *b + 1e-12,
                "{what}: ellipsoid pokes out"
            );
        }
        assert_no_point_inside(&r, points, &format!("{what} seed {i}"));
        for (k, o) in scene.obstacles.iter().enumerate() {
            assert!(
                !crate::common::intersects(&r.polytope, &o.polytope, 1e-7),
                "{what} seed {i}: obstacle {k}"
            );
        }
    }
}

#[test]
fn regions_from_a_sampled_box_field_hold_no_cloud_point() {
    let mut rng = SplitMix::new(13);
    for field in 0..3 {
        let boxes = box_field(&mut rng, 10);
        let points = surface_points(&boxes, 0.1);
        let scene = cloud_scene(&points, 0.1, &format!("field{field}"));
        // far fewer merged boxes than points: the merge is what regions touch
        assert!(
            scene.obstacles.len() * 20 < points.len(),
            "{} boxes",
            scene.obstacles.len()
        );
        let seeds = free_seeds(&mut rng, &boxes, 12, 0.3);
        assert_voxels_covered(&scene, &points, 0.1);
        check_regions(&scene, &points, &seeds, &format!("field {field}"));
    }
}

#[test]
fn a_million_point_cloud_loads_and_its_regions_hold_no_point() {
    let mut rng = SplitMix::new(1_000_000);
    let boxes = box_field(&mut rng, 10);
    let area: f64 = boxes
        .iter()
        .map(|(lo, hi)| {
            let s = [0, 1, 2].map(|k| hi[k] - lo[k]);
            2.0 * (s[0] * s[1] + s[1] * s[2] + s[0] * s[2])
        })
        .sum();
    let h = (area / 1.0e6).sqrt();
    let points = surface_points(&boxes, h);
    assert!(points.len() >= 1_000_000, "{} points", points.len());
    let scene = cloud_scene(&points, h, "million");
    let seeds = free_seeds(&mut rng, &boxes, 4, 0.3);
    check_regions(&scene, &points, &seeds, "1M points");
}

#[test]
fn a_cloud_outside_the_workspace_is_clipped_and_a_transform_moves_it() {
    // one point at the origin seen by a sensor at (5, 5, 5): the voxel lands there
    let dir = std::env::temp_dir().join(format!("safe-mra-sensors-tf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("p.ply"),
        cloud::write_ply(&[[0.0, 0.0, 0.0], [50.0, 0.0, 0.0]]),
    )
    .unwrap();
    let toml = "[workspace]\nmin = [0.0, 0.0, 0.0]\nmax = [10.0, 10.0, 10.0]\n\n\
                [[obstacles]]\ncloud = \"p.ply\"\nvoxel = 0.5\n\
                transform = { translation = [5.0, 5.0, 5.0], rpy = [0.0, 0.0, 0.0] }\n";
    std::fs::write(dir.join("s.toml"), toml).unwrap();
    let (_, scene, _) = scenario::parse_scene_file(Path::new(&dir.join("s.toml"))).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let AnyScene::D3(scene) = scene else {
        panic!("3D")
    };
    assert_eq!(
        scene.obstacles.len(),
        1,
        "the far point is outside the workspace"
    );
    let o = &scene.obstacles[0];
    for k in 0..3 {
        assert!(
            o.lower[k] <= 4.75 + 1e-12 && o.upper[k] >= 5.25 - 1e-12,
            "{o:?}"
        );
        assert!(
            o.upper[k] - o.lower[k] <= 1.0 + 1e-12,
            "at most 2 cells per axis"
        );
    }
}

/// A scene file in a fresh folder next to copies of the shipped office map, with `origin`
/// replaced in the map's YAML.
fn office_scene(tag: &str, workspace: &str, obstacle: &str, origin: &str) -> AnyScene {
    let dir = std::env::temp_dir().join(format!("safe-mra-office-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let src = sensors_dir();
    std::fs::copy(src.join("office.pgm"), dir.join("office.pgm")).unwrap();
    let yaml = std::fs::read_to_string(src.join("office.yaml"))
        .unwrap()
        .replace("origin: [-1.0, -1.0, 0.0]", origin);
    std::fs::write(dir.join("office.yaml"), yaml).unwrap();
    std::fs::write(
        dir.join("s.toml"),
        format!("{workspace}\n[[obstacles]]\nmap = \"office.yaml\"\n{obstacle}\n"),
    )
    .unwrap();
    let (_, scene, _) = scenario::parse_scene_file(&dir.join("s.toml")).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    scene
}

#[test]
fn a_map_is_the_floor_plan_of_a_3d_scene_and_a_rotated_origin_turns_it() {
    let plan = office_scene(
        "2d",
        "[workspace]\nmin = [-1.0, -1.0]\nmax = [21.0, 13.0]",
        "",
        "origin: [-1.0, -1.0, 0.0]",
    );
    let AnyScene::D2(plan) = plan else {
        panic!("2D")
    };
    let tall = office_scene(
        "3d",
        "[workspace]\nmin = [-1.0, -1.0, 0.0]\nmax = [21.0, 13.0, 3.0]",
        "height = 2.0",
        "origin: [-1.0, -1.0, 0.0]",
    );
    let AnyScene::D3(tall) = tall else {
        panic!("3D")
    };
    // the same merged cells, extruded from the floor to 2 m
    assert_eq!(plan.obstacles.len(), tall.obstacles.len());
    for (a, b) in plan.obstacles.iter().zip(&tall.obstacles) {
        assert_eq!((a.lower[0], a.lower[1]), (b.lower[0], b.lower[1]));
        assert_eq!((a.upper[0], a.upper[1]), (b.upper[0], b.upper[1]));
        assert_eq!((b.lower[2], b.upper[2]), (0.0, 2.0));
    }
    // the outer south wall (y in [0, 0.15]) at x = 5: inside below 2 m, free above
    let wall = Vector::<3>::new(5.0, 0.07, 1.0);
    assert!(tall.point_clearance(&wall, 0.0).is_err());
    assert!(
        tall.point_clearance(&Vector::<3>::new(5.0, 0.07, 2.5), 0.0)
            .is_ok()
    );
    // the map turned a quarter about its origin (0, 0): the wall point (5, 0.07) moves to
    // (-0.07, 5)
    let turned = office_scene(
        "rot",
        "[workspace]\nmin = [-15.0, -1.0]\nmax = [1.0, 23.0]",
        "",
        "origin: [0.0, 0.0, 1.5707963267948966]",
    );
    let AnyScene::D2(turned) = turned else {
        panic!("2D")
    };
    assert!(
        turned.obstacles.iter().all(|o| !o.is_box),
        "rotated cells are polytopes"
    );
    // in the unturned map with origin (0, 0) the wall point is at (6, 1.07) of the image frame;
    // turned, it is at (-1.07, 6)
    assert!(
        turned
            .point_clearance(&nalgebra::Vector2::new(-1.07, 6.0), 0.0)
            .is_err()
    );
    assert!(
        plan.point_clearance(&nalgebra::Vector2::new(5.0, 0.07), 0.0)
            .is_err()
    );
}
