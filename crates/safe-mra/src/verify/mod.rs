//! Independent verification: every link against every original obstacle at every recorded step.
//!
//! This module shares no code with planning or control: obstacles are taken as the raw vertex
//! lists of the scenario (a box's corners, a polytope's vertices), and distances are computed
//! here from scratch. The distance between a link segment `[p, q]` and an obstacle `conv(V)` is
//! the norm of the minimum-norm point of `conv({p - v, q - v : v in V})` (their Minkowski
//! difference), found exactly by Wolfe's algorithm (Math. Programming 11, 1976). When they
//! intersect, the penetration depth is the largest depth of a segment point below the obstacle's
//! facets (found here by brute-force facet enumeration); clearance is then negative. A capsule of
//! radius `r` has clearance `distance - r`.
//!
//! # Between samples
//! The clearance at the samples says nothing about the motion in between. Over one held step
//! every edge point stays within `eps_i = A_i dt^2 / 8` of its chord (`A_i` the model's
//! acceleration bound, the same one the step guard uses, itself tested against the true
//! motion), and a link is the segment between two edge points, so the link over the whole step
//! lies within `max(eps_a, eps_b)` of the convex hull of its four end positions. The
//! continuous clearance reported is `dist(hull, obstacle) - r - eps`: a lower bound on the
//! clearance over the whole motion, computed with the same exact minimum-norm machinery.

pub mod geometry;
pub mod moving;
pub mod paper_fk;

use nalgebra::SVector;

/// The outcome of a verification.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    /// The smallest clearance over every recorded sample, link and obstacle (negative:
    /// penetration).
    pub min_clearance: f64,
    /// A lower bound on the clearance over the continuous motion between samples (see the
    /// module docs); `min_clearance` when no motion was checked.
    pub min_clearance_continuous: f64,
    /// Steps at which some link has clearance < 0.
    pub colliding_steps: usize,
    /// Where the minimum occurred: (step, link, obstacle).
    pub worst: Option<(usize, usize, usize)>,
    /// Steps at which some joint was outside its position limits.
    pub joint_limit_steps: usize,
    /// The largest distance any joint was outside its limits (0: always inside).
    pub max_joint_limit_excess: f64,
    /// For a URDF robot: the check of its true collision geometry with the verifier's own
    /// forward kinematics ([`geometry`]); `None` for the paper's models, whose bodies are
    /// their geometry.
    pub geometry: Option<geometry::GeometryVerdict>,
    /// With moving obstacles: their check ([`moving`], what safety means when the world
    /// moves); `None` without any.
    pub moving: Option<moving::MovingVerdict>,
}

impl Verdict {
    /// Whether the verifier found the run safe: no sample in collision, the lower bound on the
    /// clearance between samples not negative, every joint within its limits. This, not the
    /// controller's own view, decides a run's exit code.
    pub fn is_safe(&self) -> bool {
        self.colliding_steps == 0
            && self.joint_limit_steps == 0
            && self.min_clearance >= 0.0
            && self.min_clearance_continuous >= 0.0
            && self.moving.as_ref().is_none_or(|m| m.contacts == 0)
            && self.geometry.as_ref().is_none_or(|g| {
                g.colliding_steps == 0
                    && g.min_clearance >= 0.0
                    && g.min_clearance_continuous >= 0.0
                    && g.self_collision_steps == 0
                    && g.sideways_steps == 0
                    && g.min_self_clearance >= 0.0
                    && g.min_self_clearance_continuous >= 0.0
            })
    }
}

/// An obstacle as the verifier sees it.
#[derive(Clone, Debug)]
pub struct VerifyObstacle<const D: usize> {
    vertices: Vec<SVector<f64, D>>,
    lo: SVector<f64, D>,
    hi: SVector<f64, D>,
    facets: Vec<(SVector<f64, D>, f64)>,
}

impl<const D: usize> VerifyObstacle<D> {
    /// Whether the capsule of radius `r` around segment `[p, q]` lies beyond one facet's plane
    /// by more than `r` (a cheap proof that it is clear; `false` proves nothing).
    pub fn beyond_a_facet(&self, p: &SVector<f64, D>, q: &SVector<f64, D>, r: f64) -> bool {
        self.facets
            .iter()
            .any(|(a, b)| a.dot(p) - b > r && a.dot(q) - b > r)
    }

    /// From raw vertices (at least D + 1, full-dimensional).
    pub fn new(vertices: Vec<SVector<f64, D>>) -> Self {
        let mut lo = vertices[0];
        let mut hi = vertices[0];
        for v in &vertices {
            lo = lo.inf(v);
            hi = hi.sup(v);
        }
        let facets = facets(&vertices);
        VerifyObstacle {
            vertices,
            lo,
            hi,
            facets,
        }
    }

    /// The raw vertices.
    pub fn vertices(&self) -> &[SVector<f64, D>] {
        &self.vertices
    }

    /// The box `[lo, hi]`.
    pub fn from_box(lo: SVector<f64, D>, hi: SVector<f64, D>) -> Self {
        let corners = (0..1usize << D)
            .map(|m| SVector::<f64, D>::from_fn(|k, _| if m >> k & 1 == 1 { hi[k] } else { lo[k] }))
            .collect();
        Self::new(corners)
    }
}

fn facets<const D: usize>(v: &[SVector<f64, D>]) -> Vec<(SVector<f64, D>, f64)> {
    let n = v.len();
    let scale = v.iter().map(|p| p.norm()).fold(1.0, f64::max);
    let mut out: Vec<(SVector<f64, D>, f64)> = Vec::new();
    let mut try_plane = |nrm: SVector<f64, D>, p0: &SVector<f64, D>| {
        let len = nrm.norm();
        if len < 1e-12 * scale {
            return;
        }
        let nrm = nrm / len;
        let off = nrm.dot(p0);
        let max = v
            .iter()
            .map(|p| nrm.dot(p) - off)
            .fold(f64::NEG_INFINITY, f64::max);
        let min = v
            .iter()
            .map(|p| nrm.dot(p) - off)
            .fold(f64::INFINITY, f64::min);
        let tol = 1e-9 * scale;
        let plane = if max <= tol {
            (nrm, off)
        } else if min >= -tol {
            (-nrm, -off)
        } else {
            return;
        };
        if !out
            .iter()
            .any(|(a, b)| (a - plane.0).norm() < 1e-9 && (b - plane.1).abs() < tol)
        {
            out.push(plane);
        }
    };
    for i in 0..n {
        for j in i + 1..n {
            let e1 = v[j] - v[i];
            if D == 2 {
                let mut nrm = SVector::<f64, D>::zeros();
                nrm[0] = -e1[1];
                nrm[1] = e1[0];
                try_plane(nrm, &v[i]);
            } else {
                for k in j + 1..n {
                    let e2 = v[k] - v[i];
                    let mut nrm = SVector::<f64, D>::zeros();
                    nrm[0] = e1[1] * e2[2] - e1[2] * e2[1];
                    nrm[1] = e1[2] * e2[0] - e1[0] * e2[2];
                    nrm[2] = e1[0] * e2[1] - e1[1] * e2[0];
                    try_plane(nrm, &v[i]);
                }
            }
        }
    }
    out
}

/// Solves the small dense system `m x = r` (n <= 6) by Gaussian elimination with pivoting.
fn solve_small(m: &mut [[f64; 6]; 6], r: &mut [f64; 6], n: usize) -> bool {
    for c in 0..n {
        let p = (c..n)
            .max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))
            .unwrap();
        if m[p][c].abs() < 1e-300 {
            return false;
        }
        m.swap(c, p);
        r.swap(c, p);
        for row in c + 1..n {
            let f = m[row][c] / m[c][c];
            for k in c..n {
                m[row][k] -= f * m[c][k];
            }
            r[row] -= f * r[c];
        }
    }
    for c in (0..n).rev() {
        let mut s = r[c];
        for k in c + 1..n {
            s -= m[c][k] * r[k];
        }
        r[c] = s / m[c][c];
    }
    true
}

/// Most major iterations of Wolfe's algorithm in [`min_norm`].
const WOLFE_ITERATIONS: usize = 200;

/// The distance from the origin to `conv(points)`, as a **certified lower bound**: Wolfe's
/// algorithm finds a hull point `x`, and every hull point `y` then has
/// `|y| >= x.y / |x| >= min_j x.p_j / |x|` (the plane through the nearest vertex along `x`
/// supports the hull), so `max(0, min_j x.p_j / |x|)` never exceeds the true distance, however
/// the iteration ended. When Wolfe's algorithm converges it equals `|x|` to rounding; when it
/// stops early (the iteration cap, a degenerate affine system) the bound is smaller, never
/// larger: an inconclusive search reads as closer, never as clear.
pub fn min_norm<const D: usize>(points: &[SVector<f64, D>]) -> f64 {
    min_norm_within(points, WOLFE_ITERATIONS)
}

/// [`min_norm`] with at most `iterations` major iterations.
fn min_norm_within<const D: usize>(points: &[SVector<f64, D>], iterations: usize) -> f64 {
    if points.is_empty() || !finite(points) {
        // nothing certifiable: closed
        return 0.0;
    }
    let support = |x: &SVector<f64, D>| {
        *points
            .iter()
            .min_by(|a, b| a.dot(x).total_cmp(&b.dot(x)))
            .expect("not empty")
    };
    let start = *points
        .iter()
        .min_by(|a, b| a.norm_squared().total_cmp(&b.norm_squared()))
        .expect("not empty");
    let scale = points.iter().map(|p| p.norm_squared()).fold(0.0, f64::max);
    certified(&wolfe(start, scale, support, iterations), support)
}

/// The distance between `conv(a)` and `conv(b)` as a certified lower bound (see
/// [`min_norm`]): the min-norm point of their Minkowski difference `a - b`, whose support
/// `min (a_i - b_k).x = min a_i.x - max b_k.x` costs `O(|a| + |b|)`, so a mesh of thousands of
/// vertices against a box never forms the `|a| |b|` differences.
pub fn hull_pair_distance<const D: usize>(a: &[SVector<f64, D>], b: &[SVector<f64, D>]) -> f64 {
    if a.is_empty() || b.is_empty() || !finite(a) || !finite(b) {
        return 0.0;
    }
    let support = |x: &SVector<f64, D>| {
        let pa = a
            .iter()
            .min_by(|p, q| p.dot(x).total_cmp(&q.dot(x)))
            .expect("not empty");
        let pb = b
            .iter()
            .max_by(|p, q| p.dot(x).total_cmp(&q.dot(x)))
            .expect("not empty");
        pa - pb
    };
    let ca = a.iter().fold(SVector::<f64, D>::zeros(), |s, p| s + p) / a.len() as f64;
    let cb = b.iter().fold(SVector::<f64, D>::zeros(), |s, p| s + p) / b.len() as f64;
    let start = support(&(cb - ca));
    let scale = a
        .iter()
        .chain(b)
        .map(|p| p.norm_squared())
        .fold(0.0, f64::max)
        * 4.0;
    certified(&wolfe(start, scale, support, WOLFE_ITERATIONS), support)
}

/// `max(0, s(x).x / |x|)` for the support `s`: a lower bound on the distance from the origin
/// to the hull whatever `x` in it is (the plane through the support point along `x` supports
/// the hull).
fn certified<const D: usize>(
    x: &SVector<f64, D>,
    support: impl Fn(&SVector<f64, D>) -> SVector<f64, D>,
) -> f64 {
    let n = x.norm();
    if !(n > 0.0) {
        return 0.0;
    }
    (support(x).dot(x) / n).clamp(0.0, n)
}

/// Wolfe's algorithm on the hull that `support` describes (`support(x)` is a hull point
/// minimizing `p.x`), from the hull point `start`: a hull point, the minimum-norm one when it
/// converges within `iterations`. `scale` is a squared length of the problem (tolerances).
fn wolfe<const D: usize>(
    start: SVector<f64, D>,
    scale: f64,
    support: impl Fn(&SVector<f64, D>) -> SVector<f64, D>,
    iterations: usize,
) -> SVector<f64, D> {
    let scale = scale.max(1e-300);
    let mut set: Vec<SVector<f64, D>> = vec![start];
    let mut lam: Vec<f64> = vec![1.0];
    let mut x = start;
    for _ in 0..iterations {
        let pj = support(&x);
        if x.norm_squared() - x.dot(&pj) <= 1e-14 * scale || set.contains(&pj) || set.len() > D {
            break;
        }
        set.push(pj);
        lam.push(0.0);
        loop {
            // affine minimizer: [G 1; 1^T 0] [a; mu] = [0; 1]
            let k = set.len();
            let mut m = [[0.0; 6]; 6];
            let mut r = [0.0; 6];
            for a in 0..k {
                for b in 0..k {
                    m[a][b] = set[a].dot(&set[b]);
                }
                m[a][k] = 1.0;
                m[k][a] = 1.0;
            }
            r[k] = 1.0;
            if !solve_small(&mut m, &mut r, k + 1) {
                // degenerate set: drop the newest point
                set.pop();
                lam.pop();
                break;
            }
            let alpha = &r[..k];
            if alpha.iter().all(|a| *a > 1e-14) {
                lam.copy_from_slice(alpha);
                break;
            }
            let mut theta: f64 = 1.0;
            for i in 0..k {
                if alpha[i] <= 1e-14 {
                    let den = lam[i] - alpha[i];
                    if den > 0.0 {
                        theta = theta.min(lam[i] / den);
                    }
                }
            }
            for i in 0..k {
                lam[i] = theta * alpha[i] + (1.0 - theta) * lam[i];
            }
            let mut i = 0;
            while i < set.len() {
                if lam[i] <= 1e-14 {
                    set.remove(i);
                    lam.remove(i);
                } else {
                    i += 1;
                }
            }
            let total: f64 = lam.iter().sum();
            for l in lam.iter_mut() {
                *l /= total;
            }
            if set.len() <= 1 {
                break;
            }
        }
        x = set
            .iter()
            .zip(&lam)
            .fold(SVector::<f64, D>::zeros(), |acc, (p, &l)| acc + p * l);
    }
    x
}

fn finite<const D: usize>(pts: &[SVector<f64, D>]) -> bool {
    pts.iter().all(|p| p.iter().all(|v| v.is_finite()))
}

/// A clearance as the verdict counts it: NaN (an overflow somewhere) is a collision.
fn closed(c: f64) -> f64 {
    if c.is_nan() { f64::NEG_INFINITY } else { c }
}

/// Exact clearance between segment `[p, q]` with radius `r` and an obstacle.
pub fn segment_clearance<const D: usize>(
    p: &SVector<f64, D>,
    q: &SVector<f64, D>,
    r: f64,
    ob: &VerifyObstacle<D>,
) -> f64 {
    let d = hull_distance(&[*p, *q], ob);
    if d > 1e-12 {
        return d - r;
    }
    // penetration: the deepest segment point below the facets (concave in t: ternary search)
    let depth = |t: f64| {
        let x = p + (q - p) * t;
        ob.facets
            .iter()
            .map(|(a, b)| b - a.dot(&x))
            .fold(f64::INFINITY, f64::min)
    };
    let (mut a, mut b) = (0.0, 1.0);
    for _ in 0..100 {
        let m1 = a + (b - a) / 3.0;
        let m2 = b - (b - a) / 3.0;
        if depth(m1) < depth(m2) {
            a = m1
        } else {
            b = m2
        }
    }
    -depth(0.5 * (a + b))
        .max(depth(0.0))
        .max(depth(1.0))
        .max(0.0)
        - r
}

/// Exact distance between the convex hull of `pts` and an obstacle (0 when they meet).
pub fn hull_distance<const D: usize>(pts: &[SVector<f64, D>], ob: &VerifyObstacle<D>) -> f64 {
    hull_pair_distance(pts, &ob.vertices)
}

/// A lower bound on the distance from the bounding box of `pts` to the obstacle's (cheap broad
/// phase).
fn aabb_gap<const D: usize>(pts: &[SVector<f64, D>], ob: &VerifyObstacle<D>) -> f64 {
    let mut lo = pts[0];
    let mut hi = pts[0];
    for p in pts {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let mut g2 = 0.0;
    for k in 0..D {
        let gap = (ob.lo[k] - hi[k]).max(lo[k] - ob.hi[k]).max(0.0);
        g2 += gap * gap;
    }
    g2.sqrt()
}

/// One collision body of the robot: the capsule of radius `radius` around the segment between
/// edge points `a` and `b` (a sphere when `a == b`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// First edge point.
    pub a: usize,
    /// Second edge point.
    pub b: usize,
    /// Radius (m).
    pub radius: f64,
}

impl Body {
    /// Capsules of radius `r` between consecutive edge points of an `n`-point chain.
    pub fn chain(n: usize, r: f64) -> Vec<Body> {
        (0..n.saturating_sub(1))
            .map(|i| Body {
                a: i,
                b: i + 1,
                radius: r,
            })
            .collect()
    }
}

/// Checks a trajectory step by step, in constant memory.
#[derive(Clone, Debug)]
pub struct Verifier<'a, const D: usize> {
    obstacles: &'a [VerifyObstacle<D>],
    bodies: Vec<Body>,
    verdict: Verdict,
}

impl<'a, const D: usize> Verifier<'a, D> {
    /// A verifier of `bodies` against `obstacles`.
    pub fn new(obstacles: &'a [VerifyObstacle<D>], bodies: Vec<Body>) -> Self {
        Verifier {
            obstacles,
            bodies,
            verdict: Verdict {
                min_clearance: f64::INFINITY,
                min_clearance_continuous: f64::INFINITY,
                colliding_steps: 0,
                worst: None,
                joint_limit_steps: 0,
                max_joint_limit_excess: 0.0,
                geometry: None,
                moving: None,
            },
        }
    }

    /// Checks the pose `pts` of sample `step`.
    pub fn check_pose(&mut self, step: usize, pts: &[SVector<f64, D>]) {
        let mut collides = false;
        for (l, body) in self.bodies.iter().enumerate() {
            let (p, q) = (&pts[body.a], &pts[body.b]);
            if !finite(&[*p, *q]) {
                // a pose that overflowed is no pose: a collision
                self.verdict.min_clearance = f64::NEG_INFINITY;
                self.verdict.worst = Some((step, l, 0));
                collides = true;
                continue;
            }
            for (o, ob) in self.obstacles.iter().enumerate() {
                let lb = closed(aabb_gap(&[*p, *q], ob) - body.radius);
                if lb > self.verdict.min_clearance && lb > 0.0 {
                    continue;
                }
                let c = closed(segment_clearance(p, q, body.radius, ob));
                if c < self.verdict.min_clearance {
                    self.verdict.min_clearance = c;
                    self.verdict.worst = Some((step, l, o));
                }
                collides |= c < 0.0;
            }
        }
        if collides {
            self.verdict.colliding_steps += 1;
        }
    }

    /// Checks the motion from `before` to `after`, every edge point `i` within `eps[i]` of its
    /// chord (see the module docs).
    pub fn check_motion(
        &mut self,
        before: &[SVector<f64, D>],
        after: &[SVector<f64, D>],
        eps: &[f64],
    ) {
        for body in &self.bodies {
            let hull = [before[body.a], before[body.b], after[body.a], after[body.b]];
            let slack = body.radius + eps[body.a].max(eps[body.b]);
            if !finite(&hull) || !slack.is_finite() {
                self.verdict.min_clearance_continuous = f64::NEG_INFINITY;
                continue;
            }
            for ob in self.obstacles {
                let lb = closed(aabb_gap(&hull, ob) - slack);
                if lb > self.verdict.min_clearance_continuous && lb > 0.0 {
                    continue;
                }
                let c = closed(hull_distance(&hull, ob) - slack);
                self.verdict.min_clearance_continuous =
                    self.verdict.min_clearance_continuous.min(c);
            }
        }
    }

    /// Checks the joint positions `q` of one step against `limits` (`[lower, upper]` per
    /// joint; infinite for an unbounded joint). A joint counts as outside when it is beyond
    /// its limit by more than `1e-9` (floating-point integration of a joint that rests on
    /// its limit).
    pub fn check_joints(&mut self, q: &[f64], limits: &[[f64; 2]]) {
        let excess = q
            .iter()
            .zip(limits)
            .map(|(v, [lo, hi])| {
                if v.is_nan() {
                    f64::INFINITY
                } else {
                    (lo - v).max(v - hi).max(0.0)
                }
            })
            .fold(0.0, f64::max);
        if excess > 1e-9 {
            self.verdict.joint_limit_steps += 1;
        }
        self.verdict.max_joint_limit_excess = self.verdict.max_joint_limit_excess.max(excess);
    }

    /// The verdict so far.
    pub fn verdict(&self) -> Verdict {
        let mut v = self.verdict.clone();
        v.min_clearance_continuous = v.min_clearance_continuous.min(v.min_clearance);
        v
    }
}

/// Verifies the poses of a trajectory: `steps` yields the edge points of the arm at each sample;
/// capsules of `radius` join consecutive edge points.
pub fn verify<'a, const D: usize>(
    obstacles: &[VerifyObstacle<D>],
    radius: f64,
    steps: impl IntoIterator<Item = &'a [SVector<f64, D>]>,
) -> Verdict {
    let mut v: Option<Verifier<'_, D>> = None;
    for (s, pts) in steps.into_iter().enumerate() {
        let ver = v.get_or_insert_with(|| Verifier::new(obstacles, Body::chain(pts.len(), radius)));
        ver.check_pose(s, pts);
    }
    v.map_or(
        Verdict {
            min_clearance: f64::INFINITY,
            min_clearance_continuous: f64::INFINITY,
            colliding_steps: 0,
            worst: None,
            joint_limit_steps: 0,
            max_joint_limit_excess: 0.0,
            geometry: None,
            moving: None,
        },
        |v| v.verdict(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector2, Vector3};

    #[test]
    fn segment_box_distances() {
        let ob = VerifyObstacle::from_box(Vector2::new(0.0, 0.0), Vector2::new(1.0, 1.0));
        // parallel above the box
        assert!(
            (segment_clearance(&Vector2::new(-1.0, 2.0), &Vector2::new(2.0, 2.0), 0.0, &ob) - 1.0)
                .abs()
                < 1e-12
        );
        // diagonal off the corner
        let d = segment_clearance(&Vector2::new(2.0, 1.0), &Vector2::new(1.0, 2.0), 0.0, &ob);
        assert!((d - 0.5f64.sqrt()).abs() < 1e-12, "{d}");
        // crossing through the middle: penetration depth 0.5
        let d = segment_clearance(&Vector2::new(-1.0, 0.5), &Vector2::new(2.0, 0.5), 0.0, &ob);
        assert!((d + 0.5).abs() < 1e-9, "{d}");
        // capsule radius
        assert!(
            (segment_clearance(&Vector2::new(-1.0, 2.0), &Vector2::new(2.0, 2.0), 0.25, &ob)
                - 0.75)
                .abs()
                < 1e-12
        );
    }

    #[test]
    fn segment_tetrahedron_distance() {
        let ob = VerifyObstacle::new(vec![
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, 1.0, 0.0),
            Vector3::new(0.0, 0.0, 1.0),
        ]);
        // the segment from (1,1,1) to (2,2,2): nearest to the face x+y+z=1 at distance (3-1)/sqrt 3
        let d = segment_clearance(
            &Vector3::new(1.0, 1.0, 1.0),
            &Vector3::new(2.0, 2.0, 2.0),
            0.0,
            &ob,
        );
        assert!((d - 2.0 / 3f64.sqrt()).abs() < 1e-12, "{d}");
        let d = segment_clearance(
            &Vector3::new(-1.0, -1.0, 0.5),
            &Vector3::new(-1.0, 2.0, 0.5),
            0.0,
            &ob,
        );
        assert!((d - 1.0).abs() < 1e-12, "{d}");
    }

    /// The min-norm routine gave up after 200 iterations and returned the norm of wherever it
    /// was: an upper bound, which reads a close obstacle as far. Whatever the iterations, the
    /// value must never exceed the true distance.
    #[test]
    fn min_norm_is_a_lower_bound_however_early_it_stops() {
        let mut rng = crate::rng::SplitMix::new(7);
        for _ in 0..500 {
            let c = Vector3::new(
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(0.5, 3.0),
            );
            let pts: Vec<_> = (0..12)
                .map(|_| {
                    c + Vector3::new(
                        rng.range(-1.0, 1.0),
                        rng.range(-1.0, 1.0),
                        rng.range(-0.4, 0.4),
                    )
                })
                .collect();
            let truth = min_norm_within(&pts, 10_000);
            for it in [0, 1, 2, 3] {
                let lb = min_norm_within(&pts, it);
                assert!(lb <= truth + 1e-12, "{it} iterations: {lb} > {truth}");
            }
            assert!((min_norm(&pts) - truth).abs() < 1e-9);
        }
        assert_eq!(min_norm(&[Vector3::new(f64::NAN, 0.0, 1.0)]), 0.0);
    }

    #[test]
    fn a_nan_pose_is_a_collision_and_unsafe() {
        let obs = [VerifyObstacle::from_box(
            Vector2::new(0.0, 0.0),
            Vector2::new(1.0, 1.0),
        )];
        let mut v = Verifier::new(&obs, Body::chain(2, 0.1));
        v.check_pose(0, &[Vector2::new(3.0, 3.0), Vector2::new(4.0, 3.0)]);
        assert!(v.verdict().is_safe());
        v.check_pose(1, &[Vector2::new(f64::NAN, 3.0), Vector2::new(4.0, 3.0)]);
        assert_eq!(v.verdict().colliding_steps, 1);
        assert!(!v.verdict().is_safe());
        let mut v = Verifier::new(&obs, Body::chain(2, 0.1));
        v.check_joints(&[f64::NAN], &[[-1.0, 1.0]]);
        assert!(!v.verdict().is_safe());
    }

    #[test]
    fn the_pair_distance_equals_the_explicit_minkowski_difference() {
        let mut rng = crate::rng::SplitMix::new(11);
        for _ in 0..300 {
            let off = Vector3::new(
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
            );
            let a: Vec<_> = (0..9)
                .map(|_| {
                    Vector3::new(
                        rng.range(-1.0, 1.0),
                        rng.range(-1.0, 1.0),
                        rng.range(-1.0, 1.0),
                    )
                })
                .collect();
            let b: Vec<_> = (0..7)
                .map(|_| {
                    off + Vector3::new(
                        rng.range(-0.5, 0.5),
                        rng.range(-0.5, 0.5),
                        rng.range(-0.5, 0.5),
                    )
                })
                .collect();
            let diff: Vec<_> = a
                .iter()
                .flat_map(|p| b.iter().map(move |q| p - q))
                .collect();
            let explicit = min_norm_within(&diff, 10_000);
            let pair = hull_pair_distance(&a, &b);
            assert!(pair <= explicit + 1e-12, "{pair} > {explicit}");
            assert!((pair - explicit).abs() < 1e-9, "{pair} vs {explicit}");
        }
    }
}
