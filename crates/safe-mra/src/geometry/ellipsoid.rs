//! Ellipsoids `C = {x : H(x) >= 0}` with `H(x) = 1 - (x-c)^T B (x-c)` (paper Sec. III-C), the
//! barrier function of the CBF-QP.

use super::linalg::{cholesky, sym_eigen, unit_ball_volume};
use crate::error::{Error, Result};
use nalgebra::{SMatrix, SVector};

/// An ellipsoid with center `c` and shape matrix `B` (symmetric positive definite).
///
/// # Example
/// ```
/// use safe_mra::geometry::Ellipsoid;
/// use nalgebra::{Matrix2, Vector2};
/// // the ellipse x^2/4 + y^2 <= 1
/// let e = Ellipsoid::new(Vector2::zeros(), Matrix2::new(0.25, 0.0, 0.0, 1.0)).unwrap();
/// assert_eq!(e.barrier(&Vector2::new(0.0, 0.0)), 1.0);
/// assert!((e.signed_distance(&Vector2::new(0.0, 0.5)) - 0.5).abs() < 1e-12);
/// assert!((e.signed_distance(&Vector2::new(3.0, 0.0)) + 1.0).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Ellipsoid<const D: usize> {
    center: SVector<f64, D>,
    matrix: SMatrix<f64, D, D>,
    eig_vals: SVector<f64, D>,
    eig_vecs: SMatrix<f64, D, D>,
}

impl<const D: usize> Ellipsoid<D> {
    /// Validates `matrix` (finite, symmetric to 1e-9 relative, positive definite) and builds the
    /// ellipsoid. The matrix is symmetrized exactly.
    pub fn new(center: SVector<f64, D>, matrix: SMatrix<f64, D, D>) -> Result<Self> {
        if center.iter().any(|v| !v.is_finite()) {
            return Err(Error::invalid("center", "must contain finite numbers"));
        }
        if matrix.iter().any(|v| !v.is_finite()) {
            return Err(Error::invalid("matrix", "must contain finite numbers"));
        }
        let scale = matrix.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        for i in 0..D {
            for j in i + 1..D {
                if (matrix[(i, j)] - matrix[(j, i)]).abs() > 1e-9 * scale {
                    return Err(Error::invalid(
                        format!("matrix[{i}][{j}]"),
                        format!(
                            "matrix is not symmetric ({} vs {})",
                            matrix[(i, j)],
                            matrix[(j, i)]
                        ),
                    ));
                }
            }
        }
        let sym = (matrix + matrix.transpose()) * 0.5;
        if cholesky(&sym).is_none() {
            return Err(Error::invalid("matrix", "matrix is not positive definite"));
        }
        let (eig_vals, eig_vecs) = sym_eigen(&sym);
        if eig_vals.iter().any(|l| *l <= 0.0) {
            return Err(Error::invalid("matrix", "matrix is not positive definite"));
        }
        Ok(Ellipsoid {
            center,
            matrix: sym,
            eig_vals,
            eig_vecs,
        })
    }

    /// The ellipsoid `{L w + d : |w| <= 1}` (so `B = (L L^T)^{-1}`), `L` invertible.
    pub fn from_shape(l: &SMatrix<f64, D, D>, d: SVector<f64, D>) -> Result<Self> {
        let m = l * l.transpose();
        let inv = m
            .try_inverse()
            .ok_or_else(|| Error::invalid("shape", "shape matrix is singular"))?;
        Self::new(d, inv)
    }

    /// The center `c`.
    pub fn center(&self) -> &SVector<f64, D> {
        &self.center
    }

    /// The shape matrix `B`.
    pub fn matrix(&self) -> &SMatrix<f64, D, D> {
        &self.matrix
    }

    /// Eigenvalues of `B` (the inverse squared semi-axes) and eigenvectors in columns.
    pub fn eigen(&self) -> (&SVector<f64, D>, &SMatrix<f64, D, D>) {
        (&self.eig_vals, &self.eig_vecs)
    }

    /// Semi-axis lengths `1/sqrt(lambda_i)`, in the order of [`eigen`](Self::eigen).
    pub fn semi_axes(&self) -> SVector<f64, D> {
        self.eig_vals.map(|l| 1.0 / l.sqrt())
    }

    /// The largest eigenvalue of `B` (`1 / shortest semi-axis^2`).
    pub fn lambda_max(&self) -> f64 {
        self.eig_vals.max()
    }

    /// `H(x) = 1 - (x-c)^T B (x-c)`: positive inside, zero on the boundary.
    #[inline]
    pub fn barrier(&self, x: &SVector<f64, D>) -> f64 {
        let e = x - self.center;
        1.0 - e.dot(&(self.matrix * e))
    }

    /// `grad H(x) = -2 B (x-c)`.
    #[inline]
    pub fn gradient(&self, x: &SVector<f64, D>) -> SVector<f64, D> {
        (self.matrix * (x - self.center)) * -2.0
    }

    /// `H(x) >= 0`.
    pub fn contains(&self, x: &SVector<f64, D>) -> bool {
        self.barrier(x) >= 0.0
    }

    /// A cheap lower bound on the Euclidean distance from `x` to the boundary, valid inside:
    /// `(1 - sqrt(1 - H(x))) / sqrt(lambda_max)`. Every point within that distance of `x` is in
    /// the ellipsoid, because `|B^{1/2}(y-c)| <= |B^{1/2}(x-c)| + sqrt(lambda_max) |y-x|`.
    /// Negative outside.
    #[inline]
    pub fn clearance_lower_bound(&self, x: &SVector<f64, D>) -> f64 {
        let r = (1.0 - self.barrier(x)).max(0.0).sqrt();
        (1.0 - r) / self.lambda_max().sqrt()
    }

    /// Exact signed Euclidean distance from `x` to the boundary: positive inside, negative
    /// outside (used for the paper's Fig. 5).
    ///
    /// In the eigenbasis `y = V^T (x-c)`, the nearest boundary point is `y_k / (1 + t l_k)` where
    /// `t` is the root of `g(t) = sum l_k y_k^2 / (1 + t l_k)^2 - 1` on `(-1/l_max, inf)`; `g` is
    /// monotone there, so bisection finds it to machine precision. When `y` has no component
    /// along the largest eigenvalue's axis and the root does not exist, the nearest point lies at
    /// `t = -1/l_max` (the degenerate case of an interior point on a symmetry plane).
    pub fn signed_distance(&self, x: &SVector<f64, D>) -> f64 {
        let y = self.eig_vecs.transpose() * (x - self.center);
        let l = &self.eig_vals;
        let g = |t: f64| -> f64 {
            let mut s = -1.0;
            for k in 0..D {
                let den = 1.0 + t * l[k];
                s += l[k] * y[k] * y[k] / (den * den);
            }
            s
        };
        let dist_at = |t: f64| -> f64 {
            let mut s = 0.0;
            for k in 0..D {
                let zk = y[k] / (1.0 + t * l[k]);
                s += (zk - y[k]) * (zk - y[k]);
            }
            s.sqrt()
        };
        let g0 = g(0.0);
        if g0 == 0.0 {
            return 0.0;
        }
        if g0 > 0.0 {
            // outside: root in (0, hi)
            let mut hi = 1.0 / l.max();
            while g(hi) > 0.0 {
                hi *= 2.0;
            }
            let t = bisect(&g, 0.0, hi);
            return -dist_at(t);
        }
        // inside: root in (-1/l_max, 0)
        let lmax = l.max();
        let lo = -1.0 / lmax;
        let yy: f64 = (0..D)
            .filter(|&k| l[k] >= lmax * (1.0 - 1e-12))
            .map(|k| y[k] * y[k])
            .sum();
        let yscale = y.norm().max(1.0 / lmax.sqrt());
        if yy > (1e-9 * yscale).powi(2) {
            let t = bisect(&g, lo, 0.0);
            return dist_at(t);
        }
        // degenerate: nearest point at t = lo on the l_max axes
        let mut rest = 0.0;
        let mut d2 = 0.0;
        for k in 0..D {
            if l[k] >= lmax * (1.0 - 1e-12) {
                continue;
            }
            let zk = y[k] / (1.0 - l[k] / lmax);
            rest += l[k] * zk * zk;
            d2 += (zk - y[k]) * (zk - y[k]);
        }
        if rest >= 1.0 {
            // numerically the root exists after all
            return dist_at(bisect(&g, lo, 0.0));
        }
        (d2 + (1.0 - rest) / lmax).sqrt()
    }

    /// Volume (area in 2D): `V_D / sqrt(det B)`.
    pub fn volume(&self) -> f64 {
        unit_ball_volume(D) / self.eig_vals.iter().product::<f64>().sqrt()
    }

    /// The smallest axis-aligned box `[lo, hi]` containing the ellipsoid:
    /// half-width `sqrt((B^{-1})_{ii})` along axis `i`.
    pub fn bounding_box(&self) -> (SVector<f64, D>, SVector<f64, D>) {
        let mut half = SVector::<f64, D>::zeros();
        for i in 0..D {
            let mut s = 0.0;
            for k in 0..D {
                s += self.eig_vecs[(i, k)].powi(2) / self.eig_vals[k];
            }
            half[i] = s.sqrt();
        }
        (self.center - half, self.center + half)
    }

    /// The boundary point in direction `w` (a unit vector of the unit ball): `c + L w` with
    /// `L = V diag(1/sqrt(l))`; used to draw outlines.
    pub fn boundary_point(&self, w: &SVector<f64, D>) -> SVector<f64, D> {
        let scaled = SVector::<f64, D>::from_fn(|k, _| w[k] / self.eig_vals[k].sqrt());
        self.center + self.eig_vecs * scaled
    }
}

/// Bisection for a monotone `g` with a sign change on `[a, b]`, to machine precision.
fn bisect(g: &impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let ga = g(a);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let gm = g(m);
        if gm == 0.0 {
            return m;
        }
        if (gm > 0.0) == (ga > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Vector3};

    fn brute_distance(e: &Ellipsoid<3>, x: &Vector3<f64>) -> f64 {
        // dense sampling of the boundary, refined locally
        let mut best = f64::INFINITY;
        let n = 400;
        for i in 0..=n {
            let th = std::f64::consts::PI * i as f64 / n as f64;
            for j in 0..(2 * n) {
                let ph = std::f64::consts::PI * j as f64 / n as f64;
                let w = Vector3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos());
                best = best.min((e.boundary_point(&w) - x).norm());
            }
        }
        best
    }

    #[test]
    fn signed_distance_matches_sampling() {
        let b = Matrix3::new(1.0, 0.2, 0.1, 0.2, 0.5, 0.0, 0.1, 0.0, 2.0);
        let e = Ellipsoid::new(Vector3::new(0.5, -0.2, 1.0), b).unwrap();
        for x in [
            Vector3::new(0.6, -0.1, 1.1),
            Vector3::new(3.0, 1.0, 0.0),
            Vector3::new(0.5, -0.2, 1.0),
            Vector3::new(-1.0, 0.4, 1.3),
        ] {
            let d = e.signed_distance(&x);
            let bd = brute_distance(&e, &x);
            assert!((d.abs() - bd).abs() < 2e-2 * bd.max(0.1), "{d} vs {bd}");
            assert!(
                d.abs() <= bd + 1e-9,
                "exact distance {d} exceeds a sampled one {bd}"
            );
            assert_eq!(d > 0.0, e.contains(&x));
            if d > 0.0 {
                assert!(e.clearance_lower_bound(&x) <= d + 1e-12);
            }
        }
    }

    #[test]
    fn degenerate_interior_point_on_symmetry_plane() {
        // circle-like ellipse x^2/4 + y^2 <= 1, point at the center: distance = short semi-axis
        let e = Ellipsoid::new(
            nalgebra::Vector2::zeros(),
            nalgebra::Matrix2::new(0.25, 0.0, 0.0, 1.0),
        )
        .unwrap();
        assert!((e.signed_distance(&nalgebra::Vector2::new(0.0, 0.0)) - 1.0).abs() < 1e-12);
        // point on the long axis, off-center: nearest point off-axis (evolute)
        let d = e.signed_distance(&nalgebra::Vector2::new(1.0, 0.0));
        let brute = (0..200000)
            .map(|i| {
                let t = i as f64 / 200000.0 * std::f64::consts::TAU;
                ((2.0 * t.cos() - 1.0).powi(2) + t.sin().powi(2)).sqrt()
            })
            .fold(f64::INFINITY, f64::min);
        assert!((d - brute).abs() < 1e-6, "{d} vs {brute}");
    }

    #[test]
    fn rejects_bad_matrices() {
        let c = Vector3::zeros();
        assert!(
            Ellipsoid::new(c, Matrix3::new(1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)).is_err()
        );
        assert!(Ellipsoid::new(c, -Matrix3::identity()).is_err());
        assert!(Ellipsoid::new(c, Matrix3::identity() * f64::NAN).is_err());
    }
}
