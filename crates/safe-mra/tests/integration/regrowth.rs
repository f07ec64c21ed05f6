//! Regrowing a route around a box that appears ahead (issue 24,
//! `pipeline::regrowth::regrow_plan`): on maze2d, boxes placed on the way ahead at several
//! points of the run; each regrown route keeps every one of its regions clear of the box (by
//! Wolfe's hull distance, not the repair's own check) and, run from there, reaches the goal
//! with the verifier finding no collision with the box or anything else.

use safe_mra::kinematics::Config;
use safe_mra::pipeline::regrowth::{Regrown, regrow_plan};
use safe_mra::pipeline::{execute, simulate_and_verify};
use safe_mra::scenario::{Scenario, builtin};

#[test]
fn a_route_regrown_around_a_box_ahead_keeps_clear_of_it_and_reaches_the_goal() {
    let Some(Ok(Scenario::D2(p))) = builtin("maze2d") else {
        panic!("maze2d")
    };
    let o = execute(&p, &mut |_, _| {}).unwrap();
    let tr = &o.trajectory;
    let ahead = 150; // 1.5 s
    let (mut repaired, mut tried) = (0, 0);
    for k in 1..=6 {
        let s = k * (tr.len() - ahead) / 7;
        let q = Config::new(tr.base[s], tr.joints_at(s).to_vec());
        let c = tr.points_at(s + ahead)[1];
        let (lo, hi) = (c.add_scalar(-0.1), c.add_scalar(0.1));
        // not at the robot already
        if tr.points_at(s).iter().any(|x| (x - c).norm() < 0.6) {
            continue;
        }
        let Ok((p2, plan2, how)) = regrow_plan(&p, &o.plan, &[(lo, hi)], &q) else {
            continue; // the box closed the only way: nothing to regrow
        };
        tried += 1;
        repaired += usize::from(matches!(how, Regrown::Repaired { .. }));
        assert_eq!(p2.verify_obstacles.len(), p.verify_obstacles.len() + 1);
        let corners: Vec<_> = (0..4)
            .map(|m| {
                nalgebra::Vector2::new(
                    if m & 1 == 1 { hi.x } else { lo.x },
                    if m & 2 == 2 { hi.y } else { lo.y },
                )
            })
            .collect();
        for &i in &plan2.route {
            let d = safe_mra::verify::hull_pair_distance(
                &plan2.regions[i].polytope.vertices(),
                &corners,
            );
            assert!(
                d >= p.route.iris.margin - 1e-6,
                "box {k}: region {i} is {d} m from it"
            );
        }
        let (_, report, verdict) = simulate_and_verify(&p2, &plan2, &mut |_, _| {}).unwrap();
        assert!(report.reached_goal(), "box {k}: {}", report.message());
        assert_eq!(verdict.colliding_steps, 0, "box {k}");
    }
    println!("{tried} boxes ahead regrown around, {repaired} repaired");
    assert!(
        tried >= 3 && repaired >= 1,
        "{tried} tried, {repaired} repaired"
    );
}
