//! Geometry shared by every stage: ellipsoids (the safe sets), convex polytopes (obstacles and
//! free-space regions) and small symmetric linear algebra. Everything is written once for any
//! dimension `D` through const generics; the scenes use `D = 2` and `D = 3`.

mod ellipsoid;
pub mod linalg;
mod polytope;
mod safe_set;

pub use ellipsoid::Ellipsoid;
pub use polytope::Polytope;
pub use safe_set::SafeSet;

/// A point or vector in `D` dimensions.
pub type Vector<const D: usize> = nalgebra::SVector<f64, D>;
/// A `D x D` matrix.
pub type Matrix<const D: usize> = nalgebra::SMatrix<f64, D, D>;

/// The smaller of `a` and `b`, and NaN once either is: the smallest barrier of a check that
/// meets a non-finite number is NaN, so the check fails closed. `f64::min` drops a NaN, and
/// `if !(b >= h) { h = b }` keeps one only until the next finite value replaces it.
#[inline]
pub fn min_or_nan(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else if b < a {
        b
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::min_or_nan;

    #[test]
    fn min_or_nan_keeps_a_nan_whatever_comes_after() {
        let values = [3.0, f64::NAN, -1.0, 2.0];
        let h = values.iter().fold(f64::INFINITY, |h, &v| min_or_nan(h, v));
        assert!(h.is_nan());
        let h = [3.0, -1.0, 2.0]
            .iter()
            .fold(f64::INFINITY, |h, &v| min_or_nan(h, v));
        assert_eq!(h, -1.0);
        assert_eq!(min_or_nan(f64::INFINITY, f64::INFINITY), f64::INFINITY);
    }
}
