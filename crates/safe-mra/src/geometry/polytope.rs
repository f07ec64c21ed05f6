//! Convex polytopes in halfspace form `{x : a_i^T x <= b_i}`, and the conversion of a vertex list
//! into that form (the obstacles' "vertices" input).

use crate::error::{Error, Result};
use nalgebra::SVector;

/// A convex polytope `{x : a_i^T x <= b_i}` with unit normals `a_i`.
#[derive(Clone, Debug, PartialEq)]
pub struct Polytope<const D: usize> {
    /// Outward unit normals.
    pub normals: Vec<SVector<f64, D>>,
    /// Offsets: `a_i^T x <= b_i`.
    pub offsets: Vec<f64>,
}

impl<const D: usize> Polytope<D> {
    /// The empty intersection (all of space).
    pub fn new() -> Self {
        Polytope {
            normals: Vec::new(),
            offsets: Vec::new(),
        }
    }

    /// Adds `a^T x <= b` (`a` is normalized; a zero `a` is ignored).
    pub fn push(&mut self, a: SVector<f64, D>, b: f64) {
        let n = a.norm();
        if n > 0.0 && n.is_finite() && b.is_finite() {
            self.normals.push(a / n);
            self.offsets.push(b / n);
        }
    }

    /// The axis-aligned box `[lo, hi]`.
    pub fn from_box(lo: &SVector<f64, D>, hi: &SVector<f64, D>) -> Self {
        let mut p = Self::new();
        for i in 0..D {
            let mut e = SVector::<f64, D>::zeros();
            e[i] = 1.0;
            p.push(e, hi[i]);
            p.push(-e, -lo[i]);
        }
        p
    }

    /// Number of halfspaces.
    pub fn len(&self) -> usize {
        self.normals.len()
    }

    /// No halfspaces.
    pub fn is_empty(&self) -> bool {
        self.normals.is_empty()
    }

    /// The largest `a_i^T x - b_i` (<= 0 inside; for a point inside it is minus the distance to
    /// the nearest facet plane).
    pub fn max_violation(&self, x: &SVector<f64, D>) -> f64 {
        self.normals
            .iter()
            .zip(&self.offsets)
            .map(|(a, b)| a.dot(x) - b)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// `x` satisfies every halfspace to within `tol`.
    pub fn contains(&self, x: &SVector<f64, D>, tol: f64) -> bool {
        self.max_violation(x) <= tol
    }

    /// Vertices of `{x : a x <= b}`: every D facets whose planes meet in one point inside all
    /// facets (O(m^D) for m facets: for drawing, not for the per-step path).
    pub fn vertices(&self) -> Vec<SVector<f64, D>> {
        let p = self;
        let m = p.len();
        let mut out = Vec::new();
        let mut idx = [0usize; 3];
        fn rec<const D: usize>(
            p: &Polytope<D>,
            start: usize,
            depth: usize,
            idx: &mut [usize; 3],
            out: &mut Vec<SVector<f64, D>>,
        ) {
            if depth == D {
                let mut a = nalgebra::SMatrix::<f64, D, D>::zeros();
                let mut b = SVector::<f64, D>::zeros();
                for r in 0..D {
                    for c in 0..D {
                        a[(r, c)] = p.normals[idx[r]][c];
                    }
                    b[r] = p.offsets[idx[r]];
                }
                if let Some(inv) = a.try_inverse() {
                    let x = inv * b;
                    if x.iter().all(|v| v.is_finite()) && p.max_violation(&x) <= 1e-7 {
                        out.push(x);
                    }
                }
                return;
            }
            for i in start..p.len() {
                idx[depth] = i;
                rec(p, i + 1, depth + 1, idx, out);
            }
        }
        if m >= D {
            rec(p, 0, 0, &mut idx, &mut out);
        }
        out
    }

    /// The facets of the convex hull of `vertices` (D = 2 or 3). Facets are found exactly by
    /// enumerating D-subsets of vertices whose hyperplane has every vertex on one side; this is
    /// O(V^(D+1)), fine for the tens of vertices an obstacle has.
    pub fn hull(vertices: &[SVector<f64, D>]) -> Result<Self> {
        if !(2..=3).contains(&D) {
            return Err(Error::invalid(
                "vertices",
                "only 2D and 3D polytopes are supported",
            ));
        }
        if vertices.len() < D + 1 {
            return Err(Error::invalid(
                "vertices",
                format!("a {D}D polytope needs at least {} vertices", D + 1),
            ));
        }
        if vertices.len() > 64 {
            return Err(Error::invalid(
                "vertices",
                "at most 64 vertices per obstacle",
            ));
        }
        let scale = vertices.iter().map(|v| v.norm()).fold(1.0f64, f64::max);
        let tol = 1e-9 * scale;
        let nv = vertices.len();
        let mut poly = Self::new();
        let mut consider = |idx: &[usize]| {
            let n = match D {
                2 => {
                    let e = vertices[idx[1]] - vertices[idx[0]];
                    let mut n = SVector::<f64, D>::zeros();
                    n[0] = e[1];
                    n[1] = -e[0];
                    n
                }
                _ => {
                    let e1 = vertices[idx[1]] - vertices[idx[0]];
                    let e2 = vertices[idx[2]] - vertices[idx[0]];
                    let mut n = SVector::<f64, D>::zeros();
                    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
                    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
                    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
                    n
                }
            };
            let len = n.norm();
            if len <= 1e-12 * scale * scale {
                return;
            }
            let n = n / len;
            let off = n.dot(&vertices[idx[0]]);
            let (mut above, mut below) = (false, false);
            for v in vertices {
                let s = n.dot(v) - off;
                above |= s > tol;
                below |= s < -tol;
            }
            let (n, off) = match (above, below) {
                (false, true) => (n, off),
                (true, false) => (-n, -off),
                _ => return,
            };
            let dup = poly
                .normals
                .iter()
                .zip(&poly.offsets)
                .any(|(a, b)| (a - n).norm() < 1e-9 && (b - off).abs() < tol);
            if !dup {
                poly.normals.push(n);
                poly.offsets.push(off);
            }
        };
        if D == 2 {
            for i in 0..nv {
                for j in i + 1..nv {
                    consider(&[i, j]);
                }
            }
        } else {
            for i in 0..nv {
                for j in i + 1..nv {
                    for k in j + 1..nv {
                        consider(&[i, j, k]);
                    }
                }
            }
        }
        if poly.len() < D + 1 {
            return Err(Error::invalid(
                "vertices",
                "the vertices are degenerate (they do not span a full-dimensional polytope)",
            ));
        }
        Ok(poly)
    }
}

impl<const D: usize> Default for Polytope<D> {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector2, Vector3};

    #[test]
    fn hull_of_cube_has_six_facets() {
        let mut v = Vec::new();
        for i in 0..8 {
            v.push(Vector3::new(
                (i & 1) as f64,
                ((i >> 1) & 1) as f64,
                ((i >> 2) & 1) as f64,
            ));
        }
        v.push(Vector3::new(0.5, 0.5, 0.5)); // interior point
        let p = Polytope::hull(&v).unwrap();
        assert_eq!(p.len(), 6);
        assert!(p.contains(&Vector3::new(0.5, 0.5, 0.5), 0.0));
        assert!(!p.contains(&Vector3::new(1.1, 0.5, 0.5), 1e-9));
    }

    #[test]
    fn hull_of_triangle() {
        let v = [
            Vector2::new(0.0, 0.0),
            Vector2::new(1.0, 0.0),
            Vector2::new(0.0, 1.0),
        ];
        let p = Polytope::hull(&v).unwrap();
        assert_eq!(p.len(), 3);
        assert!(p.contains(&Vector2::new(0.2, 0.2), 0.0));
        assert!(!p.contains(&Vector2::new(0.6, 0.6), 1e-9));
        assert!(
            Polytope::hull(&[
                Vector2::new(0.0, 0.0),
                Vector2::new(1.0, 1.0),
                Vector2::new(2.0, 2.0)
            ])
            .is_err()
        );
    }
}
