//! Safety between samples. The CBF condition (eq. 4) is a continuous-time statement; a digital
//! controller holds `u` for a whole period `dt`, and an edge point may leave the ellipsoid between
//! two samples even though every QP was satisfied. [`StepGuard`] certifies each held step and
//! halves `u` until the certificate holds.
//!
//! # The bound
//! With `u` held, the configuration moves linearly, `q(t) = q + t S u`, so the base moves on a
//! straight line and every link's direction is a product of rotations at constant rates. The
//! model bounds `|d^2 x_i / dt^2| <= A_i` over the step ([`Kinematics::acceleration_bounds`], the
//! contract every model states and tests; for a revolute chain
//! `A_i = sum_{j < i} l_j (sum_{k <= j} |theta_dot_k|)^2`). The path of `x_i`
//! over the step then stays within `eps_i = A_i dt^2 / 8` of the chord from `x_i(0)` to
//! `x_i(dt)` (linear interpolation error). The function
//! `c(x) = (1 - |B^{1/2}(x - c)|) / sqrt(lambda_max(B))` is concave and a lower bound on the
//! distance from `x` to the ellipsoid's boundary (for a polytope safe set: the smallest face
//! distance, exact inside and also concave), so every chord point has clearance at least
//! `min(c(x_i(0)), c(x_i(dt)))`. The step is certified when, for every edge point,
//!
//! ```text
//! H(x_i(dt)) >= 0   and   min(c(x_i(0)), c(x_i(dt))) >= eps_i .
//! ```
//!
//! A point whose body is wider than the regions' margin (`r_i =`
//! [`Kinematics::point_radius`]` > 0`) must keep that much more: `H(x_i(dt))` at least
//! [`SafeSet::barrier_margin`]`(r_i)` and `min(c(x_i(0)), c(x_i(dt))) >= eps_i + r_i`, so the
//! ball of radius `r_i` around every point of the path is in the set.
//!
//! Halving `u` keeps it CBF-feasible (the constraint set is convex and contains `u = 0` when every
//! `H >= 0`) and within any input box that contains 0; it shrinks the chord and divides `eps_i` by
//! four. After `max_halvings` the guard stops the arm (`u = 0`), which is always safe.

use super::provider::ConstraintProvider;
use crate::geometry::{SafeSet, Vector};
use crate::kinematics::{Config, Kinematics};

/// How a step was certified.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepOutcome {
    /// The filter's `u` was safe for the whole period.
    Full,
    /// `u` was halved this many times.
    Scaled(u32),
    /// No scaling certified the step: `u` was set to zero.
    Stopped,
}

/// Preallocated buffers of the sampled-data certificate.
#[derive(Clone, Debug)]
pub struct StepGuard<const D: usize> {
    next: Config<D>,
    next_points: Vec<Vector<D>>,
    accel: Vec<f64>,
    /// Halvings tried before stopping (default 30).
    pub max_halvings: u32,
}

impl<const D: usize> StepGuard<D> {
    /// Buffers for `robot`.
    pub fn new(robot: &impl Kinematics<D>) -> Self {
        let n = robot.edge_points();
        StepGuard {
            next: Config::new(Vector::<D>::zeros(), vec![0.0; robot.joint_count()]),
            next_points: vec![Vector::<D>::zeros(); n],
            accel: vec![0.0; n],
            max_halvings: 30,
        }
    }

    /// The configuration after the last certified step.
    pub fn next(&self) -> &Config<D> {
        &self.next
    }

    /// Edge points after the last certified step.
    pub fn next_points(&self) -> &[Vector<D>] {
        &self.next_points
    }

    /// Whether the step to `next_points` is certified (the bound in the module docs), with the
    /// acceleration bounds already in `self.accel`.
    fn tube_ok(
        &self,
        robot: &impl Kinematics<D>,
        points: &[Vector<D>],
        ell: &impl SafeSet<D>,
        dt: f64,
    ) -> bool {
        // written so that NaN (an overflowed pose or bound) fails every test: fail closed
        for i in 0..points.len() {
            let x1 = &self.next_points[i];
            // each point keeps its own body inside (`point_radius`, 0 in the paper's case)
            let r = robot.point_radius(i);
            if !(ell.slack(x1, r) >= 0.0) {
                return false;
            }
            let eps = self.accel[i] * dt * dt / 8.0;
            if !(eps >= 0.0 && eps.is_finite()) {
                return false;
            }
            if eps > 0.0 {
                let c0 = ell.clearance_bound(&points[i]);
                let c1 = ell.clearance_bound(x1);
                if !(c0.min(c1) >= eps + r) || c0.is_nan() || c1.is_nan() {
                    return false;
                }
            }
        }
        true
    }

    /// Certifies holding `u` for `dt` from `q` (whose edge points are `points`) inside `ell`,
    /// halving `u` in place until the certificate holds. Afterwards [`next`](Self::next) holds
    /// the configuration at the end of the step.
    pub fn certify(
        &mut self,
        robot: &impl Kinematics<D>,
        q: &Config<D>,
        points: &[Vector<D>],
        u: &mut [f64],
        ell: &impl SafeSet<D>,
        dt: f64,
    ) -> StepOutcome {
        self.certify_with(robot, q, points, u, ell, &mut [], dt)
    }

    /// [`certify`](Self::certify) with the barriers of constraint `providers` too: a step is
    /// certified only when each provider certifies it as well
    /// ([`ConstraintProvider::certify`], e.g. every self-collision pair over the whole step).
    #[allow(clippy::too_many_arguments)]
    pub fn certify_with(
        &mut self,
        robot: &impl Kinematics<D>,
        q: &Config<D>,
        points: &[Vector<D>],
        u: &mut [f64],
        ell: &impl SafeSet<D>,
        providers: &mut [&mut dyn ConstraintProvider<D>],
        dt: f64,
    ) -> StepOutcome {
        for halvings in 0..=self.max_halvings {
            self.next.copy_from(q);
            robot.integrate(&mut self.next, u, dt);
            robot.positions(&self.next, &mut self.next_points);
            robot.acceleration_bounds(q, u, dt, &mut self.accel);
            if self.tube_ok(robot, points, ell, dt)
                && providers
                    .iter_mut()
                    .all(|p| p.certify(points, &self.next_points, &self.accel, dt))
            {
                return if halvings == 0 {
                    StepOutcome::Full
                } else {
                    StepOutcome::Scaled(halvings)
                };
            }
            for v in u.iter_mut() {
                *v *= 0.5;
            }
        }
        u.fill(0.0);
        self.next.copy_from(q);
        self.next_points.copy_from_slice(points);
        StepOutcome::Stopped
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Ellipsoid;
    use crate::kinematics::Rod;
    use nalgebra::{Matrix2, Vector2};

    /// NaN compared false in every test of the certificate, so an overflowed pose was
    /// certified "full": it must stop.
    #[test]
    fn a_non_finite_step_is_never_certified() {
        let rod = Rod::new(1.0).unwrap();
        let ell = Ellipsoid::new(Vector2::new(0.0, 0.5), Matrix2::identity() * 0.25).unwrap();
        let mut g = StepGuard::new(&rod);
        let q = Config::new(Vector2::new(0.0, 0.0), vec![0.0]);
        let mut pts = vec![Vector2::zeros(); 2];
        rod.positions(&q, &mut pts);
        let mut u = [0.1, 0.0, 0.1];
        assert_eq!(
            g.certify(&rod, &q, &pts, &mut u, &ell, 0.01),
            StepOutcome::Full
        );
        let bad = Config::new(Vector2::new(f64::NAN, 0.0), vec![0.0]);
        rod.positions(&bad, &mut pts);
        let mut u = [0.1, 0.0, 0.1];
        assert_eq!(
            g.certify(&rod, &bad, &pts, &mut u, &ell, 0.01),
            StepOutcome::Stopped
        );
        assert_eq!(u, [0.0; 3]);
        let mut u = [f64::INFINITY, 0.0, 0.0];
        rod.positions(&q, &mut pts);
        assert_eq!(
            g.certify(&rod, &q, &pts, &mut u, &ell, 0.01),
            StepOutcome::Stopped
        );
    }
}
