//! `safe-mra filter` against an independent solution: the constraints are rebuilt here from
//! finite-difference Jacobians of the forward kinematics and solved by Clarabel.

use mra_qp::{Problem, reference};
use safe_mra::geometry::Vector;
use safe_mra::kinematics::{Config, Kinematics, Mra, Robot, Rod};
use safe_mra::testing::{SplitMix, ellipsoid_around};
use serde_json::{Value, json};
use std::io::Write;
use std::process::{Command, Stdio};

fn run_filter(input: &str) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_safe-mra"))
        .args(["filter", "--input", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// Constraint rows by central differences of `positions`, solved by Clarabel.
fn independent<const D: usize>(
    robot: &Robot<D>,
    q: &Config<D>,
    c: &Vector<D>,
    b: &[Vec<f64>],
    k: &[f64],
    alpha: f64,
) -> Vec<f64> {
    let n = robot.edge_points();
    let m = robot.inputs();
    let axes = robot.base_axes().to_vec();
    // the input moves the configuration linearly: base axes, then joint rates
    let step = |q: &mut Config<D>, u: &[f64], h: f64| {
        for (k, &ax) in axes.iter().enumerate() {
            q.base[ax] += u[k] * h;
        }
        for (j, v) in q.joints.iter_mut().enumerate() {
            *v += u[axes.len() + j] * h;
        }
    };
    let mut x0 = vec![Vector::<D>::zeros(); n];
    robot.positions(q, &mut x0);
    let h = 1e-6;
    let mut a = vec![0.0; n * m];
    let mut rhs = vec![0.0; n];
    let bm = |e: &Vector<D>| -> Vector<D> {
        Vector::<D>::from_fn(|r, _| (0..D).map(|s| b[r][s] * e[s]).sum())
    };
    for i in 0..n {
        let e = x0[i] - c;
        rhs[i] = -alpha * (1.0 - e.dot(&bm(&e)));
    }
    for j in 0..m {
        let mut u = vec![0.0; m];
        u[j] = 1.0;
        let (mut qp, mut qm) = (q.clone(), q.clone());
        step(&mut qp, &u, h);
        step(&mut qm, &u, -h);
        let (mut pp, mut pm) = (vec![Vector::<D>::zeros(); n], vec![Vector::<D>::zeros(); n]);
        robot.positions(&qp, &mut pp);
        robot.positions(&qm, &mut pm);
        for i in 0..n {
            let dx = (pp[i] - pm[i]) / (2.0 * h);
            let grad = bm(&(x0[i] - c)) * -2.0;
            a[i * m + j] = grad.dot(&dx);
        }
    }
    reference::solve(&Problem::new(k, &a, &rhs))
        .solution
        .expect("feasible: u = 0 satisfies every row")
}

#[test]
fn filter_agrees_with_an_independent_qp_solution() {
    let mut rng = SplitMix::new(77);
    let mut requests = Vec::new();
    let mut expected = Vec::new();
    for case in 0..120 {
        let n_ep = if case % 3 == 0 { 2 } else { 2 + case % 7 };
        let alpha = rng.range(0.5, 3.0);
        if case % 3 == 0 {
            let l = rng.range(0.3, 2.0);
            let robot = Robot::<2>::rod(Rod::new(l).unwrap());
            let q = Config::new(
                Vector::<2>::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)),
                vec![rng.range(-3.0, 3.0)],
            );
            let mut pts = vec![Vector::<2>::zeros(); 2];
            robot.positions(&q, &mut pts);
            let e = ellipsoid_around(&mut rng, &pts);
            let k: Vec<f64> = (0..3).map(|_| 3.0 * rng.normal()).collect();
            let b: Vec<Vec<f64>> = (0..2)
                .map(|r| (0..2).map(|s| e.matrix()[(r, s)]).collect())
                .collect();
            expected.push(independent::<2>(&robot, &q, e.center(), &b, &k, alpha));
            requests.push(json!({"robot": {"model": "rod", "links": [l]}, "base": q.base.as_slice(), "angles": q.joints,
                "ellipsoid": {"center": e.center().as_slice(), "matrix": b}, "nominal": k, "alpha": alpha}));
        } else {
            let links: Vec<f64> = (0..n_ep - 1).map(|_| rng.range(0.2, 1.0)).collect();
            let robot = Robot::<3>::mra(Mra::new(links.clone()).unwrap());
            let q = Config::new(
                Vector::<3>::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), 0.2),
                (0..n_ep - 1).map(|_| rng.range(-1.5, 1.5)).collect(),
            );
            let mut pts = vec![Vector::<3>::zeros(); n_ep];
            robot.positions(&q, &mut pts);
            let e = ellipsoid_around(&mut rng, &pts);
            let k: Vec<f64> = (0..n_ep + 1).map(|_| 3.0 * rng.normal()).collect();
            let b: Vec<Vec<f64>> = (0..3)
                .map(|r| (0..3).map(|s| e.matrix()[(r, s)]).collect())
                .collect();
            expected.push(independent::<3>(&robot, &q, e.center(), &b, &k, alpha));
            requests.push(json!({"robot": {"model": "mra", "links": links}, "base": q.base.as_slice(), "angles": q.joints,
                "ellipsoid": {"center": e.center().as_slice(), "matrix": b}, "nominal": k, "alpha": alpha}));
        }
    }
    let (code, out, err) = run_filter(&Value::Array(requests).to_string());
    assert_eq!(code, 0, "{err}");
    let answers: Vec<Value> = serde_json::from_str(&out).unwrap();
    let mut with_active = 0;
    for (i, (ans, exp)) in answers.iter().zip(&expected).enumerate() {
        assert_eq!(ans["status"], "optimal");
        let u: Vec<f64> = serde_json::from_value(ans["u"].clone()).unwrap();
        let scale = 1.0 + exp.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for (a, b) in u.iter().zip(exp) {
            assert!((a - b).abs() <= 1e-6 * scale, "case {i}: {u:?} vs {exp:?}");
        }
        if !ans["active"].as_array().unwrap().is_empty() {
            with_active += 1;
        }
    }
    assert!(
        with_active >= 40,
        "only {with_active} cases had active constraints"
    );
}

fn bad(input: &str, needle: &str) {
    let (code, _, err) = run_filter(input);
    assert_eq!(code, 2, "input {input}: {err}");
    assert!(err.contains(needle), "expected `{needle}` in: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

const OK: &str = r#"{"robot": {"model": "mra", "links": [1.0, 0.6, 0.6, 0.6]}, "base": [0.0, 0.0, 0.2], "angles": [0.1, 0.2, 0.3, 0.4],
 "ellipsoid": {"center": [0.3, 0.1, 1.0], "matrix": [[0.11, 0, 0], [0, 0.25, 0], [0, 0, 0.16]]}, "nominal": [0.5, -0.2, 0.1, 0.3, 0.0, -0.4], "alpha": 1.0}"#;

#[test]
fn the_issue_example_is_solved() {
    let (code, out, err) = run_filter(OK);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["status"], "optimal");
    assert_eq!(v["barrier"].as_array().unwrap().len(), 5);
}

#[test]
fn bad_filter_input_is_named() {
    bad("{not json", "malformed JSON");
    bad(&OK.replace("[0.1, 0.2, 0.3, 0.4]", "[0.1, 0.2]"), "angles");
    bad(
        &OK.replace("[0.5, -0.2, 0.1, 0.3, 0.0, -0.4]", "[0.5]"),
        "nominal",
    );
    bad(&OK.replace("[0.0, 0.0, 0.2]", "[0.0, 0.2]"), "base");
    bad(
        &OK.replace(
            "[[0.11, 0, 0], [0, 0.25, 0]",
            "[[0.11, 0.3, 0], [0, 0.25, 0]",
        ),
        "not symmetric",
    );
    bad(
        &OK.replace("[0, 0, 0.16]", "[0, 0, -0.16]"),
        "not positive definite",
    );
    bad(
        &OK.replace("\"mra\"", "\"spider\""),
        "unknown variant `spider`",
    );
    bad(
        &OK.replace("0.6, 0.6, 0.6]", "0.6, 0.0, 0.6]"),
        "robot.links[2]",
    );
    bad(&OK.replace("\"alpha\": 1.0", "\"alpha\": -1.0"), "alpha");
    bad(
        &OK.replace("\"alpha\": 1.0", "\"alpha\": 1e999"),
        "number out of range",
    );
    bad(
        &OK.replace("\"alpha\": 1.0", "\"gamma\": 1.0"),
        "unknown field",
    );
    bad(
        &format!("[{OK}, {}]", OK.replace("[0.3, 0.1, 1.0]", "[0.3, 0.1]")),
        "[1].ellipsoid.center",
    );
}

/// An overflowing barrier (a base or centre at 1e155, a link of 1e300) was answered "optimal"
/// with the nominal input passed through; it must be the stop fallback.
#[test]
fn overflowing_barriers_fail_closed_with_the_stop() {
    let req = |base: f64, centre: f64, link: f64| {
        json!({
            "robot": {"model": "mra", "links": [link, 0.6, 0.6, 0.6]},
            "base": [base, 0.0, 0.2], "angles": [0.1, 0.2, 0.3, 0.4],
            "ellipsoid": {"center": [centre, 0.1, 1.0],
                          "matrix": [[0.11, 0, 0], [0, 0.25, 0], [0, 0, 0.16]]},
            "nominal": [0.5, -0.2, 0.1, 0.3, 0.0, -0.4]
        })
        .to_string()
    };
    for (base, centre, link) in [(1e155, 0.3, 1.0), (0.0, 1e155, 1.0), (0.0, 0.3, 1e300)] {
        let (code, out, err) = run_filter(&req(base, centre, link));
        let v: Value = serde_json::from_str(out.trim()).unwrap_or(Value::Null);
        if code == 0 {
            assert_eq!(v["status"], "numerical_failure", "{out}");
            assert_eq!(v["fallback"], "stop", "{out}");
            assert!(v["u"].as_array().unwrap().iter().all(|x| x == 0.0), "{out}");
        } else {
            // refused as bad input is also closed
            assert_eq!(code, 2, "{out} {err}");
        }
    }
    // and an ordinary request is still optimal
    let (code, out, _) = run_filter(&req(0.0, 0.3, 1.0));
    assert_eq!(code, 0);
    assert!(out.contains("\"optimal\""), "{out}");
}
