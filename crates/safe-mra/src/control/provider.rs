//! Constraint providers: rows of the CBF-QP beyond the safe set's (paper eq. 12 keeps edge
//! points in one convex set; a robot also must not hit itself, later the floor or a moving
//! obstacle). A provider owns barriers `h_k(x_1 .. x_N) >= 0` of the edge points whose time
//! derivative is linear in the edge-point velocities,
//!
//! ```text
//! dh_k/dt = sum_t g_t . v_{i_t}        (a few terms per row)
//! ```
//!
//! so every row is `sum_t g_t^T J_{i_t} u >= -alpha h_k`, linear in the input, and is built from
//! the kinematics' fast view (one [`gradient_row`](crate::kinematics::Kinematics::gradient_row)
//! per term) only when the active set needs it. The filter asks a provider for its rows after
//! [`update`](ConstraintProvider::update) at the step's edge points; the step guard asks it to
//! [`certify`](ConstraintProvider::certify) the held step between the samples. A new kind of row
//! is one new type implementing this trait; neither the filter nor the guard changes.

use super::pair_groups::PairGroups;
use crate::geometry::Vector;

/// One term `g . v_point` of a row's derivative.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Term<const D: usize> {
    /// The edge point whose velocity the term takes.
    pub point: usize,
    /// Its workspace coefficient.
    pub g: Vector<D>,
}

/// Most terms a row has (a pair of segments: two ends each).
pub const MAX_TERMS: usize = 4;

/// A source of CBF rows over the edge points (see the module docs).
pub trait ConstraintProvider<const D: usize> {
    /// What the rows are, for reports ("self-collision").
    fn name(&self) -> &'static str;
    /// Evaluates the barriers at the edge points `points` and keeps the rows the QP needs
    /// (those within an activation distance). Returns `false` when a barrier or gradient is
    /// not finite or undefined: the filter then stops (fails closed). Does not allocate.
    fn update(&mut self, points: &[Vector<D>]) -> bool;
    /// The rows kept by the last [`update`](Self::update).
    fn kept(&self) -> &KeptRows<D>;
    /// Rows kept by the last [`update`](Self::update).
    fn rows(&self) -> usize {
        self.kept().len()
    }
    /// Row `k` (`k < rows()`): its stable key (the same barrier has the same key at every
    /// step, so the filter's warm start can carry it), its barrier value `h` (`>= 0` is safe)
    /// and its derivative's terms.
    fn row(&self, k: usize) -> (usize, f64, &[Term<D>]) {
        let r = &self.kept().rows[k];
        (r.key, r.h, r.terms())
    }
    /// The row with stable key `key`, if the last update kept it.
    fn row_by_key(&self, key: usize) -> Option<(f64, &[Term<D>])> {
        self.kept().by_key(key)
    }
    /// The kept rows as one slice: the filter's search for the most violated row then calls
    /// the provider once per pass, not once per row.
    fn row_slice(&self) -> Option<&[ProvidedRow<D>]> {
        Some(&self.kept().rows)
    }
    /// Whether the held step from `before` to `after` (edge points at both samples, with the
    /// model's acceleration bounds `accel` over `dt`) keeps every barrier of the provider
    /// `>= 0` for the whole step, not only at the samples. Fails closed on non-finite input.
    fn certify(
        &mut self,
        before: &[Vector<D>],
        after: &[Vector<D>],
        accel: &[f64],
        dt: f64,
    ) -> bool;
    /// Algorithm 1's switching test for a provider whose rows follow the route (per-body safe
    /// sets): whether the edge points `points` satisfy the rows of route region `region`. The
    /// simulation switches only when every provider admits the next region. Default: `true`
    /// (rows that do not depend on the route).
    fn admits(&self, _region: usize, _points: &[Vector<D>]) -> bool {
        true
    }
    /// The simulation has entered route region `region` (the rows from now on are that
    /// region's). Default: nothing.
    fn enter(&mut self, _region: usize) {}
    /// The time of the coming step (s): rows of a moving world depend on it, and
    /// [`certify`](Self::certify) takes the held step from it. Default: nothing.
    fn at_time(&mut self, _t: f64) {}
}

/// The rows a provider keeps for one step, each findable by its stable key (keys are
/// `0..keys`). Allocated once; [`clear`](Self::clear) and [`push`](Self::push) do not allocate
/// while at most `keys` rows are kept.
#[derive(Clone, Debug)]
pub struct KeptRows<const D: usize> {
    rows: Vec<ProvidedRow<D>>,
    /// per key: its row this step (`usize::MAX`: none)
    slot: Vec<usize>,
}

impl<const D: usize> KeptRows<D> {
    /// Room for rows with keys `0..keys`.
    pub fn new(keys: usize) -> Self {
        KeptRows {
            rows: Vec::with_capacity(keys),
            slot: vec![usize::MAX; keys],
        }
    }

    /// No row kept.
    pub fn clear(&mut self) {
        for r in &self.rows {
            self.slot[r.key] = usize::MAX;
        }
        self.rows.clear();
    }

    /// Keeps `row` (its key must be below `keys`).
    pub fn push(&mut self, row: ProvidedRow<D>) {
        self.slot[row.key] = self.rows.len();
        self.rows.push(row);
    }

    /// Rows kept.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// No row kept.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The kept row of key `key`: its `h` and terms.
    pub fn by_key(&self, key: usize) -> Option<(f64, &[Term<D>])> {
        let r = self.rows.get(*self.slot.get(key)?)?;
        Some((r.h, r.terms()))
    }
}

/// A capsule body between two edge points (a sphere when both are the same).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capsule {
    /// First edge point.
    pub a: usize,
    /// Second edge point.
    pub b: usize,
    /// Radius (m).
    pub radius: f64,
}

/// A kept row as a provider may store it: its stable key, barrier value and up to
/// [`MAX_TERMS`] terms.
#[derive(Clone, Copy, Debug)]
pub struct ProvidedRow<const D: usize> {
    /// The stable key ([`ConstraintProvider::row`]).
    pub key: usize,
    /// The barrier value `h`.
    pub h: f64,
    terms: [Term<D>; MAX_TERMS],
    len: usize,
}

impl<const D: usize> ProvidedRow<D> {
    /// A row of `key` and `h` with no terms yet.
    pub fn new(key: usize, h: f64) -> Self {
        let zero = Term {
            point: 0,
            g: Vector::<D>::zeros(),
        };
        ProvidedRow {
            key,
            h,
            terms: [zero; MAX_TERMS],
            len: 0,
        }
    }

    /// Adds `g . v_point` to the row's derivative (merged with a term of the same point).
    /// Returns `false` when the row already has [`MAX_TERMS`] other points.
    pub fn add(&mut self, point: usize, g: Vector<D>) -> bool {
        if let Some(t) = self.terms[..self.len].iter_mut().find(|t| t.point == point) {
            t.g += g;
        } else if self.len < MAX_TERMS {
            self.terms[self.len] = Term { point, g };
            self.len += 1;
        } else {
            return false;
        }
        true
    }

    /// The row's terms.
    pub fn terms(&self) -> &[Term<D>] {
        &self.terms[..self.len]
    }
}

/// Self-collision: one barrier per pair of capsule bodies that may meet,
/// `h = dist(segment_P, segment_Q) - r_P - r_Q - margin`.
///
/// # The row
/// With `p = (1-s) x_a + s x_b` and `q = (1-t) x_c + t x_d` the closest points of the two
/// segments and `n = (p - q) / |p - q|`, the distance's derivative is `n . (v_p - v_q)` with `s`
/// and `t` held (the envelope theorem: the distance is a minimum over `(s, t)`), and
/// `v_p = (1-s) v_a + s v_b`: four terms, linear in the edge-point velocities and so in `u`.
/// Pairs farther than `activation` get no row this step (their bounding spheres are checked
/// first, so a far pair costs one distance). Axes that cross (`|p - q| = 0`, the bodies deep in
/// each other) have no direction to push: the update fails and the filter stops.
///
/// # Between samples
/// The distance of two segments does not change when both move by the same translation, so
/// it may be measured with every end relative to P's first end `x_a`: `y_i = x_i - x_a`. It is
/// then 1-Lipschitz in P's other end and in Q's ends together: it changes at most at
/// `|y_b'| + max(|y_c'|, |y_d'|)`. A difference of two edge points moving with
/// `|d^2 x / dt^2| <= A` over a step of length `dt` has speed at most
/// `|y(dt) - y(0)| / dt + (A_i + A_a) dt` (its velocity is within that of the mean), so with
/// `L` that bound the distance over the step is at least
/// `min(h(0), h(dt), (h(0) + h(dt) - L dt) / 2)`; the guard certifies a step when that is
/// `>= 0` for every pair. A base driving both bodies adds nothing to `L`. Before that, the pairs
/// of two groups of bodies ([`with_groups`](SelfCollision::with_groups)) whose balls stay apart
/// over the step are passed together (`control/pair_groups.rs`).
#[derive(Clone, Debug)]
pub struct SelfCollision<const D: usize> {
    bodies: Vec<Capsule>,
    pairs: Vec<(usize, usize)>,
    /// Pairs closer than this get a row (m, default 0.1).
    pub activation: f64,
    /// Kept between the bodies beyond their radii (m, default 0).
    pub margin: f64,
    kept: KeptRows<D>,
    /// per body: its bounding sphere at the last update (centre, radius), computed once for
    /// all the pairs it is in
    balls: Vec<(Vector<D>, f64)>,
    /// the same at the end of a step the guard certifies
    balls_after: Vec<(Vector<D>, f64)>,
    /// the broad phase over groups of bodies ([`with_groups`](Self::with_groups))
    groups: PairGroups<D>,
    /// every pair as [`update`](ConstraintProvider::update) reads it, in the order of
    /// `groups.order()` (the pairs of a run next to each other in memory)
    table: Vec<PairEnds>,
    /// per pair: its place in `table`
    place: Vec<usize>,
}

/// A pair as the per-step update reads it: no lookup of its bodies.
#[derive(Clone, Copy, Debug)]
struct PairEnds {
    /// the pair's index (its rows' key)
    key: usize,
    /// its bodies
    bodies: (usize, usize),
    /// the edge points of its segments: P's two ends, then Q's
    ends: [usize; 4],
    /// its bodies' radii
    radii: (f64, f64),
    /// its allowance ([`SelfCollision::with_allowance`])
    allowance: f64,
}

/// What [`near_row`] found for a pair.
enum PairRow<const D: usize> {
    /// beyond the activation distance: no row
    Far,
    /// within it: its row
    Near(ProvidedRow<D>),
    /// a barrier that is not finite, or axes that cross: the filter stops
    Undefined,
}

/// Scratch of [`SelfCollision::min_barrier_capped`]: the bodies' and the groups' balls.
#[derive(Clone, Debug, Default)]
pub struct PairScratch<const D: usize> {
    balls: Vec<(Vector<D>, f64)>,
    groups: Option<PairGroups<D>>,
}

/// Closest points of the segments `[p0, p1]` and `[q0, q1]`: parameters `(s, t)` in `[0, 1]`.
/// Minimizes the convex `|p0 + s d1 - q0 - t d2|^2` over the unit square: the unconstrained
/// optimum clamped, each parameter then re-optimized for the other (exact for two segments).
pub fn closest_parameters<const D: usize>(
    p0: &Vector<D>,
    p1: &Vector<D>,
    q0: &Vector<D>,
    q1: &Vector<D>,
) -> (f64, f64) {
    let d1 = p1 - p0;
    let d2 = q1 - q0;
    let r = p0 - q0;
    let a = d1.dot(&d1);
    let e = d2.dot(&d2);
    let f = d2.dot(&r);
    let tiny = 1e-300;
    if a <= tiny && e <= tiny {
        return (0.0, 0.0);
    }
    if a <= tiny {
        return (0.0, (f / e).clamp(0.0, 1.0));
    }
    let c = d1.dot(&r);
    if e <= tiny {
        return ((-c / a).clamp(0.0, 1.0), 0.0);
    }
    let b = d1.dot(&d2);
    let denom = a * e - b * b;
    let mut s = if denom > 1e-12 * a * e {
        ((b * f - c * e) / denom).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut t = (b * s + f) / e;
    if t < 0.0 {
        t = 0.0;
        s = (-c / a).clamp(0.0, 1.0);
    } else if t > 1.0 {
        t = 1.0;
        s = ((b - c) / a).clamp(0.0, 1.0);
    }
    (s, t)
}

impl<const D: usize> SelfCollision<D> {
    /// Rows for `pairs` of `bodies` (indices into `bodies`; every index must exist).
    pub fn new(bodies: Vec<Capsule>, pairs: Vec<(usize, usize)>) -> Self {
        let n = pairs.len();
        let balls = vec![(Vector::<D>::zeros(), 0.0); bodies.len()];
        let groups = PairGroups::each_body(bodies.len(), &pairs);
        let mut sc = SelfCollision {
            balls_after: balls.clone(),
            groups,
            bodies,
            pairs,
            activation: 0.1,
            margin: 0.0,
            kept: KeptRows::new(n),
            balls,
            table: Vec::new(),
            place: Vec::new(),
        };
        sc.make_table();
        sc
    }

    /// The pairs in the groups' order with their ends, radii and allowances ([`PairEnds`]),
    /// each pair's allowance kept from the table before (0 in a new one).
    fn make_table(&mut self) {
        let allowance: Vec<f64> = (0..self.pairs.len())
            .map(|k| {
                self.place
                    .get(k)
                    .map_or(0.0, |&at| self.table[at].allowance)
            })
            .collect();
        self.table = self
            .groups
            .order()
            .iter()
            .map(|&k| {
                let (i, j) = self.pairs[k];
                let (bp, bq) = (&self.bodies[i], &self.bodies[j]);
                PairEnds {
                    key: k,
                    bodies: (i, j),
                    ends: [bp.a, bp.b, bq.a, bq.b],
                    radii: (bp.radius, bq.radius),
                    allowance: allowance[k],
                }
            })
            .collect();
        self.place = vec![0; self.pairs.len()];
        for (at, e) in self.table.iter().enumerate() {
            self.place[e.key] = at;
        }
    }

    /// Lets pair `k`'s bodies overlap by up to `depth` metres: its barrier becomes
    /// `distance - radii - margin + depth`. For fitted bodies that already overlap where the
    /// robot starts although its links do not touch, so the pair is kept from going deeper
    /// instead of not at all. Non-finite or negative depths are taken as 0 (fail closed).
    pub fn with_allowance(mut self, k: usize, depth: f64) -> Self {
        if let Some(&at) = self.place.get(k) {
            self.table[at].allowance = if depth.is_finite() && depth > 0.0 {
                depth
            } else {
                0.0
            };
        }
        self
    }

    /// Pair `k`'s allowance ([`with_allowance`](Self::with_allowance)), kept in its table entry.
    fn allowance(&self, k: usize) -> f64 {
        self.table[self.place[k]].allowance
    }

    /// Groups the bodies for the broad phase (`group_of[b]`: body `b`'s group, usually its
    /// link frame): the pairs between two groups whose bounding balls are far apart are passed
    /// with one test (see `control/pair_groups.rs`). Only the speed depends on the grouping.
    /// Ignored unless it has one group per body.
    pub fn with_groups(mut self, group_of: Vec<usize>) -> Self {
        if group_of.len() == self.bodies.len() {
            self.groups = PairGroups::new(group_of, &self.pairs);
            self.make_table();
        }
        self
    }

    /// The checked pairs.
    pub fn pairs(&self) -> &[(usize, usize)] {
        &self.pairs
    }

    /// The bodies.
    pub fn bodies(&self) -> &[Capsule] {
        &self.bodies
    }

    /// The barrier of pair `k` at `points` and the closest points' parameters and direction.
    fn pair_barrier(&self, k: usize, points: &[Vector<D>]) -> (f64, f64, f64, Vector<D>, f64) {
        let (i, j) = self.pairs[k];
        let (bp, bq) = (&self.bodies[i], &self.bodies[j]);
        segment_barrier(
            [bp.a, bp.b, bq.a, bq.b],
            (bp.radius, bq.radius),
            (self.margin, self.allowance(k)),
            points,
        )
    }

    /// A lower bound on pair `k`'s barrier from its bodies' bounding spheres `balls`.
    fn ball_bound(&self, k: usize, balls: &[(Vector<D>, f64)]) -> f64 {
        let (i, j) = self.pairs[k];
        let ((cp, rp), (cq, rq)) = (&balls[i], &balls[j]);
        (cp - cq).norm() - rp - rq - self.margin + self.allowance(k)
    }

    /// Whether pair `k` stays clear over the step from `before` to `after` (see the type's
    /// docs; the bodies' balls at both ends already in `balls` and `balls_after`).
    fn pair_certified(
        &self,
        k: usize,
        before: &[Vector<D>],
        after: &[Vector<D>],
        accel: &[f64],
        dt: f64,
    ) -> bool {
        // written so that NaN fails every comparison: fail closed. The speed of `x_i - x_o`:
        // its mean over the step plus what the two accelerations can add
        let speed = |i: usize, o: usize| {
            ((after[i] - after[o]) - (before[i] - before[o])).norm() / dt
                + (accel[i] + accel[o]) * dt
        };
        let (i, j) = self.pairs[k];
        let (bp, bq) = (&self.bodies[i], &self.bodies[j]);
        // relative to P's first end (distances do not change under a common translation, so
        // a base driving both bodies costs nothing): P's other end, Q's faster end
        let l = speed(bp.b, bp.a) + speed(bq.a, bp.a).max(speed(bq.b, bp.a));
        if !(l.is_finite() && l >= 0.0) {
            return false;
        }
        // bounding spheres first: a far pair needs no segment distance
        if stays_clear(
            self.ball_bound(k, &self.balls),
            self.ball_bound(k, &self.balls_after),
            l,
            dt,
        ) {
            return true;
        }
        let h0 = self.pair_barrier(k, before).0;
        let h1 = self.pair_barrier(k, after).0;
        stays_clear(h0, h1, l, dt)
    }

    /// The smallest pair barrier at `points`, or `cap` if every pair's is at least that: a pair
    /// whose bounding spheres are `cap` apart is passed on their distance alone, and the pairs
    /// of two groups whose balls are, on theirs. NaN stays NaN. `scratch` holds the balls
    /// (made for this `SelfCollision` at its first call, and again after one of another).
    pub fn min_barrier_capped(
        &self,
        points: &[Vector<D>],
        cap: f64,
        scratch: &mut PairScratch<D>,
    ) -> f64 {
        let balls = &mut scratch.balls;
        balls.resize(self.bodies.len(), (Vector::<D>::zeros(), 0.0));
        body_balls(&self.bodies, points, balls);
        // scratch made for another instance (another layout of groups) is made afresh
        if scratch.groups.as_ref().map(PairGroups::layout) != Some(self.groups.layout()) {
            scratch.groups = Some(self.groups.clone());
        }
        let groups = scratch.groups.as_mut().expect("made above");
        groups.update(balls);
        let mut h = cap;
        for s in groups.spans() {
            // every pair's barrier is at least its groups' gap less the margin
            if groups.apart(s, h + self.margin) {
                continue;
            }
            // a body far from the other group's ball passes its pairs in the span at once
            let (mut current, mut far) = (usize::MAX, false);
            for &k in groups.pairs_of(s) {
                let (i, j) = self.pairs[k];
                if i != current {
                    current = i;
                    far = groups.ball_apart(&balls[i], j, h + self.margin);
                }
                if far {
                    continue;
                }
                // the balls' gap is a lower bound on the barrier: at least `h`, the pair
                // cannot lower it (compared squared, without a square root)
                let need = balls[i].1 + balls[j].1 + self.margin - self.allowance(k) + h;
                if need <= 0.0 || (balls[i].0 - balls[j].0).norm_squared() >= need * need {
                    continue;
                }
                let b = self.pair_barrier(k, points).0;
                if b.is_nan() {
                    // fail closed: no later pair may hide it
                    return b;
                }
                if b < h {
                    h = b;
                }
            }
        }
        h
    }

    /// Whether every pair's barrier is `> 0` at `points` (a planner's validity test): a pair
    /// whose bounding spheres are apart passes on a squared distance, the others by their
    /// exact barrier; stops at the first that fails. NaN fails.
    pub fn all_clear(&self, points: &[Vector<D>]) -> bool {
        self.pairs.iter().enumerate().all(|(k, &(i, j))| {
            let (bp, bq) = (&self.bodies[i], &self.bodies[j]);
            let cp = (points[bp.a] + points[bp.b]) * 0.5;
            let cq = (points[bq.a] + points[bq.b]) * 0.5;
            let reach = (points[bp.a] - points[bp.b]).norm() * 0.5
                + (points[bq.a] - points[bq.b]).norm() * 0.5
                + bp.radius
                + bq.radius
                + self.margin
                - self.allowance(k);
            (reach < 0.0 || (cp - cq).norm_squared() > reach * reach)
                || self.pair_barrier(k, points).0 > 0.0
        })
    }

    /// The barrier of every pair at `points` (the smallest), for checks and tests.
    pub fn min_barrier(&self, points: &[Vector<D>]) -> f64 {
        self.closest_pair(points).map_or(f64::INFINITY, |(_, h)| h)
    }

    /// The pair (index into [`pairs`](Self::pairs)) with the smallest barrier at `points`, and
    /// that barrier (`None` without pairs).
    pub fn closest_pair(&self, points: &[Vector<D>]) -> Option<(usize, f64)> {
        let mut best: Option<(usize, f64)> = None;
        for k in 0..self.pairs.len() {
            let h = self.pair_barrier(k, points).0;
            if h.is_nan() {
                // fail closed: the first pair without a barrier, whatever comes after
                return Some((k, h));
            }
            if best.is_none_or(|b| h < b.1) {
                best = Some((k, h));
            }
        }
        best
    }
}

impl<const D: usize> ConstraintProvider<D> for SelfCollision<D> {
    fn name(&self) -> &'static str {
        "self-collision"
    }

    fn update(&mut self, points: &[Vector<D>]) -> bool {
        self.kept.clear();
        // every body's bounding sphere once, then the groups' balls from them
        body_balls(&self.bodies, points, &mut self.balls);
        self.groups.update(&self.balls);
        let level = self.activation + self.margin;
        // the fields read apart from the rows kept: one borrow each
        let (groups, balls, table, kept) = (&self.groups, &self.balls, &self.table, &mut self.kept);
        for s in groups.spans() {
            // far: every pair's barrier is above the activation distance
            if groups.apart(s, level) {
                continue;
            }
            for run in groups.runs_of(s) {
                // one body far from the other group's ball: all its pairs in the span
                if groups.ball_apart_from_group(&balls[run.body], run.other, level) {
                    continue;
                }
                for e in &table[run.start..run.end] {
                    match near_row(e, balls, points, self.margin, self.activation) {
                        PairRow::Far => {}
                        PairRow::Near(row) => kept.push(row),
                        PairRow::Undefined => return false,
                    }
                }
            }
        }
        true
    }

    fn kept(&self) -> &KeptRows<D> {
        &self.kept
    }

    fn certify(
        &mut self,
        before: &[Vector<D>],
        after: &[Vector<D>],
        accel: &[f64],
        dt: f64,
    ) -> bool {
        if !(dt > 0.0 && dt.is_finite()) {
            return false;
        }
        body_balls(&self.bodies, before, &mut self.balls);
        body_balls(&self.bodies, after, &mut self.balls_after);
        // every point of a body moves at most as fast as its faster end: its mean speed over
        // the step plus what its acceleration can add
        let speed = |i: usize| (after[i] - before[i]).norm() / dt + accel[i] * dt;
        let bodies = &self.bodies;
        self.groups
            .update_step(&self.balls, &self.balls_after, |b| {
                speed(bodies[b].a).max(speed(bodies[b].b))
            });
        for s in self.groups.spans() {
            // two link frames whose balls stay apart over the whole step: all their pairs
            if self.groups.stays_apart(s, self.margin, dt) {
                continue;
            }
            for &k in self.groups.pairs_of(s) {
                if !self.pair_certified(k, before, after, accel, dt) {
                    return false;
                }
            }
        }
        true
    }
}

/// Pair `e`'s row if its barrier is within `activation` (its bodies' balls `balls` first);
/// [`PairRow::Undefined`] when its barrier is not finite or its axes cross (no direction to
/// push). The barrier is `SelfCollision::pair_barrier`'s, read from the pair's own record.
fn near_row<const D: usize>(
    e: &PairEnds,
    balls: &[(Vector<D>, f64)],
    points: &[Vector<D>],
    margin: f64,
    activation: f64,
) -> PairRow<D> {
    let (i, j) = e.bodies;
    let ((cp, rp), (cq, rq)) = (&balls[i], &balls[j]);
    // far: |cp - cq| - rp - rq - margin + allowance > activation (the balls hold the radii)
    let reach = rp + rq + margin - e.allowance + activation;
    let d2 = (cp - cq).norm_squared();
    if reach > 0.0 && d2 > reach * reach {
        return PairRow::Far;
    }
    if !d2.is_finite() || !reach.is_finite() {
        return PairRow::Undefined;
    }
    let (h, s, t, w, dist) = segment_barrier(e.ends, e.radii, (margin, e.allowance), points);
    if !(h.is_finite() && dist.is_finite()) {
        return PairRow::Undefined;
    }
    if h > activation {
        return PairRow::Far;
    }
    if !(dist > 0.0) {
        return PairRow::Undefined;
    }
    let n = w / dist;
    let [a, b, c, d] = e.ends;
    let mut row = ProvidedRow::new(e.key, h);
    // four ends at most: the two segments' (a sphere's end twice is merged)
    row.add(a, n * (1.0 - s));
    row.add(b, n * s);
    row.add(c, -n * (1.0 - t));
    row.add(d, -n * t);
    PairRow::Near(row)
}

/// The barrier `dist - r_P - r_Q - margin + allowance` of the segments between the edge
/// points `ends` (P's two, then Q's) at `points`; and the closest points' parameters, their
/// difference `p - q` and its length.
#[inline(always)]
fn segment_barrier<const D: usize>(
    ends: [usize; 4],
    (rp, rq): (f64, f64),
    (margin, allowance): (f64, f64),
    points: &[Vector<D>],
) -> (f64, f64, f64, Vector<D>, f64) {
    let [a, b, c, d] = ends;
    let (p0, p1, q0, q1) = (&points[a], &points[b], &points[c], &points[d]);
    let (s, t) = closest_parameters(p0, p1, q0, q1);
    let w = p0.lerp(p1, s) - q0.lerp(q1, t);
    let dist = w.norm();
    (dist - rp - rq - margin + allowance, s, t, w, dist)
}

/// Every body's bounding sphere (centre, radius) at `points` into `out`.
fn body_balls<const D: usize>(
    bodies: &[Capsule],
    points: &[Vector<D>],
    out: &mut [(Vector<D>, f64)],
) {
    for (ball, b) in out.iter_mut().zip(bodies) {
        let (x, y) = (&points[b.a], &points[b.b]);
        *ball = ((x + y) * 0.5, (x - y).norm() * 0.5 + b.radius);
    }
}

/// Whether a barrier `L`-Lipschitz in time, `h0` and `h1` at the ends of a step of length
/// `dt`, stays `>= 0` over it: its lowest is at least `min(h0, h1, (h0 + h1 - L dt) / 2)`.
/// NaN fails.
fn stays_clear(h0: f64, h1: f64, l: f64, dt: f64) -> bool {
    h0 >= 0.0 && h1 >= 0.0 && 0.5 * (h0 + h1 - l * dt) >= 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix;
    use nalgebra::Vector3;

    /// The closest parameters against a dense grid search over both segments.
    #[test]
    fn closest_parameters_match_a_grid_search() {
        let mut rng = SplitMix::new(7);
        let mut v = || {
            Vector3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            )
        };
        for case in 0..300 {
            let (p0, p1, q0, mut q1) = (v(), v(), v(), v());
            if case % 10 == 0 {
                q1 = q0 + (p1 - p0) * 0.7; // parallel
            }
            let (s, t) = closest_parameters(&p0, &p1, &q0, &q1);
            let d = (p0.lerp(&p1, s) - q0.lerp(&q1, t)).norm();
            let mut best = f64::INFINITY;
            let n = 200;
            for a in 0..=n {
                for b in 0..=n {
                    let (x, y) = (a as f64 / n as f64, b as f64 / n as f64);
                    best = best.min((p0.lerp(&p1, x) - q0.lerp(&q1, y)).norm());
                }
            }
            assert!(d <= best + 1e-12, "case {case}: {d} > grid {best}");
            assert!(d >= best - 2e-2, "case {case}: {d} far below grid {best}");
        }
    }

    /// The row's terms are the barrier's derivative: against finite differences of random
    /// point motions.
    #[test]
    fn row_terms_are_the_barrier_derivative() {
        let mut rng = SplitMix::new(11);
        let bodies = vec![
            Capsule {
                a: 0,
                b: 1,
                radius: 0.05,
            },
            Capsule {
                a: 2,
                b: 3,
                radius: 0.02,
            },
            Capsule {
                a: 4,
                b: 4,
                radius: 0.03,
            },
        ];
        let mut sc = SelfCollision::<3>::new(bodies, vec![(0, 1), (0, 2), (1, 2)]);
        sc.activation = 10.0;
        for _ in 0..200 {
            let mut five = || -> Vec<Vector3<f64>> {
                (0..5)
                    .map(|_| Vector3::from_fn(|_, _| rng.range(-1.0, 1.0)))
                    .collect()
            };
            let (pts, vel) = (five(), five());
            assert!(sc.update(&pts));
            assert_eq!(sc.rows(), 3);
            let eps = 1e-6;
            let moved: Vec<Vector3<f64>> = pts.iter().zip(&vel).map(|(p, v)| p + v * eps).collect();
            let back: Vec<Vector3<f64>> = pts.iter().zip(&vel).map(|(p, v)| p - v * eps).collect();
            for k in 0..3 {
                let (key, h, terms) = sc.row(k);
                assert_eq!(key, k);
                assert!((h - sc.pair_barrier(k, &pts).0).abs() < 1e-12);
                let analytic: f64 = terms.iter().map(|t| t.g.dot(&vel[t.point])).sum();
                let fd = (sc.pair_barrier(k, &moved).0 - sc.pair_barrier(k, &back).0) / (2.0 * eps);
                assert!((analytic - fd).abs() < 1e-5, "pair {k}: {analytic} vs {fd}");
            }
        }
    }

    /// The rows an update keeps, with groups and allowances: exactly the pairs whose barrier
    /// (computed pair by pair, no broad phase) is within the activation distance, each with
    /// that barrier.
    #[test]
    fn update_keeps_exactly_the_pairs_within_activation() {
        let mut rng = SplitMix::new(21);
        let bodies: Vec<Capsule> = (0..12)
            .map(|i| Capsule {
                a: 2 * i,
                b: 2 * i + usize::from(i % 3 != 0),
                radius: 0.02 + 0.01 * (i % 4) as f64,
            })
            .collect();
        let pairs: Vec<(usize, usize)> = (0..12)
            .flat_map(|i| (i + 1..12).map(move |j| (i, j)))
            .filter(|(i, j)| (i + 2 * j) % 5 != 0)
            .collect();
        let n = pairs.len();
        let mut sc = SelfCollision::<3>::new(bodies, pairs).with_groups(
            (0..12)
                .map(|i| [0, 0, 1, 2, 2, 2, 3, 1, 4, 4, 3, 0][i])
                .collect(),
        );
        for k in (0..n).step_by(3) {
            sc = sc.with_allowance(k, 0.01 * (k % 7) as f64);
        }
        sc.margin = 0.005;
        // the allowances survive a regrouping (each is kept in its pair's table entry)
        let mut regrouped = sc.clone().with_groups((0..12).map(|i| i % 5).collect());
        regrouped.margin = sc.margin;
        let mut kept_some = 0;
        for _ in 0..400 {
            sc.activation = rng.range(0.0, 0.4);
            let pts: Vec<Vector3<f64>> = (0..24)
                .map(|_| Vector3::from_fn(|_, _| rng.range(-0.5, 0.5)))
                .collect();
            assert!(sc.update(&pts));
            let want: Vec<usize> = (0..n)
                .filter(|&k| sc.pair_barrier(k, &pts).0 <= sc.activation)
                .collect();
            let mut got: Vec<usize> = (0..sc.rows()).map(|r| sc.row(r).0).collect();
            got.sort_unstable();
            assert_eq!(got, want);
            for r in 0..sc.rows() {
                let (key, h, _) = sc.row(r);
                assert!((h - sc.pair_barrier(key, &pts).0).abs() < 1e-12);
            }
            for k in 0..n {
                assert_eq!(
                    regrouped.pair_barrier(k, &pts).0,
                    sc.pair_barrier(k, &pts).0
                );
            }
            kept_some += got.len();
        }
        assert!(kept_some > 400, "rows kept: {kept_some}");
    }

    /// A NaN edge point makes every smallest-barrier query NaN, whatever pairs come after it
    /// (a check that meets a non-finite number fails closed).
    #[test]
    fn a_nan_point_makes_every_minimum_nan() {
        let sphere = |a: usize| Capsule {
            a,
            b: a,
            radius: 0.05,
        };
        let bodies: Vec<Capsule> = (0..4).map(sphere).collect();
        let pairs = vec![(0, 1), (0, 2), (1, 2), (2, 3), (1, 3)];
        let sc = SelfCollision::<3>::new(bodies, pairs).with_groups(vec![0, 1, 1, 2]);
        let mut pts: Vec<Vector3<f64>> = (0..4)
            .map(|i| Vector3::new(0.3 * i as f64, 0.0, 0.0))
            .collect();
        let mut scratch = PairScratch::default();
        assert!((sc.min_barrier(&pts) - 0.2).abs() < 1e-12);
        pts[0].x = f64::NAN;
        assert!(sc.min_barrier(&pts).is_nan());
        assert!(sc.closest_pair(&pts).is_some_and(|(_, h)| h.is_nan()));
        assert!(sc.min_barrier_capped(&pts, 1.0, &mut scratch).is_nan());
        assert!(!sc.all_clear(&pts));
    }

    /// The step certificate against the true distance along a curved motion of the points.
    #[test]
    fn certify_never_passes_a_step_that_touches() {
        let bodies = vec![
            Capsule {
                a: 0,
                b: 1,
                radius: 0.05,
            },
            Capsule {
                a: 2,
                b: 2,
                radius: 0.05,
            },
        ];
        let mut sc = SelfCollision::<3>::new(bodies, vec![(0, 1)]);
        let mut rng = SplitMix::new(3);
        let mut passed = 0;
        for _ in 0..2000 {
            // the sphere moves on a circle arc past the segment; acceleration = w^2 R
            let (w, rad, dt) = (rng.range(0.1, 60.0), rng.range(0.1, 0.5), 0.1);
            let phase = rng.range(0.0, std::f64::consts::TAU);
            let at = |t: f64| {
                vec![
                    Vector3::new(-1.0, 0.0, 0.0),
                    Vector3::new(1.0, 0.0, 0.0),
                    Vector3::new(
                        rad * (phase + w * t).cos(),
                        rad * (phase + w * t).sin() + 0.05,
                        0.0,
                    ),
                ]
            };
            let accel = [0.0, 0.0, w * w * rad];
            let ok = sc.certify(&at(0.0), &at(dt), &accel, dt);
            let truth = (0..=1000)
                .map(|k| sc.min_barrier(&at(dt * k as f64 / 1000.0)))
                .fold(f64::INFINITY, f64::min);
            if ok {
                passed += 1;
                assert!(truth >= -1e-9, "certified a step reaching {truth}");
            }
        }
        assert!(passed > 100, "the certificate passes some steps ({passed})");
    }

    /// The step certificate with the groups' broad phase, against the true distance along a
    /// curved motion: a cluster of three spheres swings past three others.
    #[test]
    fn certify_by_groups_never_passes_a_step_that_touches() {
        let bodies: Vec<Capsule> = (0..6)
            .map(|i| Capsule {
                a: i,
                b: i,
                radius: 0.04,
            })
            .collect();
        let pairs: Vec<(usize, usize)> = (0..3).flat_map(|i| (3..6).map(move |j| (i, j))).collect();
        let mut sc = SelfCollision::<3>::new(bodies, pairs).with_groups(vec![0, 0, 0, 1, 1, 1]);
        let mut rng = SplitMix::new(4);
        let (mut passed, mut by_group) = (0, 0);
        for _ in 0..2000 {
            let (w, rad, dt) = (rng.range(0.1, 40.0), rng.range(0.2, 0.6), 0.1);
            let phase = rng.range(0.0, std::f64::consts::TAU);
            let at = |t: f64| {
                // a circle through the fixed cluster's centre
                let c = Vector3::new(
                    rad * (phase + w * t).cos(),
                    rad + rad * (phase + w * t).sin(),
                    0.0,
                );
                let mut p = vec![
                    Vector3::new(-0.1, 0.0, 0.0),
                    Vector3::new(0.0, 0.0, 0.0),
                    Vector3::new(0.1, 0.0, 0.0),
                ];
                for d in [-0.08, 0.0, 0.08] {
                    p.push(c + Vector3::new(0.0, d, 0.03));
                }
                p
            };
            let accel = [0.0, 0.0, 0.0, w * w * rad, w * w * rad, w * w * rad];
            let ok = sc.certify(&at(0.0), &at(dt), &accel, dt);
            let truth = (0..=1000)
                .map(|k| sc.min_barrier(&at(dt * k as f64 / 1000.0)))
                .fold(f64::INFINITY, f64::min);
            if ok {
                passed += 1;
                by_group += usize::from(sc.groups.stays_apart(0, sc.margin, dt));
                assert!(truth >= -1e-9, "certified a step reaching {truth}");
            }
        }
        assert!(
            by_group > 100 && passed > by_group,
            "{by_group} of {passed}"
        );
    }

    /// One scratch serving two instances in turn: each call is the exact capped minimum.
    #[test]
    fn capped_minimum_is_exact_with_scratch_shared_between_instances() {
        let mut rng = SplitMix::new(6);
        let sphere = |a: usize, radius: f64| Capsule { a, b: a, radius };
        let bodies: Vec<Capsule> = (0..8).map(|i| sphere(i, 0.05)).collect();
        let all: Vec<(usize, usize)> = (0..8)
            .flat_map(|i| (i + 1..8).map(move |j| (i, j)))
            .collect();
        let one = SelfCollision::<3>::new(bodies.clone(), all.clone())
            .with_groups(vec![0, 0, 0, 0, 1, 1, 1, 1]);
        let other = SelfCollision::<3>::new(bodies, all[..9].to_vec())
            .with_groups(vec![0, 1, 1, 2, 2, 3, 3, 3]);
        let mut scratch = PairScratch::default();
        for _ in 0..500 {
            let pts: Vec<Vector3<f64>> = (0..8)
                .map(|_| Vector3::from_fn(|_, _| rng.range(-0.6, 0.6)))
                .collect();
            for sc in [&one, &other] {
                let cap = rng.range(0.0, 0.3);
                let got = sc.min_barrier_capped(&pts, cap, &mut scratch);
                let want = sc.min_barrier(&pts).min(cap);
                assert!((got - want).abs() < 1e-12, "{got} vs {want}");
            }
        }
    }
}
