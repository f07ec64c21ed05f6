//! Real robots from their URDF files (PyPI example-robot-data, fetched by
//! `tools/fetch_robots.sh` into `target/robots`, or wherever `SAFE_MRA_ROBOTS` points):
//! forward kinematics against pinocchio (`tools/fk_reference.py`, committed data), Jacobians
//! against central differences, every shipped URDF loaded or refused cleanly, and the TIAGo and Panda scenarios end to end. Without the files each test says so and
//! passes, unless `SAFE_MRA_REQUIRE_ROBOTS` is set (as `.ci/run` does), when it fails.

use nalgebra::Vector3;
use safe_mra::import::{UrdfOptions, urdf};
use safe_mra::kinematics::{
    BaseModel, Config, KinState, Kinematics, Model, Robot, Serial, SerialPoint,
};
use safe_mra::pipeline;
use safe_mra::scenario::{self, Scenario};
use safe_mra::verify::geometry::TrueGeometry;
use serde::Deserialize;
use std::path::PathBuf;

pub(crate) fn robots_root() -> Option<PathBuf> {
    let root = std::env::var_os("SAFE_MRA_ROBOTS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/robots"));
    if root.join("example-robot-data/tiago_description").is_dir() {
        return Some(root);
    }
    assert!(
        std::env::var_os("SAFE_MRA_REQUIRE_ROBOTS").is_none(),
        "robot files not found in {} (run tools/fetch_robots.sh)",
        root.display()
    );
    eprintln!(
        "skipped: robot files not found in {} (run tools/fetch_robots.sh)",
        root.display()
    );
    None
}

#[derive(Deserialize)]
struct Reference {
    robots: Vec<RobotRef>,
}

#[derive(Deserialize)]
struct RobotRef {
    file: String,
    base_link: String,
    tip_link: String,
    joints: Vec<String>,
    configs: Vec<Vec<f64>>,
    frames: Vec<Vec<[f64; 3]>>,
    tip: Vec<[f64; 3]>,
}

fn options(root: &std::path::Path, file: &str, base: &str, tip: &str, b: BaseModel) -> UrdfOptions {
    UrdfOptions {
        file: root.join("example-robot-data").join(file),
        base_link: base.into(),
        tip_link: tip.into(),
        base: b,
        package_dirs: vec![],
        radius: None,
        max_excess: None,
    }
}

#[test]
fn forward_kinematics_matches_pinocchio_on_1000_configurations_per_robot() {
    let Some(root) = robots_root() else { return };
    let text = include_str!("../data/fk_reference.json");
    let reference: Reference = serde_json::from_str(text).unwrap();
    assert_eq!(reference.robots.len(), 3);
    for r in &reference.robots {
        let mut opt = options(&root, &r.file, &r.base_link, &r.tip_link, BaseModel::Fixed);
        if let Some(path) = r.file.strip_prefix("repo:") {
            opt.file = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join("../..")
                .join(path);
        }
        let u = urdf::load(&opt).unwrap();
        assert_eq!(u.joint_names, r.joints, "{}", r.file);
        let n = u.serial.joints().len();
        // an independent view of the same chain: one point at every joint frame's origin
        let frames = Serial::new(
            "frames",
            vec![],
            u.serial.joints().to_vec(),
            (1..=n)
                .map(|frame| SerialPoint {
                    frame,
                    offset: Vector3::zeros(),
                })
                .collect(),
        )
        .unwrap();
        let frames = Robot::<3>::new(Model::Serial(frames)).unwrap();
        let robot = Robot::<3>::new(Model::Serial(u.serial.clone())).unwrap();
        let mut got = vec![Vector3::zeros(); n];
        let mut pts = vec![Vector3::zeros(); robot.edge_points()];
        let mut worst = 0.0f64;
        assert_eq!(r.configs.len(), 1000);
        for (k, q) in r.configs.iter().enumerate() {
            let c = Config::new(Vector3::zeros(), q.clone());
            frames.positions(&c, &mut got);
            robot.positions(&c, &mut pts);
            for (j, want) in r.frames[k].iter().enumerate() {
                worst = worst.max((got[j] - Vector3::from(*want)).norm());
            }
            worst = worst.max((pts[u.tip] - Vector3::from(r.tip[k])).norm());
        }
        assert!(worst <= 1e-9, "{}: largest FK error {worst:e} m", r.file);
        // the verifier's own FK (the joint tree, not the chain model) against pinocchio too
        let text = std::fs::read_to_string(&opt.file).unwrap();
        let g =
            TrueGeometry::from_urdf(&text, &opt.file, &r.base_link, &[], &r.joints, None).unwrap();
        let tip = g.link_index(&r.tip_link).unwrap();
        let mut poses = Vec::new();
        let mut worst = 0.0f64;
        for (k, q) in r.configs.iter().enumerate() {
            g.link_poses(&Vector3::zeros(), q, &mut poses);
            worst = worst.max((poses[tip].translation.vector - Vector3::from(r.tip[k])).norm());
        }
        assert!(worst <= 1e-9, "{}: verifier FK error {worst:e} m", r.file);
    }
}

/// Dense Jacobians of the imported robots (with their fitted bodies' extra points and the
/// holonomic base with yaw) against central differences, and the fast view against them.
#[test]
fn imported_jacobians_match_central_differences() {
    let Some(root) = robots_root() else { return };
    let mut rng = safe_mra::testing::SplitMix::new(11);
    for (file, base, tip) in [
        (
            "tiago_description/robots/tiago_no_hand.urdf",
            "base_footprint",
            "arm_7_link",
        ),
        (
            "panda_description/urdf/panda_collision.urdf",
            "panda_link0",
            "panda_hand",
        ),
    ] {
        let u = urdf::load(&options(&root, file, base, tip, BaseModel::HolonomicYaw)).unwrap();
        let robot = Robot::<3>::new(Model::Serial(u.serial)).unwrap();
        let (n, m) = (robot.edge_points(), robot.inputs());
        let mut st = KinState::for_robot(&robot);
        let mut fast = KinState::for_robot(&robot);
        let (mut pp, mut pm) = (vec![Vector3::zeros(); n], vec![Vector3::zeros(); n]);
        let mut vel = vec![Vector3::zeros(); n];
        for _ in 0..50 {
            let joints: Vec<f64> = (0..robot.joint_count())
                .map(|j| {
                    let [lo, hi] = robot.joint_limits(j);
                    let (lo, hi) = (lo.max(-3.0), hi.min(3.0));
                    lo + (hi - lo) * rng.uniform()
                })
                .collect();
            let q = Config::new(Vector3::new(rng.uniform(), rng.uniform(), 0.1), joints);
            robot.forward(&q, &mut st);
            let h = 1e-6;
            let mut e = vec![0.0; m];
            for j in 0..m {
                e.fill(0.0);
                e[j] = 1.0;
                let (mut qp, mut qm) = (q.clone(), q.clone());
                robot.integrate(&mut qp, &e, h);
                robot.integrate(&mut qm, &e, -h);
                robot.positions(&qp, &mut pp);
                robot.positions(&qm, &mut pm);
                for i in 0..n {
                    let fd = (pp[i] - pm[i]) / (2.0 * h);
                    for r in 0..3 {
                        let an = st.jac(i, r, j);
                        assert!(
                            (an - fd[r]).abs() < 1e-6 * (1.0 + fd[r].abs()),
                            "{file}: point {i} axis {r} input {j}: {an} vs {}",
                            fd[r]
                        );
                    }
                }
            }
            robot.prepare(&q, &mut fast);
            let u: Vec<f64> = (0..m).map(|_| rng.uniform() * 2.0 - 1.0).collect();
            robot.velocities(&fast, &u, &mut vel);
            for (i, v) in vel.iter().enumerate() {
                for (r, vr) in v.iter().enumerate() {
                    let dense: f64 = (0..m).map(|j| st.jac(i, r, j) * u[j]).sum();
                    assert!((vr - dense).abs() < 1e-10 * (1.0 + dense.abs()));
                }
            }
        }
    }
}

fn run_example(
    root: &std::path::Path,
    name: &str,
) -> (
    safe_mra::scenario::Problem<3>,
    safe_mra::pipeline::Outcome<3>,
) {
    run_example_as(root, name, |t| t)
}

/// [`run_example`] of the example's text as `edit` changes it.
fn run_example_as(
    root: &std::path::Path,
    name: &str,
    edit: impl Fn(String) -> String,
) -> (
    safe_mra::scenario::Problem<3>,
    safe_mra::pipeline::Outcome<3>,
) {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let path = repo.join("examples/robots").join(name);
    let text = edit(std::fs::read_to_string(&path).unwrap());
    let text = text
        .replace("../../target/robots/", &format!("{}/", root.display()))
        .replace("../../data/", &format!("{}/data/", repo.display()));
    let Scenario::D3(p) = scenario::parse(&text).unwrap() else {
        panic!("3D expected")
    };
    let o = pipeline::execute(&p, &mut |_, _| {}).unwrap();
    assert!(o.report.reached_goal(), "{name}: {}", o.report.message());
    assert_eq!(o.verdict.colliding_steps, 0, "{name}");
    assert!(o.verdict.min_clearance_continuous > 0.0, "{name}");
    assert_eq!(o.verdict.joint_limit_steps, 0, "{name}");
    // the true geometry, by the verifier's own FK, obstacles and self-collision pairs
    let g = o
        .verdict
        .geometry
        .as_ref()
        .expect("a URDF robot's true geometry is checked");
    assert!(g.self_pairs > 0, "{name}: no self-collision pair checked");
    assert!(o.verdict.is_safe(), "{name}: {g:?}");
    // the verifier checked every collision body: more than the chain's segments
    assert!(p.bodies.len() >= 7, "{name}: {} bodies", p.bodies.len());
    (*p, o)
}

/// A two-wheeled base drives: at every recorded step the chord between consecutive base
/// positions lies along the mean heading to 1e-9 m (the verifier checks it too), the base
/// both drives and turns, and the inputs are `(v, omega, joint rates)`.
fn drives_like_a_unicycle(
    name: &str,
    p: &safe_mra::scenario::Problem<3>,
    o: &pipeline::Outcome<3>,
) {
    use safe_mra::kinematics::BaseDrive;
    assert_eq!(p.robot.base_drive(), BaseDrive::Unicycle, "{name}");
    assert_eq!(p.robot.inputs(), 1 + p.robot.joint_count(), "{name}");
    let t = &o.trajectory;
    assert_eq!(o.report.steps + 1, t.len(), "{name}: every step recorded");
    let (mut driven, mut turned) = (0.0f64, 0.0f64);
    for k in 1..t.len() {
        let (a, b) = (t.base[k - 1], t.base[k]);
        let (ya, yb) = (t.joints_at(k - 1)[0], t.joints_at(k)[0]);
        let mean = 0.5 * (ya + yb);
        let sideways = -(b.x - a.x) * mean.sin() + (b.y - a.y) * mean.cos();
        assert!(
            sideways.abs() <= 1e-9,
            "{name}: step {k} moved {sideways} m sideways"
        );
        driven += (b - a).norm();
        turned += (yb - ya).abs();
    }
    assert!(
        driven > 3.0 && turned > 0.01,
        "{name}: drove {driven} m, turned {turned} rad"
    );
    let g = o.verdict.geometry.as_ref().unwrap();
    assert_eq!(g.sideways_steps, 0, "{name}");
    // standing on the floor at z = 0, the base's bodies reaching below it
    assert_eq!(p.floor.as_ref().map(|f| f.level()), Some(0.0), "{name}");
}

/// The same scenes on an omnidirectional base (`holonomic_yaw`), the floor at z = 0.
#[test]
fn the_two_wheel_scenes_also_succeed_on_an_omnidirectional_base_on_the_floor() {
    let Some(root) = robots_root() else { return };
    for name in [
        "tiago_diff_drive.toml",
        "stretch_diff_drive.toml",
        "fetch_diff_drive.toml",
    ] {
        let (p, _) = run_example_as(&root, name, |t| {
            t.replace("base = \"diff_drive\"", "base = \"holonomic_yaw\"")
        });
        assert_eq!(
            p.robot.base_drive(),
            safe_mra::kinematics::BaseDrive::Axes,
            "{name}"
        );
        assert_eq!(p.floor.as_ref().map(|f| f.level()), Some(0.0), "{name}");
    }
}

#[test]
fn tiago_on_two_wheels_passes_the_door_and_reaches_over_the_table() {
    let Some(root) = robots_root() else { return };
    let (p, o) = run_example(&root, "tiago_diff_drive.toml");
    drives_like_a_unicycle("tiago", &p, &o);
}

#[test]
fn stretch_on_two_wheels_passes_the_door_and_reaches_over_the_table() {
    let Some(root) = robots_root() else { return };
    let (p, o) = run_example(&root, "stretch_diff_drive.toml");
    drives_like_a_unicycle("stretch", &p, &o);
}

#[test]
fn the_benchmark_fetch_on_two_wheels_passes_the_door_and_reaches_over_the_table() {
    let Some(root) = robots_root() else { return };
    let (p, o) = run_example(&root, "fetch_diff_drive.toml");
    drives_like_a_unicycle("fetch", &p, &o);
}

#[test]
fn tiago_passes_the_door_and_reaches_over_the_table() {
    let Some(root) = robots_root() else { return };
    run_example(&root, "tiago_door_table.toml");
}

#[test]
fn panda_on_a_holonomic_base_crosses_the_room() {
    let Some(root) = robots_root() else { return };
    run_example(&root, "panda_mobile.toml");
}

/// Every URDF the two packages ship either loads (root link to its deepest leaf) or is
/// refused with an error that names the file: no panic on real-world files.
#[test]
fn every_shipped_urdf_loads_or_is_refused_cleanly() {
    let Some(root) = robots_root() else { return };
    let mut files = Vec::new();
    for dir in [root.join("example-robot-data"), root.join("stretch")] {
        let mut stack = vec![dir];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).unwrap().flatten() {
                let p = e.path();
                if p.is_dir() {
                    stack.push(p);
                } else if p.extension().is_some_and(|x| x == "urdf") {
                    files.push(p);
                }
            }
        }
    }
    assert!(files.len() > 20, "{} files", files.len());
    let (mut loaded, mut refused) = (0, 0);
    for f in &files {
        let Ok(robot) = urdf_rs::read_file(f) else {
            refused += 1;
            continue;
        };
        let children: std::collections::HashSet<&str> =
            robot.joints.iter().map(|j| j.child.link.as_str()).collect();
        let Some(base) = robot
            .links
            .iter()
            .find(|l| !children.contains(l.name.as_str()))
        else {
            continue;
        };
        let parents: std::collections::HashSet<&str> = robot
            .joints
            .iter()
            .map(|j| j.parent.link.as_str())
            .collect();
        for leaf in robot
            .links
            .iter()
            .filter(|l| !parents.contains(l.name.as_str()))
            .take(3)
        {
            let opt = UrdfOptions {
                file: f.clone(),
                base_link: base.name.clone(),
                tip_link: leaf.name.clone(),
                base: BaseModel::HolonomicYaw,
                package_dirs: vec![],
                radius: None,
                max_excess: None,
            };
            match urdf::load(&opt) {
                Ok(_) => loaded += 1,
                Err(e) => {
                    let msg = e.to_string();
                    assert!(msg.contains(&f.display().to_string()), "{msg}");
                    refused += 1;
                }
            }
        }
    }
    eprintln!(
        "{} files: {loaded} chains loaded, {refused} refused",
        files.len()
    );
    assert!(loaded > 20, "{loaded} loaded, {refused} refused");
}

/// Runs TIAGo on two wheels (the floor at z = 0) under a nominal that drives its arm's tip
/// straight down as fast as it can, for 20 s, through the filter and the step guard, in the
/// workspace box alone as its safe set (grown below the floor for the wheels, so only the
/// floor's rows, when given, keep the arm up); returns the true geometry's verdict (floor
/// included) and the lowest a watched body's surface reached (its axis less its radius).
fn arm_driven_into_the_floor(
    with_floor_rows: bool,
) -> (safe_mra::verify::geometry::GeometryVerdict, f64) {
    use safe_mra::control::{ConstraintProvider, FilterParams, SafetyFilter, StepGuard};
    use safe_mra::verify::geometry::GeometryChecker;
    let root = robots_root().unwrap();
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/robots/tiago_diff_drive.toml");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("../../target/robots/", &format!("{}/", root.display()));
    let Scenario::D3(p) = scenario::parse(&text).unwrap() else {
        panic!("3D expected")
    };
    let mut floor = p
        .floor
        .clone()
        .expect("the base's bodies reach below z = 0: a floor");
    let watched = floor.points().to_vec();
    let set = p.scene.workspace_polytope();
    let robot = &p.robot;
    let (g, obstacles) = p.geometry.as_ref().unwrap();
    let mut check = GeometryChecker::new(g, obstacles, 0.25);
    let mut filter = SafetyFilter::new(robot);
    let mut guard = StepGuard::new(robot);
    let mut kin = KinState::for_robot(robot);
    let m = robot.inputs();
    let (mut nominal, mut u) = (vec![0.0; m], vec![0.0; m]);
    let tip = robot.edge_points() - 1;
    let mut q = p.start.clone();
    let params = FilterParams {
        alpha: p.sim.alpha,
        weights: None,
        lower: None,
        upper: None,
        margin: 0.0,
    };
    let mut lowest = f64::INFINITY;
    check.check(0, false, &q.base, &q.joints);
    for step in 1..=2000 {
        // the tip straight down: u = -J_tip^T e_z
        robot.prepare(&q, &mut kin);
        robot.gradient_row(&kin, tip, &Vector3::new(0.0, 0.0, -1.0), &mut nominal);
        for v in nominal.iter_mut() {
            *v *= 3.0;
        }
        let mut rows: Vec<&mut dyn ConstraintProvider<3>> = Vec::new();
        if with_floor_rows {
            rows.push(&mut floor);
        }
        let out = filter
            .filter_with(robot, &q, &set, &mut rows, &nominal, &params)
            .unwrap();
        u.copy_from_slice(out.u);
        guard.certify_with(
            robot,
            &q,
            &filter.kinematics().points,
            &mut u,
            &set,
            &mut rows,
            p.sim.dt,
        );
        q = guard.next().clone();
        for &(i, r) in &watched {
            lowest = lowest.min(guard.next_points()[i].z - r);
        }
        check.check(step, true, &q.base, &q.joints);
    }
    (check.verdict(), lowest)
}

/// The floor's rows stop an arm driven into the floor just above it: its bodies keep their
/// radius above z = 0 and the true geometry (floor included) has 0 contacts at and between
/// the samples. Without them the same nominal takes the bodies below the floor.
#[test]
fn a_nominal_driving_the_arm_into_the_floor_is_stopped_above_it() {
    if robots_root().is_none() {
        return;
    }
    let (v, lowest) = arm_driven_into_the_floor(true);
    assert_eq!(v.colliding_steps, 0, "{v:?}");
    assert!(v.min_clearance_continuous >= 0.0, "{v:?}");
    assert!(
        (-1e-9..0.05).contains(&lowest),
        "the arm's lowest body surface {lowest}"
    );
    let (_, lowest) = arm_driven_into_the_floor(false);
    assert!(
        lowest < -0.01,
        "without the floor rows the bodies stayed above: {lowest}"
    );
}

/// `[workspace] floor = false` (a robot with no floor): the lower face bounds every body again,
/// so the TIAGo standing at z = 0 is refused, naming the body below it.
#[test]
fn without_a_floor_a_base_reaching_below_the_lower_face_is_refused() {
    let Some(root) = robots_root() else { return };
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/robots/tiago_diff_drive.toml");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("../../target/robots/", &format!("{}/", root.display()))
        .replace(
            "max = [8.0, 5.0, 2.0]",
            "max = [8.0, 5.0, 2.0]\nfloor = false",
        );
    let e = scenario::parse(&text).unwrap_err().to_string();
    assert!(
        e.contains("start") && e.contains("outside the workspace"),
        "{e}"
    );
}
