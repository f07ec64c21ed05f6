//! The O(N_ep) control step ([`SafetyFilter`]: velocity recursion, rows built on demand, dual
//! active set on the active rows, warm started) against the dense reference ([`DenseFilter`]:
//! every Jacobian, the whole constraint matrix, the dense Goldfarb-Idnani QP), on 10,000 random
//! steps of every model: ellipsoid and polytope safe sets, weights, active input boxes, joint
//! limits, and infeasible problems. Solutions agree to 1e-10, statuses exactly.

use nalgebra::{Rotation3, Vector2, Vector3};
use safe_mra::control::{DenseFilter, FilterParams, FilterStatus, SafetyFilter};
use safe_mra::geometry::{Polytope, SafeSet, Vector};
use safe_mra::kinematics::{
    Config, JointKind, Kinematics, Mra, Robot, Rod, Serial, SerialJoint, SerialPoint,
};
use safe_mra::testing::{SplitMix, ellipsoid_around};

#[derive(Default, Debug)]
struct Counts {
    optimal: usize,
    infeasible: usize,
    active: usize,
    boxed: usize,
    limited: usize,
}

/// A random polytope around `pts`: their bounding box, grown, with random extra faces that
/// keep every point inside (some points may be pushed outside when `tight`).
fn polytope_around<const D: usize>(
    rng: &mut SplitMix,
    pts: &[Vector<D>],
    tight: bool,
) -> Polytope<D> {
    let mut lo = pts[0];
    let mut hi = pts[0];
    for p in pts {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let grow = rng.range(0.05, 0.5);
    let mut poly = Polytope::from_box(&lo.add_scalar(-grow), &hi.add_scalar(grow));
    for _ in 0..rng.int(0, 6) {
        let a = Vector::<D>::from_fn(|_, _| rng.normal()).normalize();
        let far = pts
            .iter()
            .map(|p| a.dot(p))
            .fold(f64::NEG_INFINITY, f64::max);
        let b = far
            + if tight {
                rng.range(-0.05, 0.3)
            } else {
                rng.range(0.01, 0.3)
            };
        poly.push(a, b);
    }
    poly
}

/// Solves one step with both filters and compares.
#[allow(clippy::too_many_arguments)]
fn compare<const D: usize, S: SafeSet<D>>(
    robot: &Robot<D>,
    fast: &mut SafetyFilter<D>,
    dense: &mut DenseFilter<D>,
    q: &Config<D>,
    set: &S,
    nominal: &[f64],
    params: &FilterParams<'_>,
    counts: &mut Counts,
    what: &str,
) {
    let f = fast.filter(robot, q, set, nominal, params).unwrap();
    let (fu, fs, fa) = (f.u.to_vec(), f.status, f.active.to_vec());
    let d = dense.filter(robot, q, set, nominal, params).unwrap();
    let same_kind = std::mem::discriminant(&fs) == std::mem::discriminant(&d.status);
    if !same_kind {
        // which one is right: the worst violation of the fast answer in the dense rows
        let dstatus = d.status;
        let (a, b) = dense.constraints();
        let m = fu.len();
        let mut worst: f64 = 0.0;
        for (r, bi) in b.iter().enumerate() {
            let au: f64 = (0..m).map(|j| a[r * m + j] * fu[j]).sum();
            if au - bi < worst {
                eprintln!("row {r}: a.u {au} b {bi}");
            }
            worst = worst.min(au - bi);
        }
        eprintln!(
            "lower {:?} upper {:?} weights {:?} margin {}",
            params.lower, params.upper, params.weights, params.margin
        );
        for j in 0..m {
            if let Some(lo) = params.lower {
                worst = worst.min(fu[j] - lo[j]);
            }
            if let Some(hi) = params.upper {
                worst = worst.min(hi[j] - fu[j]);
            }
        }
        fast.reset_warm_start();
        let cold = fast.filter(robot, q, set, nominal, params).unwrap().status;
        panic!(
            "{what}: fast {fs:?} (cold: {cold:?}) vs dense {dstatus:?}; fast u {fu:?} violates the dense rows by {worst:e}"
        );
    }
    match fs {
        FilterStatus::Optimal => {
            counts.optimal += 1;
            let scale = 1.0 + nominal.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            for (j, (a, b)) in fu.iter().zip(d.u).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-10 * scale,
                    "{what}: u[{j}] fast {a} vs dense {b} (nominal {nominal:?})"
                );
            }
            if !fa.is_empty() {
                counts.active += 1;
            }
            let (ids, _) = fast.active_constraints();
            use safe_mra::control::FilterConstraint as C;
            if ids
                .iter()
                .any(|c| matches!(c, C::InputLower(_) | C::InputUpper(_)))
            {
                counts.boxed += 1;
            }
            if ids
                .iter()
                .any(|c| matches!(c, C::JointLower(_) | C::JointUpper(_)))
            {
                counts.limited += 1;
            }
        }
        FilterStatus::Infeasible { .. } => {
            counts.infeasible += 1;
            assert!(
                fu.iter().all(|v| *v == 0.0),
                "{what}: the fallback is a stop"
            );
        }
        other => panic!("{what}: {other:?}"),
    }
}

fn random_params<'a>(
    rng: &mut SplitMix,
    m: usize,
    w: &'a mut Vec<f64>,
    lo: &'a mut Vec<f64>,
    hi: &'a mut Vec<f64>,
    infeasible_box: bool,
) -> FilterParams<'a> {
    let weighted = rng.uniform() < 0.3;
    let boxed = infeasible_box || rng.uniform() < 0.4;
    *w = (0..m).map(|_| rng.range(0.2, 5.0)).collect();
    *lo = (0..m).map(|_| -rng.range(0.2, 3.0)).collect();
    *hi = (0..m).map(|_| rng.range(0.2, 3.0)).collect();
    if infeasible_box {
        // a box that excludes u = 0 and pushes the base out along some axis
        let j = rng.int(0, m);
        lo[j] = rng.range(2.0, 6.0);
        hi[j] = lo[j] + rng.range(0.0, 1.0);
    }
    FilterParams {
        alpha: rng.range(0.2, 5.0),
        weights: weighted.then_some(&w[..]),
        lower: boxed.then_some(&lo[..]),
        upper: boxed.then_some(&hi[..]),
        // the sampled-data margin some of the time (the rows shift by alpha * margin)
        margin: if rng.uniform() < 0.3 {
            rng.range(0.0, 0.01)
        } else {
            0.0
        },
    }
}

fn run_model<const D: usize>(
    name: &str,
    robot: &Robot<D>,
    mut config: impl FnMut(&mut SplitMix) -> Config<D>,
    cases: usize,
    seed: u64,
) -> Counts {
    let mut rng = SplitMix::new(seed);
    let mut fast = SafetyFilter::new(robot);
    let mut dense = DenseFilter::new(robot);
    let n = robot.edge_points();
    let m = robot.inputs();
    let mut counts = Counts::default();
    let (mut w, mut lo, mut hi) = (vec![], vec![], vec![]);
    let mut pts = vec![Vector::<D>::zeros(); n];
    let mut case = 0;
    while case < cases {
        // a short closed-loop sequence, so the fast filter's warm start is exercised
        let mut q = config(&mut rng);
        robot.positions(&q, &mut pts);
        let polytope = rng.uniform() < 0.35;
        let ell = ellipsoid_around(&mut rng, &pts);
        let tight = rng.uniform() < 0.1;
        let poly = polytope_around(&mut rng, &pts, tight);
        let infeasible_box = rng.uniform() < 0.08;
        let params = random_params(&mut rng, m, &mut w, &mut lo, &mut hi, infeasible_box);
        let gain = rng.range(0.5, 6.0);
        let nominal_dir: Vec<f64> = (0..m).map(|_| rng.normal()).collect();
        for step in 0..10 {
            let nominal: Vec<f64> = nominal_dir.iter().map(|v| gain * v).collect();
            let what = format!("{name} case {case} step {step}");
            if polytope {
                compare(
                    robot,
                    &mut fast,
                    &mut dense,
                    &q,
                    &poly,
                    &nominal,
                    &params,
                    &mut counts,
                    &what,
                );
            } else {
                compare(
                    robot,
                    &mut fast,
                    &mut dense,
                    &q,
                    &ell,
                    &nominal,
                    &params,
                    &mut counts,
                    &what,
                );
            }
            // move a little along the filtered input
            let u = dense
                .filter(robot, &q, &ell, &nominal, &params)
                .unwrap()
                .u
                .to_vec();
            robot.integrate(&mut q, &u, 0.01);
            case += 1;
        }
    }
    println!("{name}: {counts:?}");
    assert!(counts.optimal > cases / 2, "{name}: {counts:?}");
    assert!(
        counts.active > cases / 5,
        "{name}: too few active constraints {counts:?}"
    );
    assert!(
        counts.infeasible > 0,
        "{name}: no infeasible case {counts:?}"
    );
    assert!(counts.boxed > 0, "{name}: no active input bound {counts:?}");
    counts
}

fn rand3(rng: &mut SplitMix, s: f64) -> Vector3<f64> {
    Vector3::new(rng.range(-s, s), rng.range(-s, s), rng.range(-s, s))
}

#[test]
fn rod_fast_step_equals_dense_reference() {
    let robot = Robot::<2>::rod(Rod::new(0.9).unwrap());
    run_model(
        "rod",
        &robot,
        |r| {
            Config::new(
                Vector2::new(r.range(-2.0, 2.0), r.range(-2.0, 2.0)),
                vec![r.range(-4.0, 4.0)],
            )
        },
        2000,
        1,
    );
}

#[test]
fn mra_fast_step_equals_dense_reference() {
    for (n_ep, seed) in [(2usize, 2u64), (5, 3), (9, 4), (30, 5)] {
        let mut rng = SplitMix::new(seed);
        let links: Vec<f64> = (0..n_ep - 1).map(|_| rng.range(0.2, 0.8)).collect();
        let robot = Robot::<3>::mra(Mra::new(links).unwrap());
        run_model(
            &format!("mra N_ep={n_ep}"),
            &robot,
            |r| {
                Config::new(
                    Vector3::new(r.range(-1.0, 1.0), r.range(-1.0, 1.0), 0.2),
                    (0..n_ep - 1).map(|_| r.range(-1.5, 1.5)).collect(),
                )
            },
            1000,
            seed,
        );
    }
}

#[test]
fn serial_chains_with_limits_fast_step_equals_dense_reference() {
    for (n, seed) in [(3usize, 6u64), (7, 7), (12, 8)] {
        let mut rng = SplitMix::new(seed);
        let joints: Vec<SerialJoint> = (0..n)
            .map(|k| {
                let prismatic = rng.uniform() < 0.25;
                SerialJoint {
                    name: format!("j{k}"),
                    origin: rand3(&mut rng, 0.5),
                    rotation: *Rotation3::from_scaled_axis(rand3(&mut rng, 1.5)).matrix(),
                    axis: rand3(&mut rng, 1.0),
                    kind: if prismatic {
                        JointKind::Prismatic
                    } else {
                        JointKind::Revolute
                    },
                    limits: Some([-rng.range(0.3, 1.5), rng.range(0.3, 1.5)]),
                }
            })
            .collect();
        let mut points = vec![SerialPoint {
            frame: 0,
            offset: Vector3::zeros(),
        }];
        for f in 1..=n {
            points.push(SerialPoint {
                frame: f,
                offset: rand3(&mut rng, 0.3),
            });
        }
        let limits: Vec<[f64; 2]> = joints.iter().map(|j| j.limits.unwrap()).collect();
        let robot =
            Robot::<3>::serial(Serial::new("urdf", vec![0, 1], joints, points).unwrap()).unwrap();
        let c = run_model(
            &format!("serial n={n}"),
            &robot,
            |r| {
                // joints inside their limits, some close to one
                let q = limits
                    .iter()
                    .map(|[lo, hi]| {
                        if r.uniform() < 0.2 {
                            hi - 1e-3
                        } else {
                            r.range(*lo, *hi)
                        }
                    })
                    .collect();
                Config::new(Vector3::new(r.range(-1.0, 1.0), r.range(-1.0, 1.0), 0.3), q)
            },
            1500,
            seed,
        );
        assert!(c.limited > 0, "no active joint limit: {c:?}");
    }
}

#[test]
fn planar_chain_fast_step_equals_dense_reference() {
    let chain = Serial::chain(
        vec![0, 1],
        (0..4)
            .map(|k| safe_mra::kinematics::Joint {
                axis: Vector3::z(),
                link: Vector3::new(0.4 + 0.1 * k as f64, 0.05, 0.0),
            })
            .collect(),
    )
    .unwrap();
    let robot = Robot::<2>::serial(chain).unwrap();
    run_model(
        "planar chain",
        &robot,
        |r| {
            Config::new(
                Vector2::new(r.range(-1.0, 1.0), 0.0),
                (0..4).map(|_| r.range(-2.0, 2.0)).collect(),
            )
        },
        1000,
        9,
    );
}

#[test]
fn huge_nominal_inputs_are_scaled_not_infeasible() {
    let robot = Robot::<3>::mra(Mra::new(vec![1.0, 0.5, 0.5]).unwrap());
    let q = Config::new(Vector3::new(0.0, 0.0, 0.2), vec![0.1, 0.3, 0.2]);
    let mut pts = vec![Vector::<3>::zeros(); 4];
    robot.positions(&q, &mut pts);
    let ell = ellipsoid_around(&mut SplitMix::new(1), &pts);
    let mut fast = SafetyFilter::new(&robot);
    let mut dense = DenseFilter::new(&robot);
    for big in [1e10, 1e100, 1e300, f64::MAX] {
        let nominal = [big, -big, big, 0.0, -big];
        let f = fast
            .filter(&robot, &q, &ell, &nominal, &FilterParams::default())
            .unwrap();
        assert_eq!(f.status, FilterStatus::Optimal, "{big}");
        assert!(f.u.iter().all(|v| v.is_finite()));
        let fu = f.u.to_vec();
        let d = dense
            .filter(&robot, &q, &ell, &nominal, &FilterParams::default())
            .unwrap();
        assert_eq!(d.status, FilterStatus::Optimal, "{big}");
        for (a, b) in fu.iter().zip(d.u) {
            assert!((a - b).abs() <= 1e-9 * big, "{a} vs {b}");
        }
    }
}

/// The constraint providers' rows (self-collision pairs and the floor) in the fast step against
/// the same rows assembled densely: the benchmark Fetch on two wheels standing on the floor, at
/// 300 random configurations (many with pairs near or in contact and points near the floor),
/// random nominals, a polytope around the robot. Solutions agree to 1e-9, status kinds exactly,
/// and the rows are really in play (some are active).
#[test]
fn provider_rows_match_the_dense_reference() {
    use safe_mra::control::ConstraintProvider;
    let repo = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let text = std::fs::read_to_string(repo.join("examples/robots/fetch_diff_drive.toml"))
        .unwrap()
        .replace("../../data/", &format!("{}/data/", repo.display()));
    let safe_mra::scenario::Scenario::D3(p) = safe_mra::scenario::parse(&text).unwrap() else {
        panic!("3D expected")
    };
    let robot = &p.robot;
    let (sc, floor) = (p.self_collision.clone().unwrap(), p.floor.clone().unwrap());
    let mut rng = SplitMix::new(23);
    let mut fast = SafetyFilter::new(robot);
    let mut dense = DenseFilter::new(robot);
    let mut pts = vec![Vector::<3>::zeros(); robot.edge_points()];
    let (mut provided_active, mut optimal) = (0, 0);
    for _ in 0..300 {
        let mut q = p.start.clone();
        for (j, v) in q.joints.iter_mut().enumerate() {
            let [lo, hi] = robot.joint_limits(j);
            *v = rng.range(lo.max(-3.0), hi.min(3.0).max(lo.max(-3.0)));
        }
        robot.positions(&q, &mut pts);
        let set = polytope_around(&mut rng, &pts, false);
        let nominal: Vec<f64> = (0..robot.inputs()).map(|_| 2.0 * rng.normal()).collect();
        let params = FilterParams::default();
        let (mut s1, mut f1) = (sc.clone(), floor.clone());
        let (mut s2, mut f2) = (sc.clone(), floor.clone());
        let mut rows_fast: Vec<&mut dyn ConstraintProvider<3>> = vec![&mut s1, &mut f1];
        let a = fast
            .filter_with(robot, &q, &set, &mut rows_fast, &nominal, &params)
            .unwrap();
        let (ua, sa) = (a.u.to_vec(), a.status);
        let used = fast
            .active_constraints()
            .0
            .iter()
            .any(|c| matches!(c, safe_mra::control::FilterConstraint::Provided { .. }));
        let mut rows_dense: Vec<&mut dyn ConstraintProvider<3>> = vec![&mut s2, &mut f2];
        let b = dense
            .filter_with(robot, &q, &set, &mut rows_dense, &nominal, &params)
            .unwrap();
        // the same kind of status (an infeasible problem may name another of its rows)
        assert_eq!(
            std::mem::discriminant(&sa),
            std::mem::discriminant(&b.status),
            "statuses {sa:?} and {:?} at {:?}",
            b.status,
            q.joints
        );
        for (x, y) in ua.iter().zip(b.u) {
            assert!(
                (x - y).abs() <= 1e-9 * (1.0 + y.abs()),
                "fast {ua:?} vs dense {:?}",
                b.u
            );
        }
        optimal += usize::from(sa == FilterStatus::Optimal);
        provided_active += usize::from(used && sa == FilterStatus::Optimal);
    }
    eprintln!("{optimal} optimal of 300, {provided_active} with a provider row active");
    assert!(
        provided_active > 30,
        "{provided_active} steps used a provider row"
    );
}
