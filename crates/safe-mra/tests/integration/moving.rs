//! A world that moves (issue 24): a person (a capsule walking at 1.2 m/s) crosses the
//! mobile_arm's way beyond the doorway (`examples/moving/mobile_arm_person.toml`). With the
//! moving-obstacle rows the robot waits and reaches the goal, never touched; the same motion
//! planned without them is caught by the verifier.

use safe_mra::kinematics::{Config, Kinematics};
use safe_mra::pipeline::{Sample, execute, verify_motion};
use safe_mra::scenario::{Problem, Scenario, parse_file};
use std::path::PathBuf;

fn person_scene() -> Problem<3> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/moving/mobile_arm_person.toml");
    let Scenario::D3(p) = parse_file(&path).unwrap() else {
        panic!("3D expected")
    };
    *p
}

#[test]
fn the_person_never_touches_the_robot_and_the_goal_is_reached() {
    let p = person_scene();
    assert_eq!(p.moving.len(), 1);
    let o = execute(&p, &mut |_, _| {}).unwrap();
    let m = o.verdict.moving.as_ref().expect("the moving check ran");
    println!(
        "{} steps, moving clearance {:.4} m, contacts {}, excused {}",
        o.report.steps, m.min_clearance_continuous, m.contacts, m.excused
    );
    assert!(o.report.reached_goal(), "{}", o.report.message());
    assert_eq!((m.contacts, m.excused), (0, 0));
    assert!(m.min_clearance_continuous >= 0.0);
    assert!(o.verdict.is_safe(), "{:?}", o.verdict);
}

#[test]
fn without_the_rows_the_person_walks_into_the_robot_and_the_verifier_says_so() {
    let with = person_scene();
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
    let v = verify_motion(&with, &samples).unwrap();
    let mv = v.moving.as_ref().unwrap();
    assert!(mv.contacts > 0, "{mv:?}");
    assert!(!v.is_safe());
}
