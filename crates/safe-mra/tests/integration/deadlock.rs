//! A deadlock: the rod must turn half way round inside a long thin ellipse. The nominal
//! controller turns it about its base, which would swing the tip out; the filter blocks that,
//! the arm stalls, and the recovery (a detour pose inside the ellipse, solved like eq. 8) gets it
//! to the goal. Each stall and recovery is counted.

use nalgebra::{Matrix2, Vector2};
use safe_mra::geometry::Ellipsoid;
use safe_mra::kinematics::{Config, Robot, Rod};
use safe_mra::sim::{SimSettings, simulate};

#[test]
fn a_stalled_rod_recovers_and_reaches_the_goal() {
    let robot = Robot::<2>::rod(Rod::new(1.0).unwrap());
    // x^2/9 + y^2/0.3025 <= 1 (semi-minor axis 0.55: the 1 m rod can only turn about its middle)
    let ell = Ellipsoid::new(
        Vector2::zeros(),
        Matrix2::new(1.0 / 9.0, 0.0, 0.0, 1.0 / 0.3025),
    )
    .unwrap();
    let start = Config::new(Vector2::new(-0.5, 0.0), vec![std::f64::consts::FRAC_PI_2]); // pointing +x
    let goal = Config::new(Vector2::new(0.5, 0.0), vec![-std::f64::consts::FRAC_PI_2]); // pointing -x
    let settings = SimSettings {
        max_steps_per_region: 20000,
        ..Default::default()
    };
    let (traj, rep) = simulate(
        &robot,
        std::slice::from_ref(&ell),
        &[goal],
        &start,
        &settings,
        &mut (),
    )
    .unwrap();
    assert!(rep.stalls >= 1, "no stall: {rep:?}");
    assert!(rep.recoveries >= 1, "no recovery: {rep:?}");
    assert!(rep.reached_goal(), "{}", rep.message());
    assert!(traj.barrier.iter().all(|h| *h >= 0.0));
}
