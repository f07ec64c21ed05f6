//! The safe sets a CBF can keep edge points in: the paper's ellipsoids (one barrier
//! `H = 1 - (x-c)^T B (x-c)`) and, as an extension, the obstacle-free polytopes themselves (one
//! linear barrier `H_f = b_f - a_f x` per face, in metres). Both are convex, so a link whose edge
//! points are inside is inside too.

use super::{Ellipsoid, Polytope, Vector};

/// A convex safe set described by one or more barrier functions, all `>= 0` inside.
pub trait SafeSet<const D: usize> {
    /// Number of barrier functions.
    fn barriers(&self) -> usize;
    /// Barrier `j` at `x`.
    fn barrier_at(&self, j: usize, x: &Vector<D>) -> f64;
    /// Gradient of barrier `j` at `x`.
    fn gradient_at(&self, j: usize, x: &Vector<D>) -> Vector<D>;
    /// Barrier `j` and its gradient at `x` together (one pass where they share work).
    #[inline]
    fn barrier_and_gradient(&self, j: usize, x: &Vector<D>) -> (f64, Vector<D>) {
        (self.barrier_at(j, x), self.gradient_at(j, x))
    }
    /// The smallest barrier value at `x` (`>= 0` exactly when `x` is in the set).
    fn min_barrier(&self, x: &Vector<D>) -> f64 {
        (0..self.barriers())
            .map(|j| self.barrier_at(j, x))
            .fold(f64::INFINITY, f64::min)
    }
    /// The barrier level that keeps a ball of radius `r` around `x` inside the set:
    /// `min_j H_j(x) >= barrier_margin(r)` implies every point within `r` of `x` is in the set
    /// (and `clearance_bound(x) >= r`). `barrier_margin(0) = 0`; a radius the set cannot hold
    /// anywhere gives a level no point reaches (fail closed).
    ///
    /// # Why a body is clear (each body its own radius)
    /// The regions keep a margin `m` from every obstacle (every point of the set is at least `m`
    /// from all of them). A capsule of radius `r >= m` around the segment between two edge
    /// points is clear when both points satisfy `H >= barrier_margin(r - m)`: the set of such
    /// points is convex (it is the set shrunk by `r - m`: a polytope's faces moved in, or an
    /// ellipsoid scaled about its centre), so the whole segment is in it, every point of the
    /// capsule is within `r - m` of the segment and so in the set, and the set is `m` clear.
    fn barrier_margin(&self, r: f64) -> f64;
    /// `min_j H_j(x) - barrier_margin(r)`: `>= 0` exactly when the ball test above holds.
    #[inline]
    fn slack(&self, x: &Vector<D>, r: f64) -> f64 {
        if r == 0.0 {
            self.min_barrier(x)
        } else {
            self.min_barrier(x) - self.barrier_margin(r)
        }
    }
    /// A lower bound on the distance from `x` to the boundary, concave in `x`, negative outside.
    fn clearance_bound(&self, x: &Vector<D>) -> f64;
    /// Signed distance to the boundary (positive inside), for records and figures.
    fn boundary_distance(&self, x: &Vector<D>) -> f64;
}

impl<const D: usize> SafeSet<D> for Ellipsoid<D> {
    fn barriers(&self) -> usize {
        1
    }
    #[inline]
    fn barrier_at(&self, _j: usize, x: &Vector<D>) -> f64 {
        self.barrier(x)
    }
    #[inline]
    fn gradient_at(&self, _j: usize, x: &Vector<D>) -> Vector<D> {
        self.gradient(x)
    }
    #[inline]
    fn min_barrier(&self, x: &Vector<D>) -> f64 {
        self.barrier(x)
    }
    #[inline]
    fn barrier_and_gradient(&self, _j: usize, x: &Vector<D>) -> (f64, Vector<D>) {
        let e = x - self.center();
        let be = self.matrix() * e;
        (1.0 - e.dot(&be), be * -2.0)
    }
    /// The ellipsoid scaled by `s = 1 - r sqrt(lambda_max)` about its centre, `H >= 1 - s^2`,
    /// lies `r` inside: a ball of radius `r` is inside `r sqrt(lambda_max)` of the unit ball
    /// in the coordinates `B^{1/2}(x - c)`. `s <= 0` (the shortest semi-axis is below `r`): no
    /// point holds the ball, the level is above every barrier value (`H <= 1`).
    fn barrier_margin(&self, r: f64) -> f64 {
        if r == 0.0 {
            return 0.0;
        }
        let s = 1.0 - r * self.lambda_max().sqrt();
        if s > 0.0 { 1.0 - s * s } else { 2.0 }
    }
    fn clearance_bound(&self, x: &Vector<D>) -> f64 {
        self.clearance_lower_bound(x)
    }
    fn boundary_distance(&self, x: &Vector<D>) -> f64 {
        self.signed_distance(x)
    }
}

/// Faces have unit normals, so `H_f` is the distance to face `f`'s plane; inside, the smallest
/// `H_f` is exactly the distance to the boundary (and concave).
impl<const D: usize> SafeSet<D> for Polytope<D> {
    fn barriers(&self) -> usize {
        self.len()
    }
    #[inline]
    fn barrier_at(&self, j: usize, x: &Vector<D>) -> f64 {
        self.offsets[j] - self.normals[j].dot(x)
    }
    #[inline]
    fn gradient_at(&self, j: usize, _x: &Vector<D>) -> Vector<D> {
        -self.normals[j]
    }
    /// Faces have unit normals: `H_f >= r` for every face is exactly the polytope shrunk by `r`.
    #[inline]
    fn barrier_margin(&self, r: f64) -> f64 {
        r
    }
    fn clearance_bound(&self, x: &Vector<D>) -> f64 {
        self.min_barrier(x)
    }
    /// Exact inside; outside, minus the largest face violation (a lower bound on the distance).
    fn boundary_distance(&self, x: &Vector<D>) -> f64 {
        self.min_barrier(x)
    }
}
