//! Reliability: narrow passages found with automatic seeds, inputs the simulator must reject,
//! validation that names the field, clearance over the continuous motion (not only at the
//! samples), deadlocks the route planner must avoid.

use nalgebra::{Vector2, Vector3};
use safe_mra::error::Error;
use safe_mra::geometry::Ellipsoid;
use safe_mra::kinematics::{Config, Kinematics, Mra, Robot};
use safe_mra::pipeline::execute;
use safe_mra::rng::SplitMix;
use safe_mra::scenario::{Problem, Scenario, parse};
use safe_mra::sim::{SimSettings, simulate};
use safe_mra::verify::segment_clearance;

fn d2(text: &str) -> Box<Problem<2>> {
    match parse(text) {
        Ok(Scenario::D2(p)) => p,
        Ok(_) => panic!("expected 2D"),
        Err(e) => panic!("{e}"),
    }
}

fn reaches<const D: usize>(p: &Problem<D>) {
    let o = execute(p, &mut |_, _| {}).unwrap_or_else(|e| panic!("{}: {e}", p.name));
    assert!(
        o.report.reached_goal(),
        "{}: {}",
        p.name,
        o.report.message()
    );
    assert_eq!(o.verdict.colliding_steps, 0, "{}", p.name);
    assert!(o.verdict.min_clearance_continuous > 0.0, "{}", p.name);
}

const SLOT: &str = r#"
name = "slot"
[workspace]
min = [0.0, 0.0]
max = [10.0, 10.0]
[[obstacles]]
min = [4.5, 0.0]
max = [5.5, 4.85]
[[obstacles]]
min = [4.5, 5.15]
max = [5.5, 10.0]
[robot]
model = "rod"
links = [0.8]
radius = 0.1
[start]
base = [2.0, 5.0]
angles = [1.5708]
[goal]
base = [7.5, 5.0]
angles = [1.5708]
"#;

#[test]
fn a_slot_barely_wider_than_the_capsule_is_found_automatically() {
    // 0.30 m slot, 1 m long, for a capsule of radius 0.10 m
    reaches(&d2(SLOT));
}

/// `count` random 0.2 m boxes in a `size` m square (seeded), a rod from one corner to the other.
fn box_field(seed: u64, size: f64, count: usize) -> String {
    let mut rng = SplitMix::new(seed);
    let mut s =
        format!("name = \"boxes_{seed}\"\n[workspace]\nmin = [0.0, 0.0]\nmax = [{size}, {size}]\n");
    let mut n = 0;
    while n < count {
        let (x, y) = (rng.range(0.2, size - 0.4), rng.range(0.2, size - 0.4));
        let near = |cx: f64, cy: f64| (x - cx).abs() < 1.5 && (y - cy).abs() < 1.5;
        if near(2.0, 2.0) || near(size - 2.0, size - 2.0) {
            continue;
        }
        s += &format!(
            "[[obstacles]]\nmin = [{x:.3}, {y:.3}]\nmax = [{:.3}, {:.3}]\n",
            x + 0.2,
            y + 0.2
        );
        n += 1;
    }
    s += &format!(
        "[robot]\nmodel = \"rod\"\nlinks = [0.5]\n[start]\nbase = [2.0, 2.0]\nangles = [0.7]\n\
         [goal]\nbase = [{g}, {g}]\nangles = [0.7]\n",
        g = size - 2.0
    );
    s
}

#[test]
fn two_thousand_random_boxes_are_crossed_with_automatic_seeds() {
    // 2,000 boxes of 0.2 m in a 40 m square (5 % of the area), six seeded layouts
    for seed in 0..6 {
        reaches(&d2(&box_field(seed, 40.0, 2000)));
    }
}

#[test]
fn simulate_rejects_inconsistent_inputs_instead_of_panicking() {
    let robot = Robot::<3>::mra(Mra::new(vec![1.0, 0.5]).unwrap());
    let q = Config::new(Vector3::new(0.0, 0.0, 0.2), vec![0.0, 0.3]);
    let ell = Ellipsoid::new(Vector3::new(0.0, 0.0, 0.8), nalgebra::Matrix3::identity()).unwrap();
    let s = SimSettings::default();
    let none: [Ellipsoid<3>; 0] = [];
    assert!(simulate(&robot, &none, &[], &q, &s, &mut ()).is_err());
    assert!(simulate(&robot, std::slice::from_ref(&ell), &[], &q, &s, &mut ()).is_err());
    let short = Config::new(q.base, vec![0.0]);
    assert!(
        simulate(
            &robot,
            std::slice::from_ref(&ell),
            std::slice::from_ref(&short),
            &q,
            &s,
            &mut ()
        )
        .is_err()
    );
    let nan = Config::new(q.base, vec![f64::NAN, 0.0]);
    assert!(
        simulate(
            &robot,
            std::slice::from_ref(&ell),
            std::slice::from_ref(&q),
            &nan,
            &s,
            &mut ()
        )
        .is_err()
    );
    let bad = SimSettings { dt: -1.0, ..s };
    assert!(simulate(&robot, &[ell], std::slice::from_ref(&q), &q, &bad, &mut ()).is_err());
}

fn field_of(text: &str) -> String {
    match parse(text) {
        Err(Error::Invalid { field, .. }) => field,
        Err(e) => panic!("not an input error: {e}"),
        Ok(_) => panic!("accepted"),
    }
}

#[test]
fn validation_names_the_field() {
    // a huge workspace is caught at the workspace, not inside a solver
    assert_eq!(
        field_of(&SLOT.replace("max = [10.0, 10.0]", "max = [1e308, 10.0]")),
        "workspace.max[0]"
    );
    // the start on the workspace boundary
    let edge = SLOT.replace("base = [2.0, 5.0]", "base = [0.1, 5.0]");
    assert_eq!(field_of(&edge), "start");
    // tolerances larger than a tenth of the arm's reach
    let tol = format!("{SLOT}\n[controller]\ngoal_tolerance = 0.5\n");
    assert_eq!(field_of(&tol), "controller.goal_tolerance");
    let budget = format!("{SLOT}\n[controller]\nmax_steps_per_region = 100000000000\n");
    assert_eq!(field_of(&budget), "controller.max_steps_per_region");
    // too many edge points
    let long = SLOT.replace(
        "links = [0.8]",
        &format!("links = [{}]", vec!["0.01"; 400].join(", ")),
    );
    let long = long.replace("model = \"rod\"", "model = \"mra\"");
    assert!(parse(&long).is_err());
    // a huge angle of an unbounded joint is wrapped, not kept
    let p = d2(&SLOT.replace("angles = [1.5708]\n[goal]", "angles = [1e300]\n[goal]"));
    assert!(p.start.joints[0].abs() <= std::f64::consts::PI);
}

#[test]
fn clearance_is_bounded_over_the_continuous_motion() {
    // a large time step: the arm moves far between samples
    let text = SLOT.to_string() + "\n[controller]\ndt = 0.08\ngain = 2.0\n";
    let p = d2(&text);
    let o = execute(&p, &mut |_, _| {}).unwrap();
    assert!(o.report.reached_goal(), "{}", o.report.message());
    let v = &o.verdict;
    assert!(v.min_clearance_continuous <= v.min_clearance + 1e-12);
    // the true minimum over finely sub-sampled held steps is never below the reported bound
    let traj = &o.trajectory;
    assert_eq!(traj.stride(), 1);
    let mut truth = f64::INFINITY;
    let mut pts = vec![Vector2::zeros(); 2];
    for s in 1..traj.len() {
        let q0 = Config::new(traj.base[s - 1], traj.joints_at(s - 1).to_vec());
        let u = &traj.u[s * traj.m..(s + 1) * traj.m];
        for k in 0..=64 {
            let mut q = q0.clone();
            p.robot.integrate(&mut q, u, 0.08 * k as f64 / 64.0);
            p.robot.positions(&q, &mut pts);
            for ob in &p.verify_obstacles {
                truth = truth.min(segment_clearance(&pts[0], &pts[1], p.radius, ob));
            }
        }
    }
    assert!(
        truth >= v.min_clearance_continuous - 1e-9,
        "true {truth} < bound {}",
        v.min_clearance_continuous
    );
    assert!(truth > 0.0);
}
