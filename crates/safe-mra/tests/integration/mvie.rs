//! The MVIE solver against log-det solutions of a conic solver (reference values made once by
//! `tools/mvie_reference.py` with cvxpy and Clarabel, committed in `tests/data`), and by its own
//! optimality conditions.

use nalgebra::{SMatrix, SVector};
use safe_mra::geometry::Polytope;
use safe_mra::regions::mvie::{MvieSettings, mvie};
use serde_json::Value;

fn check<const D: usize>(case: &Value) -> f64 {
    let a: Vec<Vec<f64>> = serde_json::from_value(case["a"].clone()).unwrap();
    let b: Vec<f64> = serde_json::from_value(case["b"].clone()).unwrap();
    let mut p = Polytope::<D>::new();
    for (ai, bi) in a.iter().zip(&b) {
        p.push(SVector::<f64, D>::from_column_slice(ai), *bi);
    }
    let center: Vec<f64> = serde_json::from_value(case["center"].clone()).unwrap();
    let start = SVector::<f64, D>::from_column_slice(&center);
    let r = mvie(&p, &start, None, &MvieSettings::default()).unwrap();
    let reference = case["log_det"].as_f64().unwrap();
    // strictly inside its polytope
    for (ai, bi) in p.normals.iter().zip(&p.offsets) {
        assert!(
            (r.l.transpose() * ai).norm() + ai.dot(&r.d) < *bi,
            "ellipsoid pokes out"
        );
    }
    // optimality conditions: sum lambda_i a_i = 0 and (L L^T)^{-1/2}-stationarity, checked as
    // sum lambda_i (a_i u_i^T + u_i a_i^T) / 2 = C^{-1} with C = (L L^T)^{1/2}, u_i = C a_i / |C a_i|
    let lam = &r.multipliers;
    let mut g = SVector::<f64, D>::zeros();
    for (l, ai) in lam.iter().zip(&p.normals) {
        g += ai * *l;
    }
    let scale: f64 = lam.iter().sum::<f64>().max(1.0);
    assert!(g.norm() <= 1e-4 * scale, "center stationarity {}", g.norm());
    let m = r.l * r.l.transpose();
    let (ev, vecs) = safe_mra::geometry::linalg::sym_eigen(&m);
    let c = vecs * SMatrix::<f64, D, D>::from_diagonal(&ev.map(|x| x.sqrt())) * vecs.transpose();
    let mut s = SMatrix::<f64, D, D>::zeros();
    for (l, ai) in lam.iter().zip(&p.normals) {
        let ca = c * ai;
        let u = ca / ca.norm();
        s += (ai * u.transpose() + u * ai.transpose()) * (0.5 * l);
    }
    let cinv = c.try_inverse().unwrap();
    assert!(
        (s - cinv).norm() <= 1e-4 * cinv.norm(),
        "shape stationarity {}",
        (s - cinv).norm()
    );
    // the gap bound holds and the volume matches the conic solver
    assert!(r.gap <= 1e-6);
    assert!(
        (r.log_det - reference).abs() <= 1e-6 * (1.0 + reference.abs()),
        "log det {} vs reference {reference}",
        r.log_det
    );
    // volume ratio to the optimum
    (r.log_det - reference).exp()
}

#[test]
fn mvie_matches_the_conic_reference() {
    let data: Value = serde_json::from_str(include_str!("../data/mvie_reference.json")).unwrap();
    let mut worst: f64 = 1.0;
    for case in data["cases"].as_array().unwrap() {
        let ratio = match case["dim"].as_u64().unwrap() {
            2 => check::<2>(case),
            _ => check::<3>(case),
        };
        worst = worst.min(ratio);
    }
    assert!(worst >= 0.999999, "worst volume ratio {worst}");
}
