//! A nominal that folds the arm into the robot's own body is stopped by the self-collision
//! rows: the MotionBenchMaker Fetch (its meshes and SRDF) and the TIAGo (no SRDF). The judge is
//! the independent verifier's self-collision check of the true geometry (own FK, meshes), over
//! the samples and between them; the same nominal without the rows does meet itself, so the
//! test can fail. (The TIAGo's fold failed with 585 self-contacts in 600 steps while its COLLADA
//! torso meshes were read with every point of their shared position array: its three torso
//! bodies were one box's size, overlapping the shoulder's where the links are apart.)

use nalgebra::Vector3;
use safe_mra::control::{
    ConstraintProvider, FilterParams, FilterStatus, SafetyFilter, StepGuard, proportional,
};
use safe_mra::geometry::Polytope;
use safe_mra::kinematics::{Config, Kinematics};
use safe_mra::rng::SplitMix;
use safe_mra::scenario::{Problem, Scenario, parse};
use safe_mra::verify::geometry::GeometryChecker;
use std::path::PathBuf;

fn problem(text: &str) -> Problem<3> {
    let Scenario::D3(p) = parse(text).unwrap() else {
        panic!("3D expected")
    };
    *p
}

/// The verifier's true self clearance over a run of `steps` from `p.start` toward `target`,
/// with or without the controller's self rows.
fn fold(p: &Problem<3>, target: &Config<3>, with_rows: bool) -> (usize, f64, f64) {
    let robot = &p.robot;
    let (g, obstacles) = p.geometry.as_ref().unwrap();
    let mut checker = GeometryChecker::new(g, obstacles, 0.25);
    // a safe set that only keeps the robot in its workspace: the self rows are the test
    let mut set = Polytope::<3>::new();
    for k in 0..3 {
        let mut e = Vector3::zeros();
        e[k] = 1.0;
        set.push(e, p.scene.upper[k] - 1e-3);
        set.push(-e, -(p.scene.lower[k] + 1e-3));
    }
    let mut sc = p.self_collision.clone().unwrap();
    let mut filter = SafetyFilter::new(robot);
    let mut guard = StepGuard::new(robot);
    let m = robot.inputs();
    let (mut nominal, mut u) = (vec![0.0; m], vec![0.0; m]);
    let mut q = p.start.clone();
    let dt = 0.01;
    let mut stops = 0;
    checker.check(0, false, &q.base, &q.joints);
    for step in 1..=600 {
        proportional(robot, &q, target, 2.0, &mut nominal);
        let params = FilterParams {
            margin: 0.002,
            ..FilterParams::default()
        };
        let mut rows: Vec<&mut dyn ConstraintProvider<3>> = Vec::new();
        if with_rows {
            rows.push(&mut sc);
        }
        let out = filter
            .filter_with(robot, &q, &set, &mut rows, &nominal, &params)
            .unwrap();
        stops += usize::from(out.status != FilterStatus::Optimal);
        u.copy_from_slice(out.u);
        let points = filter.kinematics().points.clone();
        guard.certify_with(robot, &q, &points, &mut u, &set, &mut rows, dt);
        q.copy_from(guard.next());
        checker.check(step, true, &q.base, &q.joints);
    }
    let v = checker.verdict();
    let _ = stops;
    (
        v.self_collision_steps,
        v.min_self_clearance,
        v.min_self_clearance_continuous,
    )
}

/// A configuration the verifier finds well inside the robot itself (seeded search of `tries`
/// random configurations).
fn folded(p: &Problem<3>, seed: u64, tries: usize) -> Config<3> {
    let (g, obstacles) = p.geometry.as_ref().unwrap();
    let mut rng = SplitMix::new(seed);
    let mut best: Option<(f64, Config<3>)> = None;
    for _ in 0..tries {
        let mut q = p.start.clone();
        for (j, v) in q.joints.iter_mut().enumerate() {
            let [lo, hi] = p.robot.joint_limits(j);
            let (lo, hi) = (lo.max(-3.0), hi.min(3.0));
            *v = rng.range(lo, hi.max(lo));
        }
        // the start first: without an SRDF the pairs touching there are exempt
        let mut c = GeometryChecker::new(g, obstacles, 0.25);
        c.check(0, false, &p.start.base, &p.start.joints);
        c.check(1, false, &q.base, &q.joints);
        let v = c.verdict();
        // meeting itself, the deeper the better (distances stop at contact: count the pairs)
        let s = if v.self_collision_steps > 0 {
            v.min_self_clearance - 1.0
        } else {
            v.min_self_clearance
        };
        if best.as_ref().is_none_or(|b| s < b.0) {
            best = Some((s, q));
        }
    }
    let (s, q) = best.unwrap();
    assert!(s < -0.5, "no folded configuration found ({s})");
    q
}

fn check_robot(text: &str, name: &str, tries: usize) {
    let p = problem(text);
    assert!(
        p.self_collision
            .as_ref()
            .is_some_and(|s| !s.pairs().is_empty()),
        "{name}"
    );
    let target = folded(&p, 7, tries);
    let (without, _, _) = fold(&p, &target, false);
    assert!(
        without > 0,
        "{name}: the nominal alone does not fold into itself"
    );
    let (steps, at, between) = fold(&p, &target, true);
    assert_eq!(steps, 0, "{name}: {steps} self-contacts (clearance {at})");
    assert!(
        at > 0.0 && between >= 0.0,
        "{name}: self clearance {at} at samples, {between} between"
    );
}

#[test]
fn fetch_folding_into_itself_is_stopped() {
    let data = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/mbm/fetch");
    let text = format!(
        "name = \"fetch_fold\"\n[workspace]\nmin = [-2.0, -2.0, -0.5]\nmax = [2.0, 2.0, 2.5]\n\
         [robot]\nmodel = \"urdf\"\nfile = \"{}\"\nbase_link = \"base_link\"\ntip_link = \"gripper_link\"\n\
         base = \"fixed\"\nsrdf = \"{}\"\n[start]\nbase = [0.0, 0.0, 0.0]\n\
         joints = {{ torso_lift_joint = 0.3, shoulder_lift_joint = -0.5 }}\n[goal]\nbase = [0.0, 0.0, 0.0]\n\
         joints = {{ torso_lift_joint = 0.3, shoulder_lift_joint = -0.4 }}\n",
        data.join("fetch.urdf").display(),
        data.join("fetch.srdf").display()
    );
    check_robot(&text, "Fetch", 3000);
}

/// The TIAGo (no SRDF ships with it: adjacent links and pairs touching at the start are
/// exempt), its arm folded into its torso and base from a pose beside the torso.
#[test]
fn tiago_folding_into_itself_is_stopped() {
    let Some(root) = crate::urdf_robots::robots_root() else {
        return;
    };
    let urdf = root.join("example-robot-data/tiago_description/robots/tiago_no_hand.urdf");
    let text = format!(
        "name = \"tiago_fold\"\n[workspace]\nmin = [-2.0, -2.0, -0.5]\nmax = [2.0, 2.0, 2.5]\n\
         [robot]\nmodel = \"urdf\"\nfile = \"{}\"\nbase_link = \"base_footprint\"\ntip_link = \"arm_7_link\"\n\
         base = \"fixed\"\n[start]\nbase = [0.0, 0.0, 0.0]\n\
         joints = {{ torso_lift_joint = 0.2, arm_1_joint = 1.5, arm_2_joint = 0.5, arm_4_joint = 0.5 }}\n[goal]\nbase = [0.0, 0.0, 0.0]\n\
         joints = {{ torso_lift_joint = 0.2, arm_1_joint = 1.5, arm_2_joint = 0.6, arm_4_joint = 0.5 }}\n",
        urdf.display()
    );
    // its meshes (812 vertices for the head alone) make each try dearer than the Fetch's
    check_robot(&text, "TIAGo", 500);
}
