//! The deepest common point of two safe sets: where a transition state between two regions is
//! looked for.

use crate::geometry::{Ellipsoid, SafeSet, Vector};

/// The point of `pi ∩ pj` farthest inside both (the largest `t` with `a x + t <= b` for every
/// face, a Chebyshev centre, regularized towards `near`), and that depth; `None` if they do not
/// overlap.
pub fn deepest_polytope_point<const D: usize>(
    pi: &crate::geometry::Polytope<D>,
    pj: &crate::geometry::Polytope<D>,
    near: &Vector<D>,
) -> Option<(Vector<D>, f64)> {
    deepest_polytope_point_with(pi, pj, near, &mut OverlapWorkspace::default())
}

/// Buffers [`deepest_polytope_point_with`] reuses from call to call (a graph asks it for every
/// pair of regions).
#[derive(Debug)]
pub struct OverlapWorkspace {
    a: Vec<f64>,
    b: Vec<f64>,
    qp: mra_qp::QpWorkspace,
}

impl Default for OverlapWorkspace {
    fn default() -> Self {
        OverlapWorkspace {
            a: Vec::new(),
            b: Vec::new(),
            qp: mra_qp::QpWorkspace::new(4, 64),
        }
    }
}

/// [`deepest_polytope_point`] in `ws`'s buffers.
pub fn deepest_polytope_point_with<const D: usize>(
    pi: &crate::geometry::Polytope<D>,
    pj: &crate::geometry::Polytope<D>,
    near: &Vector<D>,
    ws: &mut OverlapWorkspace,
) -> Option<(Vector<D>, f64)> {
    use mra_qp::{Problem, Status};
    ws.a.clear();
    ws.b.clear();
    for p in [pi, pj] {
        for (n, off) in p.normals.iter().zip(&p.offsets) {
            // off - n.(near + y) - t >= 0
            ws.a.extend(n.iter().map(|v| -v));
            ws.a.push(-1.0);
            ws.b.push(n.dot(near) - off);
        }
    }
    let mut target = [0.0; 4];
    target[D] = 1e3;
    let mut w = [1e-6; 4];
    w[D] = 1.0;
    let mut x = [0.0; 4];
    ws.qp.reset_warm_start();
    let st = ws
        .qp
        .solve(
            &Problem::new(&target[..D + 1], &ws.a, &ws.b).with_weights(&w[..D + 1]),
            &mut x[..D + 1],
        )
        .ok()?;
    if st != Status::Optimal {
        return None;
    }
    let p = near + Vector::<D>::from_column_slice(&x[..D]);
    let depth = pi.min_barrier(&p).min(pj.min_barrier(&p));
    (depth > 0.0).then_some((p, depth))
}

/// The point of `ei ∩ ej` deepest in both, `argmax min(H_i, H_j)`, or `None` when they do not
/// intersect. By duality the maximizer lies on the curve `p(l) = argmax l H_i + (1-l) H_j =
/// (l B_i + (1-l) B_j)^{-1} (l B_i c_i + (1-l) B_j c_j)`, along which `H_i` grows and `H_j`
/// shrinks with `l`; the root of `H_i = H_j` (or an end of the curve) is found by the Illinois
/// method, regula falsi that halves the stale end's value (superlinear: about 8 points of the
/// curve where bisection to the same precision took 60; a graph asks this of every pair of
/// regions).
pub fn deepest_point<const D: usize>(ei: &Ellipsoid<D>, ej: &Ellipsoid<D>) -> Option<Vector<D>> {
    let (bi, bj) = (ei.matrix(), ej.matrix());
    let (bci, bcj) = (bi * ei.center(), bj * ej.center());
    let at = |l: f64| -> Option<Vector<D>> {
        let m = bi * l + bj * (1.0 - l);
        m.try_inverse().map(|mi| mi * (bci * l + bcj * (1.0 - l)))
    };
    let gap = |p: &Vector<D>| ei.barrier(p) - ej.barrier(p);
    let (p0, p1) = (at(0.0)?, at(1.0)?);
    let (g0, g1) = (gap(&p0), gap(&p1));
    let p = if g0 >= 0.0 {
        p0
    } else if g1 <= 0.0 {
        p1
    } else {
        illinois_root(g0, g1, |l| Some(gap(&at(l)?))).and_then(at)?
    };
    (ei.barrier(&p).min(ej.barrier(&p)) > 0.0).then_some(p)
}

/// The root in `(0, 1)` of an increasing `f` with `f(0) = f0 < 0 < f(1) = f1`, by the Illinois
/// method, to within `1e-14` in `f` or `1e-15` in the argument (at most 100 evaluations, each
/// step kept strictly inside the bracket); `None` if `f` fails at a point.
fn illinois_root(f0: f64, f1: f64, mut f: impl FnMut(f64) -> Option<f64>) -> Option<f64> {
    let (mut a, mut b, mut fa, mut fb) = (0.0, 1.0, f0, f1);
    // which end moved last: -1 the lower, 1 the upper
    let mut side = 0;
    let mut x = 0.5;
    for _ in 0..100 {
        x = (a * fb - b * fa) / (fb - fa);
        if !(x > a && x < b) {
            x = 0.5 * (a + b);
        }
        let fx = f(x)?;
        if fx.abs() <= 1e-14 || b - a <= 1e-15 {
            break;
        }
        if fx < 0.0 {
            (a, fa) = (x, fx);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            (b, fb) = (x, fx);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Illinois root against bisection to the last bit, on curves from flat (a cubed
    /// term: within tolerance in `f` far from the root) to steep (a cube root's, where regula
    /// falsi without the halving stalls at one end).
    #[test]
    fn the_illinois_root_is_the_bisection_root() {
        for (k, f) in [
            &(|x: f64| x - 0.3) as &dyn Fn(f64) -> f64,
            &|x: f64| (x - 0.7).powi(3),
            &|x: f64| (x - 0.999).cbrt(),
            &|x: f64| (20.0 * (x - 0.01)).exp() - 1.0,
        ]
        .iter()
        .enumerate()
        {
            let (mut a, mut b) = (0.0f64, 1.0f64);
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if f(m) < 0.0 { a = m } else { b = m }
            }
            let mut calls = 0;
            let x = illinois_root(f(0.0), f(1.0), |x| {
                calls += 1;
                Some(f(x))
            })
            .unwrap();
            assert!(
                f(x).abs() <= 1e-14 || (x - a).abs() < 1e-14,
                "case {k}: f = {}",
                f(x)
            );
            if k != 1 {
                assert!((x - a).abs() < 1e-12, "case {k}: {x} vs {a}");
            }
            assert!(calls <= 100, "case {k}: {calls} calls");
        }
    }

    /// Two overlapping ellipsoids: the point found is as deep in both as the best of a dense
    /// scan of the curve, and equally deep in each.
    #[test]
    fn the_deepest_point_of_two_ellipsoids_is_equally_deep_in_both() {
        use crate::geometry::Matrix;
        let ei = Ellipsoid::<3>::from_shape(
            &Matrix::<3>::new(1.0, 0.0, 0.0, 0.2, 0.5, 0.0, 0.1, -0.1, 0.3),
            Vector::<3>::new(0.0, 0.0, 0.0),
        )
        .unwrap();
        let ej = Ellipsoid::<3>::from_shape(
            &Matrix::<3>::new(0.4, 0.0, 0.0, 0.0, 0.9, 0.0, 0.3, 0.2, 0.6),
            Vector::<3>::new(0.8, 0.3, -0.1),
        )
        .unwrap();
        let p = deepest_point(&ei, &ej).expect("they overlap");
        let (hi, hj) = (ei.barrier(&p), ej.barrier(&p));
        assert!((hi - hj).abs() < 1e-9, "{hi} vs {hj}");
        // no point of a fine grid around is deeper in both
        let mut best = f64::NEG_INFINITY;
        for x in -40..=40 {
            for y in -40..=40 {
                for z in -40..=40 {
                    let q = Vector::<3>::new(x as f64, y as f64, z as f64) * 0.03;
                    best = best.max(ei.barrier(&q).min(ej.barrier(&q)));
                }
            }
        }
        assert!(hi >= best - 1e-9, "{hi} below the grid's {best}");
    }
}
