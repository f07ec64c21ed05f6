//! Checks shared by the region tests: exact obstacle-freedom by Clarabel (an independent LP
//! solver), the ellipsoid inside its polytope, the seed inside its ellipsoid.
#![allow(dead_code)]

pub mod mutate;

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
    let r = reference::solve(&Problem::new(&k, &a, &b));
    let witness_ok = |x: &[f64]| {
        let x = SVector::<f64, D>::from_column_slice(x);
        // a witness must really lie in both (Clarabel's tolerances are looser than eps)
        p.max_violation(&x) <= -0.5 * eps && o.max_violation(&x) <= 1e-10
    };
    if r.solution.as_deref().is_some_and(witness_ok) || r.infeasible {
        return oracle_verdict(r.solution.as_deref(), r.infeasible, &r.status, witness_ok);
    }
    // Clarabel is undecided (touching sets are a borderline-infeasible LP, where an interior
    // point method can run out of iterations): decide by the vertices instead, the certified
    // lower bound on the distance between the two hulls (Wolfe's min-norm point); a bound of
    // 0 leaves it undecided, and that fails the test
    let mut shrunk = p.clone();
    for b in shrunk.offsets.iter_mut() {
        *b -= eps;
    }
    let (vp, vo) = (brute_vertices(&shrunk), brute_vertices(o));
    if vp.is_empty() {
        return false; // shrinking emptied P: nothing to meet
    }
    let lower = safe_mra::verify::hull_distance(&vp, &safe_mra::verify::VerifyObstacle::new(vo));
    oracle_verdict(
        None,
        lower > 0.0,
        &format!("{} and no certified vertex gap", r.status),
        witness_ok,
    )
}

/// Every vertex of `{x : a x <= b}` by brute force: each D-subset of faces solved, kept if it
/// satisfies every face (the test's own enumeration, for small polytopes).
pub fn brute_vertices<const D: usize>(p: &Polytope<D>) -> Vec<SVector<f64, D>> {
    let f = p.offsets.len();
    let mut out: Vec<SVector<f64, D>> = Vec::new();
    let mut idx = vec![0usize; D];
    fn next(idx: &mut [usize], f: usize) -> bool {
        let d = idx.len();
        for k in (0..d).rev() {
            if idx[k] < f - d + k {
                idx[k] += 1;
                for j in k + 1..d {
                    idx[j] = idx[j - 1] + 1;
                }
                return true;
            }
        }
        false
    }
    if f < D {
        return out;
    }
    for (k, v) in idx.iter_mut().enumerate() {
        *v = k;
    }
    loop {
        let m = nalgebra::DMatrix::<f64>::from_fn(D, D, |r, c| p.normals[idx[r]][c]);
        let rhs = nalgebra::DVector::<f64>::from_fn(D, |r, _| p.offsets[idx[r]]);
        if let Some(x) = m
            .lu()
            .solve(&rhs)
            .map(|x| SVector::<f64, D>::from_column_slice(x.as_slice()))
            && x.iter().all(|v| v.is_finite())
            && p.max_violation(&x) <= 1e-9
            && !out.iter().any(|y| (y - x).norm() < 1e-12)
        {
            out.push(x);
        }
        if !next(&mut idx, f) {
            return out;
        }
    }
}

/// The oracle's reading of a Clarabel result: a witness that checks is an intersection,
/// certified primal infeasibility is none, and anything else (a solver that gave up, a
/// witness that does not check) fails the test: an undecided oracle must never pass a region.
pub fn oracle_verdict(
    solution: Option<&[f64]>,
    infeasible: bool,
    status: &str,
    witness_ok: impl Fn(&[f64]) -> bool,
) -> bool {
    match solution {
        Some(x) if witness_ok(x) => true,
        _ if infeasible => false,
        Some(_) => panic!(
            "the Clarabel oracle is undecided: its witness ({status}) does not lie in both sets"
        ),
        None => panic!("the Clarabel oracle is undecided: {status}"),
    }
}

/// IRIS on its own: the region meets no obstacle of `s`, its ellipsoid lies in its polytope,
/// and every seed point is in the polytope (the ellipsoid may grow away from a seed beside a
/// wall: `IrisSettings::seed_in_ellipsoid` is off). `what` names it.
pub fn check_region<const D: usize>(s: &Scene<D>, r: &Region<D>, what: &str) {
    check_free_region(s, r, what);
    for p in &r.seed {
        assert!(
            r.polytope.contains(p, 1e-12),
            "{what}: seed point outside polytope"
        );
    }
}

/// What a route's region must be for the CBF's guarantee: no obstacle meets its polytope, its
/// ellipsoid lies in the polytope, and it holds its seed's centre. (The route planner caps
/// intermediate regions at the arm's working height while their body seeds are lifted above
/// the mast, so a seed's end may lie beyond the cap: `route/seeding.rs`.)
pub fn check_safe_region<const D: usize>(s: &Scene<D>, r: &Region<D>, what: &str) {
    check_free_region(s, r, what);
    let c = r.seed.iter().fold(SVector::<f64, D>::zeros(), |s, p| s + p) / r.seed.len() as f64;
    assert!(
        r.ellipsoid.contains(&c),
        "{what}: seed center not in ellipsoid"
    );
}

/// No obstacle meets the region's polytope, and its ellipsoid lies in the polytope.
fn check_free_region<const D: usize>(s: &Scene<D>, r: &Region<D>, what: &str) {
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
}
