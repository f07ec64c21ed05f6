//! Per-body safe sets along a configuration-space route (issue 20), on MotionBenchMaker's
//! Fetch (`data/mbm/fetch/slice`, VAMP's 112-sphere model): the gripper reaches into a shelf
//! with every link's bodies in sets of their own, verified by the true geometry; a nominal that
//! drives the arm into the shelf is stopped by the filter; the paper's single-set mode refuses
//! the same problem (no whole-robot route exists).

use safe_mra::kinematics::Config;
use safe_mra::pipeline;
use safe_mra::route::cspace::BodyChecker;
use safe_mra::scenario::{self, Problem, Scenario, moveit::benchmark_scenario};
use std::path::PathBuf;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The problem `class`/`id` of the slice as `safe-mra mbm` builds it.
fn problem(class: &str, id: &str) -> Problem<3> {
    let repo = repo();
    let robots = repo.join("examples/robots");
    let text = std::fs::read_to_string(robots.join("fetch_spheres.toml")).unwrap();
    #[derive(serde::Deserialize)]
    struct RobotFile {
        robot: scenario::RobotSpec,
    }
    let spec: RobotFile = toml::from_str(&text).unwrap();
    let dir = repo.join("data/mbm/fetch/slice").join(class);
    let file = benchmark_scenario(
        &format!("{class}_{id}"),
        &dir.join(format!("scene{id}.yaml")),
        &dir.join(format!("request{id}.yaml")),
        &spec.robot,
    )
    .unwrap();
    let Scenario::D3(p) = scenario::from_file_in(file, Some(&robots)).unwrap() else {
        panic!("3D expected")
    };
    *p
}

fn checker(p: &Problem<3>) -> BodyChecker<'_, 3, safe_mra::kinematics::Robot<3>> {
    BodyChecker::new(
        &p.robot,
        &p.bodies,
        &p.verify_obstacles,
        (p.scene.lower, p.scene.upper),
        0.0,
    )
    .with_self_pairs(p.self_collision.as_ref())
    .with_floor(p.floor.as_ref())
}

/// Into a tall bookshelf and back: reached, every joint within tolerance, and the true
/// geometry (the verifier's own kinematics) clear of the shelf, the floor and itself at
/// every step and between steps.
#[test]
fn the_fetch_reaches_into_a_bookshelf_with_per_body_sets_verified() {
    let p = problem("bookshelf_tall_fetch", "0001");
    let o = pipeline::execute(&p, &mut |_, _| {}).unwrap();
    assert!(o.plan.per_body.is_some());
    assert!(o.report.reached_goal(), "{}", o.report.message());
    assert!(o.verdict.is_safe());
    let g = o.verdict.geometry.as_ref().expect("true geometry");
    assert_eq!(g.colliding_steps, 0);
    assert_eq!(g.self_collision_steps, 0);
    assert!(
        g.min_clearance_continuous > 0.0,
        "{}",
        g.min_clearance_continuous
    );
    // met joint by joint (MoveIt's joint constraints), not only by the edge points
    assert!(!o.trajectory.is_empty());
    let last = o.trajectory.joints_at(o.trajectory.len() - 1);
    let tol = p.sim.goal_joint_tolerance.expect("a joint goal");
    for (j, (a, b)) in last.iter().zip(&p.goal.joints).enumerate() {
        assert!((a - b).abs() <= tol + 1e-12, "joint {j}: {a} vs {b}");
    }
}

/// The paper's mode (the whole robot in one convex set) has no route for the same problem:
/// the grasp's hull crosses the shelf. `auto` then takes the per-body sets and says why.
#[test]
fn whole_robot_sets_refuse_the_shelf_and_auto_falls_back_to_per_body() {
    let mut p = problem("bookshelf_thin_fetch", "0002");
    p.route.scope = safe_mra::route::SetScope::Whole;
    assert!(pipeline::plan_problem(&p).is_err());
    p.route.scope = safe_mra::route::SetScope::Auto;
    let plan = pipeline::plan_problem(&p).unwrap();
    assert!(plan.per_body.is_some());
    assert!(plan.fallback.is_some());
}

/// A nominal that drives the arm through the shelf: the route's last waypoint is replaced by
/// a configuration the straight way to which hits the shelf. The filter keeps every body in
/// its set: 0 collisions by the true geometry, and the bad target is not reached.
#[test]
fn a_nominal_into_the_shelf_is_filtered() {
    let p = problem("bookshelf_tall_fetch", "0001");
    let mut plan = pipeline::plan_problem(&p).unwrap();
    let k = plan.waypoints.len();
    let from = if k >= 2 {
        plan.waypoints[k - 2].clone()
    } else {
        p.start.clone()
    };
    let goal = plan.waypoints[k - 1].clone();
    // the first joint push from the goal whose straight way from the last waypoint collides
    let mut check = checker(&p);
    let bad = (1..p.goal.joints.len())
        .flat_map(|j| [0.8, -0.8].map(|d| (j, d)))
        .find_map(|(j, d)| {
            let mut q: Config<3> = goal.clone();
            let [lo, hi] = safe_mra::kinematics::Kinematics::joint_limits(&p.robot, j);
            q.joints[j] = (q.joints[j] + d).clamp(lo, hi);
            (!check.segment_free(&from, &q)).then_some(q)
        })
        .expect("a push from the goal into the shelf");
    *plan.waypoints.last_mut().unwrap() = bad;
    let (_, report, verdict) = pipeline::simulate_and_verify(&p, &plan, &mut |_, _| {}).unwrap();
    assert!(
        !report.reached_goal(),
        "reached a configuration inside the shelf"
    );
    let g = verdict.geometry.as_ref().expect("true geometry");
    assert_eq!(g.colliding_steps, 0);
    assert!(
        g.min_clearance_continuous > 0.0,
        "{}",
        g.min_clearance_continuous
    );
    assert!(verdict.is_safe());
}

/// Dynamic-domain sampling with the smaller tree extended first (as VAMP's and pRRTC's
/// RRT-Connect do) finds the way into a small bookshelf's compartment within 4,000 nodes, where
/// plain RRT-Connect (the two trees in turn, every sample extended) does not: the tree rooted
/// between the boards gets every far sample, and every extension toward one hits a board.
/// Over all 700 Fetch problems this took the searches that reached their caps from 21 to 0.
#[test]
fn dynamic_domain_rrt_connect_reaches_into_a_compartment_plain_rrt_connect_misses() {
    use safe_mra::route::cspace::{CspaceSettings, plan_path};
    let p = problem("bookshelf_small_fetch", "0002");
    let capped = CspaceSettings {
        max_nodes: 4000,
        restarts: 0,
        ..p.route.cspace
    };
    assert!(capped.dynamic_domain.is_some() && capped.balance);
    let plain = CspaceSettings {
        dynamic_domain: None,
        balance: false,
        ..capped
    };
    let e = plan_path(&mut checker(&p), &p.start, &p.goal, &plain).unwrap_err();
    assert!(e.to_string().contains("4000 tree nodes"), "{e}");
    let mut check = checker(&p);
    let path = plan_path(&mut check, &p.start, &p.goal, &capped).unwrap();
    assert!(path.nodes > 0 && path.nodes < 4000, "{}", path.nodes);
    for w in path.waypoints.windows(2) {
        assert!(check.segment_free(&w[0], &w[1]));
    }
}
