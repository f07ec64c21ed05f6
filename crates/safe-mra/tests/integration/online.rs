//! The filter in a measured-state loop ([`safe_mra::online`], the ROS 2 node's core) and the
//! verifier on a recorded motion ([`safe_mra::pipeline::verify_motion`]): on the built-in
//! mobile_arm, the scenario's own nominal along its route reaches the goal with every step
//! filtered online and the recorded motion verified; a nominal at the wall is stopped short of
//! it; a pose outside every safe set and a non-finite one are refused with zero; a motion
//! through the wall is caught by the verifier.

use safe_mra::control::FilterStatus;
use safe_mra::kinematics::{Config, Kinematics};
use safe_mra::online::{OnlineFilter, Refusal};
use safe_mra::pipeline::{Sample, plan_problem, verify_motion};
use safe_mra::scenario::{Problem, Scenario, builtin};

const DT: f64 = 0.01;

fn mobile_arm() -> Problem<3> {
    let Some(Ok(Scenario::D3(p))) = builtin("mobile_arm") else {
        panic!("mobile_arm is a 3D built-in")
    };
    *p
}

/// Steps `f` from `p`'s start for `steps` periods with `nominal(f, q, u)`, each command held
/// for `DT`: the recorded samples.
fn drive(
    p: &Problem<3>,
    f: &mut OnlineFilter<3>,
    steps: usize,
    mut nominal: impl FnMut(&OnlineFilter<3>, &Config<3>, &mut [f64]),
) -> Vec<Sample<3>> {
    let mut q = p.start.clone();
    let mut u = vec![0.0; p.robot.inputs()];
    let mut out = Vec::with_capacity(steps);
    for k in 0..steps {
        nominal(f, &q, &mut u);
        let rep = f.step(&q, &u);
        assert_eq!(rep.refusal, None, "step {k} refused: {rep:?}");
        let cmd = f.command().to_vec();
        out.push(Sample {
            t: k as f64 * DT,
            q: q.clone(),
            u: cmd.clone(),
        });
        p.robot.integrate(&mut q, &cmd, DT);
    }
    out
}

#[test]
fn the_route_is_followed_online_to_the_goal_and_the_motion_verifies() {
    let p = mobile_arm();
    let plan = plan_problem(&p).unwrap();
    let mut f = OnlineFilter::new(&p, &plan, DT).unwrap();
    let samples = drive(&p, &mut f, 3000, |f, q, u| f.route_nominal(q, u));
    assert_eq!(f.region(), f.sets().len() - 1, "the last set reached");
    let mut goal_points = vec![nalgebra::Vector3::zeros(); p.robot.edge_points()];
    let mut points = goal_points.clone();
    p.robot.positions(&p.goal, &mut goal_points);
    p.robot.positions(&samples.last().unwrap().q, &mut points);
    let off = points
        .iter()
        .zip(&goal_points)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    assert!(off < 0.05, "{off} m from the goal");
    let v = verify_motion(&p, &samples).unwrap();
    assert!(v.is_safe(), "{v:?}");
}

#[test]
fn a_nominal_at_the_wall_is_stopped_short_of_it() {
    let p = mobile_arm();
    let plan = plan_problem(&p).unwrap();
    let mut f = OnlineFilter::new(&p, &plan, DT).unwrap();
    // the base driven at (0.6, -0.35) m/s: into the partition wall (x = 4.4) below the doorway
    let samples = drive(&p, &mut f, 2000, |_, _, u| {
        u.iter_mut().for_each(|v| *v = 0.0);
        u[0] = 0.6;
        u[1] = -0.35;
    });
    let last = &samples.last().unwrap().q;
    assert!(last.base[0] > p.start.base[0] + 1.0, "the base moved");
    assert!(
        last.base[0] < 4.4,
        "the base went into the wall: {:?}",
        last.base
    );
    let v = verify_motion(&p, &samples).unwrap();
    assert!(v.is_safe(), "{v:?}");
    // the same motion unfiltered goes through the wall, and the verifier says so
    let mut q = p.start.clone();
    let mut raw = Vec::new();
    let mut u = vec![0.0; p.robot.inputs()];
    (u[0], u[1]) = (0.6, -0.35);
    for k in 0..2000 {
        raw.push(Sample {
            t: k as f64 * DT,
            q: q.clone(),
            u: u.clone(),
        });
        p.robot.integrate(&mut q, &u, DT);
    }
    let v = verify_motion(&p, &raw).unwrap();
    assert!(!v.is_safe() && v.colliding_steps > 0, "{v:?}");
}

#[test]
fn poses_outside_every_set_or_not_finite_are_refused_with_zero() {
    let p = mobile_arm();
    let plan = plan_problem(&p).unwrap();
    let mut f = OnlineFilter::new(&p, &plan, DT).unwrap();
    let nominal = vec![0.3; p.robot.inputs()];
    let rep = f.step(&p.start, &nominal);
    assert_eq!(rep.refusal, None);
    assert!(f.command().iter().any(|v| *v != 0.0));
    // inside the partition wall: in no safe set
    let mut q = p.start.clone();
    (q.base[0], q.base[1]) = (4.5, 1.0);
    let rep = f.step(&q, &nominal);
    assert_eq!(rep.refusal, Some(Refusal::OutsideEverySet));
    assert!(f.command().iter().all(|v| *v == 0.0));
    let mut q = p.start.clone();
    q.joints[1] = f64::NAN;
    assert_eq!(f.step(&q, &nominal).refusal, Some(Refusal::BadState));
    assert!(f.command().iter().all(|v| *v == 0.0));
    let rep = f.step(&p.start, &[0.0; 2]);
    assert_eq!(
        rep.refusal,
        Some(Refusal::BadState),
        "a nominal of the wrong length"
    );
    let mut bad = nominal.clone();
    bad[0] = f64::INFINITY;
    let rep = f.step(&p.start, &bad);
    assert_eq!(rep.refusal, Some(Refusal::Rejected));
    assert_eq!(rep.status, FilterStatus::Optimal);
    assert!(OnlineFilter::new(&p, &plan, 0.0).is_err());
}

#[test]
fn a_recorded_motion_with_times_out_of_order_is_an_error() {
    let p = mobile_arm();
    let s = |t: f64| Sample {
        t,
        q: p.start.clone(),
        u: vec![0.0; p.robot.inputs()],
    };
    let e = verify_motion(&p, &[s(0.0), s(0.0)]).unwrap_err();
    assert!(e.to_string().contains("sample 1"), "{e}");
    let mut short = s(1.0);
    short.u.pop();
    assert!(verify_motion(&p, &[s(0.0), short]).is_err());
}
