//! Small dense linear algebra for 2x2 and 3x3 symmetric matrices, written once for any dimension
//! `D` (the scenes use D = 2 and 3).

use nalgebra::{SMatrix, SVector};

/// Eigen-decomposition of a symmetric matrix by cyclic Jacobi rotations: `m = V diag(l) V^T`.
/// Returns `(l, V)` with the eigenvectors in the columns of `V`. Exact to rounding for the tiny
/// sizes used here (it converges quadratically; at most 50 sweeps).
pub fn sym_eigen<const D: usize>(m: &SMatrix<f64, D, D>) -> (SVector<f64, D>, SMatrix<f64, D, D>) {
    let mut a = *m;
    let mut v = SMatrix::<f64, D, D>::identity();
    for _sweep in 0..50 {
        let mut off = 0.0;
        for p in 0..D {
            for q in p + 1..D {
                off += a[(p, q)] * a[(p, q)];
            }
        }
        let scale: f64 = (0..D).map(|i| a[(i, i)] * a[(i, i)]).sum::<f64>() + off;
        if off <= 1e-32 * scale || off == 0.0 {
            break;
        }
        for p in 0..D {
            for q in p + 1..D {
                let apq = a[(p, q)];
                if apq == 0.0 {
                    continue;
                }
                let theta = (a[(q, q)] - a[(p, p)]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..D {
                    let akp = a[(k, p)];
                    let akq = a[(k, q)];
                    a[(k, p)] = c * akp - s * akq;
                    a[(k, q)] = s * akp + c * akq;
                }
                for k in 0..D {
                    let apk = a[(p, k)];
                    let aqk = a[(q, k)];
                    a[(p, k)] = c * apk - s * aqk;
                    a[(q, k)] = s * apk + c * aqk;
                }
                for k in 0..D {
                    let vkp = v[(k, p)];
                    let vkq = v[(k, q)];
                    v[(k, p)] = c * vkp - s * vkq;
                    v[(k, q)] = s * vkp + c * vkq;
                }
            }
        }
    }
    (SVector::<f64, D>::from_fn(|i, _| a[(i, i)]), v)
}

/// Lower Cholesky factor `L` with `m = L L^T`, or `None` when `m` is not positive definite.
pub fn cholesky<const D: usize>(m: &SMatrix<f64, D, D>) -> Option<SMatrix<f64, D, D>> {
    let mut l = SMatrix::<f64, D, D>::zeros();
    for j in 0..D {
        let mut s = m[(j, j)];
        for k in 0..j {
            s -= l[(j, k)] * l[(j, k)];
        }
        if !(s > 0.0) || !s.is_finite() {
            return None;
        }
        let d = s.sqrt();
        l[(j, j)] = d;
        for i in j + 1..D {
            let mut t = m[(i, j)];
            for k in 0..j {
                t -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = t / d;
        }
    }
    Some(l)
}

/// Inverse of a lower-triangular matrix with non-zero diagonal.
pub fn lower_inverse<const D: usize>(l: &SMatrix<f64, D, D>) -> SMatrix<f64, D, D> {
    let mut inv = SMatrix::<f64, D, D>::zeros();
    for col in 0..D {
        for i in col..D {
            let mut s = if i == col { 1.0 } else { 0.0 };
            for k in col..i {
                s -= l[(i, k)] * inv[(k, col)];
            }
            inv[(i, col)] = s / l[(i, i)];
        }
    }
    inv
}

/// Volume of the unit ball in `D` dimensions (pi for D = 2, 4 pi / 3 for D = 3).
pub fn unit_ball_volume(d: usize) -> f64 {
    use std::f64::consts::PI;
    match d {
        1 => 2.0,
        2 => PI,
        3 => 4.0 * PI / 3.0,
        _ => {
            // V_d = pi^(d/2) / Gamma(d/2 + 1) by recursion V_d = 2 pi / d V_{d-2}
            2.0 * PI / d as f64 * unit_ball_volume(d - 2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    #[test]
    fn eigen_reconstructs() {
        let m = Matrix3::new(4.0, 1.0, 0.5, 1.0, 3.0, -0.2, 0.5, -0.2, 2.0);
        let (l, v) = sym_eigen(&m);
        let back = v * SMatrix::<f64, 3, 3>::from_diagonal(&l) * v.transpose();
        assert!((back - m).norm() < 1e-12);
        assert!((v.transpose() * v - Matrix3::identity()).norm() < 1e-12);
    }

    #[test]
    fn cholesky_and_inverse() {
        let m = Matrix3::new(4.0, 1.0, 0.5, 1.0, 3.0, -0.2, 0.5, -0.2, 2.0);
        let l = cholesky(&m).unwrap();
        assert!((l * l.transpose() - m).norm() < 1e-12);
        let li = lower_inverse(&l);
        assert!((li * l - Matrix3::identity()).norm() < 1e-12);
        assert!(cholesky(&(-m)).is_none());
    }
}
