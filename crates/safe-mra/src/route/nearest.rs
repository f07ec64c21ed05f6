//! The nearest node of a configuration-space planner's tree, exact for the planner's metric:
//! the driven base axes and the joints weigh alike, and an unbounded angle is a circle (its
//! distance the short way round).
//!
//! RRT-Connect asks for the nearest node once per sample; the scan it had (per node, with a
//! floating-point remainder per angle) made that 44 % of planning a MotionBenchMaker shelf
//! problem (`perf`). This one keeps each coordinate's values in a column (angles already in
//! `(-pi, pi]`, so the short way is `min(d, 2 pi - d)`, no remainder) and sums the squared
//! distances of 64 nodes at a time, axis by axis, in loops the compiler vectorizes.
//!
//! Why a scan and not a tree: an incremental k-d tree (exact, with circular cells) was tried
//! first and was slower than this scan on the planner's queries. The samples are uniform over
//! the joint box while a tree's nodes crowd into a corner of it, so the nearest node is far
//! and in 8 dimensions almost every cell is within that distance: the tree visited most nodes
//! and paid for its stack (10,000 nodes, queries from the whole box: 514 us against 323 us for
//! the plain scan, 71 us for this one). Hand-written rather than a crate for the
//! same reason, and because the k-d tree crates fix the dimension at compile time.

use crate::kinematics::wrap_angle;
use std::f64::consts::{PI, TAU};

/// Nodes summed at a time.
const BLOCK: usize = 64;

/// Points of dimension `dim`, nearest queries in the planner's metric.
#[derive(Clone, Debug)]
pub(crate) struct NearestIndex {
    wraps: Vec<bool>,
    /// per coordinate: every point's value (an angle in `(-pi, pi]`)
    columns: Vec<Vec<f64>>,
    query: Vec<f64>,
}

impl NearestIndex {
    /// An empty index; `wraps[k]`: coordinate `k` is an unbounded angle.
    pub(crate) fn new(wraps: &[bool]) -> Self {
        NearestIndex {
            wraps: wraps.to_vec(),
            columns: vec![Vec::new(); wraps.len()],
            query: Vec::new(),
        }
    }

    /// Points inserted.
    pub(crate) fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    fn normalize(wraps: &[bool], x: impl Iterator<Item = f64>, out: &mut Vec<f64>) {
        out.clear();
        out.extend(
            x.zip(wraps)
                .map(|(v, &w)| if w { wrap_angle(v) } else { v }),
        );
    }

    /// Inserts a point (its `dim` coordinates); its index is the number inserted before it.
    pub(crate) fn insert(&mut self, x: impl Iterator<Item = f64>) {
        let mut p = std::mem::take(&mut self.query);
        Self::normalize(&self.wraps, x, &mut p);
        assert_eq!(
            p.len(),
            self.wraps.len(),
            "a point of the index's dimension"
        );
        for (column, v) in self.columns.iter_mut().zip(&p) {
            column.push(*v);
        }
        self.query = p;
    }

    /// The inserted point nearest `x` and its squared distance (`None` when empty; the first
    /// of equally near points).
    pub(crate) fn nearest(&mut self, x: impl Iterator<Item = f64>) -> Option<(usize, f64)> {
        let n = self.len();
        if n == 0 {
            return None;
        }
        let mut q = std::mem::take(&mut self.query);
        Self::normalize(&self.wraps, x, &mut q);
        assert_eq!(
            q.len(),
            self.wraps.len(),
            "a query of the index's dimension"
        );
        let mut best = (0, f64::INFINITY);
        let mut sums = [0.0f64; BLOCK];
        for start in (0..n).step_by(BLOCK) {
            let len = BLOCK.min(n - start);
            let sums = &mut sums[..len];
            sums.fill(0.0);
            for ((column, &qk), &wraps) in self.columns.iter().zip(&q).zip(&self.wraps) {
                let column = &column[start..start + len];
                if wraps {
                    for (s, &v) in sums.iter_mut().zip(column) {
                        let d = (qk - v).abs();
                        let d = if d > PI { TAU - d } else { d };
                        *s += d * d;
                    }
                } else {
                    for (s, &v) in sums.iter_mut().zip(column) {
                        let d = qk - v;
                        *s += d * d;
                    }
                }
            }
            for (i, &s) in sums.iter().enumerate() {
                if s < best.1 {
                    best = (start + i, s);
                }
            }
        }
        self.query = q;
        Some(best)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix;

    fn brute(points: &[Vec<f64>], wraps: &[bool], q: &[f64]) -> f64 {
        points
            .iter()
            .map(|p| {
                p.iter()
                    .zip(q)
                    .zip(wraps)
                    .map(|((a, b), &w)| {
                        let d = if w { wrap_angle(a - b) } else { a - b };
                        d * d
                    })
                    .sum::<f64>()
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn nearest_is_the_linear_scans_with_angles_on_circles() {
        let mut rng = SplitMix::new(5);
        // metres, radians within limits, and unbounded angles given beyond (-pi, pi]
        let wraps = [false, false, true, false, true, true];
        for n in [1usize, 2, 7, 63, 64, 65, 300, 3000] {
            let mut index = NearestIndex::new(&wraps);
            let mut points = Vec::new();
            for _ in 0..n {
                let p: Vec<f64> = wraps
                    .iter()
                    .map(|&w| {
                        if w {
                            rng.range(-9.0, 9.0)
                        } else {
                            rng.range(-2.0, 2.0)
                        }
                    })
                    .collect();
                index.insert(p.iter().copied());
                points.push(p);
            }
            assert_eq!(index.len(), n);
            for _ in 0..200 {
                let q: Vec<f64> = wraps
                    .iter()
                    .map(|&w| {
                        if w {
                            rng.range(-9.0, 9.0)
                        } else {
                            rng.range(-3.0, 3.0)
                        }
                    })
                    .collect();
                let (i, d2) = index.nearest(q.iter().copied()).unwrap();
                let want = brute(&points, &wraps, &q);
                assert!((d2 - want).abs() <= 1e-12 * (1.0 + want), "{d2} vs {want}");
                assert!((brute(&points[i..=i], &wraps, &q) - want).abs() <= 1e-12 * (1.0 + want));
            }
        }
    }

    #[test]
    fn an_empty_index_has_no_nearest() {
        let mut index = NearestIndex::new(&[false, true]);
        assert!(index.nearest([0.0, 0.0].into_iter()).is_none());
    }
}
