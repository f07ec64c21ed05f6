//! The floor a mobile base stands on, as CBF rows: every edge point the base does not carry
//! rigidly keeps its body's radius above the floor,
//!
//! ```text
//! h_i = x_i[z] - r_i - floor >= 0,     dh_i/dt = e_z . v_i
//! ```
//!
//! one term per row, linear in the input. A half space is convex, so the paper's argument holds
//! for it as for a safe set: a capsule whose two ends keep their radius above the floor lies
//! above it. The points the base carries rigidly (its own bodies, which may reach below the
//! floor they stand on: wheels, a base plate) get no row; their height never changes.
//!
//! # Between samples
//! Over a held step each point's height `z(t)` has `|z''| <= A` (the model's acceleration
//! bound), so it stays above its linear interpolation less `A dt^2 / 8` (the largest gap
//! between a function of bounded curvature and its chord, at mid-step):
//! `min_t h(t) >= min(h(0), h(dt)) - A dt^2 / 8`. The guard certifies a step when that is
//! `>= 0` for every point.

use super::provider::{ConstraintProvider, KeptRows, ProvidedRow};
use crate::geometry::Vector;

/// The floor's rows (see the module docs).
#[derive(Clone, Debug)]
pub struct Floor<const D: usize> {
    /// `(edge point, radius it keeps above the floor)` for every point the base does not carry.
    points: Vec<(usize, f64)>,
    /// The floor's height (the workspace's lower bound on the last axis).
    level: f64,
    /// Points higher than this above their clearance get no row this step (m).
    pub activation: f64,
    kept: KeptRows<D>,
}

impl<const D: usize> Floor<D> {
    /// The floor at `level` under the points `points` (edge point, radius).
    pub fn new(level: f64, points: Vec<(usize, f64)>) -> Self {
        let n = points.len();
        Floor {
            points,
            level,
            activation: 0.3,
            kept: KeptRows::new(n),
        }
    }

    /// The floor's height.
    pub fn level(&self) -> f64 {
        self.level
    }

    /// The watched points and their radii.
    pub fn points(&self) -> &[(usize, f64)] {
        &self.points
    }

    /// `h` of watched point `k` at `points`.
    fn barrier(&self, k: usize, points: &[Vector<D>]) -> f64 {
        let (i, r) = self.points[k];
        points[i][D - 1] - r - self.level
    }

    /// The smallest barrier at `points` (infinite: no watched point; NaN stays NaN).
    pub fn min_barrier(&self, points: &[Vector<D>]) -> f64 {
        (0..self.points.len()).fold(f64::INFINITY, |h, k| {
            crate::geometry::min_or_nan(h, self.barrier(k, points))
        })
    }
}

impl<const D: usize> ConstraintProvider<D> for Floor<D> {
    fn name(&self) -> &'static str {
        "floor"
    }

    fn update(&mut self, points: &[Vector<D>]) -> bool {
        self.kept.clear();
        let mut up = Vector::<D>::zeros();
        up[D - 1] = 1.0;
        for k in 0..self.points.len() {
            let h = self.barrier(k, points);
            if !h.is_finite() {
                return false;
            }
            if h > self.activation {
                continue;
            }
            let mut row = ProvidedRow::new(k, h);
            row.add(self.points[k].0, up);
            self.kept.push(row);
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
        (0..self.points.len()).all(|k| {
            let i = self.points[k].0;
            // NaN fails: closed (`f64::min` would drop a NaN end)
            let low = crate::geometry::min_or_nan(self.barrier(k, before), self.barrier(k, after))
                - accel[i] * dt * dt / 8.0;
            low >= 0.0
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix;
    use nalgebra::Vector3;

    /// A point swinging on a circle through the floor: the certificate never passes a step
    /// whose true motion dips below, and passes most steps that stay clear.
    #[test]
    fn certify_never_passes_a_step_that_dips_below() {
        let mut f = Floor::<3>::new(0.0, vec![(0, 0.05)]);
        let mut rng = SplitMix::new(11);
        let (mut passed, mut clear) = (0, 0);
        for _ in 0..2000 {
            let (w, rad, dt) = (rng.range(0.1, 30.0), rng.range(0.1, 0.5), 0.1);
            let (phase, centre) = (rng.range(0.0, std::f64::consts::TAU), rng.range(0.0, 0.7));
            let at = |t: f64| {
                vec![Vector3::new(
                    rad * (phase + w * t).cos(),
                    0.0,
                    centre + rad * (phase + w * t).sin(),
                )]
            };
            let truth = (0..=1000)
                .map(|k| f.min_barrier(&at(dt * k as f64 / 1000.0)))
                .fold(f64::INFINITY, f64::min);
            let ok = f.certify(&at(0.0), &at(dt), &[w * w * rad], dt);
            if ok {
                passed += 1;
                assert!(truth >= -1e-12, "certified a step reaching {truth}");
            }
            if truth > 0.01 {
                clear += 1;
            }
        }
        assert!(passed > clear / 2, "{passed} certified of {clear} clear");
    }

    /// Rows only for points near the floor, with the upward gradient; NaN fails the update.
    #[test]
    fn rows_for_near_points_and_nan_fails() {
        let mut f = Floor::<3>::new(0.0, vec![(1, 0.1), (2, 0.1)]);
        let pts = [
            Vector3::new(0.0, 0.0, -0.2),
            Vector3::new(0.0, 0.0, 0.15),
            Vector3::new(0.0, 0.0, 2.0),
        ];
        assert!(f.update(&pts));
        assert_eq!(f.rows(), 1);
        let (key, h, terms) = f.row(0);
        assert_eq!(key, 0);
        assert!((h - 0.05).abs() < 1e-12);
        assert_eq!(terms[0].point, 1);
        assert_eq!(terms[0].g, Vector3::z());
        assert!(f.row_by_key(1).is_none());
        let bad = [pts[0], Vector3::new(0.0, 0.0, f64::NAN), pts[2]];
        assert!(!f.update(&bad));
        // the smallest barrier is NaN too, although a finite point comes after the NaN one
        assert!(f.min_barrier(&bad).is_nan());
        assert!((f.min_barrier(&pts) - 0.05).abs() < 1e-12);
        // and a step with a NaN at either end is not certified
        let accel = [0.0; 3];
        assert!(f.certify(&pts, &pts, &accel, 0.01));
        assert!(!f.certify(&bad, &pts, &accel, 0.01));
        assert!(!f.certify(&pts, &bad, &accel, 0.01));
    }
}
