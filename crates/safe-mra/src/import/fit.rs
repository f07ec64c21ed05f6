//! Collision bodies fitted to collision geometry: spheres and capsules that cover every point
//! of a shape (its vertices, or its spheres), with as little excess as a few pieces allow.
//!
//! A shape is a set of balls ("items": a mesh's vertices with a micrometre of slack for their
//! f32 rounding, a box's corners, a sphere, a capsule's two end balls); a convex body covering
//! every item covers their convex hull, so it covers the shape.
//!
//! # One capsule, its axis free
//! Where the best fit below is one capsule (of a bounding sphere, the capsule along the items'
//! principal axis and the slabs' single pieces), a simplex search then moves its two axis ends
//! freely to shrink its volume, the radius always the farthest item's distance
//! (`free_capsule`). The principal axis follows where a mesh has many vertices; a bent link
//! (the Panda's forearm, a cylinder below and its wrist housing offset above) wants an axis
//! along the bend: the Panda's fitted volume went from 2.53x its hulls' to 1.71x
//! (`tests/integration/fitted_bodies.rs`), its MotionBenchMaker problems accepted with its OBJ
//! meshes from 429 to 600 of 700, the Fetch's from 491 to 562. The free capsule may be no
//! fatter than the one it starts from and reach no farther along that one's axis
//! ([`Piece::within_reach_of`]): without the first bound bodies got shorter and fatter (the
//! built-in `mobile_arm`'s box base no longer passed its door), without the second the Panda's
//! forearm grew into its wrist and RRT-Connect failed on problems it had solved.
//!
//! # More pieces where one would be wasteful
//! A long or bent link in one capsule carries a lot of empty space. [`pieces`] also cuts the
//! shape into 1 to 4 slabs across an axis and covers each slab with its own capsule (parallel
//! to that axis, through the best of three centres of the slab's cross-section), keeping the
//! cut with the smallest total volume (an extra piece must save at least [`PIECE_GAIN`] of it).
//! Six axes are tried: the vertices' covariance's three eigenvectors and the link frame's three
//! (the principal axis alone follows where a mesh has many vertices, not always where it is
//! long: the fitted volume of the Fetch went from 2.04x its hulls' to 1.81x, the Panda's from
//! 3.56x to 2.53x, `tests/integration/fitted_bodies.rs`). The pieces
//! cover the shape's convex hull, so cutting pays off where the hull itself narrows; a
//! non-convex mesh (a gripper on a bar) would need its faces clipped instead, not done here. A slab must cover the part of the hull between its two planes, not
//! only the vertices there: the hull's intersection with a slab is the hull of the vertices
//! inside and of the points where segments between vertices on either side cross the planes,
//! so a slab's radius also covers the largest distance from the axis over that section: at
//! most the upper concave envelope of (position along the axis, distance plus radius) over
//! the items, because that distance is convex along any segment between items.

use nalgebra::{Matrix3, Vector3};

/// Balls `(centre, radius)` that a body must cover.
pub type Items = Vec<(Vector3<f64>, f64)>;

/// An extra piece must shrink the total volume by this fraction.
pub const PIECE_GAIN: f64 = 0.15;

/// Most slabs a shape is cut into.
pub const MAX_PIECES: usize = 4;

/// A fitted piece: a capsule between two points (a sphere when they coincide).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// One end of the axis.
    pub p: Vector3<f64>,
    /// The other end.
    pub q: Vector3<f64>,
    /// Radius.
    pub radius: f64,
}

impl Piece {
    /// Whether this capsule is no fatter than `other` (radius) and reaches no farther along
    /// `other`'s axis at either end (support values along it): what the free capsule search may
    /// trade for volume without growing a body where the chain's next link is.
    pub fn within_reach_of(&self, other: &Piece) -> bool {
        if self.radius > other.radius {
            return false;
        }
        let axis = other.q - other.p;
        let len = axis.norm();
        if !(len > 0.0) {
            return true;
        }
        let d = axis / len;
        let reach = |c: &Piece, d: &Vector3<f64>| c.p.dot(d).max(c.q.dot(d)) + c.radius;
        reach(self, &d) <= reach(other, &d) && reach(self, &-d) <= reach(other, &-d)
    }

    /// The volume of the capsule.
    pub fn volume(&self) -> f64 {
        use std::f64::consts::PI;
        let r = self.radius;
        PI * r * r * (self.p - self.q).norm() + 4.0 / 3.0 * PI * r * r * r
    }
}

/// Distance from `p` to the segment `[a, b]`.
pub fn seg_dist(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let d = b - a;
    let l2 = d.norm_squared();
    let t = if l2 > 0.0 {
        ((p - a).dot(&d) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + d * t)).norm()
}

/// A sphere around every item: centred in their bounding box.
pub fn bounding_sphere(items: &Items) -> (Vector3<f64>, f64) {
    let (lo, hi) = items.iter().fold(
        (
            Vector3::repeat(f64::INFINITY),
            Vector3::repeat(f64::NEG_INFINITY),
        ),
        |(lo, hi), (c, r)| {
            (
                lo.inf(&(c - Vector3::repeat(*r))),
                hi.sup(&(c + Vector3::repeat(*r))),
            )
        },
    );
    let centre = (lo + hi) * 0.5;
    let r = items
        .iter()
        .map(|(c, r)| (c - centre).norm() + r)
        .fold(0.0, f64::max);
    (centre, r)
}

/// A capsule around every item along their principal axis (largest eigenvector of the
/// centres' covariance), with its ends pulled in from the extreme projections by the
/// fraction of the cross-section radius that gives the smallest covering radius (the ends'
/// half-spheres then still cover the extremes). For long links off the chain's axis
/// (a torso with its head, a mast) this is far tighter than a sphere.
pub fn principal_capsule(items: &Items) -> (Vector3<f64>, Vector3<f64>, f64) {
    let (mean, axis) = principal_axis(items);
    let (mut tmin, mut tmax, mut rp) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for (c, r) in items {
        let d = c - mean;
        let t = d.dot(&axis);
        tmin = tmin.min(t);
        tmax = tmax.max(t);
        rp = rp.max((d - axis * t).norm() + r);
    }
    let mut best = (mean, mean, f64::INFINITY);
    for step in 0..=8 {
        let s = rp * step as f64 / 8.0;
        let (t0, t1) = if tmin + s <= tmax - s {
            (tmin + s, tmax - s)
        } else {
            let m = (tmin + tmax) / 2.0;
            (m, m)
        };
        let (p, q) = (mean + axis * t0, mean + axis * t1);
        let r = covering_radius(items, &p, &q);
        if r < best.2 {
            best = (p, q, r);
        }
    }
    best
}

/// The best covering of `items` by 1 to [`MAX_PIECES`] capsules or spheres (module docs).
///
/// Every candidate axis is tried (the covariance's three eigenvectors and
/// the frame's three axes): the covariance follows where a mesh has many vertices (a cylinder's
/// finely cut caps), not always the direction the shape is long in, and meshes are mostly drawn
/// along their link frame's axes. Where the best is one capsule, its axis is then freed (module docs).
pub fn pieces(items: &Items) -> Vec<Piece> {
    let one = single(items);
    let mut best = vec![one];
    let mut best_vol = one.volume();
    if items.len() < 8 {
        return best;
    }
    let (mean, cov) = mean_and_covariance(items);
    for axis in candidate_axes(&cov) {
        let (fitted, vol) = pieces_along(items, &mean, &axis);
        if vol < best_vol {
            best_vol = vol;
            best = fitted;
        }
    }
    if let [one] = best[..] {
        let free = free_capsule(items, &one);
        if free.volume() < one.volume() {
            return vec![free];
        }
    }
    best
}

/// One capsule or sphere around `items`: the smaller of the bounding sphere and the principal
/// capsule, its axis then freed (module docs).
pub(super) fn one_piece(items: &Items) -> Piece {
    let one = single(items);
    let free = free_capsule(items, &one);
    if free.volume() < one.volume() {
        free
    } else {
        one
    }
}

/// The directions [`pieces`] tries: the eigenvectors of the items' covariance `cov`, then
/// the frame's axes.
pub(super) fn candidate_axes(cov: &Matrix3<f64>) -> Vec<Vector3<f64>> {
    let eig = cov.symmetric_eigen();
    let mut axes: Vec<Vector3<f64>> = Vec::with_capacity(6);
    for a in (0..3)
        .map(|i| eig.eigenvectors.column(i).into_owned())
        .chain([Vector3::x(), Vector3::y(), Vector3::z()])
    {
        let a = if a.norm() > 0.0 && a.iter().all(|v| v.is_finite()) {
            a.normalize()
        } else {
            continue;
        };
        if axes.iter().all(|b| b.dot(&a).abs() < 1.0 - 1e-9) {
            axes.push(a);
        }
    }
    axes
}

/// The best covering of `items` by 1 to [`MAX_PIECES`] capsules parallel to `axis` (slabs
/// across it), with its total volume; each extra piece must save [`PIECE_GAIN`].
fn pieces_along(items: &Items, mean: &Vector3<f64>, axis: &Vector3<f64>) -> (Vec<Piece>, f64) {
    let (mean, axis) = (*mean, *axis);
    let mut best: Vec<Piece> = Vec::new();
    let mut best_vol = f64::INFINITY;
    let ts: Vec<f64> = items.iter().map(|(c, _)| (c - mean).dot(&axis)).collect();
    let (tmin, tmax) = ts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
            (a.min(*t), b.max(*t))
        });
    if !(tmax > tmin) {
        return (best, best_vol);
    }
    let perp: Vec<Vector3<f64>> = items
        .iter()
        .zip(&ts)
        .map(|((c, _), t)| c - mean - axis * *t)
        .collect();
    for k in 1..=MAX_PIECES {
        let bounds: Vec<f64> = (0..=k)
            .map(|i| tmin + (tmax - tmin) * i as f64 / k as f64)
            .collect();
        let mut fitted = Vec::with_capacity(k);
        for s in 0..k {
            let (lo, hi) = (bounds[s], bounds[s + 1]);
            let inside = |t: f64| (s == 0 || t > lo) && (s + 1 == k || t <= hi);
            // the slab's axis: parallel to `axis`, through the point of the cross section
            // that is the best of a few centres (any parallel axis covers, the radius
            // is taken for it below; only the volume depends on the choice)
            let offset = slab_offset(&perp, &ts, items, &inside);
            let at = |t: f64| mean + offset + axis * t;
            let d_s: Vec<f64> = perp
                .iter()
                .zip(items)
                .map(|(p, (_, r))| (p - offset).norm() + r)
                .collect();
            let envelope = upper_envelope(&ts, &d_s);
            let mut r = d_s
                .iter()
                .zip(&ts)
                .filter(|(_, t)| inside(**t))
                .map(|(d, _)| *d)
                .fold(0.0f64, f64::max);
            // the hull's sections at the slab's inner cuts
            if s > 0 {
                r = r.max(envelope_at(&envelope, lo));
            }
            if s + 1 < k {
                r = r.max(envelope_at(&envelope, hi));
            }
            // pull the outer end in (the inner ends stay on the cuts, where the sections are)
            let mut ends = (lo, hi);
            for step in (1..=8).rev() {
                let pull = r * step as f64 / 8.0;
                let trial = (
                    if s == 0 { (lo + pull).min(hi) } else { lo },
                    if s + 1 == k { (hi - pull).max(lo) } else { hi },
                );
                if trial.0 > trial.1 {
                    continue;
                }
                let (p, q) = (at(trial.0), at(trial.1));
                let covered = items
                    .iter()
                    .zip(&ts)
                    .filter(|(_, t)| inside(**t))
                    .all(|((c, ri), _)| seg_dist(c, &p, &q) + ri <= r);
                if covered {
                    ends = trial;
                    break;
                }
            }
            fitted.push(Piece {
                p: at(ends.0),
                q: at(ends.1),
                radius: r,
            });
        }
        let vol: f64 = fitted.iter().map(Piece::volume).sum();
        if vol < (1.0 - PIECE_GAIN) * best_vol {
            best_vol = vol;
            best = fitted;
        }
    }
    (best, best_vol)
}

/// Where the axis of a slab crosses its cross-section (relative to the line through the
/// items' mean along the slabs' axis), for
/// the items with `inside(t)`: of their centroid, their bounding box's centre and their
/// smallest enclosing circle's centre (approximated by Badoiu and Clarkson's iteration: step
/// towards the farthest item by `1/(i+1)`), the one whose farthest item (distance plus
/// radius) is nearest. The centroid is pulled off-centre by a dense cluster of vertices; the
/// circle's centre is what a capsule's radius depends on.
fn slab_offset(
    perp: &[Vector3<f64>],
    ts: &[f64],
    items: &Items,
    inside: &dyn Fn(f64) -> bool,
) -> Vector3<f64> {
    let members: Vec<(Vector3<f64>, f64)> = perp
        .iter()
        .zip(ts)
        .zip(items)
        .filter(|((_, t), _)| inside(**t))
        .map(|((p, _), (_, r))| (*p, *r))
        .collect();
    // a slab with no item still holds the hull between its two sections
    if members.is_empty() {
        return Vector3::zeros();
    }
    let farthest = |c: &Vector3<f64>| {
        members.iter().map(|(p, r)| ((p - c).norm() + r, p)).fold(
            (f64::NEG_INFINITY, &members[0].0),
            |a, b| {
                if b.0 > a.0 { b } else { a }
            },
        )
    };
    let centroid = members.iter().fold(Vector3::zeros(), |a, (p, _)| a + p) / members.len() as f64;
    let (lo, hi) = members.iter().fold(
        (
            Vector3::repeat(f64::INFINITY),
            Vector3::repeat(f64::NEG_INFINITY),
        ),
        |(lo, hi), (p, _)| (lo.inf(p), hi.sup(p)),
    );
    let mut circle = centroid;
    for i in 1..=64 {
        let (_, p) = farthest(&circle);
        circle += (p - circle) / (i as f64 + 1.0);
    }
    [centroid, (lo + hi) * 0.5, circle]
        .into_iter()
        .filter(|c| c.iter().all(|v| v.is_finite()))
        .map(|c| (farthest(&c).0, c))
        .fold((f64::INFINITY, Vector3::zeros()), |a, b| {
            if b.0 < a.0 { b } else { a }
        })
        .1
}

/// The upper concave envelope of the points `(t_i, d_i)`, as its vertices by increasing `t`
/// (Andrew's monotone chain). At any `t` its value is the largest `(1 - w) d_a + w d_b` over
/// every pair of points on either side (indeed over every convex combination), so it bounds `d`
/// over the hull's section at `t` (`d` is convex along segments between items).
fn upper_envelope(ts: &[f64], ds: &[f64]) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = ts.iter().copied().zip(ds.iter().copied()).collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(pts.len());
    for p in pts {
        // equal t: keep the larger d only
        if let Some(last) = hull.last()
            && last.0 == p.0
        {
            hull.pop();
        }
        while hull.len() >= 2 {
            let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
            // drop b when it lies on or below the chord from a to p
            let cross = (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0);
            if cross >= 0.0 {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(p);
    }
    hull
}

/// The envelope's value at `c` (`c` within its `t` range).
fn envelope_at(env: &[(f64, f64)], c: f64) -> f64 {
    let k = env.partition_point(|p| p.0 < c);
    match k {
        0 => env.first().map_or(0.0, |p| p.1),
        k if k >= env.len() => env.last().map_or(0.0, |p| p.1),
        k => {
            let (a, b) = (env[k - 1], env[k]);
            let w = (c - a.0) / (b.0 - a.0);
            a.1 + (b.1 - a.1) * w
        }
    }
}

/// One capsule or sphere around `items`, whichever is smaller: the bounding sphere or the
/// principal capsule ([`pieces`] then frees the axis of the best one-piece fit).
pub(super) fn single(items: &Items) -> Piece {
    let (c, rs) = bounding_sphere(items);
    let (p, q, rc) = principal_capsule(items);
    let sphere = Piece {
        p: c,
        q: c,
        radius: rs,
    };
    let capsule = Piece { p, q, radius: rc };
    if capsule.volume() < sphere.volume() {
        capsule
    } else {
        sphere
    }
}

/// Directions (a Fibonacci lattice on the sphere) along which [`extreme_items`] keeps the
/// farthest item.
const EXTREME_DIRECTIONS: usize = 96;

/// Simplex moves of each [`free_capsule`] search (two searches: the second restarts from the
/// first's best with a smaller simplex, the usual cure for a Nelder-Mead simplex that
/// collapsed early).
const SIMPLEX_MOVES: usize = 1500;

/// [`EXTREME_DIRECTIONS`] unit vectors spread evenly over the sphere.
fn directions() -> Vec<Vector3<f64>> {
    lattice(EXTREME_DIRECTIONS)
}

/// `count` unit vectors spread evenly over the sphere (a Fibonacci lattice).
pub(super) fn lattice(count: usize) -> Vec<Vector3<f64>> {
    let golden = std::f64::consts::PI * (3.0 - 5.0f64.sqrt());
    (0..count)
        .map(|k| {
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / count as f64;
            let rho = (1.0 - z * z).sqrt();
            let a = golden * k as f64;
            Vector3::new(rho * a.cos(), rho * a.sin(), z)
        })
        .collect()
}

/// The items farthest along each of [`directions`] (`c . d + r` largest): a few dozen of a
/// mesh's hundreds of vertices, nearly its hull. The search's objective uses them only; the
/// radius it returns is taken over every item.
pub(super) fn extreme_items(items: &Items) -> Items {
    let mut keep = vec![false; items.len()];
    for d in directions() {
        let (_, i) = items
            .iter()
            .enumerate()
            .map(|(i, (c, r))| (c.dot(&d) + r, i))
            .fold((f64::NEG_INFINITY, 0), |a, b| if b.0 > a.0 { b } else { a });
        keep[i] = true;
    }
    items
        .iter()
        .zip(&keep)
        .filter(|(_, k)| **k)
        .map(|(it, _)| *it)
        .collect()
}

/// The radius that covers every item from the segment `[p, q]`.
pub(super) fn covering_radius(items: &Items, p: &Vector3<f64>, q: &Vector3<f64>) -> f64 {
    items
        .iter()
        .map(|(c, r)| seg_dist(c, p, q) + r)
        .fold(0.0, f64::max)
}

/// A capsule around `items` whose axis ends move freely (six numbers), from `start`: a
/// Nelder-Mead search for the smallest volume (the radius the farthest item's distance from
/// the axis) [`within_reach_of`](Piece::within_reach_of) `start` (module docs); `start` itself
/// when no such capsule is smaller. Any axis is valid (its radius covers
/// every item, so the capsule covers their hull: it is convex); the search only makes it small.
/// Hand-written: six unknowns, a nonsmooth objective, called at load time only.
fn free_capsule(items: &Items, start: &Piece) -> Piece {
    if items.len() < 8 {
        return *start;
    }
    let reps = extreme_items(items);
    let volume = |x: &[f64; 6]| {
        let (p, q) = (
            Vector3::new(x[0], x[1], x[2]),
            Vector3::new(x[3], x[4], x[5]),
        );
        let piece = Piece {
            p,
            q,
            radius: covering_radius(&reps, &p, &q),
        };
        if piece.within_reach_of(start) {
            piece.volume()
        } else {
            f64::INFINITY
        }
    };
    let (_, extent) = bounding_sphere(items);
    let mut x = [
        start.p.x, start.p.y, start.p.z, start.q.x, start.q.y, start.q.z,
    ];
    for step in [0.1, 0.02] {
        x = nelder_mead(&volume, x, step * extent, SIMPLEX_MOVES);
    }
    let (p, q) = (
        Vector3::new(x[0], x[1], x[2]),
        Vector3::new(x[3], x[4], x[5]),
    );
    let free = Piece {
        p,
        q,
        radius: covering_radius(items, &p, &q),
    };
    // the radius over every item may exceed the one over the extreme items a little
    if free.within_reach_of(start) {
        free
    } else {
        *start
    }
}

/// The Nelder-Mead simplex search (reflection 1, expansion 2, contraction 1/2, shrink 1/2)
/// for a minimum of `f` from `x0`, the first simplex `x0` and `x0 + step e_i`, for `moves`
/// moves; returns the best vertex.
pub(super) fn nelder_mead<const N: usize>(
    f: &dyn Fn(&[f64; N]) -> f64,
    x0: [f64; N],
    step: f64,
    moves: usize,
) -> [f64; N] {
    let mut simplex: Vec<([f64; N], f64)> = (0..=N)
        .map(|i| {
            let mut x = x0;
            if i > 0 {
                x[i - 1] += step;
            }
            (x, f(&x))
        })
        .collect();
    let along = |a: &[f64; N], b: &[f64; N], t: f64| {
        let mut x = *a;
        for k in 0..N {
            x[k] = a[k] + t * (b[k] - a[k]);
        }
        x
    };
    for _ in 0..moves {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let (best, worst) = (simplex[0].1, simplex[N].1);
        if !(worst - best > 1e-15 * best.abs()) {
            break;
        }
        let mut centroid = [0.0; N];
        for (x, _) in &simplex[..N] {
            for k in 0..N {
                centroid[k] += x[k] / N as f64;
            }
        }
        let xw = simplex[N].0;
        let xr = along(&centroid, &xw, -1.0);
        let fr = f(&xr);
        if fr < best {
            let xe = along(&centroid, &xw, -2.0);
            let fe = f(&xe);
            simplex[N] = if fe < fr { (xe, fe) } else { (xr, fr) };
        } else if fr < simplex[N - 1].1 {
            simplex[N] = (xr, fr);
        } else {
            let (xc, fc) = if fr < worst {
                let xc = along(&centroid, &xr, 0.5);
                (xc, f(&xc))
            } else {
                let xc = along(&centroid, &xw, 0.5);
                (xc, f(&xc))
            };
            if fc < worst.min(fr) {
                simplex[N] = (xc, fc);
            } else {
                let x0 = simplex[0].0;
                for v in simplex.iter_mut().skip(1) {
                    v.0 = along(&x0, &v.0, 0.5);
                    v.1 = f(&v.0);
                }
            }
        }
    }
    simplex
        .into_iter()
        .fold(
            ([0.0; N], f64::INFINITY),
            |a, b| if b.1 < a.1 { b } else { a },
        )
        .0
}

/// The centres' mean and covariance.
pub(super) fn mean_and_covariance(items: &Items) -> (Vector3<f64>, Matrix3<f64>) {
    let n = items.len() as f64;
    let mean = items.iter().map(|(c, _)| c).sum::<Vector3<f64>>() / n;
    let cov = items
        .iter()
        .map(|(c, _)| (c - mean) * (c - mean).transpose())
        .sum::<Matrix3<f64>>()
        / n;
    (mean, cov)
}

/// The centres' mean and the principal axis of their covariance.
fn principal_axis(items: &Items) -> (Vector3<f64>, Vector3<f64>) {
    let (mean, cov) = mean_and_covariance(items);
    let eig = cov.symmetric_eigen();
    let axis = eig.eigenvectors.column(eig.eigenvalues.imax()).into_owned();
    let axis = if axis.norm() > 0.0 {
        axis.normalize()
    } else {
        Vector3::z()
    };
    (mean, axis)
}

/// What the fits' tests share: the cover test and the random bent clouds.
#[cfg(test)]
pub(super) mod testing {
    use super::*;
    use crate::rng::SplitMix;

    /// Whether the ball `(x, r)` is inside one of `pieces`.
    pub fn covered(pieces: &[Piece], x: &Vector3<f64>, r: f64) -> bool {
        pieces
            .iter()
            .any(|p| seg_dist(x, &p.p, &p.q) + r <= p.radius + 1e-12)
    }

    /// `n` items along a bar from `-half` to `half` on x, bent by `bend * t^2` in y, `0.03`
    /// thick, `wide` thick beyond `t > wide_from` (a gripper on a forearm), the z spread scaled
    /// by `z_scale`; each item's radius drawn by `radius`.
    pub fn bent_cloud(
        rng: &mut SplitMix,
        n: usize,
        (half, bend): (f64, f64),
        (wide_from, wide): (f64, f64),
        z_scale: f64,
        radius: &dyn Fn(&mut SplitMix) -> f64,
    ) -> Items {
        (0..n)
            .map(|_| {
                let t = rng.range(-half, half);
                let w = if t > wide_from { wide } else { 0.03 };
                let c = Vector3::new(
                    t,
                    bend * t * t + rng.range(-w, w),
                    rng.range(-w, w) * z_scale,
                );
                (c, radius(rng))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::testing::covered;
    use super::*;
    use crate::rng::SplitMix;

    /// Random point clouds (long, bent, with a wide end): every item and every random convex combination
    /// of items (points of the hull, which a cut between slabs must not lose) is covered.
    #[test]
    fn pieces_cover_the_hull_not_only_the_vertices() {
        let mut rng = SplitMix::new(5);
        let mut several = 0;
        for case in 0..60 {
            let n = 20 + case * 3;
            let bend = rng.range(0.0, 1.5);
            // odd cases: a bar with a wide end (a gripper on a forearm)
            let wide = if case % 2 == 1 {
                (0.5, 0.4)
            } else {
                (f64::INFINITY, 0.03)
            };
            let items = super::testing::bent_cloud(
                &mut rng,
                n,
                (1.0, bend),
                wide,
                1.0 + case as f64 / 20.0,
                &|r| r.range(0.0, 0.02),
            );
            let chosen = pieces(&items);
            let total: f64 = chosen.iter().map(Piece::volume).sum();
            assert!(
                total <= single(&items).volume() + 1e-15,
                "case {case}: cutting grew the volume"
            );
            // the free capsule mostly wins now: the best slabs (as `pieces` tries them) are
            // checked on their own, so the cut path stays covered
            let (mean, cov) = mean_and_covariance(&items);
            let cut = candidate_axes(&cov)
                .iter()
                .map(|axis| pieces_along(&items, &mean, axis))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap()
                .0;
            several += usize::from(cut.len() > 1);
            for fitted in [&chosen, &cut] {
                for (c, r) in &items {
                    assert!(covered(fitted, c, *r), "case {case}: an item is outside");
                }
                for _ in 0..2000 {
                    // a random convex combination of three items (radii combined the same way)
                    let (i, j, k) = (
                        (rng.range(0.0, n as f64) as usize).min(n - 1),
                        (rng.range(0.0, n as f64) as usize).min(n - 1),
                        (rng.range(0.0, n as f64) as usize).min(n - 1),
                    );
                    let (a, b) = (rng.range(0.0, 1.0), rng.range(0.0, 1.0));
                    let (a, b) = if a + b > 1.0 {
                        (1.0 - a, 1.0 - b)
                    } else {
                        (a, b)
                    };
                    let w = [1.0 - a - b, a, b];
                    let x = items[i].0 * w[0] + items[j].0 * w[1] + items[k].0 * w[2];
                    let r = items[i].1 * w[0] + items[j].1 * w[1] + items[k].1 * w[2];
                    assert!(
                        covered(fitted, &x, r),
                        "case {case}: a hull point is outside"
                    );
                }
            }
        }
        // the cuts cover the items' convex hull, so they pay off where the hull itself narrows
        assert!(
            several >= 1,
            "some clouds are cut into several pieces ({several})"
        );
    }

    /// The envelope's value is the largest interpolation over straddling pairs (brute force).
    /// A cone drawn as a finely cut base disk and a few vertices at its tip: the vertices'
    /// principal axis lies across the disk, where the shape is short. The fit must still lie
    /// along the cone (a frame axis): with the principal axis alone its volume was 4 times
    /// this bound.
    #[test]
    fn a_mesh_with_a_dense_cap_is_fitted_along_its_length() {
        let mut items: Items = (0..1000)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 1000.0;
                (Vector3::new(0.0, 0.3 * a.cos(), 0.3 * a.sin()), 1e-6)
            })
            .collect();
        for (y, z) in [(0.01, 0.01), (-0.01, 0.01), (0.01, -0.01), (-0.01, -0.01)] {
            items.push((Vector3::new(1.5, y, z), 1e-6));
        }
        let fitted = pieces(&items);
        for (c, r) in &items {
            assert!(covered(&fitted, c, *r), "an item is outside");
        }
        let vol: f64 = fitted.iter().map(Piece::volume).sum();
        assert!(vol < 0.5, "fitted volume {vol} m^3 for a cone of 0.14 m^3");
    }

    /// A bent forearm (a disk at one end, a block offset to the side at the other, as the
    /// Panda's `link5`): the free capsule covers every item and is no larger than the best of
    /// 50,000 random axes (each with its exact covering radius), an independent search; and
    /// smaller than the principal capsule, whose axis the block's vertices pull off the bend.
    #[test]
    fn the_free_capsule_beats_a_random_search_over_axes() {
        let mut items: Items = Vec::new();
        for i in 0..64 {
            let a = i as f64 * std::f64::consts::TAU / 64.0;
            for z in [-0.265, -0.2] {
                items.push((Vector3::new(0.055 * a.cos(), 0.055 * a.sin(), z), 1e-6));
            }
        }
        for x in [-0.05, 0.05] {
            for y in [0.02, 0.13] {
                for z in [-0.03, 0.05] {
                    items.push((Vector3::new(x, y, z), 1e-6));
                }
            }
        }
        let (p, q, r) = principal_capsule(&items);
        let principal = Piece { p, q, radius: r };
        let free = free_capsule(&items, &principal);
        for (c, r) in &items {
            assert!(covered(&[free], c, *r), "an item is outside");
        }
        assert!(
            free.within_reach_of(&principal),
            "{free:?} outgrew {principal:?}"
        );
        let mut rng = SplitMix::new(21);
        let mut best = f64::INFINITY;
        for _ in 0..50_000 {
            let mut end = || {
                Vector3::new(
                    rng.range(-0.06, 0.06),
                    rng.range(-0.06, 0.14),
                    rng.range(-0.27, 0.06),
                )
            };
            let (a, b) = (end(), end());
            let radius = covering_radius(&items, &a, &b);
            best = best.min(Piece { p: a, q: b, radius }.volume());
        }
        let v = free.volume();
        assert!(v <= best, "free capsule {v} m^3, random search {best} m^3");
        assert!(
            v < 0.8 * principal.volume(),
            "free capsule {v} m^3, principal {} m^3",
            principal.volume()
        );
    }

    /// The bound on a free capsule: no fatter, and no farther along the first's axis at either
    /// end; a tilted capsule inside those bounds passes, one a hair past either does not.
    #[test]
    fn within_reach_bounds_radius_and_both_ends_along_the_axis() {
        let base = Piece {
            p: Vector3::new(0.0, 0.0, 0.0),
            q: Vector3::new(1.0, 0.0, 0.0),
            radius: 0.2,
        };
        let tilted = Piece {
            p: Vector3::new(0.1, -0.1, 0.05),
            q: Vector3::new(0.9, 0.1, -0.05),
            radius: 0.15,
        };
        assert!(tilted.within_reach_of(&base));
        assert!(
            !Piece {
                radius: 0.2 + 1e-9,
                ..base
            }
            .within_reach_of(&base)
        );
        // reaches 1e-9 past the far end, then past the near end
        let far = Piece {
            q: Vector3::new(1.05 + 1e-9, 0.3, 0.0),
            ..tilted
        };
        assert!(!far.within_reach_of(&base));
        let near = Piece {
            p: Vector3::new(-0.05 - 1e-9, 0.0, 0.0),
            ..tilted
        };
        assert!(!near.within_reach_of(&base));
        // a sphere has no axis: the radius alone bounds
        let ball = Piece { q: base.p, ..base };
        assert!(tilted.within_reach_of(&ball));
    }

    #[test]
    fn envelope_is_the_largest_interpolation() {
        let mut rng = SplitMix::new(9);
        for _ in 0..100 {
            let n = 30;
            let ts: Vec<f64> = (0..n).map(|_| rng.range(-1.0, 1.0)).collect();
            let ds: Vec<f64> = (0..n).map(|_| rng.range(0.0, 1.0)).collect();
            let env = upper_envelope(&ts, &ds);
            for _ in 0..20 {
                let c = rng.range(-0.9, 0.9);
                let mut best = f64::NEG_INFINITY;
                for a in 0..n {
                    for b in 0..n {
                        if ts[a] <= c && ts[b] > c {
                            let w = (c - ts[a]) / (ts[b] - ts[a]);
                            best = best.max(ds[a] + (ds[b] - ds[a]) * w);
                        }
                    }
                }
                if best.is_finite() {
                    assert!(envelope_at(&env, c) >= best - 1e-12);
                    assert!(envelope_at(&env, c) <= best + 1e-9);
                }
            }
        }
    }
}
