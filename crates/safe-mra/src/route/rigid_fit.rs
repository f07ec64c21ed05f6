//! Whether the robot's rigid part fits in two safe sets at once: a necessary condition for a
//! transition state, decided before the transition SQP is run.
//!
//! A transition state between two regions puts every edge point `i` inside both safe sets with
//! `slack(x_i, r_i) >= margin` ([`crate::transition`]). The edge points no joint moves relative
//! to the base (the *rigid* points: the base, a mast, a torso without a joint) only translate
//! with the base along the axes it drives, so a transition state exists only if some
//! translation `t` of them keeps
//! `F(t) = min over sets S, rigid points k of S.slack(c_k + t, r_k) >= margin`.
//! Every safe set's barriers are concave (a polytope's faces are linear, an ellipsoid's
//! barrier is a concave quadratic), so `F` is concave, and each barrier's tangent plane at any
//! point bounds it from above. Kelley's cutting planes then give both answers with
//! certificates: the largest `s` below every tangent plane collected so far (a small QP over
//! `(t, s)` with `t` in the workspace's box) bounds `max F` from above, so a bound below the
//! margin proves that no transition state exists; a `t` with `F(t) >= margin` proves only
//! that the rigid part fits, and the SQP is run. For polytopes the tangent planes are the
//! faces themselves, so one cut round decides.
//!
//! Why: in 3D most candidate edges whose overlap is deep enough for a point fail in the SQP,
//! each after every pose template has run its trust region down (1.8 ms a failed edge against
//! 0.17 ms a found one, `bench --regrow mra3d`); most of them fail because the robot's base
//! and mast do not fit where the two regions overlap, which this test finds in microseconds.

use crate::geometry::{SafeSet, Vector};
use crate::kinematics::{Config, Kinematics};
use mra_qp::{Problem, QpWorkspace, Status};

/// Cut rounds at most for curved sets before the test gives up (and the SQP decides).
pub const MAX_ROUNDS: usize = 24;

/// What the bound must fall below the margin by to refuse (covers the QP's regularization).
pub const REFUSE_TOLERANCE: f64 = 1e-6;

/// The robot's rigid points and the room the base has, for [`RigidFit::fits`].
#[derive(Clone, Debug)]
pub struct RigidFit<const D: usize> {
    /// Each rigid edge point's position at the reference configuration, with its radius.
    points: Vec<(Vector<D>, f64)>,
    /// The axes the base drives (the coordinates of `t`).
    driven: Vec<usize>,
    /// Where the base may translate along each driven axis.
    lower: Vec<f64>,
    upper: Vec<f64>,
    qp: QpWorkspace,
    a: Vec<f64>,
    b: Vec<f64>,
}

impl<const D: usize> RigidFit<D> {
    /// The rigid points of `robot` at `q` (found by [`rigid_edge_points`]), with the base free
    /// to translate so that it stays within `[lower, upper]` on its driven axes.
    pub fn new(
        robot: &impl Kinematics<D>,
        q: &Config<D>,
        lower: &Vector<D>,
        upper: &Vector<D>,
    ) -> Self {
        let mut pts = vec![Vector::<D>::zeros(); robot.edge_points()];
        robot.positions(q, &mut pts);
        let points = rigid_edge_points(robot, q)
            .into_iter()
            .map(|i| (pts[i], robot.point_radius(i)))
            .collect();
        let lo = *lower - q.base;
        let hi = *upper - q.base;
        Self::from_points(points, robot.base_axes().to_vec(), &lo, &hi)
    }

    /// Points `(position, radius)` that translate together along `driven` by at least `lower`
    /// and at most `upper`.
    fn from_points(
        points: Vec<(Vector<D>, f64)>,
        driven: Vec<usize>,
        lower: &Vector<D>,
        upper: &Vector<D>,
    ) -> Self {
        let lower = driven.iter().map(|&k| lower[k]).collect();
        let upper = driven.iter().map(|&k| upper[k]).collect();
        RigidFit {
            points,
            driven,
            lower,
            upper,
            qp: QpWorkspace::new(4, 64),
            a: Vec::new(),
            b: Vec::new(),
        }
    }

    /// `F(t)` of the module docs: the smallest slack of a rigid point translated by `t`.
    fn value<S: SafeSet<D>>(&self, sets: &[&S], t: &Vector<D>) -> f64 {
        sets.iter()
            .flat_map(|s| self.points.iter().map(move |(c, r)| s.slack(&(c + t), *r)))
            .fold(f64::INFINITY, f64::min)
    }

    /// Whether the rigid points may fit in every set of `sets` with `margin` (module docs):
    /// `false` only when a cutting-plane bound proves they cannot.
    pub fn fits<S: SafeSet<D>>(&mut self, sets: &[&S], margin: f64) -> bool {
        if self.points.is_empty() {
            return true;
        }
        let mut t = Vector::<D>::zeros();
        if self.driven.is_empty() {
            return self.value(sets, &t) >= margin;
        }
        let n = self.driven.len();
        self.a.clear();
        self.b.clear();
        let mut x = [0.0; 4];
        let mut target = [0.0; 4];
        let mut weights = [1e-6; 4];
        let (mut lo, mut hi) = ([f64::NEG_INFINITY; 4], [f64::INFINITY; 4]);
        lo[..n].copy_from_slice(&self.lower);
        hi[..n].copy_from_slice(&self.upper);
        if (0..n).any(|k| !(lo[k] <= hi[k])) {
            return false;
        }
        // maximize s (a far target with unit weight), t held near 0 by a tiny weight
        target[n] = 1e3;
        weights[n] = 1.0;
        for _ in 0..MAX_ROUNDS {
            // tangent planes at t: s <= H_j(c_k + t) - m_S(r_k) + g_j . (t' - t)
            for s in sets {
                for (c, r) in &self.points {
                    let at = c + t;
                    let m = s.barrier_margin(*r);
                    for j in 0..s.barriers() {
                        let (h, g) = s.barrier_and_gradient(j, &at);
                        let mut dot = 0.0;
                        for &k in &self.driven {
                            self.a.push(g[k]);
                            dot += g[k] * t[k];
                        }
                        self.a.push(-1.0);
                        self.b.push(-(h - m - dot));
                    }
                }
            }
            let p = Problem::new(&target[..=n], &self.a, &self.b)
                .with_weights(&weights[..=n])
                .with_bounds(&lo[..=n], &hi[..=n]);
            self.qp.reset_warm_start();
            match self.qp.solve(&p, &mut x[..=n]) {
                Ok(Status::Optimal) => {}
                // inconclusive: let the SQP decide
                _ => return true,
            }
            if !x[..=n].iter().all(|v| v.is_finite()) {
                return true;
            }
            if x[n] < margin - REFUSE_TOLERANCE {
                return false;
            }
            for (col, &k) in self.driven.iter().enumerate() {
                t[k] = x[col];
            }
            if self.value(sets, &t) >= margin {
                return true;
            }
        }
        true
    }
}

/// The edge points whose offset from the base no joint changes: compared over 16 random
/// configurations within the joint limits (to 1e-9 of the reach).
pub fn rigid_edge_points<const D: usize>(robot: &impl Kinematics<D>, q: &Config<D>) -> Vec<usize> {
    let n = robot.edge_points();
    let mut rng = crate::rng::SplitMix::new(0xb0d1);
    let mut reference = vec![Vector::<D>::zeros(); n];
    robot.positions(q, &mut reference);
    let mut fixed = vec![true; n];
    let mut pts = vec![Vector::<D>::zeros(); n];
    let tol = 1e-9 * robot.reach().max(1.0);
    let mut sample = q.clone();
    for _ in 0..16 {
        for (j, v) in sample.joints.iter_mut().enumerate() {
            let [lo, hi] = robot.joint_limits(j);
            let (lo, hi) = (lo.max(-4.0), hi.min(4.0));
            *v = rng.range(lo, hi.max(lo));
        }
        robot.positions(&sample, &mut pts);
        for i in 0..n {
            if ((pts[i] - sample.base) - (reference[i] - q.base)).norm() > tol {
                fixed[i] = false;
            }
        }
    }
    (0..n).filter(|&i| fixed[i]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Ellipsoid, Polytope};
    use crate::rng::SplitMix;
    use nalgebra::{Matrix2, Vector2};

    /// The largest `F(t)` over a grid of translations in `[-1.5, 1.5]^2`, step 0.01 (an
    /// independent search: `F` is 1-Lipschitz for polytopes, so the grid is within 0.0071 of
    /// the true maximum).
    fn grid_max<S: SafeSet<2>>(fit: &RigidFit<2>, sets: &[&S]) -> f64 {
        let mut best = f64::NEG_INFINITY;
        for i in 0..=300 {
            for j in 0..=300 {
                let t = Vector2::new(-1.5 + 0.01 * i as f64, -1.5 + 0.01 * j as f64);
                best = best.max(fit.value(sets, &t));
            }
        }
        best
    }

    /// The margin the tests ask for.
    const MARGIN: f64 = 0.02;

    /// Random rigid points free to translate in `[-1.5, 1.5]^2`: the grid's best `F` for
    /// `sets` and the test's answer.
    fn decide<S: SafeSet<2>>(sets: &[&S], rng: &mut SplitMix) -> (f64, bool) {
        let (lo, hi) = (Vector2::repeat(-1.5), Vector2::repeat(1.5));
        let mut fit = RigidFit::from_points(random_points(rng), vec![0, 1], &lo, &hi);
        (grid_max(&fit, sets), fit.fits(sets, MARGIN))
    }

    fn random_points(rng: &mut SplitMix) -> Vec<(Vector2<f64>, f64)> {
        let n = 1 + (rng.range(0.0, 3.0) as usize).min(2);
        (0..n)
            .map(|_| {
                let c = Vector2::new(rng.range(-0.4, 0.4), rng.range(-0.4, 0.4));
                (c, rng.range(0.0, 0.1))
            })
            .collect()
    }

    /// Random polygons (8 faces around a random centre) and rigid point sets: the test refuses
    /// exactly where no translation on a fine grid fits (polytopes: one cut round decides), and
    /// never where one does.
    #[test]
    fn polytopes_refused_exactly_where_no_translation_fits() {
        let mut rng = SplitMix::new(11);
        let (mut refused, mut fitted) = (0, 0);
        for case in 0..80 {
            let mut sets = Vec::new();
            for _ in 0..2 {
                let mut p = Polytope::<2>::new();
                let c = Vector2::new(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5));
                for f in 0..8 {
                    let a = f as f64 * std::f64::consts::TAU / 8.0 + rng.range(-0.2, 0.2);
                    let n = Vector2::new(a.cos(), a.sin());
                    p.push(n, n.dot(&c) + rng.range(0.1, 0.8));
                }
                sets.push(p);
            }
            let refs: Vec<&Polytope<2>> = sets.iter().collect();
            let (best, fits) = decide(&refs, &mut rng);
            if fits {
                fitted += 1;
                assert!(
                    best >= MARGIN - 0.008,
                    "case {case}: fits, but the grid's best is {best}"
                );
            } else {
                refused += 1;
                assert!(
                    best < MARGIN,
                    "case {case}: refused, but the grid finds {best}"
                );
            }
        }
        assert!(
            refused >= 10 && fitted >= 10,
            "{refused} refused, {fitted} fitted"
        );
    }

    /// The same with ellipsoids (curved: several cut rounds): never refused where a
    /// translation fits, and refused where none comes near.
    #[test]
    fn ellipsoids_never_refused_where_a_translation_fits() {
        let mut rng = SplitMix::new(12);
        let (mut refused, mut clearly_out) = (0, 0);
        for case in 0..80 {
            let sets: Vec<Ellipsoid<2>> = (0..2)
                .map(|_| {
                    let c = Vector2::new(rng.range(-0.6, 0.6), rng.range(-0.6, 0.6));
                    let a = rng.range(0.0, 3.0);
                    let (s1, s2) = (rng.range(0.2, 0.9), rng.range(0.1, 0.5));
                    let r = Matrix2::new(a.cos(), -a.sin(), a.sin(), a.cos());
                    let d = Matrix2::new(1.0 / (s1 * s1), 0.0, 0.0, 1.0 / (s2 * s2));
                    Ellipsoid::new(c, r * d * r.transpose()).expect("positive definite")
                })
                .collect();
            let refs: Vec<&Ellipsoid<2>> = sets.iter().collect();
            let (best, fits) = decide(&refs, &mut rng);
            if !fits {
                refused += 1;
                assert!(
                    best < MARGIN,
                    "case {case}: refused, but the grid finds {best}"
                );
            }
            if best < MARGIN - 0.1 {
                clearly_out += 1;
                assert!(
                    !fits,
                    "case {case}: the grid's best is {best}, far below the margin"
                );
            }
        }
        assert!(
            refused >= 10 && clearly_out >= 5,
            "{refused} refused, {clearly_out} far out"
        );
    }
}
