//! Checks shared by the region tests: exact obstacle-freedom by Clarabel (an independent LP
//! solver), the ellipsoid inside its polytope, the seed inside its ellipsoid.
#![allow(dead_code)]

use mra_qp::{Problem, reference};
use nalgebra::SVector;
use safe_mra::geometry::Polytope;
use safe_mra::regions::Region;
use safe_mra::scene::Scene;

/// True when `P` shrunk by `eps` and obstacle `O` have a common point (Clarabel LP).
pub fn intersects<const D: usize>(p: &Polytope<D>, o: &Polytope<D>, eps: f64) -> bool {
    // feasibility: min 1/2 |x|^2 s.t. -a x >= -(b - eps) for P, -a x >= -b for O
    let mut a = Vec::new();
    let mut b = Vec::new();
    for (n, off) in p.normals.iter().zip(&p.offsets) {
        a.extend(n.iter().map(|v| -v));
        b.push(-(off - eps));
    }
    for (n, off) in o.normals.iter().zip(&o.offsets) {
        a.extend(n.iter().map(|v| -v));
        b.push(-off);
    }
    let k = vec![0.0; D];
    match reference::solve(&Problem::new(&k, &a, &b)).solution {
        // a witness must really lie in both (Clarabel's tolerances are looser than eps)
        Some(x) => {
            let x = SVector::<f64, D>::from_column_slice(&x);
            p.max_violation(&x) <= -0.5 * eps && o.max_violation(&x) <= 1e-10
        }
        None => false,
    }
}

/// The region meets no obstacle of `s`, its ellipsoid lies in its polytope, and the seed's
/// centre is in the ellipsoid and every seed point in the polytope. `what` names it.
pub fn check_region<const D: usize>(s: &Scene<D>, r: &Region<D>, what: &str) {
    check_safe_region(s, r, what);
    for p in &r.seed {
        assert!(
            r.polytope.contains(p, 1e-12),
            "{what}: seed point outside polytope"
        );
    }
}

/// What a region must be for the CBF's guarantee: no obstacle meets its polytope, its
/// ellipsoid lies in the polytope, and it holds its seed's centre. (The route planner caps
/// intermediate regions at the arm's working height while their body seeds are lifted above
/// the mast, so a seed's end may lie beyond the cap: `route/seeding.rs`.)
pub fn check_safe_region<const D: usize>(s: &Scene<D>, r: &Region<D>, what: &str) {
    for (i, o) in s.obstacles.iter().enumerate() {
        assert!(
            !intersects(&r.polytope, &o.polytope, 1e-7),
            "{what}: region intersects obstacle {i}"
        );
    }
    let (l, d) = &r.shape;
    for (a, b) in r.polytope.normals.iter().zip(&r.polytope.offsets) {
        assert!(
            (l.transpose() * a).norm() + a.dot(d) <= *b + 1e-12,
            "{what}: ellipsoid pokes out"
        );
    }
    let c = r.seed.iter().fold(SVector::<f64, D>::zeros(), |s, p| s + p) / r.seed.len() as f64;
    assert!(
        r.ellipsoid.contains(&c),
        "{what}: seed center not in ellipsoid"
    );
}
