//! A world that moves (issue 24): a person (a capsule walking at 1.2 m/s) crosses the
//! mobile_arm's way beyond the doorway (`examples/moving/mobile_arm_person.toml`). With the
//! moving-obstacle rows the robot waits and reaches the goal, never touched; the same motion
//! planned without them is caught by the verifier; twenty random crossings (speeds up to the
//! robot's) all keep the verifier's definition of safety in a moving world. A box sliding
//! across a table (`examples/moving/mobile_arm_sliding_box.toml`) holds the arm back until it
//! has passed; without the rows the box runs into the arm.

use safe_mra::kinematics::{Config, Kinematics};
use safe_mra::pipeline::{Sample, execute, verify_motion};
use safe_mra::scenario::{Problem, Scenario, parse_file};
use std::path::PathBuf;

fn example(name: &str) -> Problem<3> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/moving")
        .join(name);
    let Scenario::D3(p) = parse_file(&path).unwrap() else {
        panic!("3D expected")
    };
    *p
}

fn person_scene() -> Problem<3> {
    example("mobile_arm_person.toml")
}

fn sliding_box_scene() -> Problem<3> {
    example("mobile_arm_sliding_box.toml")
}

#[test]
fn the_person_never_touches_the_robot_and_the_goal_is_reached() {
    never_touched_and_reached(&person_scene());
}

#[test]
fn the_sliding_box_holds_the_arm_back_and_the_goal_is_reached_after() {
    let p = sliding_box_scene();
    assert!(matches!(
        p.moving[0].shape,
        safe_mra::control::MovingShape::Box { .. }
    ));
    let steps = never_touched_and_reached(&p);
    // without the box the reach takes under half the time: the arm waited for it
    let mut empty = p.clone();
    empty.moving.clear();
    let free = execute(&empty, &mut |_, _| {}).unwrap();
    assert!(free.report.reached_goal());
    println!("{steps} steps with the box, {} without", free.report.steps);
    assert!(steps > 2 * free.report.steps);
}

#[test]
fn without_the_rows_the_box_runs_into_the_arm_and_the_verifier_says_so() {
    caught_without_the_rows(&sliding_box_scene());
}

/// Runs `p`: the goal is reached with no contact, excused or not; the number of steps.
fn never_touched_and_reached(p: &Problem<3>) -> usize {
    assert_eq!(p.moving.len(), 1);
    let o = execute(p, &mut |_, _| {}).unwrap();
    let m = o.verdict.moving.as_ref().expect("the moving check ran");
    println!(
        "{} steps, moving clearance {:.4} m, contacts {}, excused {}",
        o.report.steps, m.min_clearance_continuous, m.contacts, m.excused
    );
    assert!(o.report.reached_goal(), "{}", o.report.message());
    assert_eq!((m.contacts, m.excused), (0, 0));
    assert!(m.min_clearance_continuous >= 0.0);
    assert!(o.verdict.is_safe(), "{:?}", o.verdict);
    o.report.steps
}

#[test]
fn without_the_rows_the_person_walks_into_the_robot_and_the_verifier_says_so() {
    caught_without_the_rows(&person_scene());
}

/// `with` planned and run without its moving obstacles, then verified with them: unsafe.
fn caught_without_the_rows(with: &Problem<3>) {
    let mut without = with.clone();
    without.moving.clear();
    let o = execute(&without, &mut |_, _| {}).unwrap();
    assert!(o.report.reached_goal());
    let tr = &o.trajectory;
    assert_eq!(tr.stride(), 1, "every step recorded");
    let m = with.robot.inputs();
    let samples: Vec<Sample<3>> = (0..tr.len())
        .map(|k| Sample {
            t: tr.t[k],
            q: Config::new(tr.base[k], tr.joints_at(k).to_vec()),
            u: tr.u[(k + 1).min(tr.len() - 1) * m..((k + 1).min(tr.len() - 1) + 1) * m].to_vec(),
        })
        .collect();
    let v = verify_motion(with, &samples).unwrap();
    let mv = v.moving.as_ref().unwrap();
    assert!(mv.contacts > 0, "{mv:?}");
    assert!(!v.is_safe());
}

/// The person scene with a person crossing at `x`, setting off at `t0` at `speed` (north when
/// `north`, else south), 0.25 m wide.
fn crossing(x: f64, t0: f64, speed: f64, north: bool) -> Problem<3> {
    let mut p = person_scene();
    let (y0, y1) = if north { (0.4, 5.6) } else { (5.6, 0.4) };
    let ob = &mut p.moving[0];
    ob.shape = safe_mra::control::MovingShape::Capsule {
        a: nalgebra::Vector3::new(x, y0, -0.6),
        b: nalgebra::Vector3::new(x, y0, 1.1),
        radius: 0.25,
    };
    let t1 = t0 + (y1 - y0).abs() / speed;
    ob.motion = safe_mra::control::Motion::path(vec![
        (0.0, nalgebra::Vector3::zeros()),
        (t0, nalgebra::Vector3::zeros()),
        (t1, nalgebra::Vector3::new(0.0, y1 - y0, 0.0)),
    ])
    .unwrap();
    p
}

/// Twenty random crossings (place, time, direction, speeds up to the robot's 1.5 m/s): the
/// verifier's definition of safety in a moving world holds in every run.
#[test]
fn twenty_random_crossings_never_end_in_a_contact_the_robot_could_avoid() {
    let mut rng = safe_mra::testing::SplitMix::new(2024);
    let (mut reached, mut excused, mut worst) = (0, 0, f64::INFINITY);
    for k in 0..20 {
        let (x, t0) = (rng.range(5.0, 6.6), rng.range(3.0, 12.0));
        let (speed, north) = (rng.range(0.3, 1.5), rng.uniform() < 0.5);
        let p = crossing(x, t0, speed, north);
        let o = execute(&p, &mut |_, _| {}).unwrap();
        let m = o.verdict.moving.as_ref().unwrap();
        assert_eq!(
            m.contacts, 0,
            "crossing {k} (x {x:.2}, from {t0:.1} s at {speed:.2} m/s): {m:?}"
        );
        assert!(o.verdict.is_safe(), "crossing {k}: {:?}", o.verdict);
        reached += usize::from(o.report.reached_goal());
        excused += m.excused;
        worst = worst.min(m.min_clearance_continuous);
    }
    println!(
        "20 crossings: {reached} reached the goal, 0 contacts, {excused} excused, closest {worst:.3} m"
    );
    assert!(reached >= 18, "{reached} of 20 reached the goal");
}

/// A cart rolls into the doorway ahead and stays (`mobile_arm_cart_in_doorway.toml`): the
/// route ahead is regrown around it from where the robot waits, and the robot goes through
/// the other doorway, never touched; told to wait instead, it never gets there.
#[test]
fn a_cart_left_in_the_doorway_is_driven_around_after_the_route_is_regrown() {
    let p = example("mobile_arm_cart_in_doorway.toml");
    let o = execute(&p, &mut |_, _| {}).unwrap();
    let m = o.verdict.moving.as_ref().unwrap();
    println!(
        "{} steps, regrowths {:?} ms ({} found no route), moving clearance {:.4} m",
        o.report.steps, o.report.regrow_ms, o.report.regrow_failed, m.min_clearance_continuous
    );
    assert!(o.report.reached_goal(), "{}", o.report.message());
    assert!(!o.report.regrow_ms.is_empty());
    assert_eq!((m.contacts, m.excused), (0, 0));
    assert!(o.verdict.is_safe(), "{:?}", o.verdict);
    // the runs joined into one motion: every step once, in time order
    let tr = &o.trajectory;
    assert_eq!(tr.stride(), 1);
    assert_eq!(tr.len(), o.report.steps + 1);
    assert!(tr.step.windows(2).all(|w| w[1] == w[0] + 1));
    assert!(tr.t.windows(2).all(|w| w[1] > w[0]));
    // through the far doorway (y in [5.2, 6.8]): the near one is blocked
    let far = (0..tr.len()).any(|k| tr.base[k].x > 4.4 && tr.base[k].y > 5.2);
    assert!(far, "went through the far doorway");

    let mut waiting = p.clone();
    waiting.sim.regrow_after = 1e9;
    let w = execute(&waiting, &mut |_, _| {}).unwrap();
    assert!(!w.report.reached_goal());
    assert!(w.report.regrow_ms.is_empty());
    assert!(w.verdict.is_safe());
}
