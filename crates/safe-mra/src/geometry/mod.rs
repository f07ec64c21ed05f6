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
