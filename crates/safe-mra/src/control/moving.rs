//! Moving obstacles (issue 24): spheres and capsules translating along a known motion (a
//! constant velocity, or a piecewise-linear path held after its last time), kept apart from
//! every body of the robot by a time-varying barrier per (body, obstacle) pair:
//!
//! ```text
//! h(x, t) = dist(segment_body(x), segment_obstacle(t)) - r_body - r_obstacle - margin
//! dh/dt   = n . (v_p - v_q)            (n: from the obstacle's closest point to the body's)
//! ```
//!
//! with `v_q` the obstacle's velocity. The CBF condition `dh/dt >= -alpha h` is then
//! `n . v_p >= -alpha h + n . v_q + e`, still linear in the input: the obstacle's motion moves to
//! the right-hand side. `e >= 0` is the robust term for a speed known only to within `e` m/s
//! (a sensor's estimate). A provider row's right-hand side is `-alpha h_row`, so the row
//! reports `h_row = h - (n . v_q + e) / alpha`: an obstacle coming closer tightens the row
//! before it is near.
//!
//! # Between samples
//! Over a held step of length `dt` the body's ends move by at most `D_b` (their chords; plus
//! `A dt^2 / 8` off the chord for an acceleration bound `A`) and the obstacle by `D_o` (its
//! motion over the step, exact). Every pair of points of the two segments then moves apart by at
//! most `L = D_b + D_o`, so the distance at any time in the step is at least
//! `(d(0) + d(dt) - L) / 2` (each point pair's distance is `L/dt`-Lipschitz in time: its lower
//! envelope from both ends meets there). The guard certifies a step when that, less the bodies'
//! radii and the margin, is `>= 0` for every pair, checked for every pair whose bounding
//! spheres come that close.
//!
//! # When the robot cannot flee
//! An obstacle faster than the robot may catch it: the QP is then infeasible and the filter
//! stops the robot (the step guard's answer, too). What the verifier counts as safe in a moving
//! world is in [`crate::verify::moving`].

use super::provider::{Capsule, ConstraintProvider, KeptRows, ProvidedRow, closest_parameters};
use crate::error::{Error, Result};
use crate::geometry::Vector;

/// How an obstacle translates over time.
#[derive(Clone, Debug, PartialEq)]
pub enum Motion<const D: usize> {
    /// `offset(t) = v t`.
    Velocity(Vector<D>),
    /// Piecewise-linear through `(t_k, offset_k)` (times increasing), held before the first
    /// time and after the last.
    Path(Vec<(f64, Vector<D>)>),
}

impl<const D: usize> Motion<D> {
    /// A path through `points` (times strictly increasing, every value finite).
    pub fn path(points: Vec<(f64, Vector<D>)>) -> Result<Self> {
        if points.is_empty() {
            return Err(Error::invalid("motion.path", "needs at least one point"));
        }
        for (k, (t, x)) in points.iter().enumerate() {
            if !t.is_finite() || x.iter().any(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    format!("motion.path[{k}]"),
                    "must be finite",
                ));
            }
            if k > 0 && !(*t > points[k - 1].0) {
                return Err(Error::invalid(
                    format!("motion.path[{k}]"),
                    format!("time {t} does not follow {}", points[k - 1].0),
                ));
            }
        }
        Ok(Motion::Path(points))
    }

    /// The translation at time `t`.
    pub fn offset(&self, t: f64) -> Vector<D> {
        match self {
            Motion::Velocity(v) => v * t,
            Motion::Path(p) => {
                let k = p.partition_point(|(tk, _)| *tk <= t);
                if k == 0 {
                    p[0].1
                } else if k == p.len() {
                    p[k - 1].1
                } else {
                    let (t0, x0) = &p[k - 1];
                    let (t1, x1) = &p[k];
                    x0.lerp(x1, (t - t0) / (t1 - t0))
                }
            }
        }
    }

    /// The velocity at time `t` (a path's segment's; at a corner, the one after it).
    pub fn velocity(&self, t: f64) -> Vector<D> {
        match self {
            Motion::Velocity(v) => *v,
            Motion::Path(p) => {
                let k = p.partition_point(|(tk, _)| *tk <= t);
                if k == 0 || k == p.len() {
                    Vector::<D>::zeros()
                } else {
                    let (t0, x0) = &p[k - 1];
                    let (t1, x1) = &p[k];
                    (x1 - x0) / (t1 - t0)
                }
            }
        }
    }

    /// The largest speed the motion reaches.
    pub fn max_speed(&self) -> f64 {
        match self {
            Motion::Velocity(v) => v.norm(),
            Motion::Path(p) => p
                .windows(2)
                .map(|w| (w[1].1 - w[0].1).norm() / (w[1].0 - w[0].0))
                .fold(0.0, f64::max),
        }
    }
}

/// The shape of a moving obstacle at time 0.
#[derive(Clone, Debug, PartialEq)]
pub enum MovingShape<const D: usize> {
    /// A capsule of `radius` around the segment `[a, b]` (a sphere when `a == b`).
    Capsule {
        /// One end of the axis (the centre of a sphere).
        a: Vector<D>,
        /// The other end.
        b: Vector<D>,
        /// Radius (m).
        radius: f64,
    },
    /// An axis-aligned box `[min, max]` (a box sliding across a table); it translates, never
    /// turns, so it stays axis-aligned.
    Box {
        /// Lower corner.
        min: Vector<D>,
        /// Upper corner.
        max: Vector<D>,
    },
}

/// A moving obstacle: its shape at time 0 and how it translates.
#[derive(Clone, Debug, PartialEq)]
pub struct MovingObstacle<const D: usize> {
    /// The shape at time 0.
    pub shape: MovingShape<D>,
    /// How it translates.
    pub motion: Motion<D>,
}

impl<const D: usize> MovingObstacle<D> {
    /// A capsule of `radius` around `[a, b]` (a sphere when `a == b`).
    pub fn capsule(a: Vector<D>, b: Vector<D>, radius: f64, motion: Motion<D>) -> Self {
        MovingObstacle {
            shape: MovingShape::Capsule { a, b, radius },
            motion,
        }
    }

    /// The axis-aligned box `[min, max]`.
    pub fn aabb(min: Vector<D>, max: Vector<D>, motion: Motion<D>) -> Self {
        MovingObstacle {
            shape: MovingShape::Box { min, max },
            motion,
        }
    }

    /// The radius around the shape's core (a capsule's; 0 for a box).
    pub fn radius(&self) -> f64 {
        match &self.shape {
            MovingShape::Capsule { radius, .. } => *radius,
            MovingShape::Box { .. } => 0.0,
        }
    }

    /// The ends of the core at time `t`: a capsule's axis, a box's lower and upper corners.
    pub fn core_at(&self, t: f64) -> (Vector<D>, Vector<D>) {
        let o = self.motion.offset(t);
        match &self.shape {
            MovingShape::Capsule { a, b, .. } => (a + o, b + o),
            MovingShape::Box { min, max } => (min + o, max + o),
        }
    }

    /// The centre and radius of a ball holding the whole obstacle at time `t`.
    pub fn bounding_ball(&self, t: f64) -> (Vector<D>, f64) {
        let (p, q) = self.core_at(t);
        ((p + q) * 0.5, (q - p).norm() * 0.5 + self.radius())
    }

    /// The point of the obstacle's core (its ends `c0`, `c1` at some time, [`Self::core_at`])
    /// closest to the segment `[p0, p1]`: the segment's parameter and the core's point.
    fn closest_to(
        &self,
        p0: &Vector<D>,
        p1: &Vector<D>,
        (c0, c1): &(Vector<D>, Vector<D>),
    ) -> (f64, Vector<D>) {
        match &self.shape {
            MovingShape::Capsule { .. } => {
                let (s, u) = closest_parameters(p0, p1, c0, c1);
                (s, c0.lerp(c1, u))
            }
            MovingShape::Box { .. } => segment_box_closest(p0, p1, c0, c1),
        }
    }
}

/// The point of the segment `[p0, p1]` closest to the box `[lo, hi]`: its parameter `s` and the
/// box's point nearest to it. Exact: the squared distance from `p(s)` to the box is convex and
/// piecewise quadratic in `s`, quadratic between the (at most `2 D`) parameters where `p(s)`
/// crosses a face's plane, so the minimum is the best of each piece's own minimum. On a segment
/// that meets the box, a parameter inside it (distance 0).
pub fn segment_box_closest<const D: usize>(
    p0: &Vector<D>,
    p1: &Vector<D>,
    lo: &Vector<D>,
    hi: &Vector<D>,
) -> (f64, Vector<D>) {
    // the pieces' ends: 0, 1 and every face-plane crossing between (at most 2 D + 2 of them,
    // on the stack: the planar and spatial cases)
    const { assert!(D <= 3, "boxes in at most three dimensions") };
    let d = p1 - p0;
    let mut cuts = [0.0_f64; 8];
    let mut n = 0;
    for k in 0..D {
        if d[k] != 0.0 {
            for face in [lo[k], hi[k]] {
                let s = (face - p0[k]) / d[k];
                if s > 0.0 && s < 1.0 {
                    cuts[n] = s;
                    n += 1;
                }
            }
        }
    }
    cuts[n] = 0.0;
    cuts[n + 1] = 1.0;
    let cuts = &mut cuts[..n + 2];
    cuts.sort_unstable_by(f64::total_cmp);
    let gap2 = |s: f64| {
        let x = p0 + d * s;
        (x - x.sup(lo).inf(hi)).norm_squared()
    };
    let (mut best_s, mut best) = (0.0, gap2(0.0));
    for w in cuts.windows(2) {
        let (s0, s1) = (w[0], w[1]);
        // on the piece, each axis is below, inside or above its slab throughout: the squared
        // gap is sum_k (p0_k + d_k s - face_k)^2 over the axes outside
        let mid = p0 + d * (0.5 * (s0 + s1));
        let (mut a, mut b) = (0.0, 0.0);
        for k in 0..D {
            let face = if mid[k] < lo[k] {
                lo[k]
            } else if mid[k] > hi[k] {
                hi[k]
            } else {
                continue;
            };
            a += d[k] * d[k];
            b += d[k] * (p0[k] - face);
        }
        let s = if a > 0.0 { (-b / a).clamp(s0, s1) } else { s0 };
        for s in [s, s1] {
            let g = gap2(s);
            if g < best {
                (best_s, best) = (s, g);
            }
        }
    }
    let x = p0 + d * best_s;
    (best_s, x.sup(lo).inf(hi))
}

/// Where an obstacle is at the step's time: computed once per step ([`MovingObstacles::at_time`])
/// for all the bodies.
#[derive(Clone, Copy, Debug)]
struct ObstacleNow<const D: usize> {
    /// The core's ends.
    core: (Vector<D>, Vector<D>),
    /// Its bounding ball.
    center: Vector<D>,
    ball: f64,
    /// Its velocity.
    v: Vector<D>,
    /// Its speed.
    speed: f64,
    /// How far from its centre a body's ball may be and still get a row: its ball, the
    /// activation distance, the margin and what it may close in `1 / alpha` seconds (set by
    /// [`ConstraintProvider::update`]).
    reach: f64,
}

/// The rows keeping every body clear of every moving obstacle (see the module docs).
#[derive(Clone, Debug)]
pub struct MovingObstacles<const D: usize> {
    bodies: Vec<Capsule>,
    obstacles: Vec<MovingObstacle<D>>,
    /// each obstacle at `t`
    now: Vec<ObstacleNow<D>>,
    /// The time of the step (s), set by the loop ([`ConstraintProvider::at_time`]).
    t: f64,
    /// The CBF gain the filter uses (the obstacle's term is folded into the row's `h`).
    pub alpha: f64,
    /// A pair gets a row when its clearance, or its row's `h` (the clearance less what the
    /// obstacle closes in `1 / alpha` seconds), is below this (m).
    pub activation: f64,
    /// Kept between bodies and obstacles beyond their radii (m).
    pub margin: f64,
    /// The obstacles' speed is known to within this (m/s): the robust term.
    pub speed_error: f64,
    kept: KeptRows<D>,
}

impl<const D: usize> MovingObstacles<D> {
    /// Rows between `bodies` (capsules between edge points) and `obstacles`, for a filter with
    /// CBF gain `alpha`.
    pub fn new(bodies: Vec<Capsule>, obstacles: Vec<MovingObstacle<D>>, alpha: f64) -> Self {
        let keys = bodies.len() * obstacles.len();
        let mut m = MovingObstacles {
            bodies,
            now: Vec::with_capacity(obstacles.len()),
            obstacles,
            t: 0.0,
            alpha,
            activation: 0.3,
            margin: 0.0,
            speed_error: 0.0,
            kept: KeptRows::new(keys),
        };
        m.at_time(0.0);
        m
    }

    /// The obstacles.
    pub fn obstacles(&self) -> &[MovingObstacle<D>] {
        &self.obstacles
    }

    /// The time the rows are for.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Clearance of body `i` from obstacle `j` at `points` and time `t` (beyond both radii),
    /// with the closest points' parameter on the body and the direction from the obstacle.
    fn pair(&self, i: usize, j: usize, points: &[Vector<D>], t: f64) -> (f64, f64, Vector<D>) {
        self.pair_with(i, j, points, &self.obstacles[j].core_at(t))
    }

    /// [`Self::pair`] with the obstacle's core at the time given.
    fn pair_with(
        &self,
        i: usize,
        j: usize,
        points: &[Vector<D>],
        core: &(Vector<D>, Vector<D>),
    ) -> (f64, f64, Vector<D>) {
        let body = &self.bodies[i];
        let ob = &self.obstacles[j];
        let (p0, p1) = (&points[body.a], &points[body.b]);
        let (s, q) = ob.closest_to(p0, p1, core);
        let w = p0.lerp(p1, s) - q;
        (w.norm() - body.radius - ob.radius(), s, w)
    }

    /// The smallest clearance of any body from any obstacle at `points` and time `t` (beyond
    /// the radii; infinite without obstacles).
    pub fn min_clearance(&self, points: &[Vector<D>], t: f64) -> f64 {
        let mut h = f64::INFINITY;
        for i in 0..self.bodies.len() {
            for j in 0..self.obstacles.len() {
                let c = self.pair(i, j, points, t).0;
                if !(c >= h) {
                    h = c;
                }
            }
        }
        h
    }
}

impl<const D: usize> ConstraintProvider<D> for MovingObstacles<D> {
    fn name(&self) -> &'static str {
        "moving obstacles"
    }

    fn kept(&self) -> &KeptRows<D> {
        &self.kept
    }

    fn at_time(&mut self, t: f64) {
        self.t = t;
        self.now.clear();
        for ob in &self.obstacles {
            let (center, ball) = ob.bounding_ball(t);
            let v = ob.motion.velocity(t);
            self.now.push(ObstacleNow {
                core: ob.core_at(t),
                center,
                ball,
                v,
                speed: v.norm(),
                reach: f64::INFINITY,
            });
        }
    }

    fn update(&mut self, points: &[Vector<D>]) -> bool {
        self.kept.clear();
        if !(self.alpha > 0.0 && self.alpha.is_finite() && self.t.is_finite()) {
            return false;
        }
        let n_ob = self.obstacles.len();
        let (alpha, e) = (self.alpha, self.speed_error);
        let near = self.margin + self.activation;
        for now in self.now.iter_mut() {
            now.reach = now.ball + near + (now.speed + e) / alpha;
        }
        for i in 0..self.bodies.len() {
            let body = self.bodies[i];
            let (pa, pb) = (&points[body.a], &points[body.b]);
            // the body's bounding ball: a far pair is passed on one distance
            let (bc, br) = ((pa + pb) * 0.5, (pa - pb).norm() * 0.5 + body.radius);
            for j in 0..n_ob {
                let now = &self.now[j];
                // the row's h is at least the balls' gap less what the obstacle may close
                // (compared squared: no root for the pairs passed)
                let far = br + now.reach;
                if (bc - now.center).norm_squared() > far * far {
                    continue;
                }
                let (c, s, w) = self.pair_with(i, j, points, &now.core);
                let h = c - self.margin;
                if !h.is_finite() {
                    return false;
                }
                let d = w.norm();
                if !(d > 0.0) {
                    // the cores meet: no direction to push (the bodies are deep in each other)
                    return false;
                }
                let n = w / d;
                let h_row = h - (n.dot(&now.v) + e) / alpha;
                if h.min(h_row) > self.activation {
                    continue;
                }
                let mut row = ProvidedRow::new(i * n_ob + j, h_row);
                row.add(body.a, n * (1.0 - s));
                row.add(body.b, n * s);
                self.kept.push(row);
            }
        }
        true
    }

    fn certify(
        &mut self,
        before: &[Vector<D>],
        after: &[Vector<D>],
        accel: &[f64],
        dt: f64,
    ) -> bool {
        let (t0, t1) = (self.t, self.t + dt);
        for (i, body) in self.bodies.iter().enumerate() {
            let moved = (after[body.a] - before[body.a])
                .norm()
                .max((after[body.b] - before[body.b]).norm());
            let bend = accel[body.a].max(accel[body.b]) * dt * dt / 8.0;
            for (j, ob) in self.obstacles.iter().enumerate() {
                let drift = (ob.motion.offset(t1) - ob.motion.offset(t0)).norm();
                let c0 = self.pair(i, j, before, t0).0;
                let c1 = self.pair(i, j, after, t1).0;
                let r = body.radius + ob.radius();
                // distances between the axes at both ends, and their bound between
                let (d0, d1) = (c0 + r, c1 + r);
                let low = 0.5 * (d0 + d1 - moved - drift) - bend - r - self.margin;
                if !(low >= 0.0 && c0 >= self.margin && c1 >= self.margin) {
                    return false;
                }
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn person() -> MovingObstacle<3> {
        MovingObstacle::capsule(
            Vector3::new(0.0, -2.0, 0.0),
            Vector3::new(0.0, -2.0, 1.7),
            0.25,
            Motion::Velocity(Vector3::new(0.0, 1.2, 0.0)),
        )
    }

    /// A box sliding along x at 0.5 m/s.
    fn sliding_box() -> MovingObstacle<3> {
        MovingObstacle::aabb(
            Vector3::new(-1.0, -0.2, 0.0),
            Vector3::new(-0.7, 0.2, 0.3),
            Motion::Velocity(Vector3::new(0.5, 0.0, 0.0)),
        )
    }

    #[test]
    fn the_segment_box_distance_matches_the_hull_distance_of_wolfes_algorithm() {
        // the verifier's Minkowski-difference distance (another method) on random pairs
        let mut rng = crate::rng::SplitMix::new(11);
        let (lo, hi) = (Vector3::new(-0.3, -0.2, -0.1), Vector3::new(0.4, 0.1, 0.5));
        let corners: Vec<Vector3<f64>> = (0..8)
            .map(|c| Vector3::from_fn(|k, _| if c >> k & 1 == 1 { hi[k] } else { lo[k] }))
            .collect();
        let mut touching = 0;
        for _ in 0..3000 {
            let mut v = || Vector3::from_fn(|_, _| rng.range(-1.0, 1.0));
            let (p0, p1) = (v(), v());
            let (s, q) = segment_box_closest(&p0, &p1, &lo, &hi);
            let mine = (p0.lerp(&p1, s) - q).norm();
            let wolfe = crate::verify::hull_pair_distance(&[p0, p1], &corners);
            assert!((mine - wolfe).abs() < 1e-9, "{mine} vs {wolfe}");
            assert!(
                (q - q.sup(&lo).inf(&hi)).norm() == 0.0,
                "the point is in the box"
            );
            touching += usize::from(mine == 0.0);
        }
        assert!(touching > 100, "segments through the box tried too");
        // a point segment, and one parallel to a face
        let (s, q) = segment_box_closest(
            &Vector3::new(1.0, 0.0, 0.0),
            &Vector3::new(1.0, 0.0, 0.0),
            &lo,
            &hi,
        );
        assert_eq!((s, q), (0.0, Vector3::new(0.4, 0.0, 0.0)));
        let (p0, p1) = (Vector3::new(-1.0, 0.5, 0.2), Vector3::new(1.0, 0.5, 0.2));
        let (s, q) = segment_box_closest(&p0, &p1, &lo, &hi);
        assert!(((p0.lerp(&p1, s) - q).norm() - 0.4).abs() < 1e-12);
    }

    #[test]
    fn a_sliding_boxs_row_matches_finite_differences() {
        let bodies = vec![Capsule {
            a: 0,
            b: 1,
            radius: 0.05,
        }];
        let mut m = MovingObstacles::new(bodies, vec![sliding_box()], 3.0);
        m.activation = 10.0;
        let pts = [Vector3::new(0.1, 0.3, 0.5), Vector3::new(0.5, -0.1, 0.7)];
        let vel = [Vector3::new(-0.3, 0.2, 0.1), Vector3::new(0.1, 0.4, -0.2)];
        m.at_time(1.1);
        assert!(m.update(&pts));
        let (_, h_row, terms) = m.row(0);
        let (h, _, _) = m.pair(0, 0, &pts, 1.1);
        let eps = 1e-6;
        let moved: Vec<_> = pts.iter().zip(&vel).map(|(p, v)| p + v * eps).collect();
        let dh = (m.pair(0, 0, &moved, 1.1 + eps).0 - h) / eps;
        let robot: f64 = terms.iter().map(|t| t.g.dot(&vel[t.point])).sum();
        let obstacle_part = -(h - h_row) * 3.0;
        assert!(
            (robot + obstacle_part - dh).abs() < 1e-5,
            "{robot} + {obstacle_part} != {dh}"
        );
        assert!(obstacle_part < 0.0, "the box slides toward the body");
    }

    #[test]
    fn a_path_is_held_before_and_after_and_linear_between() {
        let m = Motion::path(vec![
            (1.0, Vector3::new(0.0, 0.0, 0.0)),
            (3.0, Vector3::new(2.0, 0.0, 0.0)),
        ])
        .unwrap();
        assert_eq!(m.offset(0.0), Vector3::zeros());
        assert_eq!(m.offset(2.0), Vector3::new(1.0, 0.0, 0.0));
        assert_eq!(m.offset(9.0), Vector3::new(2.0, 0.0, 0.0));
        assert_eq!(m.velocity(2.0), Vector3::new(1.0, 0.0, 0.0));
        assert_eq!(m.velocity(5.0), Vector3::zeros());
        assert_eq!(m.max_speed(), 1.0);
        assert!(Motion::path(vec![(1.0, Vector3::zeros()), (1.0, Vector3::zeros())]).is_err());
    }

    #[test]
    fn the_rows_derivative_matches_finite_differences_with_the_obstacle_moving() {
        // a capsule body between points 0 and 1; the person walking at it
        let bodies = vec![Capsule {
            a: 0,
            b: 1,
            radius: 0.1,
        }];
        let mut m = MovingObstacles::new(bodies, vec![person()], 2.0);
        m.activation = 10.0;
        let pts = [Vector3::new(0.1, 0.0, 0.5), Vector3::new(0.4, 0.2, 1.0)];
        let vel = [Vector3::new(0.3, -0.2, 0.1), Vector3::new(-0.1, 0.5, 0.0)];
        m.at_time(0.7);
        assert!(m.update(&pts));
        let (_, h_row, terms) = m.row(0);
        let (h, _, _) = m.pair(0, 0, &pts, 0.7);
        // dh/dt along the motion, numerically
        let eps = 1e-6;
        let moved: Vec<_> = pts.iter().zip(&vel).map(|(p, v)| p + v * eps).collect();
        let h1 = m.pair(0, 0, &moved, 0.7 + eps).0;
        let dh = (h1 - h) / eps;
        let robot: f64 = terms.iter().map(|t| t.g.dot(&vel[t.point])).sum();
        // the row: robot part + alpha (h - h_row) = the whole derivative's obstacle part
        let obstacle_part = -(h - h_row) * 2.0;
        assert!(
            (robot + obstacle_part - dh).abs() < 1e-5,
            "{robot} + {obstacle_part} != {dh}"
        );
    }

    #[test]
    fn a_step_the_obstacle_crosses_is_not_certified() {
        let bodies = vec![Capsule {
            a: 0,
            b: 0,
            radius: 0.1,
        }];
        let mut m = MovingObstacles::new(bodies, vec![person()], 1.0);
        // the robot's point at y = 0; the person from y = -2 at 1.2 m/s: at y = -0.6 after
        // 1.17 s, past the point after 2.1 s
        let p = [Vector3::new(0.0, 0.0, 0.5)];
        let accel = [0.0];
        m.at_time(1.0);
        assert!(m.certify(&p, &p, &accel, 0.1), "still 0.45 m off at 1.1 s");
        // from 1.2 s to 2.0 s it walks through the point: both ends may look clear
        m.at_time(1.2);
        assert!(!m.certify(&p, &p, &accel, 1.6));
    }
}
