//! The broad phase of the self-collision pairs: bodies in groups (the bodies one link frame
//! carries), each group's bounding ball made from its bodies' balls, and all the pairs between
//! two groups passed at once when the groups' balls are far enough apart.
//!
//! A URDF robot's fitted bodies come many to a link (VAMP's Fetch: 112 spheres, about 2,600
//! pairs), and most pairs of links are far apart at any configuration. One test per pair of
//! groups then stands for tens of pair tests (the planner's validity check spent 24 % of its
//! time on the pairs' balls, `perf`).
//!
//! # Why a pass is safe
//! Every body lies in its bounding ball, and every ball of a group lies in the group's ball
//! (its radius is the largest `|c_b - C| + r_b` over the group), so the distance between two
//! bodies of groups `G` and `H` is at least `|C_G - C_H| - R_G - R_H`. A test that passes the
//! pairs on that gap therefore passes only pairs whose own balls' gap passes too. The balls are
//! recomputed from the bodies at every call, so nothing is assumed about rigidity: a grouping
//! that puts far-moving bodies together is only slower, never wrong.

use crate::geometry::Vector;
use std::sync::atomic::{AtomicU64, Ordering};

/// Layouts made so far (each [`PairGroups::new`] is one; a clone shares its original's).
static LAYOUTS: AtomicU64 = AtomicU64::new(0);

/// Pairs of bodies grouped by their groups' pair; see the module docs.
#[derive(Clone, Debug)]
pub(crate) struct PairGroups<const D: usize> {
    /// per body: its group
    group_of: Vec<usize>,
    /// per group: how many bodies it has
    members: Vec<usize>,
    /// which grouping of which pairs this is ([`layout`](Self::layout))
    layout: u64,
    /// the pairs' indices, those of one span together
    order: Vec<usize>,
    /// per pair of groups with pairs: (group, group, range in `order`)
    spans: Vec<(usize, usize, usize, usize)>,
    /// per span: its range in `runs`
    span_runs: Vec<(usize, usize)>,
    /// the pairs of a span with the same first body, one after another: that body, the group
    /// of their second bodies, and their range in `order`
    runs: Vec<Run>,
    /// per group: its bounding ball (centre, radius) at the last [`update`](Self::update)
    balls: Vec<(Vector<D>, f64)>,
    /// per group, for the step guard ([`update_step`](Self::update_step)): its ball at the
    /// step's start, and the largest speed of an end of its bodies over the step
    balls_before: Vec<(Vector<D>, f64)>,
    speed: Vec<f64>,
}

impl<const D: usize> PairGroups<D> {
    /// Groups `group_of` (one per body) over `pairs` (indices of bodies). Pairs within a span
    /// keep their order, and spans come in the order of their groups.
    pub(crate) fn new(group_of: Vec<usize>, pairs: &[(usize, usize)]) -> Self {
        let groups = group_of.iter().map(|g| g + 1).max().unwrap_or(0);
        let mut members = vec![0; groups];
        for &g in &group_of {
            members[g] += 1;
        }
        let key = |k: usize| {
            let (gi, gj) = (group_of[pairs[k].0], group_of[pairs[k].1]);
            (gi.min(gj), gi.max(gj))
        };
        let mut order: Vec<usize> = (0..pairs.len()).collect();
        order.sort_by_key(|&k| key(k));
        let mut spans = Vec::new();
        let mut start = 0;
        for end in 1..=order.len() {
            if end == order.len() || key(order[end]) != key(order[start]) {
                let (gi, gj) = key(order[start]);
                spans.push((gi, gj, start, end));
                start = end;
            }
        }
        let (mut runs, mut span_runs) = (Vec::new(), Vec::with_capacity(spans.len()));
        for &(_, _, start, end) in &spans {
            let first = runs.len();
            let mut at = start;
            while at < end {
                let (body, other) = pairs[order[at]];
                let mut stop = at + 1;
                while stop < end && pairs[order[stop]].0 == body {
                    stop += 1;
                }
                // a span is one pair of groups: every pair of a run has its second body in
                // the same group
                runs.push(Run {
                    body,
                    other: group_of[other],
                    start: at,
                    end: stop,
                });
                at = stop;
            }
            span_runs.push((first, runs.len()));
        }
        PairGroups {
            layout: LAYOUTS.fetch_add(1, Ordering::Relaxed),
            group_of,
            members,
            order,
            spans,
            span_runs,
            runs,
            balls: vec![(Vector::<D>::zeros(), 0.0); groups],
            balls_before: vec![(Vector::<D>::zeros(), 0.0); groups],
            speed: vec![0.0; groups],
        }
    }

    /// Equal for two values only when one is a clone of the other (the same groups of the
    /// same pairs): scratch made for one serves the other.
    pub(crate) fn layout(&self) -> u64 {
        self.layout
    }

    /// Each body its own group: the pairs in their own order.
    pub(crate) fn each_body(bodies: usize, pairs: &[(usize, usize)]) -> Self {
        Self::new((0..bodies).collect(), pairs)
    }

    /// The groups' balls from the bodies' balls `bodies` (centre, radius). NaN stays NaN.
    pub(crate) fn update(&mut self, bodies: &[(Vector<D>, f64)]) {
        for b in self.balls.iter_mut() {
            *b = (Vector::<D>::zeros(), 0.0);
        }
        for (g, (c, _)) in self.group_of.iter().zip(bodies) {
            self.balls[*g].0 += c;
        }
        for (b, &n) in self.balls.iter_mut().zip(&self.members) {
            if n > 0 {
                b.0 /= n as f64;
            }
        }
        for (g, (c, r)) in self.group_of.iter().zip(bodies) {
            let ball = &mut self.balls[*g];
            let reach = (c - ball.0).norm() + r;
            // written so that a NaN radius makes the group's NaN (every test then fails)
            if !(reach <= ball.1) {
                ball.1 = reach;
            }
        }
    }

    /// For [`stays_apart`](Self::stays_apart): the groups' balls from the bodies' balls at the
    /// start (`before`) and the end (`after`) of a step, and each group's largest
    /// `speed(body)` (a bound on the speed of every point of the body over the step).
    pub(crate) fn update_step(
        &mut self,
        before: &[(Vector<D>, f64)],
        after: &[(Vector<D>, f64)],
        speed: impl Fn(usize) -> f64,
    ) {
        self.update(before);
        std::mem::swap(&mut self.balls, &mut self.balls_before);
        self.update(after);
        self.speed.fill(0.0);
        for (b, &g) in self.group_of.iter().enumerate() {
            let v = speed(b);
            // a NaN speed makes the group's NaN (it then never stays apart)
            if !(v <= self.speed[g]) {
                self.speed[g] = v;
            }
        }
    }

    /// Whether every pair of bodies of span `s` stays more than `margin` apart over the whole
    /// step of length `dt` of the last [`update_step`](Self::update_step). The distance
    /// between two bodies is at least the groups' balls' gap `g` at both samples and changes
    /// at most at the sum of the two groups' speeds `L` (the distance of two segments moves at
    /// most as fast as their fastest points), so over the step it is at least
    /// `min(g0, g1, (g0 + g1 - L dt) / 2)`. A span of one pair is never passed here. NaN fails.
    pub(crate) fn stays_apart(&self, s: usize, margin: f64, dt: f64) -> bool {
        let (gi, gj, start, end) = self.spans[s];
        if end - start < 2 {
            return false;
        }
        let gap = |balls: &[(Vector<D>, f64)]| {
            (balls[gi].0 - balls[gj].0).norm() - balls[gi].1 - balls[gj].1 - margin
        };
        let (g0, g1) = (gap(&self.balls_before), gap(&self.balls));
        let low = 0.5 * (g0 + g1 - (self.speed[gi] + self.speed[gj]) * dt);
        g0 >= 0.0 && g1 >= 0.0 && low >= 0.0
    }

    /// The spans (pairs of groups with pairs), `0..spans()`.
    pub(crate) fn spans(&self) -> std::ops::Range<usize> {
        0..self.spans.len()
    }

    /// Whether span `s`'s two groups' balls are more than `gap` apart (then so is every pair
    /// of bodies in it). A span of one pair is never passed here: its own test is as cheap.
    /// NaN is never apart.
    pub(crate) fn apart(&self, s: usize, gap: f64) -> bool {
        let (gi, gj, start, end) = self.spans[s];
        if end - start < 2 {
            return false;
        }
        let ((ci, ri), (cj, rj)) = (&self.balls[gi], &self.balls[gj]);
        let reach = ri + rj + gap;
        reach >= 0.0 && (ci - cj).norm_squared() > reach * reach
    }

    /// Whether `ball` (centre, radius) is more than `gap` from the ball of `body`'s group (then
    /// so is every body of that group). NaN is never apart.
    pub(crate) fn ball_apart(&self, ball: &(Vector<D>, f64), body: usize, gap: f64) -> bool {
        self.ball_apart_from_group(ball, self.group_of[body], gap)
    }

    /// The pairs of span `s` (indices into the pair list).
    pub(crate) fn pairs_of(&self, s: usize) -> &[usize] {
        let (_, _, start, end) = self.spans[s];
        &self.order[start..end]
    }

    /// The runs of span `s`: its pairs by their first body (their positions in
    /// [`order`](Self::order)).
    pub(crate) fn runs_of(&self, s: usize) -> &[Run] {
        let (first, end) = self.span_runs[s];
        &self.runs[first..end]
    }

    /// Whether `ball` (centre, radius) is more than `gap` from group `g`'s ball (then so is
    /// every body of the group). NaN is never apart.
    pub(crate) fn ball_apart_from_group(
        &self,
        ball: &(Vector<D>, f64),
        g: usize,
        gap: f64,
    ) -> bool {
        let (c, r) = &self.balls[g];
        let reach = ball.1 + r + gap;
        reach >= 0.0 && (ball.0 - c).norm_squared() > reach * reach
    }

    /// Every pair's index, the pairs of one span together, the spans in order: a run's range
    /// indexes it.
    pub(crate) fn order(&self) -> &[usize] {
        &self.order
    }
}

/// The pairs of one span with the same first body ([`PairGroups::runs_of`]): one ball test of
/// that body against the other group passes them all.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Run {
    /// The pairs' first body.
    pub(crate) body: usize,
    /// The group of their second bodies.
    pub(crate) other: usize,
    /// Their positions in [`PairGroups::order`].
    pub(crate) start: usize,
    /// One past the last.
    pub(crate) end: usize,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix;
    use nalgebra::Vector3;

    #[test]
    fn a_group_ball_holds_its_bodies_balls_and_spans_cover_every_pair_once() {
        let mut rng = SplitMix::new(9);
        let group_of: Vec<usize> = (0..30).map(|_| rng.int(0, 6)).collect();
        let pairs: Vec<(usize, usize)> = (0..30)
            .flat_map(|i| (i + 1..30).map(move |j| (i, j)))
            .filter(|(i, j)| (i + j) % 3 != 0)
            .collect();
        let mut g = PairGroups::<3>::new(group_of.clone(), &pairs);
        let mut seen = vec![0; pairs.len()];
        for s in g.spans() {
            for &k in g.pairs_of(s) {
                seen[k] += 1;
                let (gi, gj, _, _) = g.spans[s];
                let (a, b) = (group_of[pairs[k].0], group_of[pairs[k].1]);
                assert_eq!((gi, gj), (a.min(b), a.max(b)));
            }
        }
        assert!(seen.iter().all(|&n| n == 1));
        // a span's runs are its pairs in order, each run one first body with its second
        // bodies in one group
        for s in g.spans() {
            let (_, _, start, end) = g.spans[s];
            let mut at = start;
            for run in g.runs_of(s) {
                assert_eq!(run.start, at);
                assert!(run.end > run.start);
                for &k in &g.order()[run.start..run.end] {
                    assert_eq!(pairs[k].0, run.body);
                    assert_eq!(group_of[pairs[k].1], run.other);
                }
                at = run.end;
            }
            assert_eq!(at, end);
        }
        let balls: Vec<(Vector3<f64>, f64)> = (0..30)
            .map(|_| {
                let c = Vector3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                );
                (c, rng.range(0.0, 0.3))
            })
            .collect();
        g.update(&balls);
        for (b, (c, r)) in balls.iter().enumerate() {
            let (gc, gr) = g.balls[group_of[b]];
            assert!((c - gc).norm() + r <= gr + 1e-12);
        }
        // a span is apart only if every pair in it is, a body from a group only if it is from
        // every body in it
        for s in g.spans() {
            for gap in [-0.5, 0.0, 0.1, 0.5] {
                let apart = g.apart(s, gap);
                for &k in g.pairs_of(s) {
                    let ((ci, ri), (cj, rj)) = (balls[pairs[k].0], balls[pairs[k].1]);
                    let far = (ci - cj).norm() - ri - rj > gap;
                    assert!(far || !apart);
                    assert!(far || !g.ball_apart(&balls[pairs[k].0], pairs[k].1, gap));
                }
            }
        }
    }
}
