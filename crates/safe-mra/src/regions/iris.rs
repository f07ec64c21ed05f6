//! IRIS-style region inflation (Deits and Tedrake 2015) with exact geometry.
//!
//! From a seed (a point, or a segment / set of points whose hull must stay free), alternate
//!
//! 1. **separating hyperplanes**: for every obstacle, the exact closest point to the current
//!    ellipsoid `E = {L w + d}` in E's metric, `min |w|^2 s.t. d + L w in obstacle` (a tiny QP
//!    solved by the project's QP solver); obstacles are taken nearest first, those already cut off
//!    by an earlier plane are skipped (lazily: a bounding-box lower bound on the metric distance
//!    orders them, so an obstacle cut off before its turn costs no QP: a cloud of 15,000 boxes
//!    needs hundreds of QPs per iteration, not 15,000), and each plane is tangent to the scaled
//!    ellipsoid at the closest point. Its offset is `min over the obstacle's vertices of a.v - margin`, so the
//!    obstacle inflated by the margin (the link radius) lies exactly outside. Workspace faces
//!    (moved in by the margin) are added too. If a tangent plane would cut the seed, a maximum-
//!    margin plane between the seed points and the obstacle's vertices (a small QP) replaces it
//!    (route planning); IRIS on its own takes FIRI's plane instead (of the planes that keep the
//!    seed in and the obstacle out, the one farthest from the ellipsoid's centre), turned
//!    toward the max-margin plane only as far as the margins need.
//! 2. **MVIE** of the resulting polytope ([`mvie`](super::mvie)).
//!
//! until the ellipsoid's volume grows by less than `growth_tol` (relative; a growth below it
//! on an inner iteration's loose MVIE is confirmed on the refined one first). The region
//! returned pairs the last polytope with its own MVIE.
//!
//! The seed is always kept inside the polytope (every separating plane keeps it on the inner
//! side, as FIRI does). IRIS on its own ([`IrisSettings::default`]) returns the largest
//! iterate: its ellipsoid may grow away from a seed beside a wall into the free space beyond.
//! Route planning ([`IrisSettings::for_route`], `seed_in_ellipsoid`) also keeps the seed's
//! center (the point, or the segment's midpoint) inside the ellipsoid: the
//! region returned is the largest iterate whose MVIE holds it (with `keep_growing` off, a later
//! one that loses it ends the growth). Iterates before the first that holds it do not stop the growth: their planes still
//! keep the seed inside the polytope, and a later, larger iterate usually holds it (stopping
//! there, with the polytope clipped to a box around the seed, made regions up to 100x smaller
//! than Drake's IRIS from the same seed). Only if no iterate holds it is the first polytope
//! intersected with a centrally symmetric box around the seed, shrunk until the MVIE (then
//! centered near the seed) contains it.

use super::mvie::{Mvie, MvieSettings, mvie, refine};
use crate::error::{Error, PlanError, Result};
use crate::geometry::{Ellipsoid, Matrix, Polytope, Vector, linalg::lower_inverse};
use crate::scene::{Obstacle, Scene};
use mra_qp::{Problem, QpWorkspace, Status};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::time::Instant;

/// Settings of region inflation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IrisSettings {
    /// Stop when the volume grows by less than this fraction in one iteration.
    pub growth_tol: f64,
    /// Once an iterate's ellipsoid has held the seed, go on growing after one that loses it
    /// and return the largest that holds it (`true`: the largest regions, IRIS on its own);
    /// `false` stops at the first that loses it (route planning: regions stay centred on their
    /// seeds, which consecutive regions' overlap around the arm relies on).
    pub keep_growing: bool,
    /// Whether the ellipsoid must hold the seed's centre (`true`: route planning, whose
    /// consecutive regions overlap around the arm only if each stays centred on its seed).
    /// `false` (IRIS on its own): only the polytope must hold the seed, as in FIRI (Wang et
    /// al. 2023): the separating planes always keep it inside, and the ellipsoid grows into the
    /// largest free space the polytope gives, even where the seed sits beside a wall.
    pub seed_in_ellipsoid: bool,
    /// At most this many hyperplane/MVIE iterations (0 counts as 1).
    pub max_iterations: usize,
    /// Clearance kept from obstacles and workspace faces (the link radius).
    pub margin: f64,
    /// The MVIE solver's settings.
    pub mvie: MvieSettings,
    /// Clip regions to this box instead of the workspace (`None`: the workspace). Route planning
    /// clips the axes the base cannot drive to where the arm can reach, so that the ellipsoids
    /// are centered on the arm's actual zone instead of, say, the middle of a tall room.
    pub bounds: Option<([f64; 3], [f64; 3])>,
}

impl Default for IrisSettings {
    /// IRIS on its own (`safe-mra regions --seeds`, `inflate_region`): grow until the volume
    /// gains less than 0.1 % (Drake's relative threshold), up to 100 iterations, keeping the
    /// largest iterate that holds the seed: measured against Drake's IRIS on the same seeds
    /// (tests/iris_volume.rs).
    fn default() -> Self {
        IrisSettings {
            growth_tol: 1e-3,
            max_iterations: 100,
            keep_growing: true,
            seed_in_ellipsoid: false,
            margin: 0.0,
            mvie: MvieSettings::default(),
            bounds: None,
        }
    }
}

impl IrisSettings {
    /// The settings route planning uses: stop at 2 % volume growth or 12 iterations, and at the
    /// first iterate that loses the seed. Measured on the 50-scene suite with ellipsoids only:
    /// 49/50 with these, 47/50 with the larger regions of [`Default`] (larger, off-centre
    /// ellipsoids overlap less around the arm), at a lower planning time.
    pub fn for_route() -> Self {
        IrisSettings {
            growth_tol: 2e-2,
            max_iterations: 12,
            keep_growing: false,
            seed_in_ellipsoid: true,
            ..Self::default()
        }
    }
}

/// Whether every seed point's ball (radius `radii[i]`, none: 0) is inside `poly`.
fn seed_in<const D: usize>(poly: &Polytope<D>, seed: &[Vector<D>], radii: &[f64]) -> bool {
    seed.iter().enumerate().all(|(i, s)| {
        let r = radii.get(i).copied().unwrap_or(0.0);
        (0..poly.len()).all(|f| poly.normals[f].dot(s) + r <= poly.offsets[f] + 1e-12)
    })
}

/// One obstacle-free region: a polytope and its maximum-volume inscribed ellipsoid.
#[derive(Clone, Debug)]
pub struct Region<const D: usize> {
    /// The seed points (one point, or the ends of a segment).
    pub seed: Vec<Vector<D>>,
    /// The obstacle-free polytope `{x : a x <= b}`.
    pub polytope: Polytope<D>,
    /// Its MVIE: the safe set `C_k` of the CBF.
    pub ellipsoid: Ellipsoid<D>,
    /// `L` and `d` of the ellipsoid `{L w + d}`.
    pub shape: (Matrix<D>, Vector<D>),
    /// Bound on the MVIE's `log det` suboptimality.
    pub mvie_gap: f64,
    /// Hyperplane/MVIE iterations done.
    pub iterations: usize,
    /// Wall time of the inflation in milliseconds.
    pub time_ms: f64,
}

/// Reusable buffers for inflating many regions in one scene.
#[derive(Debug)]
pub struct Inflator<const D: usize> {
    qp: QpWorkspace,
    a: Vec<f64>,
    b: Vec<f64>,
    bounds: Vec<(f64, usize)>,
    exact: BinaryHeap<Nearest<D>>,
}

/// An obstacle with its exact closest point `w` in the ellipsoid's metric, nearest first in a
/// [`BinaryHeap`].
#[derive(Debug)]
struct Nearest<const D: usize> {
    dist: f64,
    index: usize,
    w: Vector<D>,
}

impl<const D: usize> PartialEq for Nearest<D> {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl<const D: usize> Eq for Nearest<D> {}

impl<const D: usize> PartialOrd for Nearest<D> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl<const D: usize> Ord for Nearest<D> {
    /// Reversed (the heap's top is the nearest), ties by index so the order is deterministic.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .dist
            .total_cmp(&self.dist)
            .then(other.index.cmp(&self.index))
    }
}

impl<const D: usize> Default for Inflator<D> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const D: usize> Inflator<D> {
    /// Empty buffers.
    pub fn new() -> Self {
        Inflator {
            qp: QpWorkspace::new(D + 1, 64),
            a: Vec::new(),
            b: Vec::new(),
            bounds: Vec::new(),
            exact: BinaryHeap::new(),
        }
    }

    /// Inflates a region from `seed` (1 point, or 2+ points whose convex hull must stay in the
    /// polytope).
    pub fn inflate(
        &mut self,
        scene: &Scene<D>,
        seed: &[Vector<D>],
        settings: &IrisSettings,
    ) -> Result<Region<D>> {
        self.inflate_bodies(scene, seed, &[], settings)
    }

    /// [`inflate`](Self::inflate) for a seed of bodies: seed point `i` is the centre of a ball
    /// of radius `radii[i]` (metres beyond `settings.margin`; an empty slice: all 0) that must
    /// stay in the polytope with the hull of the seed. Every plane `a.x <= b` (unit `a`) is
    /// kept only when `a.s_i + radii[i] <= b` for every seed point, the exact condition for the
    /// ball; a seed point closer than `margin + radii[i]` to an obstacle is refused.
    pub fn inflate_bodies(
        &mut self,
        scene: &Scene<D>,
        seed: &[Vector<D>],
        radii: &[f64],
        settings: &IrisSettings,
    ) -> Result<Region<D>> {
        let t0 = Instant::now();
        if seed.is_empty() {
            return Err(Error::invalid("seed", "needs at least one point"));
        }
        if !radii.is_empty() && radii.len() != seed.len() {
            return Err(Error::invalid(
                "seed",
                format!("{} radii for {} seed points", radii.len(), seed.len()),
            ));
        }
        let radius = |i: usize| radii.get(i).copied().unwrap_or(0.0);
        let center = seed.iter().fold(Vector::<D>::zeros(), |s, p| s + p) / seed.len() as f64;
        for (i, p) in seed.iter().enumerate() {
            scene
                .point_clearance(p, settings.margin + radius(i))
                .map_err(|e| {
                    Error::Plan(PlanError::SeedNotFree {
                        index: None,
                        point: p.as_slice().to_vec(),
                        why: e,
                    })
                })?;
        }
        // a small ball at the seed center to start from
        let r0 = 1e-3 * scene.extent();
        let mut l = Matrix::<D>::identity() * r0;
        let mut d = center;
        // iterations use a loose MVIE tolerance; the final region is refined to the tight one
        let loose = MvieSettings {
            gap_tol: settings.mvie.gap_tol.max(1e-2),
            ..settings.mvie
        };
        // the largest iterate whose ellipsoid holds the seed's centre. Until one does,
        // iterations go on from the ellipsoids that miss it (their planes still keep the seed in
        // the polytope; a later, larger one usually holds it); after one has, the first that
        // loses it ends the growth unless `keep_growing`
        let mut best: Option<(Polytope<D>, Mvie<D>)> = None;
        let mut first_poly: Option<Polytope<D>> = None;
        let mut prev_logdet = f64::NEG_INFINITY;
        let mut iterations = 0;
        for it in 0..settings.max_iterations.max(1) {
            iterations = it + 1;
            let poly = self.separate(scene, seed, radii, &l, &d, settings)?;
            let interior = if poly.contains(&d, -1e-12) { d } else { center };
            let mut sol = mvie(&poly, &interior, Some((&l, &d)), &loose)?;
            let mut grown = (sol.log_det - prev_logdet).exp() - 1.0; // relative volume growth
            if grown < settings.growth_tol && sol.gap > settings.growth_tol {
                // the loose log-det may be off by up to its gap: a growth below the tolerance
                // is confirmed on the refined ellipsoid before it stops the growth (an
                // ellipsoid that slides along a wall grows a little at every iteration, and
                // stopping on the loose value's noise left such a region at 0.81 of Drake's)
                sol = refine(&poly, &sol, &settings.mvie)?;
                grown = (sol.log_det - prev_logdet).exp() - 1.0;
            }
            let logdet = sol.log_det;
            // the polytope holds the seed by construction (every plane keeps its balls on the
            // inner side); the ellipsoid too, where asked
            let holds_seed = if settings.seed_in_ellipsoid {
                sol.ellipsoid()?.contains(&center)
            } else {
                seed_in(&poly, seed, radii)
            };
            l = sol.l;
            d = sol.d;
            if first_poly.is_none() {
                first_poly = Some(poly.clone());
            }
            if holds_seed {
                if best.as_ref().is_none_or(|b| logdet > b.1.log_det) {
                    best = Some((poly, sol));
                }
            } else if best.is_some() && !settings.keep_growing {
                break;
            }
            if grown < settings.growth_tol {
                break;
            }
            prev_logdet = logdet;
        }
        let (mut poly, mut sol) = match best {
            Some(b) => b,
            // no iterate held the seed: clip the first polytope around it
            None => self.seed_guard(
                first_poly.as_ref().expect("at least one iteration"),
                seed,
                radii,
                &center,
                settings,
            )?,
        };
        if sol.gap > settings.mvie.gap_tol {
            sol = refine(&poly, &sol, &settings.mvie)?;
        }
        let held = if settings.seed_in_ellipsoid {
            sol.ellipsoid()?.contains(&center)
        } else {
            seed_in(&poly, seed, radii)
        };
        if !held {
            (poly, sol) = self.seed_guard(&poly, seed, radii, &center, settings)?;
        }
        Ok(Region {
            seed: seed.to_vec(),
            polytope: poly,
            ellipsoid: sol.ellipsoid()?,
            shape: (sol.l, sol.d),
            mvie_gap: sol.gap,
            iterations,
            time_ms: t0.elapsed().as_secs_f64() * 1e3,
        })
    }

    /// The separating polytope for the ellipsoid `{L w + d}`.
    fn separate(
        &mut self,
        scene: &Scene<D>,
        seed: &[Vector<D>],
        radii: &[f64],
        l: &Matrix<D>,
        d: &Vector<D>,
        settings: &IrisSettings,
    ) -> Result<Polytope<D>> {
        let margin = settings.margin;
        // the seed's balls are on the inner side of the unit-normal plane `a.x <= b`
        let seed_inside = |a: &Vector<D>, b: f64, tol: f64| {
            seed.iter()
                .enumerate()
                .all(|(i, s)| a.dot(s) + radii.get(i).copied().unwrap_or(0.0) <= b - tol)
        };
        let mut poly = Polytope::new();
        for k in 0..D {
            let mut e = Vector::<D>::zeros();
            e[k] = 1.0;
            let (lo, hi) = match &settings.bounds {
                Some((lo, hi)) => (lo[k].max(scene.lower[k]), hi[k].min(scene.upper[k])),
                None => (scene.lower[k], scene.upper[k]),
            };
            poly.push(e, hi - margin);
            poly.push(-e, -(lo + margin));
        }
        let linv_t = lower_inverse(l).transpose();
        // Obstacles are visited nearest first in E's metric, lazily: a cheap lower bound on each
        // one's metric distance (below) orders them, and the exact closest point (a QP) is
        // computed only for an obstacle that the planes so far do not cut off. The planes are
        // those of the eager order: an obstacle cut off when its bound comes up is cut off at
        // its exact turn too (planes are only added), and an exact distance is taken only once
        // no bound below it remains.
        let row_norms = Vector::<D>::from_fn(|k, _| l.row(k).norm().max(f64::MIN_POSITIVE));
        self.bounds.clear();
        for (i, ob) in scene.obstacles.iter().enumerate() {
            self.bounds
                .push((metric_distance_bound(ob, l, d, &row_norms), i));
        }
        self.bounds.sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
        self.exact.clear();
        let scale = scene.extent();
        let mut next_bound = 0;
        loop {
            let bound = self.bounds.get(next_bound).map(|b| b.0);
            let take_exact = match (self.exact.peek(), bound) {
                (Some(e), Some(b)) => e.dist <= b,
                (Some(_), None) => true,
                (None, Some(_)) => false,
                (None, None) => break,
            };
            if !take_exact {
                let i = self.bounds[next_bound].1;
                next_bound += 1;
                let ob = &scene.obstacles[i];
                if !excluded(&poly, ob, margin) {
                    let w = self.closest_point(ob, i, l, d)?;
                    self.exact.push(Nearest {
                        dist: w.norm(),
                        index: i,
                        w,
                    });
                }
                continue;
            }
            let Nearest { dist, index: i, w } = self.exact.pop().expect("peeked");
            let ob = &scene.obstacles[i];
            if excluded(&poly, ob, margin) {
                continue;
            }
            let mut a = if dist > 1e-12 {
                linv_t * w
            } else {
                Vector::<D>::zeros()
            };
            let mut ok = a.norm() > 0.0;
            if ok {
                a /= a.norm();
                let b = support_offset(&a, &ob.vertices, margin);
                ok = seed_inside(&a, b, 1e-12 * scale);
                if ok {
                    poly.push(a, b);
                }
            }
            if !ok {
                // IRIS on its own: the plane farthest from the ellipsoid's centre (in its
                // metric) that keeps the seed on the inner side, where there is one, else the
                // tangent plane; either is then turned toward the max-margin plane as far as
                // the margins need (below)
                let tangent = if settings.seed_in_ellipsoid {
                    a
                } else {
                    self.seed_keeping_plane(seed, &ob.vertices, &linv_t, d)
                        .unwrap_or(a)
                };
                a = self.max_margin_plane(seed, &ob.vertices).ok_or_else(|| {
                    Error::Plan(PlanError::SeedNotFree {
                        index: None,
                        point: seed[0].as_slice().to_vec(),
                        why: format!("it touches obstacle {i} (inflated by the link radius)"),
                    })
                })?;
                let b = support_offset(&a, &ob.vertices, margin);
                if !seed_inside(&a, b, 0.0) {
                    return Err(PlanError::SeedNotFree {
                        index: None,
                        point: seed[0].as_slice().to_vec(),
                        why: format!("it is within the link radius of obstacle {i}"),
                    }
                    .into());
                }
                // IRIS on its own: turn the tangent plane (which cut the seed) toward the
                // max-margin plane only as far as keeping the seed needs (bisection on the
                // blend; the max-margin end keeps it), so the plane stays as far from the
                // ellipsoid as the seed allows, as FIRI's seed-constrained planes do
                if !settings.seed_in_ellipsoid && tangent.norm() > 0.0 {
                    let blend = |t: f64| {
                        let v = tangent * (1.0 - t) + a * t;
                        let n = v.norm();
                        (n > 1e-12).then(|| v / n)
                    };
                    let keeps = |t: f64| {
                        blend(t).is_some_and(|v| {
                            seed_inside(&v, support_offset(&v, &ob.vertices, margin), 0.0)
                        })
                    };
                    let (mut lo, mut hi) = (0.0, 1.0);
                    for _ in 0..40 {
                        let mid = 0.5 * (lo + hi);
                        if keeps(mid) {
                            hi = mid;
                        } else {
                            lo = mid;
                        }
                    }
                    if let Some(v) = blend(hi).filter(|_| keeps(hi)) {
                        a = v;
                    }
                }
                let b = support_offset(&a, &ob.vertices, margin);
                poly.push(a, b);
            }
        }
        Ok(poly)
    }

    /// The closest point of obstacle `i` to the ellipsoid `{L w + d}` in its metric: `w` of
    /// `min 1/2 |w|^2  s.t.  -(L^T a_f) w >= a_f d - b_f` for every facet `f`.
    fn closest_point(
        &mut self,
        ob: &Obstacle<D>,
        i: usize,
        l: &Matrix<D>,
        d: &Vector<D>,
    ) -> Result<Vector<D>> {
        self.a.clear();
        self.b.clear();
        for (af, bf) in ob.polytope.normals.iter().zip(&ob.polytope.offsets) {
            let la = l.transpose() * af;
            self.a.extend(la.iter().map(|v| -v));
            self.b.push(af.dot(d) - bf);
        }
        match self.min_norm_point() {
            Ok((Status::Optimal, w)) => Ok(w),
            Ok((st, _)) => Err(PlanError::Inflation(format!(
                "closest-point QP for obstacle {i} failed: {st:?}"
            ))
            .into()),
            Err(e) => Err(PlanError::Inflation(format!("closest-point QP: {e}")).into()),
        }
    }

    /// `min 1/2 |w|^2  s.t.  A w >= b` over the rows in `self.a` (`D` columns) and `self.b`,
    /// solved cold: the status and `w`.
    fn min_norm_point(&mut self) -> std::result::Result<(Status, Vector<D>), mra_qp::QpError> {
        let zero = [0.0; 3];
        let mut w = [0.0; 3];
        self.qp.reset_warm_start();
        let st = self
            .qp
            .solve(&Problem::new(&zero[..D], &self.a, &self.b), &mut w[..D])?;
        Ok((st, Vector::<D>::from_column_slice(&w[..D])))
    }

    /// The plane of FIRI's restrictive inflation (Wang et al. 2023): the unit normal of the plane
    /// that keeps the `seed` points on its inner side and the obstacle `verts` beyond and, of
    /// all such planes, is farthest from the ellipsoid `{L w + d}`'s centre in its metric, so
    /// it cuts the ellipsoid's growth least. In the ellipsoid's coordinates `w = L^-1 (x - d)`
    /// a plane `y.w <= 1` lies `1 / |y|` from the centre, so it is the QP
    /// `min 1/2 |y|^2` s.t. `y.w_v >= 1` (each vertex) and `y.w_s <= 1` (each seed point); the
    /// world normal is `L^-T y`. `None` where no plane keeps the centre, the seed and not the
    /// obstacle on one side (the QP is infeasible). Margins are left to the caller: the plane
    /// goes through the obstacle's vertices and may touch the seed.
    fn seed_keeping_plane(
        &mut self,
        seed: &[Vector<D>],
        verts: &[Vector<D>],
        linv_t: &Matrix<D>,
        d: &Vector<D>,
    ) -> Option<Vector<D>> {
        let linv = linv_t.transpose();
        self.a.clear();
        self.b.clear();
        for v in verts {
            self.a.extend((linv * (v - d)).iter().copied());
            self.b.push(1.0);
        }
        for s in seed {
            self.a.extend((linv * (s - d)).iter().map(|x| -x));
            self.b.push(-1.0);
        }
        let (st, y) = self.min_norm_point().ok()?;
        if st != Status::Optimal {
            return None;
        }
        let a = linv_t * y;
        let n = a.norm();
        (n > 0.0 && n.is_finite()).then(|| a / n)
    }

    /// Unit normal `a` of the maximum-margin plane with `seed` on the side `a.x < b` and the
    /// obstacle `verts` beyond: `min 1/2 |v|^2 + eps/2 beta^2` s.t. `v.o - beta >= 1`,
    /// `beta - v.s >= 1` (an SVM), in coordinates centered at the seed.
    fn max_margin_plane(&mut self, seed: &[Vector<D>], verts: &[Vector<D>]) -> Option<Vector<D>> {
        let c = seed.iter().fold(Vector::<D>::zeros(), |s, p| s + p) / seed.len() as f64;
        self.a.clear();
        self.b.clear();
        for o in verts {
            let o = o - c;
            self.a.extend(o.iter().copied());
            self.a.push(-1.0);
            self.b.push(1.0);
        }
        for s in seed {
            let s = s - c;
            self.a.extend(s.iter().map(|v| -v));
            self.a.push(1.0);
            self.b.push(1.0);
        }
        let zero = [0.0; 4];
        let mut w = [1.0; 4];
        w[D] = 1e-6;
        let mut x = [0.0; 4];
        self.qp.reset_warm_start();
        let st = self
            .qp
            .solve(
                &Problem::new(&zero[..D + 1], &self.a, &self.b).with_weights(&w[..D + 1]),
                &mut x[..D + 1],
            )
            .ok()?;
        if st != Status::Optimal {
            return None;
        }
        let v = Vector::<D>::from_column_slice(&x[..D]);
        let n = v.norm();
        if n > 0.0 { Some(v / n) } else { None }
    }

    /// Shrinks a centrally symmetric box around the seed center (containing the seed) until the
    /// MVIE of `poly` intersected with it contains the center.
    fn seed_guard(
        &mut self,
        poly: &Polytope<D>,
        seed: &[Vector<D>],
        radii: &[f64],
        center: &Vector<D>,
        settings: &IrisSettings,
    ) -> Result<(Polytope<D>, Mvie<D>)> {
        let reach = seed
            .iter()
            .enumerate()
            .map(|(i, s)| {
                (s - center)
                    .abs()
                    .add_scalar(radii.get(i).copied().unwrap_or(0.0))
            })
            .fold(Vector::<D>::zeros(), |m, v| m.sup(&v));
        let mut half = poly
            .normals
            .iter()
            .zip(&poly.offsets)
            .map(|(a, b)| b - a.dot(center))
            .fold(f64::INFINITY, f64::min)
            .max(1e-9)
            * 4.0;
        for _ in 0..40 {
            let mut p = poly.clone();
            for k in 0..D {
                let mut e = Vector::<D>::zeros();
                e[k] = 1.0;
                p.push(e, center[k] + reach[k] + half);
                p.push(-e, -(center[k] - reach[k] - half));
            }
            let sol = mvie(&p, center, None, &settings.mvie)?;
            if sol.ellipsoid()?.contains(center) {
                return Ok((p, sol));
            }
            half *= 0.5;
        }
        Err(PlanError::Inflation(format!(
            "could not keep the seed {:?} inside its region's ellipsoid",
            center.as_slice()
        ))
        .into())
    }
}

/// A lower bound on the distance in the metric of `E = {L w + d}` from `d` to obstacle `ob`
/// (`min |w|` with `L w + d` in it), from its bounding box: with `g` the box's gap from `d` per
/// axis (0 where `d` is within its range), every `x` in it has `|x_k - d_k| >= g_k`, and
/// `x - d = L w` gives `|w| >= g_k / |L_k|` (row `k`) and, along `u = g / |g|`,
/// `|w| >= |g| / |L^T u|`. `O(D^2)`, no QP.
fn metric_distance_bound<const D: usize>(
    ob: &Obstacle<D>,
    l: &Matrix<D>,
    d: &Vector<D>,
    row_norms: &Vector<D>,
) -> f64 {
    let g = (ob.lower - d)
        .sup(&(d - ob.upper))
        .sup(&Vector::<D>::zeros());
    let gn = g.norm();
    if gn == 0.0 {
        return 0.0;
    }
    let signed = Vector::<D>::from_fn(|k, _| if ob.lower[k] > d[k] { g[k] } else { -g[k] });
    let along = l.transpose() * (signed / gn);
    let mut bound = gn / along.norm().max(f64::MIN_POSITIVE);
    for k in 0..D {
        bound = bound.max(g[k] / row_norms[k]);
    }
    bound
}

/// Whether obstacle `ob`, inflated by `margin`, lies beyond one of `poly`'s planes: from its
/// bounding box first (exact for a box, `O(D)` per plane), then from its vertices.
fn excluded<const D: usize>(poly: &Polytope<D>, ob: &Obstacle<D>, margin: f64) -> bool {
    poly.normals.iter().zip(&poly.offsets).any(|(a, b)| {
        let low = (0..D)
            .map(|k| (a[k] * ob.lower[k]).min(a[k] * ob.upper[k]))
            .sum::<f64>();
        low - margin >= *b || (!ob.is_box && support_offset(a, &ob.vertices, margin) >= *b)
    })
}

/// `min over the obstacle's vertices of a.v - margin`: the plane `a x = b` then has the whole
/// obstacle, inflated by the margin, on its far side (exactly, from the vertices).
fn support_offset<const D: usize>(a: &Vector<D>, vertices: &[Vector<D>], margin: f64) -> f64 {
    vertices
        .iter()
        .map(|v| a.dot(v))
        .fold(f64::INFINITY, f64::min)
        - margin
}
