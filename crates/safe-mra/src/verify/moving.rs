//! Safety in a moving world (issue 24), checked independently of the controller.
//!
//! # What safe means when obstacles move
//! A robot cannot always escape an obstacle faster than itself. A run is safe when every
//! contact between a body and a moving obstacle (clearance beyond both radii below zero, at a
//! sample or anywhere between two, by the bound below) is **excused**, and a contact is excused
//! only when both hold:
//! 1. the robot did not move into it: at a sample, the body's closest point is not moving
//!    toward the obstacle (`n . v <= 1e-9` m/s toward it, `n` the direction between the closest
//!    points); between samples, the body did not move at all over that step;
//! 2. the obstacle was faster than the robot can flee: its speed exceeds
//!    `controller.max_base_speed` (without a speed limit, no contact is excused).
//!
//! Every other contact makes the run unsafe. An obstacle within what the robot can outrun must
//! therefore never touch it, and a faster one may only run into a robot that is standing
//! still or moving away.
//!
//! # The distances
//! Computed here, not with the controller's closest-point code: the distance of two segments
//! is the minimum over the first segment's parameter of a point-to-segment distance, a convex
//! function, bracketed by golden-section search and bounded below by its Lipschitz constant
//! times the bracket (a certified lower bound, as everything the verifier reports). Between
//! samples, every pair of points of the body and the obstacle moves apart by at most the
//! body's largest end displacement (plus the acceleration bound `eps` off the chord) and the
//! obstacle's displacement, so the clearance over the step is at least
//! `(d(0) + d(dt) - L) / 2 - r`.

use crate::control::{MovingObstacle, MovingShape};
use nalgebra::SVector;

/// Distance from `x` to the segment `[a, b]`.
fn point_segment<const D: usize>(
    x: &SVector<f64, D>,
    a: &SVector<f64, D>,
    b: &SVector<f64, D>,
) -> f64 {
    (x - a.lerp(b, point_parameter(x, a, b))).norm()
}

/// A certified lower bound on the distance between segments `[p0, p1]` and `[q0, q1]`, and
/// the point of the first segment where it is reached (approximately).
pub fn segment_distance<const D: usize>(
    p0: &SVector<f64, D>,
    p1: &SVector<f64, D>,
    q0: &SVector<f64, D>,
    q1: &SVector<f64, D>,
) -> (f64, SVector<f64, D>) {
    distance_along(p0, p1, |x| point_segment(x, q0, q1))
}

/// Distance from `x` to the box `[lo, hi]`.
fn point_box<const D: usize>(
    x: &SVector<f64, D>,
    lo: &SVector<f64, D>,
    hi: &SVector<f64, D>,
) -> f64 {
    let mut g2 = 0.0;
    for k in 0..D {
        let g = (lo[k] - x[k]).max(x[k] - hi[k]).max(0.0);
        g2 += g * g;
    }
    g2.sqrt()
}

/// A certified lower bound on the distance between the segment `[p0, p1]` and the obstacle's
/// core at time `t` (a capsule's axis, a box), with the segment's point where it is reached
/// (approximately) and the core's point nearest to that.
pub fn core_distance<const D: usize>(
    p0: &SVector<f64, D>,
    p1: &SVector<f64, D>,
    ob: &MovingObstacle<D>,
    t: f64,
) -> (f64, SVector<f64, D>, SVector<f64, D>) {
    let (c0, c1) = ob.core_at(t);
    match ob.shape {
        MovingShape::Capsule { .. } => {
            let (d, p) = segment_distance(p0, p1, &c0, &c1);
            (d, p, c0.lerp(&c1, point_parameter(&p, &c0, &c1)))
        }
        MovingShape::Box { .. } => {
            let (d, p) = distance_along(p0, p1, |x| point_box(x, &c0, &c1));
            (d, p, p.sup(&c0).inf(&c1))
        }
    }
}

/// A certified lower bound on `min_s dist(p0 + s (p1 - p0))` for the distance `dist` to a
/// convex set (1-Lipschitz and convex, so convex along the segment), and the segment's point
/// where it is reached (approximately).
fn distance_along<const D: usize>(
    p0: &SVector<f64, D>,
    p1: &SVector<f64, D>,
    dist: impl Fn(&SVector<f64, D>) -> f64,
) -> (f64, SVector<f64, D>) {
    let f = |s: f64| dist(&p0.lerp(p1, s));
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let g = (5.0_f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..80 {
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    // the convex f is |p1 - p0|-Lipschitz: its minimum over the bracket and both ends
    let lip = (p1 - p0).norm();
    let candidates = [(0.0, f(0.0)), (1.0, f(1.0)), (x1, f1), (x2, f2)];
    let (s, best) = candidates
        .iter()
        .copied()
        .fold((0.0, f64::INFINITY), |a, c| if c.1 < a.1 { c } else { a });
    let inside = f(lo).min(f(hi)) - lip * (hi - lo);
    let low = best.min(inside).min(f(0.0)).min(f(1.0));
    (low, p0.lerp(p1, s))
}

/// What the moving-obstacle check found.
#[derive(Clone, Debug, PartialEq)]
pub struct MovingVerdict {
    /// The smallest clearance of any body from any moving obstacle at the samples (m).
    pub min_clearance: f64,
    /// Its lower bound over the motion between samples (m).
    pub min_clearance_continuous: f64,
    /// Samples or steps with a contact that is not excused (see the module docs).
    pub contacts: usize,
    /// Contacts excused: an obstacle faster than the robot can flee ran into it while it stood
    /// or moved away.
    pub excused: usize,
}

/// The independent moving-obstacle check of a run (see the module docs).
pub struct MovingCheck<'a, const D: usize> {
    obstacles: &'a [MovingObstacle<D>],
    bodies: Vec<(usize, usize, f64)>,
    flee_speed: f64,
    verdict: MovingVerdict,
}

impl<'a, const D: usize> MovingCheck<'a, D> {
    /// Checks `bodies` (`(edge point, edge point, radius)`) against `obstacles`; the robot
    /// can flee at `flee_speed` m/s (infinite: no contact is excused).
    pub fn new(
        obstacles: &'a [MovingObstacle<D>],
        bodies: Vec<(usize, usize, f64)>,
        flee_speed: f64,
    ) -> Self {
        MovingCheck {
            obstacles,
            bodies,
            flee_speed,
            verdict: MovingVerdict {
                min_clearance: f64::INFINITY,
                min_clearance_continuous: f64::INFINITY,
                contacts: 0,
                excused: 0,
            },
        }
    }

    /// One step: the edge points `before` at `t - dt` and `after` at `t`, each point within
    /// `eps` of its chord between (`dt = 0`: the start alone).
    pub fn check(
        &mut self,
        t: f64,
        dt: f64,
        before: &[SVector<f64, D>],
        after: &[SVector<f64, D>],
        eps: &[f64],
    ) {
        let mut contact = false;
        let mut excusable = true;
        for &(a, b, r) in &self.bodies {
            let moved = if dt > 0.0 {
                (after[a] - before[a])
                    .norm()
                    .max((after[b] - before[b]).norm())
            } else {
                0.0
            };
            for ob in self.obstacles {
                let rr = r + ob.radius();
                let (d1, p, qc) = core_distance(&after[a], &after[b], ob, t);
                let c1 = d1 - rr;
                let fast = ob.motion.max_speed() > self.flee_speed;
                self.verdict.min_clearance = self.verdict.min_clearance.min(c1);
                let mut low = c1;
                if dt > 0.0 {
                    let d0 = core_distance(&before[a], &before[b], ob, t - dt).0;
                    let drift = (ob.motion.offset(t) - ob.motion.offset(t - dt)).norm();
                    let bend = eps[a].max(eps[b]);
                    low = low.min(0.5 * (d0 + d1 - moved - drift) - bend - rr);
                }
                if !(low.is_finite()) {
                    low = f64::NEG_INFINITY;
                }
                self.verdict.min_clearance_continuous =
                    self.verdict.min_clearance_continuous.min(low);
                if low < 0.0 {
                    contact = true;
                    // did the robot move into it? its closest point's velocity toward the
                    // obstacle over the step (its chord), or any motion between samples
                    let toward = if dt > 0.0 {
                        let n = (p - qc).normalize();
                        let s = point_parameter(&p, &after[a], &after[b]);
                        let v = (after[a] - before[a]).lerp(&(after[b] - before[b]), s) / dt;
                        // NaN (the axes meet) counts as toward: fail closed
                        !(n.dot(&v) >= -1e-9) || (c1 >= 0.0 && moved > 1e-12)
                    } else {
                        false
                    };
                    excusable &= fast && !toward;
                }
            }
        }
        if contact {
            if excusable {
                self.verdict.excused += 1;
            } else {
                self.verdict.contacts += 1;
            }
        }
    }

    /// What was found.
    pub fn verdict(&self) -> MovingVerdict {
        self.verdict.clone()
    }
}

/// The parameter of the point of `[a, b]` closest to `x`.
fn point_parameter<const D: usize>(
    x: &SVector<f64, D>,
    a: &SVector<f64, D>,
    b: &SVector<f64, D>,
) -> f64 {
    let d = b - a;
    let len2 = d.norm_squared();
    if len2 > 0.0 {
        ((x - a).dot(&d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::Motion;
    use nalgebra::Vector3;

    #[test]
    fn the_segment_distance_is_a_lower_bound_close_to_the_exact_one() {
        let mut rng = crate::rng::SplitMix::new(7);
        for _ in 0..2000 {
            let mut v = || {
                Vector3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                )
            };
            let (p0, p1, q0, q1) = (v(), v(), v(), v());
            let (low, _) = segment_distance(&p0, &p1, &q0, &q1);
            // the controller's closest points (another method) give the exact distance
            let (s, t) = crate::control::provider::closest_parameters(&p0, &p1, &q0, &q1);
            let exact = (p0.lerp(&p1, s) - q0.lerp(&q1, t)).norm();
            assert!(
                low <= exact + 1e-12 && low >= exact - 1e-9,
                "{low} vs {exact}"
            );
        }
    }

    #[test]
    fn a_fast_obstacle_hitting_a_standing_robot_is_excused_a_slow_one_is_not() {
        let ob = |speed: f64| {
            let c = Vector3::new(0.0, -1.0, 0.0);
            MovingObstacle::capsule(c, c, 0.2, Motion::Velocity(Vector3::new(0.0, speed, 0.0)))
        };
        let p = [Vector3::new(0.0, 0.0, 0.0)];
        for (speed, excused) in [(2.0, true), (0.5, false)] {
            let obs = [ob(speed)];
            let mut c = MovingCheck::new(&obs, vec![(0, 0, 0.1)], 1.0);
            // as the sphere's centre comes within 0.1 m of the robot's point
            let t = 0.9 / speed;
            c.check(t, 0.01, &p, &p, &[0.0]);
            let v = c.verdict();
            assert!(v.min_clearance < 0.0);
            assert_eq!(
                (v.excused, v.contacts),
                if excused { (1, 0) } else { (0, 1) }
            );
        }
        // the robot moving into a fast one is not excused either
        let obs = [ob(2.0)];
        let mut c = MovingCheck::new(&obs, vec![(0, 0, 0.1)], 1.0);
        let before = [Vector3::new(0.0, 0.05, 0.0)];
        c.check(0.45, 0.01, &before, &p, &[0.0]);
        assert_eq!(c.verdict().contacts, 1);
    }
}
