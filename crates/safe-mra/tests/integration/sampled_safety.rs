//! Property tests of safety between samples: random ellipsoids, configurations inside them,
//! nominal inputs and sample times up to 0.2 s. After the CBF-QP and the step guard, no edge
//! point leaves the ellipsoid at the samples or at 32 sub-steps of every held step, and link
//! lengths are preserved.

use proptest::prelude::*;
use safe_mra::control::{FilterParams, SafetyFilter, StepGuard};
use safe_mra::geometry::Vector;
use safe_mra::kinematics::{Config, Kinematics, Mra, Robot, Rod};
use safe_mra::testing::{SplitMix, ellipsoid_around};

fn run_case<const D: usize>(
    robot: &Robot<D>,
    mut q: Config<D>,
    seed: u64,
    dt: f64,
    gain: f64,
    steps: usize,
) -> Result<(), TestCaseError> {
    let n = robot.edge_points();
    let m = robot.inputs();
    let mut rng = SplitMix::new(seed);
    let mut pts = vec![Vector::<D>::zeros(); n];
    robot.positions(&q, &mut pts);
    let links: Vec<f64> = pts.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
    let ell = ellipsoid_around(&mut rng, &pts);
    let mut filter = SafetyFilter::new(robot);
    let mut guard = StepGuard::new(robot);
    let params = FilterParams {
        alpha: rng.range(0.2, 5.0),
        ..Default::default()
    };
    let mut u = vec![0.0; m];
    let mut sub = q.clone();
    for _ in 0..steps {
        let nominal: Vec<f64> = (0..m).map(|_| gain * rng.normal()).collect();
        let out = filter.filter(robot, &q, &ell, &nominal, &params).unwrap();
        u.copy_from_slice(out.u);
        guard.certify(robot, &q, &filter.kinematics().points, &mut u, &ell, dt);
        for k in 1..=32 {
            sub.copy_from(&q);
            robot.integrate(&mut sub, &u, dt * k as f64 / 32.0);
            robot.positions(&sub, &mut pts);
            for (i, p) in pts.iter().enumerate() {
                prop_assert!(
                    ell.barrier(p) >= 0.0,
                    "edge point {i} left the ellipsoid: H = {}",
                    ell.barrier(p)
                );
            }
        }
        q.copy_from(guard.next());
        robot.positions(&q, &mut pts);
        for l in 0..n - 1 {
            prop_assert!(((pts[l + 1] - pts[l]).norm() - links[l]).abs() < 1e-9);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn mra_never_leaves_its_ellipsoid(
        seed in any::<u64>(),
        n_ep in 2usize..8,
        dt in 0.001f64..0.2,
        gain in 0.1f64..20.0,
        angles in proptest::collection::vec(-3.2f64..3.2, 7),
    ) {
        let mut rng = SplitMix::new(seed ^ 0x5eed);
        let links: Vec<f64> = (0..n_ep - 1).map(|_| rng.range(0.1, 1.2)).collect();
        let robot = Robot::<3>::mra(Mra::new(links).unwrap());
        let q = Config::new(Vector::<3>::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), 0.2), angles[..n_ep - 1].to_vec());
        run_case::<3>(&robot, q, seed, dt, gain, 12)?;
    }

    #[test]
    fn rod_never_leaves_its_ellipse(
        seed in any::<u64>(),
        dt in 0.001f64..0.2,
        gain in 0.1f64..20.0,
        l in 0.1f64..3.0,
        theta in -7.0f64..7.0,
    ) {
        let robot = Robot::<2>::rod(Rod::new(l).unwrap());
        let q = Config::new(Vector::<2>::new(1.0, -1.0), vec![theta]);
        run_case::<2>(&robot, q, seed, dt, gain, 12)?;
    }
}
