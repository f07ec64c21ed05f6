//! Collision bodies fitted to collision geometry: spheres and capsules that cover every point
//! of a shape (its vertices, or its spheres), with as little excess as a few pieces allow.
//!
//! A shape is a set of balls ("items": a mesh's vertices with a micrometre of slack for their
//! f32 rounding, a box's corners, a sphere, a capsule's two end balls); a convex body covering
//! every item covers their convex hull, so it covers the shape.
//!
//! # More pieces where one would be wasteful
//! A long or bent link in one capsule carries a lot of empty space. [`pieces`] also cuts the
//! shape into 2, 3 or 4 slabs across its principal axis and covers each slab with its own
//! capsule, keeping the cut with the smallest total volume (an extra piece must save at least
//! [`PIECE_GAIN`] of it). A slab must cover the part of the hull between its two planes, not
//! only the vertices there: the hull's intersection with a slab is the hull of the vertices
//! inside and of the points where segments between vertices on either side cross the planes,
//! so those crossing points (with their radii interpolated) are items of both slabs.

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
    let n = items.len() as f64;
    let mean = items.iter().map(|(c, _)| c).sum::<Vector3<f64>>() / n;
    let cov = items
        .iter()
        .map(|(c, _)| (c - mean) * (c - mean).transpose())
        .sum::<Matrix3<f64>>()
        / n;
    let eig = cov.symmetric_eigen();
    let k = eig.eigenvalues.imax();
    let axis = eig.eigenvectors.column(k).into_owned();
    let axis = if axis.norm() > 0.0 {
        axis.normalize()
    } else {
        Vector3::z()
    };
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
        let r = items
            .iter()
            .map(|(c, r)| seg_dist(c, &p, &q) + r)
            .fold(0.0, f64::max);
        if r < best.2 {
            best = (p, q, r);
        }
    }
    best
}

/// The best covering of `items` by 1 to [`MAX_PIECES`] capsules or spheres (module docs).
pub fn pieces(items: &Items) -> Vec<Piece> {
    let one = single(items);
    let mut best = vec![one];
    let mut best_vol = one.volume();
    if items.len() < 8 {
        return best;
    }
    let (mean, axis) = principal_axis(items);
    let ts: Vec<f64> = items.iter().map(|(c, _)| (c - mean).dot(&axis)).collect();
    // the distance from the principal line plus the item's radius: convex along any segment
    // between items (the radius interpolated), so at a crossing point it is at most the
    // interpolation of the two ends' values
    let ds: Vec<f64> = items
        .iter()
        .zip(&ts)
        .map(|((c, r), t)| (c - mean - axis * *t).norm() + r)
        .collect();
    let (tmin, tmax) = ts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
            (a.min(*t), b.max(*t))
        });
    if !(tmax > tmin) {
        return best;
    }
    let at = |t: f64| mean + axis * t;
    for k in 2..=MAX_PIECES {
        let bounds: Vec<f64> = (0..=k)
            .map(|i| tmin + (tmax - tmin) * i as f64 / k as f64)
            .collect();
        // the largest line distance over the hull's section at each inner cut
        let section: Vec<f64> = bounds[1..k]
            .iter()
            .map(|&c| crossing_bound(&ts, &ds, c))
            .collect();
        let mut fitted = Vec::with_capacity(k);
        for s in 0..k {
            let (lo, hi) = (bounds[s], bounds[s + 1]);
            let inside = |t: f64| (s == 0 || t > lo) && (s + 1 == k || t <= hi);
            let mut r = ds
                .iter()
                .zip(&ts)
                .filter(|(_, t)| inside(**t))
                .map(|(d, _)| *d)
                .fold(0.0f64, f64::max);
            if s > 0 {
                r = r.max(section[s - 1]);
            }
            if s + 1 < k {
                r = r.max(section[s]);
            }
            // pull the outer end in (the inner ends stay on the cuts, where the sections are)
            let mut ends = (lo, hi);
            for step in (1..=8).rev() {
                let pull = r * step as f64 / 8.0;
                let trial = (
                    if s == 0 { (lo + pull).min(hi) } else { lo },
                    if s + 1 == k {
                        (hi - pull).max(ends.0.max(lo))
                    } else {
                        hi
                    },
                );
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
    best
}

/// `max (1 - w) d_a + w d_b` over every pair of items on either side of the plane `t = c`
/// (`w` where the segment between them crosses it): a bound on `d` over the hull's section
/// there.
fn crossing_bound(ts: &[f64], ds: &[f64], c: f64) -> f64 {
    let mut best = 0.0f64;
    for (ta, da) in ts.iter().zip(ds) {
        if *ta > c {
            continue;
        }
        for (tb, db) in ts.iter().zip(ds) {
            if *tb <= c {
                continue;
            }
            let w = (c - ta) / (tb - ta);
            best = best.max(da + (db - da) * w);
        }
    }
    best
}

/// One capsule or sphere around `items`, whichever is smaller.
fn single(items: &Items) -> Piece {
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

/// The centres' mean and the principal axis of their covariance.
fn principal_axis(items: &Items) -> (Vector3<f64>, Vector3<f64>) {
    let n = items.len() as f64;
    let mean = items.iter().map(|(c, _)| c).sum::<Vector3<f64>>() / n;
    let cov = items
        .iter()
        .map(|(c, _)| (c - mean) * (c - mean).transpose())
        .sum::<Matrix3<f64>>()
        / n;
    let eig = cov.symmetric_eigen();
    let axis = eig.eigenvectors.column(eig.eigenvalues.imax()).into_owned();
    let axis = if axis.norm() > 0.0 {
        axis.normalize()
    } else {
        Vector3::z()
    };
    (mean, axis)
}
