//! Algorithm 1 end to end on the built-in scenarios: plan, simulate, verify independently.

use safe_mra::pipeline::execute;
use safe_mra::scenario::{Problem, Scenario, builtin, mra3d_with};

fn check<const D: usize>(p: &Problem<D>) {
    let o = execute(p, &mut |_, _| {}).unwrap();
    let (plan, rep, v) = (&o.plan, &o.report, &o.verdict);
    // every ellipsoid on the route lies in its polytope and the polytopes are obstacle-free
    for &r in &plan.route {
        let reg = &plan.regions[r];
        let (l, d) = &reg.shape;
        for (a, b) in reg.polytope.normals.iter().zip(&reg.polytope.offsets) {
            assert!((l.transpose() * a).norm() + a.dot(d) <= b + 1e-9);
        }
        assert!(reg.mvie_gap <= 1e-3);
    }
    assert_eq!(plan.waypoints.len(), plan.route.len());
    assert!(rep.reached_goal(), "{}: {}", p.name, rep.message());
    assert!(
        rep.min_barrier >= 0.0,
        "{}: min barrier {}",
        p.name,
        rep.min_barrier
    );
    assert_eq!(rep.qp_infeasible, 0);
    assert_eq!(
        v.colliding_steps, 0,
        "{}: min clearance {}",
        p.name, v.min_clearance
    );
    assert!(v.min_clearance > 0.0);
}

#[test]
fn maze2d_reaches_the_goal_safely() {
    let Some(Ok(Scenario::D2(p))) = builtin("maze2d") else {
        panic!("maze2d is 2D")
    };
    check(&p);
}

#[test]
fn mra3d_reaches_the_goal_safely_for_2_to_8_edge_points() {
    for n in 2..=8 {
        let Ok(Scenario::D3(p)) = mra3d_with(n) else {
            panic!("mra3d is 3D")
        };
        check(&p);
    }
}

#[test]
fn chain_robots_with_capsule_links_reach_the_goal_safely() {
    let Ok(Scenario::D3(p)) =
        safe_mra::scenario::parse(include_str!("../../scenarios/chain3d.toml"))
    else {
        panic!("chain3d is 3D")
    };
    assert!(p.radius > 0.0);
    check(&p);
    let Ok(Scenario::D2(p)) =
        safe_mra::scenario::parse(include_str!("../../scenarios/maze2d_chain.toml"))
    else {
        panic!("maze2d_chain is 2D")
    };
    check(&p);
}
