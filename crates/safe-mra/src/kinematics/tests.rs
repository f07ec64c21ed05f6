//! Every model against independent methods: analytic Jacobians against central finite
//! differences, the fast view (velocity recursion, single rows) against the dense Jacobians, the
//! step guard's acceleration bound against the true motion, rigid links.

use super::*;
use nalgebra::{Matrix3, Rotation3, Vector2, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Checks positions, dense Jacobians (by central differences), the fast view against the dense
/// one and the acceleration bound against second differences of the held-step motion.
fn check_model<const D: usize>(
    robot: &impl Kinematics<D>,
    q: &Config<D>,
    tol: f64,
    rng: &mut ChaCha8Rng,
) {
    let n = robot.edge_points();
    let m = robot.inputs();
    let mut st = KinState::for_robot(robot);
    robot.forward(q, &mut st);
    let mut pts = vec![Vector::<D>::zeros(); n];
    robot.positions(q, &mut pts);
    for i in 0..n {
        assert!(
            (pts[i] - st.points[i]).norm() < 1e-12,
            "positions vs forward"
        );
    }
    // dense Jacobian by central differences along each input direction
    let h = 1e-6;
    let mut u = vec![0.0; m];
    let (mut qp, mut qm) = (q.clone(), q.clone());
    let (mut pp, mut pm) = (vec![Vector::<D>::zeros(); n], vec![Vector::<D>::zeros(); n]);
    for j in 0..m {
        u.fill(0.0);
        u[j] = 1.0;
        qp.copy_from(q);
        qm.copy_from(q);
        robot.integrate(&mut qp, &u, h);
        robot.integrate(&mut qm, &u, -h);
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
    // the fast view: prepare + velocities + rows equal the dense J u and g^T J
    let mut fast = KinState::for_robot(robot);
    robot.prepare(q, &mut fast);
    for i in 0..n {
        assert!(
            (fast.points[i] - st.points[i]).norm() < 1e-12,
            "prepare points"
        );
    }
    let u: Vec<f64> = (0..m).map(|_| rng.gen_range(-2.0..2.0)).collect();
    let mut vel = vec![Vector::<D>::zeros(); n];
    robot.velocities(&fast, &u, &mut vel);
    let mut row = vec![0.0; m];
    for i in 0..n {
        for r in 0..D {
            let dense: f64 = (0..m).map(|j| st.jac(i, r, j) * u[j]).sum();
            assert!(
                (vel[i][r] - dense).abs() < 1e-10 * (1.0 + dense.abs()),
                "velocity {i}.{r}"
            );
        }
        let g = Vector::<D>::from_fn(|_, _| rng.gen_range(-1.0..1.0));
        row.fill(f64::NAN);
        robot.gradient_row(&fast, i, &g, &mut row);
        for j in 0..m {
            let dense: f64 = (0..D).map(|r| g[r] * st.jac(i, r, j)).sum();
            assert!(
                (row[j] - dense).abs() < 1e-10 * (1.0 + dense.abs()),
                "row {i} col {j}: {} vs {dense}",
                row[j]
            );
        }
    }
    // acceleration bound: second differences along the held step never exceed it
    let dt = rng.gen_range(0.01..0.5);
    let mut bound = vec![0.0; n];
    robot.acceleration_bounds(q, &u, dt, &mut bound);
    let k = 64;
    let hh = dt / k as f64;
    let mut path = vec![vec![Vector::<D>::zeros(); n]; k + 1];
    for (s, p) in path.iter_mut().enumerate() {
        let mut qs = q.clone();
        robot.integrate(&mut qs, &u, hh * s as f64);
        robot.positions(&qs, p);
    }
    for s in 1..k {
        for i in 0..n {
            let acc = (path[s + 1][i] - path[s][i] * 2.0 + path[s - 1][i]).norm() / (hh * hh);
            assert!(
                acc <= bound[i] * (1.0 + 1e-3) + 1e-6,
                "point {i}: |x''| = {acc} > bound {}",
                bound[i]
            );
        }
    }
}

fn rand_vec3(rng: &mut ChaCha8Rng, s: f64) -> Vector3<f64> {
    Vector3::new(
        rng.gen_range(-s..s),
        rng.gen_range(-s..s),
        rng.gen_range(-s..s),
    )
}

#[test]
fn rod_matches_independent_methods() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..200 {
        let rod = Rod::new(rng.gen_range(0.1..3.0)).unwrap();
        let q = Config::new(
            Vector2::new(rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0)),
            vec![rng.gen_range(-7.0..7.0)],
        );
        check_model(&rod, &q, 1e-6, &mut rng);
    }
}

#[test]
fn mra_matches_independent_methods_up_to_100_edge_points() {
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
            check_model(&arm, &q, 1e-5, &mut rng);
        }
    }
}

fn random_chain(rng: &mut ChaCha8Rng, n_ep: usize) -> Serial {
    let joints: Vec<Joint> = (0..n_ep - 1)
        .map(|_| Joint {
            axis: rand_vec3(rng, 1.0),
            link: rand_vec3(rng, 1.0),
        })
        .collect();
    let axes: Vec<usize> = match rng.gen_range(0..3) {
        0 => vec![0, 1],
        1 => vec![0, 1, 2],
        _ => vec![2],
    };
    Serial::chain(axes, joints).unwrap()
}

#[test]
fn chain_matches_independent_methods_up_to_100_edge_points() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for n_ep in [2usize, 3, 5, 7, 20, 100] {
        for _ in 0..20 {
            let chain = random_chain(&mut rng, n_ep);
            let q = Config::new(
                rand_vec3(&mut rng, 3.0),
                (0..n_ep - 1).map(|_| rng.gen_range(-3.2..3.2)).collect(),
            );
            check_model(&chain, &q, 1e-5, &mut rng);
            // rigid links
            let mut p0 = vec![Vector3::zeros(); n_ep];
            let mut p1 = vec![Vector3::zeros(); n_ep];
            Kinematics::<3>::positions(&chain, &q, &mut p0);
            let q1 = Config::new(q.base, q.joints.iter().map(|a| a + 0.7).collect());
            Kinematics::<3>::positions(&chain, &q1, &mut p1);
            for i in 0..n_ep - 1 {
                let (a, b) = ((p0[i + 1] - p0[i]).norm(), (p1[i + 1] - p1[i]).norm());
                assert!((a - b).abs() < 1e-9 * a.max(1.0));
            }
        }
    }
}

/// A URDF-like chain: fixed joint rotations, revolute and prismatic joints, points on any frame.
fn random_serial(rng: &mut ChaCha8Rng, n: usize) -> Serial {
    let joints: Vec<SerialJoint> = (0..n)
        .map(|k| {
            let prismatic = rng.gen_bool(0.3);
            let rot = Rotation3::from_scaled_axis(rand_vec3(rng, 2.0));
            SerialJoint {
                name: format!("j{k}"),
                origin: rand_vec3(rng, 0.6),
                rotation: *rot.matrix(),
                axis: rand_vec3(rng, 1.0),
                kind: if prismatic {
                    JointKind::Prismatic
                } else {
                    JointKind::Revolute
                },
                limits: if prismatic || rng.gen_bool(0.5) {
                    Some([-1.0, 1.0])
                } else {
                    None
                },
            }
        })
        .collect();
    let mut points = vec![SerialPoint {
        frame: 0,
        offset: Vector3::zeros(),
    }];
    let mut f = 0;
    while points.len() < n + 2 {
        f = (f + rng.gen_range(0..2)).min(n);
        points.push(SerialPoint {
            frame: f,
            offset: rand_vec3(rng, 0.4),
        });
    }
    points.push(SerialPoint {
        frame: n,
        offset: rand_vec3(rng, 0.4),
    });
    Serial::new("urdf", vec![0, 1], joints, points).unwrap()
}

/// A random chain on a two-wheeled base: `base_yaw` in front, then `n` random joints.
fn random_unicycle(rng: &mut ChaCha8Rng, n: usize) -> Serial {
    let arm = random_serial(rng, n);
    let mut joints = vec![SerialJoint::base_yaw()];
    joints.extend(arm.joints().iter().cloned());
    let points: Vec<SerialPoint> = arm
        .points()
        .iter()
        .map(|p| SerialPoint {
            frame: if p.frame == 0 {
                rng.gen_range(0..2)
            } else {
                p.frame + 1
            },
            offset: p.offset,
        })
        .collect();
    let mut points = points;
    points.sort_by_key(|p| p.frame);
    Serial::new("urdf", vec![0, 1], joints, points)
        .unwrap()
        .with_unicycle()
        .unwrap()
}

/// The unicycle's Jacobians (against central differences of its exact arcs), fast view and
/// acceleration bound (against the arcs' second differences, which the `|v omega|` term
/// covers).
#[test]
fn unicycle_chains_match_independent_methods() {
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    for n in [0usize, 1, 3, 7] {
        for _ in 0..30 {
            let s = random_unicycle(&mut rng, n);
            assert_eq!(Kinematics::<3>::inputs(&s), n + 2);
            let q = Config::new(
                rand_vec3(&mut rng, 2.0),
                (0..=n).map(|_| rng.gen_range(-3.0..3.0)).collect(),
            );
            check_model(&s, &q, 1e-5, &mut rng);
        }
    }
}

/// The chord against a fine RK4 integration of `x' = v cos yaw, y' = v sin yaw, yaw' =
/// omega`, and its direction: the mean heading, to rounding.
#[test]
fn unicycle_chord_is_the_arc_and_lies_along_the_mean_heading() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..200 {
        let (yaw, v, dt) = (
            rng.gen_range(-4.0..4.0),
            rng.gen_range(-2.0..2.0),
            rng.gen_range(0.001..0.5),
        );
        let omega = if rng.gen_bool(0.2) {
            rng.gen_range(-1e-7..1e-7)
        } else {
            rng.gen_range(-3.0..3.0)
        };
        let [dx, dy] = unicycle_chord(yaw, v, omega, dt);
        let f = |s: &[f64; 3]| [v * s[2].cos(), v * s[2].sin(), omega];
        let mut st = [0.0, 0.0, yaw];
        let k = 2000;
        let h = dt / k as f64;
        for _ in 0..k {
            let a = f(&st);
            let b = f(&std::array::from_fn(|i| st[i] + 0.5 * h * a[i]));
            let c = f(&std::array::from_fn(|i| st[i] + 0.5 * h * b[i]));
            let d = f(&std::array::from_fn(|i| st[i] + h * c[i]));
            st = std::array::from_fn(|i| st[i] + h / 6.0 * (a[i] + 2.0 * b[i] + 2.0 * c[i] + d[i]));
        }
        assert!(
            (dx - st[0]).abs() < 1e-10 && (dy - st[1]).abs() < 1e-10,
            "{dx} {dy} vs {st:?}"
        );
        let mean = yaw + 0.5 * omega * dt;
        let sideways = -dx * mean.sin() + dy * mean.cos();
        assert!(sideways.abs() < 1e-12, "sideways {sideways}");
    }
}

/// A unicycle needs its heading as joint 0 on a base in x and y.
#[test]
fn unicycle_needs_a_yaw_joint_first() {
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    assert!(random_serial(&mut rng, 3).with_unicycle().is_err());
    let s = random_unicycle(&mut rng, 2);
    let twin = s.holonomic_twin();
    assert_eq!(Kinematics::<3>::base_drive(&twin), BaseDrive::Axes);
    assert_eq!(
        Kinematics::<3>::inputs(&twin),
        Kinematics::<3>::inputs(&s) + 1
    );
}

#[test]
fn general_serial_chains_match_independent_methods() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for n in [1usize, 2, 4, 7, 11, 30] {
        for _ in 0..30 {
            let s = random_serial(&mut rng, n);
            let q = Config::new(
                rand_vec3(&mut rng, 2.0),
                (0..n).map(|_| rng.gen_range(-1.0..1.0)).collect(),
            );
            check_model(&s, &q, 1e-5, &mut rng);
        }
    }
}

#[test]
fn planar_chain_in_2d() {
    let chain = Serial::chain(
        vec![0, 1],
        vec![
            Joint {
                axis: Vector3::z(),
                link: Vector3::new(1.0, 0.0, 0.0),
            },
            Joint {
                axis: Vector3::z(),
                link: Vector3::new(0.5, 0.3, 0.0),
            },
        ],
    )
    .unwrap();
    let robot = Robot::<2>::serial(chain).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..50 {
        let q = Config::new(
            Vector2::new(rng.gen_range(-2.0..2.0), 2.0),
            vec![rng.gen_range(-4.0..4.0), rng.gen_range(-4.0..4.0)],
        );
        check_model::<2>(&robot, &q, 1e-6, &mut rng);
    }
}

#[test]
fn robots_match_their_models() {
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let r2 = Robot::<2>::rod(Rod::new(0.8).unwrap());
    check_model(
        &r2,
        &Config::new(Vector2::new(0.1, 0.2), vec![0.4]),
        1e-6,
        &mut rng,
    );
    let r3 = Robot::<3>::mra(Mra::new(vec![1.0, 0.5, 0.4]).unwrap());
    check_model(
        &r3,
        &Config::new(Vector3::new(0.1, 0.2, 0.2), vec![0.4, 0.3, -0.2]),
        1e-6,
        &mut rng,
    );
    let s = Robot::<3>::serial(random_serial(&mut rng, 5)).unwrap();
    check_model(
        &s,
        &Config::new(Vector3::zeros(), vec![0.1; 5]),
        1e-5,
        &mut rng,
    );
}

#[test]
fn wrong_dimensions_are_errors() {
    // a chain with a joint axis off z does not fit a plane
    let tilted = Serial::chain(
        vec![0, 1],
        vec![Joint {
            axis: Vector3::y(),
            link: Vector3::new(1.0, 0.0, 0.0),
        }],
    )
    .unwrap();
    assert!(Robot::<2>::serial(tilted.clone()).is_err());
    assert!(Robot::<3>::serial(tilted).is_ok());
    // a base axis the workspace does not have
    let up = Serial::chain(
        vec![2],
        vec![Joint {
            axis: Vector3::z(),
            link: Vector3::x(),
        }],
    )
    .unwrap();
    assert!(Robot::<2>::serial(up).is_err());
    assert!(Mra::new(vec![1.0, -1.0]).is_err());
    assert!(Mra::new(vec![]).is_err());
    assert!(Rod::new(f64::NAN).is_err());
    // prismatic joints need limits; a rotation must be a rotation
    let mut j = SerialJoint {
        name: "p".into(),
        origin: Vector3::zeros(),
        rotation: Matrix3::identity(),
        axis: Vector3::x(),
        kind: JointKind::Prismatic,
        limits: None,
    };
    let pts = vec![
        SerialPoint {
            frame: 0,
            offset: Vector3::zeros(),
        },
        SerialPoint {
            frame: 1,
            offset: Vector3::x(),
        },
    ];
    assert!(Serial::new("urdf", vec![0, 1], vec![j.clone()], pts.clone()).is_err());
    j.limits = Some([0.0, 1.0]);
    j.rotation = Matrix3::identity() * 2.0;
    assert!(Serial::new("urdf", vec![0, 1], vec![j.clone()], pts.clone()).is_err());
    j.rotation = Matrix3::identity();
    assert!(Serial::new("urdf", vec![0, 1], vec![j], pts).is_ok());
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
