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
/// shrinks with `l`; bisection finds `H_i = H_j` (or an end of the curve).
pub fn deepest_point<const D: usize>(ei: &Ellipsoid<D>, ej: &Ellipsoid<D>) -> Option<Vector<D>> {
    let at = |l: f64| -> Option<Vector<D>> {
        let m = ei.matrix() * l + ej.matrix() * (1.0 - l);
        let rhs = ei.matrix() * ei.center() * l + ej.matrix() * ej.center() * (1.0 - l);
        m.try_inverse().map(|mi| mi * rhs)
    };
    let gap = |p: &Vector<D>| ei.barrier(p) - ej.barrier(p);
    let (mut a, mut b) = (0.0, 1.0);
    let p = if gap(&at(0.0)?) >= 0.0 {
        at(0.0)?
    } else if gap(&at(1.0)?) <= 0.0 {
        at(1.0)?
    } else {
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if gap(&at(m)?) < 0.0 { a = m } else { b = m }
        }
        at(0.5 * (a + b))?
    };
    (ei.barrier(&p).min(ej.barrier(&p)) > 0.0).then_some(p)
}
