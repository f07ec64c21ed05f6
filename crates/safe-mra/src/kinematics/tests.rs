//! Analytic Jacobians against central finite differences, and link lengths, for every model.

use super::*;
use nalgebra::{Vector2, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn check_model<const D: usize>(robot: &impl Kinematics<D>, q: &Config<D>, tol: f64) {
    let n = robot.edge_points();
    let m = robot.inputs();
    let mut st = KinState::for_robot(robot);
    robot.forward(q, &mut st);
    // positions() agrees with forward()
    let mut pts = vec![Vector::<D>::zeros(); n];
    robot.positions(q, &mut pts);
    for i in 0..n {
        assert!((pts[i] - st.points[i]).norm() < 1e-12);
    }
    // link lengths preserved
    let links = robot.link_lengths();
    for i in 0..n - 1 {
        let d = (st.points[i + 1] - st.points[i]).norm();
        assert!(
            (d - links[i]).abs() < 1e-9 * links[i].max(1.0),
            "link {i}: {d} vs {}",
            links[i]
        );
    }
    // Jacobian by central differences along each input direction
    let h = 1e-6;
    let mut u = vec![0.0; m];
    let (mut qp, mut qm) = (q.clone(), q.clone());
    let (mut pp, mut pm) = (vec![Vector::<D>::zeros(); n], vec![Vector::<D>::zeros(); n]);
    for j in 0..m {
        u.fill(0.0);
        u[j] = 1.0;
        qp.copy_from(q);
        qm.copy_from(q);
        qp.integrate(robot.base_axes(), &u, h);
        qm.integrate(robot.base_axes(), &u, -h);
        robot.positions(&qp, &mut pp);
        robot.positions(&qm, &mut pm);
        for i in 0..n {
            let fd = (pp[i] - pm[i]) / (2.0 * h);
            for r in 0..D {
                let an = st.jac(i, r, j);
                assert!(
                    (an - fd[r]).abs() < tol * (1.0 + fd[r].abs()),
                    "point {i} axis {r} input {j}: analytic {an} vs fd {}",
                    fd[r]
                );
            }
        }
    }
}

#[test]
fn rod_jacobian_matches_finite_differences() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..200 {
        let rod = Rod::new(rng.gen_range(0.1..3.0)).unwrap();
        let q = Config::new(
            Vector2::new(rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0)),
            vec![rng.gen_range(-7.0..7.0)],
        );
        check_model(&rod, &q, 1e-6);
    }
}

#[test]
fn mra_jacobian_matches_finite_differences_up_to_100_edge_points() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for n_ep in [2usize, 3, 4, 5, 6, 8, 13, 30, 100] {
        for _ in 0..20 {
            let links: Vec<f64> = (0..n_ep - 1).map(|_| rng.gen_range(0.05..1.5)).collect();
            let arm = Mra::new(links).unwrap();
            let q = Config::new(
                Vector3::new(
                    rng.gen_range(-3.0..3.0),
                    rng.gen_range(-3.0..3.0),
                    rng.gen_range(0.0..1.0),
                ),
                (0..n_ep - 1).map(|_| rng.gen_range(-3.2..3.2)).collect(),
            );
            check_model(&arm, &q, 1e-5);
        }
    }
}

#[test]
fn chain_jacobian_matches_finite_differences_up_to_100_edge_points() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for n_ep in [2usize, 3, 5, 7, 20, 100] {
        for _ in 0..20 {
            let joints: Vec<Joint> = (0..n_ep - 1)
                .map(|_| Joint {
                    axis: Vector3::new(
                        rng.gen_range(-1.0..1.0),
                        rng.gen_range(-1.0..1.0),
                        rng.gen_range(-1.0..1.0),
                    ),
                    link: Vector3::new(
                        rng.gen_range(-1.0..1.0),
                        rng.gen_range(-1.0..1.0),
                        rng.gen_range(-1.0..1.0),
                    ),
                })
                .collect();
            let axes: Vec<usize> = match rng.gen_range(0..3) {
                0 => vec![0, 1],
                1 => vec![0, 1, 2],
                _ => vec![2],
            };
            let chain = Chain::new(axes, joints).unwrap();
            let q = Config::new(
                Vector3::new(
                    rng.gen_range(-3.0..3.0),
                    rng.gen_range(-3.0..3.0),
                    rng.gen_range(-3.0..3.0),
                ),
                (0..n_ep - 1).map(|_| rng.gen_range(-3.2..3.2)).collect(),
            );
            check_model(&chain, &q, 1e-5);
        }
    }
}

#[test]
fn planar_chain_in_2d() {
    let chain = Chain::new(
        vec![0, 1],
        vec![
            Joint {
                axis: Vector3::z(),
                link: Vector3::new(1.0, 0.0, 0.0),
            },
            Joint {
                axis: Vector3::z(),
                link: Vector3::new(0.5, 0.0, 0.0),
            },
        ],
    )
    .unwrap();
    let robot = Robot::Chain(chain);
    robot.check_dimension(2).unwrap();
    let q = Config::new(Vector2::new(1.0, 2.0), vec![0.3, -0.7]);
    check_model::<2>(&robot, &q, 1e-6);
}

#[test]
fn dimension_checks() {
    assert!(
        Robot::Rod(Rod::new(1.0).unwrap())
            .check_dimension(3)
            .is_err()
    );
    assert!(
        Robot::Mra(Mra::new(vec![1.0]).unwrap())
            .check_dimension(2)
            .is_err()
    );
    assert!(Mra::new(vec![1.0, -1.0]).is_err());
    assert!(Mra::new(vec![]).is_err());
    assert!(Rod::new(f64::NAN).is_err());
}

#[test]
fn wrap_angle_range() {
    use std::f64::consts::PI;
    for a in [-10.0, -PI, -1.0, 0.0, 1.0, PI, 3.5, 100.0] {
        let w = wrap_angle(a);
        assert!(w > -PI - 1e-12 && w <= PI + 1e-12);
        assert!(
            ((a - w) / (2.0 * PI)).fract().abs() < 1e-9
                || ((a - w) / (2.0 * PI)).fract().abs() > 1.0 - 1e-9
        );
    }
}
