//! Collision bodies with a bounded excess: spheres and capsules that cover a shape's convex
//! hull and reach at most a given distance beyond it, with as many pieces as that takes (up to
//! a cap). `[robot] max_excess` asks for it (issue 19: "at most 1 cm beyond the mesh, more
//! pieces where one would be wasteful").
//!
//! # The excess, exactly
//! For a convex set `K` (the hull of the items) and any set `S` (the union of the pieces), the
//! largest distance from a point of `S` to `K` is `max over unit d of h_S(d) - h_K(d)`, `h`
//! the support function (the distance from `x` to `K` is `max_d d.x - h_K(d)`; take the max
//! over `x`). A capsule's support is `max(p.d, q.d) + r`, the hull's `max(c.d + r_c)` over the
//! items. [`excess`] evaluates it over [`EXCESS_DIRECTIONS`] lattice directions and the six
//! axis directions (the search's objective, a lower estimate); the fit's decisions and
//! [`reach_beyond`] then climb from the best of them on the sphere to the local maximum
//! (`refined_excess`: on a box the lattice alone was 1.2 mm short; with the climb the estimate
//! is within 1 mm of the exact point-to-box distance, `a_box_is_covered_within_the_bound`).
//!
//! # Cutting the hull, not the vertices
//! A part too far from the hull is cut by a plane and each side is covered by its own capsule.
//! A side must cover the hull's part on its side, not only the items there: `hull(P) ∩ H` is
//! the hull of the items in `H` and of the section `hull(P) ∩ plane`, whose vertices are where
//! the hull's edges (segments between items on either side) cross the plane. Every crossing of
//! two items on opposite sides is a point of the section, so the section is the 2D hull of
//! those crossings (`section`; a crossing keeps the larger of its two items' radii, which
//! covers the hull of the two balls there). Both sides get the section, so the two parts'
//! hulls are exactly the two halves of the hull: the union of the pieces covers it.
//!
//! # Which part is cut, and where
//! Greedy: the part whose capsule reaches farthest beyond the hull is cut next, across each of
//! its covariance's eigenvectors and the frame's axes at the middle of its extent, and the cut
//! whose two capsules reach least far beyond the hull is kept; until every piece is within the
//! bound or [`MAX_BOUNDED_PIECES`] are used. A trial cut's capsules are searched from the
//! principal capsule, a kept cut's from the smallest-volume one (its axis freed:
//! [`super::fit`]); searching every trial from the latter took 1.5 times as long and accepted
//! 683 of the meshed Panda's 700 MotionBenchMaker problems instead of 689.
//!
//! # What round pieces cannot do
//! The excess is bounded, not the volume. Capsules laid along a flat part cover it only where
//! their round sections cover its flat section: one row across a plate of thickness `t` takes
//! at least `pi / 2` of the plate's volume (at radius `t / sqrt(2)`), and one disc or four
//! equal discs on a square section take `pi / 2` of its area as well. A box- or plate-shaped
//! link therefore stays above 1.5 times its hull within [`MAX_BOUNDED_PIECES`] (BENCHMARKS.md,
//! issue 19, "Why spheres and capsules stop short of 1.5x").

use super::fit::{
    Items, Piece, bounding_sphere, candidate_axes, covering_radius, extreme_items, lattice,
    mean_and_covariance, nelder_mead, one_piece, pieces, single,
};
use nalgebra::Vector3;

/// The most pieces one collision element is cut into.
pub const MAX_BOUNDED_PIECES: usize = 12;

/// Directions (a Fibonacci lattice) along which [`excess`] compares supports.
pub const EXCESS_DIRECTIONS: usize = 600;

/// The most crossings a cut computes before it gives up on a part (a mesh of thousands of
/// vertices split in half has millions of pairs; the part then keeps its one capsule).
const MAX_CROSSINGS: usize = 1_000_000;

/// The support values of the hull of `items` along `dirs`.
fn hull_support(items: &Items, dirs: &[Vector3<f64>]) -> Vec<f64> {
    dirs.iter()
        .map(|d| {
            items
                .iter()
                .map(|(c, r)| c.dot(d) + r)
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .collect()
}

/// The support value of a piece along `d`.
fn piece_support(p: &Piece, d: &Vector3<f64>) -> f64 {
    p.p.dot(d).max(p.q.dot(d)) + p.radius
}

/// How far `piece` reaches beyond the hull whose supports along `dirs` are `hull` (module
/// docs): `max_d h_piece(d) - h_hull(d)`, at least 0, over `dirs` only (a lower estimate: the
/// search's objective).
pub fn excess(piece: &Piece, dirs: &[Vector3<f64>], hull: &[f64]) -> f64 {
    dirs.iter()
        .zip(hull)
        .map(|(d, h)| piece_support(piece, d) - h)
        .fold(0.0, f64::max)
}

/// [`excess`], then the best direction climbed on the sphere (steps in its two tangent
/// directions, halved from 0.05 rad down to 1e-4 rad) against the hull of `items` itself: the
/// largest gap lies between lattice directions where the hull has a sharp corner (a box's
/// estimate rose by 1.2 mm this way).
fn refined_excess(piece: &Piece, items: &Items, dirs: &[Vector3<f64>], hull: &[f64]) -> f64 {
    let gap = |d: &Vector3<f64>| {
        let h = items
            .iter()
            .map(|(c, r)| c.dot(d) + r)
            .fold(f64::NEG_INFINITY, f64::max);
        piece_support(piece, d) - h
    };
    let Some((mut d, mut best)) = dirs
        .iter()
        .zip(hull)
        .map(|(d, h)| (*d, piece_support(piece, d) - h))
        .max_by(|a, b| a.1.total_cmp(&b.1))
    else {
        return 0.0;
    };
    let mut step = 0.05;
    // each move raises the gap; the cap only bounds the work
    for _ in 0..CLIMB_MOVES {
        if !(step > 1e-4) {
            break;
        }
        let u = d
            .cross(&if d.x.abs() < 0.9 {
                Vector3::x()
            } else {
                Vector3::y()
            })
            .normalize();
        let v = d.cross(&u);
        let mut moved = false;
        for t in [u, -u, v, -v] {
            let trial = (d + t * step).normalize();
            let g = gap(&trial);
            if g > best {
                (d, best, moved) = (trial, g, true);
            }
        }
        if !moved {
            step /= 2.0;
        }
    }
    best.max(0.0)
}

/// Moves at most of the climb in `refined_excess`.
const CLIMB_MOVES: usize = 400;

/// How far the farthest of `fitted` reaches beyond the hull of `items` ([`excess`] over
/// [`EXCESS_DIRECTIONS`] directions, then climbed to the local maximum).
pub fn reach_beyond(items: &Items, fitted: &[Piece]) -> f64 {
    let dirs = excess_directions();
    let hull = hull_support(items, &dirs);
    fitted
        .iter()
        .map(|p| refined_excess(p, items, &dirs, &hull))
        .fold(0.0, f64::max)
}

/// The directions of the excess: the lattice and the six axis directions.
fn excess_directions() -> Vec<Vector3<f64>> {
    let mut dirs = lattice(EXCESS_DIRECTIONS);
    for a in [Vector3::x(), Vector3::y(), Vector3::z()] {
        dirs.push(a);
        dirs.push(-a);
    }
    dirs
}

/// A part of the hull being covered: its items (vertices of its hull among them), its piece and
/// that piece's excess.
struct Part {
    items: Items,
    piece: Piece,
    excess: f64,
    /// no cut splits it (too few items, or too many crossings)
    uncut: bool,
}

/// A covering of `items` whose every piece reaches at most `max_excess` beyond their hull, or
/// the best [`MAX_BOUNDED_PIECES`] allow (module docs). Where the fit of [`pieces`] is already
/// within the bound, it is returned as it is.
pub fn bounded_pieces(items: &Items, max_excess: f64) -> Vec<Piece> {
    let key = FitKey::of(items, max_excess);
    let cache = FITTED.get_or_init(Default::default);
    if let Some(found) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
        return found;
    }
    let fitted = fit_within(items, max_excess);
    if let Ok(mut c) = cache.lock() {
        if c.len() >= CACHE_ENTRIES {
            c.clear();
        }
        c.insert(key, fitted.clone());
    }
    fitted
}

/// The most fits [`FITTED`] keeps (then it starts over): a few robots' collision elements.
const CACHE_ENTRIES: usize = 512;

/// Fits already made in this process, by their items and bound: a benchmark run loads the
/// same robot for each of its hundreds of problems, and a bounded fit of the Panda's meshes
/// takes seconds. The key is the items' and the bound's exact bits, so a hit is the same fit.
static FITTED: std::sync::OnceLock<
    std::sync::Mutex<std::collections::HashMap<FitKey, Vec<Piece>>>,
> = std::sync::OnceLock::new();

/// The exact bits of a fit's input.
#[derive(Clone, PartialEq, Eq, Hash)]
struct FitKey(Vec<u64>);

impl FitKey {
    fn of(items: &Items, max_excess: f64) -> Self {
        let mut bits = Vec::with_capacity(items.len() * 4 + 1);
        bits.push(max_excess.to_bits());
        for (c, r) in items {
            bits.extend([c.x.to_bits(), c.y.to_bits(), c.z.to_bits(), r.to_bits()]);
        }
        Self(bits)
    }
}

/// [`bounded_pieces`] without the cache.
fn fit_within(items: &Items, max_excess: f64) -> Vec<Piece> {
    let dirs = excess_directions();
    let hull = hull_support(items, &dirs);
    let fitted = pieces(items);
    let items = &distinct(items);
    if items.len() < 8
        || fitted
            .iter()
            .all(|p| refined_excess(p, items, &dirs, &hull) <= max_excess)
    {
        return fitted;
    }
    let coarse = lattice(COARSE_DIRECTIONS);
    let coarse_hull = hull_support(items, &coarse);
    let whole = items;
    let make = |items: Items, moves: usize| {
        let piece = tight_capsule(&items, &coarse, &coarse_hull, moves);
        Part {
            excess: refined_excess(&piece, whole, &dirs, &hull),
            items,
            piece,
            uncut: false,
        }
    };
    let mut parts = vec![make(items.clone(), SEARCH_MOVES)];
    while parts.len() < MAX_BOUNDED_PIECES {
        let Some((worst, _)) = parts
            .iter()
            .enumerate()
            .filter(|(_, p)| p.excess > max_excess && p.items.len() >= 8 && !p.uncut)
            .max_by(|a, b| a.1.excess.total_cmp(&b.1.excess))
        else {
            break;
        };
        let Some((a, b)) = best_cut(&parts[worst].items, &make) else {
            // nothing to cut (too few items or too many crossings): leave it as it is
            parts[worst].uncut = true;
            continue;
        };
        parts[worst] = a;
        parts.push(b);
    }
    let bounded: Vec<Piece> = parts.iter().map(|p| p.piece).collect();
    // more pieces only where they reach less far beyond the hull than the volume fit's
    let worst = |ps: &[Piece]| {
        ps.iter()
            .map(|p| refined_excess(p, whole, &dirs, &hull))
            .fold(0.0, f64::max)
    };
    if worst(&bounded) < worst(&fitted) {
        bounded
    } else {
        fitted
    }
}

/// Directions of the search's objective in [`tight_capsule`] (the final excess uses
/// [`EXCESS_DIRECTIONS`]).
const COARSE_DIRECTIONS: usize = 150;

/// Simplex moves of each of [`tight_capsule`]'s two searches for a kept part.
const SEARCH_MOVES: usize = 800;

/// Simplex moves of each search for a trial cut's parts (the kept cut's are searched again with
/// [`SEARCH_MOVES`]).
const TRIAL_MOVES: usize = 250;

/// A capsule covering `items` that reaches least far beyond the hull whose supports along
/// `dirs` are `hull` (the whole element's, not the part's: the part's own cut faces are inside
/// it): a Nelder-Mead search over the axis ends from the smallest-volume capsule, the radius
/// always the farthest item's distance from the axis (so any axis covers).
fn tight_capsule(items: &Items, dirs: &[Vector3<f64>], hull: &[f64], moves: usize) -> Piece {
    // a trial cut's parts start from the principal capsule; a kept part from its free
    // smallest-volume capsule (the search from it takes longer, and only kept parts need it)
    let start = if moves < SEARCH_MOVES {
        single(items)
    } else {
        one_piece(items)
    };
    // the search's radius over the items extreme along a few dozen directions (nearly the
    // hull's vertices); the capsule's radius is then taken over every item
    let reps = extreme_items(items);
    let axis = |x: &[f64; 6]| {
        (
            Vector3::new(x[0], x[1], x[2]),
            Vector3::new(x[3], x[4], x[5]),
        )
    };
    let score = |piece: &Piece| excess(piece, dirs, hull) + 1e-3 * piece.radius;
    let objective = |x: &[f64; 6]| {
        let (p, q) = axis(x);
        score(&Piece {
            p,
            q,
            radius: covering_radius(&reps, &p, &q),
        })
    };
    let (_, extent) = bounding_sphere(items);
    let mut x = [
        start.p.x, start.p.y, start.p.z, start.q.x, start.q.y, start.q.z,
    ];
    for step in [0.2, 0.05] {
        x = nelder_mead(&objective, x, step * extent, moves);
    }
    let (p, q) = axis(&x);
    let found = Piece {
        p,
        q,
        radius: covering_radius(items, &p, &q),
    };
    if score(&found) < score(&start) {
        found
    } else {
        start
    }
}

/// `items` without repeats (a mesh file repeats a vertex for each face normal or texture
/// coordinate it carries: the Panda's forearm has 900 vertices at 152 places).
fn distinct(items: &Items) -> Items {
    let mut out = items.clone();
    let key =
        |(c, r): &(Vector3<f64>, f64)| [c.x.to_bits(), c.y.to_bits(), c.z.to_bits(), r.to_bits()];
    out.sort_by_key(key);
    out.dedup_by_key(|it| key(it));
    out
}

/// The cut of `items` (across each candidate axis at the middle of their extent) whose two
/// parts' pieces reach least far beyond the hull; `None` when no cut splits them.
fn best_cut(items: &Items, make: &dyn Fn(Items, usize) -> Part) -> Option<(Part, Part)> {
    let (_, cov) = mean_and_covariance(items);
    let mut best: Option<(Part, Part)> = None;
    for axis in candidate_axes(&cov) {
        let (lo, hi) = items
            .iter()
            .map(|(c, _)| c.dot(&axis))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
                (a.min(t), b.max(t))
            });
        if !(hi > lo) {
            continue;
        }
        let Some((left, right)) = split(items, &axis, (lo + hi) / 2.0) else {
            continue;
        };
        let (a, b) = (make(left, TRIAL_MOVES), make(right, TRIAL_MOVES));
        let score = a.excess.max(b.excess);
        if best
            .as_ref()
            .is_none_or(|(x, y)| score < x.excess.max(y.excess))
        {
            best = Some((a, b));
        }
    }
    // the chosen cut's two capsules searched again, longer
    best.map(|(a, b)| (make(a.items, SEARCH_MOVES), make(b.items, SEARCH_MOVES)))
}

/// The two halves of the hull of `items` on either side of the plane `n . x = offset`, each as
/// its items there and the section (module docs); `None` when one side is empty or the pairs
/// exceed [`MAX_CROSSINGS`].
fn split(items: &Items, n: &Vector3<f64>, offset: f64) -> Option<(Items, Items)> {
    let s: Vec<f64> = items.iter().map(|(c, _)| c.dot(n) - offset).collect();
    let below: Vec<usize> = (0..items.len()).filter(|&i| s[i] < 0.0).collect();
    let above: Vec<usize> = (0..items.len()).filter(|&i| s[i] > 0.0).collect();
    if below.is_empty() || above.is_empty() || below.len() * above.len() > MAX_CROSSINGS {
        return None;
    }
    let mut crossings: Items = items
        .iter()
        .zip(&s)
        .filter(|(_, si)| **si == 0.0)
        .map(|(it, _)| *it)
        .collect();
    for &i in &below {
        for &j in &above {
            let (ci, ri) = items[i];
            let (cj, rj) = items[j];
            let t = s[i] / (s[i] - s[j]);
            crossings.push((ci + (cj - ci) * t, ri.max(rj)));
        }
    }
    let cut = section(&crossings, n);
    let side = |keep: &dyn Fn(f64) -> bool| -> Items {
        items
            .iter()
            .zip(&s)
            .filter(|(_, si)| keep(**si))
            .map(|(it, _)| *it)
            .chain(cut.iter().copied())
            .collect()
    };
    Some((side(&|v| v < 0.0), side(&|v| v > 0.0)))
}

/// The vertices of the 2D convex hull of `points` (all in one plane of normal `n`), each with
/// the largest radius among `points` (Andrew's monotone chain in the plane's coordinates).
fn section(points: &Items, n: &Vector3<f64>) -> Items {
    let r = points.iter().map(|(_, r)| *r).fold(0.0, f64::max);
    let u = n.cross(&if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    });
    let u = u.normalize();
    let v = n.cross(&u);
    let mut uv: Vec<(f64, f64, usize)> = points
        .iter()
        .enumerate()
        .map(|(i, (c, _))| (c.dot(&u), c.dot(&v), i))
        .collect();
    uv.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let cross = |o: &(f64, f64, usize), a: &(f64, f64, usize), b: &(f64, f64, usize)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64, usize)> = Vec::with_capacity(64);
    for pass in 0..2 {
        let start = hull.len();
        let ordered: Box<dyn Iterator<Item = &(f64, f64, usize)>> = if pass == 0 {
            Box::new(uv.iter())
        } else {
            Box::new(uv.iter().rev())
        };
        for p in ordered {
            while hull.len() >= start + 2
                && cross(&hull[hull.len() - 2], &hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(*p);
        }
        hull.pop();
    }
    let mut out: Items = hull.iter().map(|&(_, _, i)| (points[i].0, r)).collect();
    if out.is_empty() {
        out.extend(points.first().map(|(c, _)| (*c, r)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::import::fit::testing::{bent_cloud, covered};
    use crate::rng::SplitMix;

    /// A random point of the capsule `p`: a point of its axis plus up to its radius in a
    /// random direction.
    fn point_in(p: &Piece, rng: &mut SplitMix) -> Vector3<f64> {
        let u = loop {
            let u = Vector3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            );
            if u.norm() > 0.1 && u.norm() <= 1.0 {
                break u.normalize();
            }
        };
        p.p + (p.q - p.p) * rng.range(0.0, 1.0) + u * p.radius
    }

    /// Random clouds (bent bars, a wide end): every item and random convex combinations of
    /// items (points of the hull, which the cuts must not lose: a part that covered only its
    /// own side's items and not the section would fail here) are covered by the pieces.
    #[test]
    fn bounded_pieces_cover_the_hull_not_only_the_items() {
        let mut rng = SplitMix::new(11);
        let mut cut = 0;
        for case in 0..30 {
            let n = 20 + case * 4;
            let bend = rng.range(0.0, 1.0);
            let wide = if case % 2 == 1 {
                (0.1, 0.08)
            } else {
                (f64::INFINITY, 0.03)
            };
            let items = bent_cloud(&mut rng, n, (0.2, bend), wide, 1.0, &|_| 1e-6);
            let fitted = bounded_pieces(&items, 0.005);
            cut += usize::from(fitted.len() > 4);
            for (c, r) in &items {
                assert!(covered(&fitted, c, *r), "case {case}: an item is outside");
            }
            for _ in 0..2000 {
                let w: Vec<f64> = (0..4).map(|_| rng.range(0.0, 1.0)).collect();
                let sum: f64 = w.iter().sum();
                let x = (0..4)
                    .map(|k| items[(rng.range(0.0, n as f64) as usize).min(n - 1)].0 * (w[k] / sum))
                    .sum::<Vector3<f64>>();
                assert!(
                    covered(&fitted, &x, 0.0),
                    "case {case}: a hull point is outside"
                );
            }
        }
        assert!(
            cut > 10,
            "only {cut} of 30 clouds were cut into more than four pieces"
        );
    }

    /// The distance from `x` to the box `[-h, h]` (exact, no support functions).
    fn box_distance(x: &Vector3<f64>, h: &Vector3<f64>) -> f64 {
        (x.abs() - h).sup(&Vector3::zeros()).norm()
    }

    /// A hand-sized box (0.20 x 0.08 x 0.06 m, turned): one capsule reaches 2.5 cm beyond its
    /// faces; the bounded fit keeps every sampled point of every piece within the bound of
    /// the box by the exact point-to-box distance (an independent check of [`excess`]), with a
    /// millimetre for the finite direction set.
    #[test]
    fn a_box_is_covered_within_the_bound() {
        let h = Vector3::new(0.10, 0.04, 0.03);
        let turn = nalgebra::Rotation3::from_euler_angles(0.3, -0.5, 0.8);
        let mut items: Items = Vec::new();
        for k in 0..8 {
            let s = Vector3::new(
                if k & 1 == 0 { -1.0 } else { 1.0 },
                if k & 2 == 0 { -1.0 } else { 1.0 },
                if k & 4 == 0 { -1.0 } else { 1.0 },
            );
            items.push((turn * h.component_mul(&s), 0.0));
        }
        // the faces' centres too, so the item count allows cutting
        for a in 0..3 {
            for s in [-1.0, 1.0] {
                let mut c = Vector3::zeros();
                c[a] = s * h[a];
                items.push((turn * c, 0.0));
            }
        }
        let one = pieces(&items);
        let mut rng = SplitMix::new(3);
        let reach = |fitted: &[Piece], rng: &mut SplitMix| {
            let mut worst = 0.0f64;
            for p in fitted {
                for _ in 0..4000 {
                    let x = turn.inverse() * point_in(p, rng);
                    worst = worst.max(box_distance(&x, &h));
                }
            }
            worst
        };
        let before = reach(&one, &mut rng);
        assert!(
            before > 0.02,
            "one capsule reaches only {before} beyond the box"
        );
        // 1.2 cm is reached; 6 mm is not within 12 pieces, and the fit says how far it got
        for bound in [0.012, 0.006] {
            let fitted = bounded_pieces(&items, bound);
            let after = reach(&fitted, &mut rng);
            let claimed = reach_beyond(&items, &fitted);
            assert!(
                (after - claimed).abs() <= 1e-3,
                "bound {bound}: the pieces reach {after} beyond the box, the fit says {claimed}"
            );
            if bound > 0.01 {
                assert!(
                    after <= bound + 1e-3,
                    "bound {bound}: {} pieces reach {after} beyond the box",
                    fitted.len()
                );
            } else {
                assert!(after < before / 2.0, "bound {bound}: {after}");
            }
            for (c, r) in &items {
                assert!(
                    covered(&fitted, c, *r),
                    "bound {bound}: a corner is outside"
                );
            }
        }
    }
}
