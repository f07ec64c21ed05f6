//! Input limits (a box on u): the scenario still reaches the goal safely and every applied input
//! respects the box.

use safe_mra::route::plan;
use safe_mra::scenario::{Scenario, ScenarioFile, builtin, from_file};
use safe_mra::sim::simulate_plan;
use safe_mra::verify::verify;

#[test]
fn limited_inputs_are_respected() {
    let text = safe_mra::scenario::BUILTINS[1].2;
    let mut file: ScenarioFile = toml::from_str(text).unwrap();
    file.controller.max_base_speed = Some(0.4);
    file.controller.max_joint_rate = Some(0.5);
    file.controller.max_steps_per_region = 20000;
    let Ok(Scenario::D3(p)) = from_file(file) else {
        panic!("mra3d is 3D")
    };
    let plan = plan(&p.scene, &p.robot, &p.start, &p.goal, None, &p.route).unwrap();
    let (traj, rep) = simulate_plan(&p.robot, &plan, &p.start, &p.sim, &mut ()).unwrap();
    assert!(rep.reached_goal(), "{}", rep.message());
    assert!(rep.min_barrier >= 0.0);
    let m = traj.m;
    for s in 0..traj.len() {
        for j in 0..m {
            let lim = if j < 2 { 0.4 } else { 0.5 };
            assert!(
                traj.u[s * m + j].abs() <= lim + 1e-9,
                "step {s} input {j}: {}",
                traj.u[s * m + j]
            );
        }
    }
    let v = verify(
        &p.verify_obstacles,
        p.radius,
        (0..traj.len()).map(|s| traj.points_at(s)),
    );
    assert_eq!(v.colliding_steps, 0);
    // the unlimited run is faster: the limits really bind
    let Some(Ok(Scenario::D3(free))) = builtin("mra3d") else {
        panic!()
    };
    let (_, rep_free) = simulate_plan(&free.robot, &plan, &free.start, &free.sim, &mut ()).unwrap();
    assert!(rep.steps > rep_free.steps);
}
