//! Per-body safe sets (issue 20): every group of bodies (a link's bodies) keeps its edge points
//! in a convex set of its own, one set per route segment, instead of the whole robot in one set
//! (the paper's eq. 12). The rows are the paper's, body by body: for every edge point `i` of
//! group `g` and every face `f` of the group's current polytope `P_{g,s}` (unit normal `a_f`),
//!
//! ```text
//! h = b_f - a_f . x_i - r_i >= 0,      dh/dt = -a_f . v_i
//! ```
//!
//! one term per row, linear in the input.
//!
//! # Why a body inside its own set is clear
//! `P_{g,s}` is obstacle-free: every obstacle lies outside each of its faces' planes
//! (`a_f . v >= b_f` for every obstacle vertex `v` of the face's obstacle, regions grown with
//! no margin, [`crate::route::per_body`]). A point with `h >= 0` for every face keeps its ball
//! of radius `r_i` in `P_{g,s}` (the set shrunk by `r_i` is the polytope with every face moved
//! in by `r_i`, exactly, because the normals are unit). A capsule of radius `r` between edge
//! points `i` and `j` of the group, both with `r_i, r_j >= r`, has its axis in the shrunk set
//! (convex) and so every point of it in `P_{g,s}`: clear of every obstacle. A point shared by
//! the bodies of two groups gets the rows of both.
//!
//! # Switching
//! The route's segment `s` runs from waypoint `s` to waypoint `s + 1`; `P_{g,s}` holds group
//! `g` at every sample of that segment and so at both waypoints, and `P_{g,s+1}` holds it at
//! waypoint `s + 1`. The simulation switches every group at once, at the waypoint, when each
//! group is inside its next set ([`admits`](ConstraintProvider::admits), Algorithm 1's rule per
//! body). A group is not switched earlier on its own: its next set is grown around its sweep
//! over the next segment, so an early switch could block the rest of the current one.
//!
//! # Between samples
//! A point with `|x''| <= A` stays within `A dt^2 / 8` of its chord over a held step, and a
//! row is linear in `x` with a unit normal, so `min_t h(t) >= min(h(0), h(dt)) - A dt^2 / 8`
//! ([`certify`](ConstraintProvider::certify) checks it for every face, active or not).

use super::provider::{ConstraintProvider, KeptRows, ProvidedRow};
use crate::geometry::{Polytope, Vector};

/// One edge point of a group: which point, its group and the radius it keeps inside.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Member {
    /// The edge point.
    pub point: usize,
    /// Its group (a link's bodies).
    pub group: usize,
    /// The radius of the widest body of the group that ends at the point (m).
    pub radius: f64,
}

/// The per-body safe sets' rows (see the module docs).
#[derive(Clone, Debug)]
pub struct PerBodySets<const D: usize> {
    members: Vec<Member>,
    /// `sets[s][g]`: group `g`'s polytope on segment `s`.
    sets: Vec<Vec<Polytope<D>>>,
    /// The segment in force.
    segment: usize,
    /// Faces farther than this from a point (beyond its radius) get no row this step (m).
    pub activation: f64,
    /// The barrier margin `h0` of these rows (m): a row reports `h - h0`, so a point settles
    /// `h0` inside its set rather than on the face, where the step guard would have to stop it
    /// and the verifier could not certify the motion between samples (a point already less
    /// than `h0` inside is pushed back out; where it cannot be, the QP is infeasible and the
    /// filter stops). Measured on MotionBenchMaker's Panda: reporting `h - min(h0, h)` instead
    /// (no push back) let points creep onto the face through the rows' curvature over
    /// thousands of steps, and one run in 700 could not be certified; pushing back from the
    /// full barrier margin (2 mm) stopped a Fetch in a bookshelf whose sets hold it tighter, so
    /// the pipeline sets a quarter of it. The certificate between samples uses `h` itself.
    /// Default 0.
    pub margin: f64,
    /// Most faces of any polytope: the stride of the stable keys `member * stride + face`.
    stride: usize,
    kept: KeptRows<D>,
}

impl<const D: usize> PerBodySets<D> {
    /// The rows of `members`, the group sets `sets[segment][group]`. Errors when a member
    /// names a group that a segment has no set for, or there is no segment.
    pub fn new(members: Vec<Member>, sets: Vec<Vec<Polytope<D>>>) -> crate::error::Result<Self> {
        use crate::error::Error;
        if sets.is_empty() {
            return Err(Error::invalid("per-body sets", "no route segment"));
        }
        let groups = members.iter().map(|m| m.group + 1).max().unwrap_or(0);
        if let Some(s) = sets.iter().position(|s| s.len() < groups) {
            return Err(Error::invalid(
                "per-body sets",
                format!(
                    "segment {s} has sets for {} groups, the members name {groups}",
                    sets[s].len()
                ),
            ));
        }
        if let Some(m) = members
            .iter()
            .find(|m| !(m.radius >= 0.0 && m.radius.is_finite()))
        {
            return Err(Error::invalid(
                "per-body sets",
                format!("edge point {} has radius {}", m.point, m.radius),
            ));
        }
        let stride = sets
            .iter()
            .flatten()
            .map(|p| p.len())
            .max()
            .unwrap_or(0)
            .max(1);
        let keys = members.len() * stride;
        Ok(PerBodySets {
            members,
            sets,
            segment: 0,
            activation: 0.3,
            margin: 0.0,
            stride,
            kept: KeptRows::new(keys),
        })
    }

    /// The segment in force.
    pub fn segment(&self) -> usize {
        self.segment
    }

    /// Route segments.
    pub fn segments(&self) -> usize {
        self.sets.len()
    }

    /// The members (edge point, group, radius).
    pub fn members(&self) -> &[Member] {
        &self.members
    }

    /// Group `g`'s set on segment `s`.
    pub fn set(&self, s: usize, g: usize) -> &Polytope<D> {
        &self.sets[s][g]
    }

    /// The smallest `h` of any member on segment `s` at `points` (NaN stays NaN).
    pub fn min_barrier_on(&self, s: usize, points: &[Vector<D>]) -> f64 {
        let mut h = f64::INFINITY;
        for m in &self.members {
            let p = &self.sets[s][m.group];
            for f in 0..p.len() {
                let b = p.offsets[f] - p.normals[f].dot(&points[m.point]) - m.radius;
                if !(b >= h) {
                    h = b;
                }
            }
        }
        h
    }
}

impl<const D: usize> ConstraintProvider<D> for PerBodySets<D> {
    fn name(&self) -> &'static str {
        "per-body safe sets"
    }

    fn update(&mut self, points: &[Vector<D>]) -> bool {
        self.kept.clear();
        let sets = &self.sets[self.segment];
        for (k, m) in self.members.iter().enumerate() {
            let p = &sets[m.group];
            let x = &points[m.point];
            for f in 0..p.len() {
                let h = p.offsets[f] - p.normals[f].dot(x) - m.radius;
                if !h.is_finite() {
                    return false;
                }
                if h > self.activation {
                    continue;
                }
                let mut row = ProvidedRow::new(k * self.stride + f, h - self.margin);
                row.add(m.point, -p.normals[f]);
                self.kept.push(row);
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
        let sets = &self.sets[self.segment];
        self.members.iter().all(|m| {
            let p = &sets[m.group];
            let sag = accel[m.point] * dt * dt / 8.0;
            (0..p.len()).all(|f| {
                let h = |x: &Vector<D>| p.offsets[f] - p.normals[f].dot(x) - m.radius;
                // NaN fails: closed (`f64::min` would drop a NaN end)
                crate::geometry::min_or_nan(h(&before[m.point]), h(&after[m.point])) - sag >= 0.0
            })
        })
    }

    fn admits(&self, region: usize, points: &[Vector<D>]) -> bool {
        region < self.sets.len() && self.min_barrier_on(region, points) >= 0.0
    }

    fn enter(&mut self, region: usize) {
        if region < self.sets.len() && region != self.segment {
            self.kept.clear();
            self.segment = region;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix;
    use nalgebra::Vector3;

    fn unit_box() -> Polytope<3> {
        Polytope::from_box(
            &Vector3::new(-1.0, -1.0, -1.0),
            &Vector3::new(1.0, 1.0, 1.0),
        )
    }

    /// A point swinging on a circle that leaves the box: the certificate never passes a step
    /// whose true motion leaves the shrunk box, and passes most steps that stay inside.
    #[test]
    fn certify_never_passes_a_step_that_leaves_the_set() {
        let members = vec![Member {
            point: 0,
            group: 0,
            radius: 0.1,
        }];
        let mut s = PerBodySets::new(members, vec![vec![unit_box()]]).unwrap();
        let mut rng = SplitMix::new(5);
        let (mut passed, mut clear) = (0, 0);
        for _ in 0..2000 {
            let (w, rad, dt) = (rng.range(0.1, 30.0), rng.range(0.1, 0.5), 0.1);
            let phase = rng.range(0.0, std::f64::consts::TAU);
            let c = Vector3::new(rng.range(0.0, 0.8), rng.range(-0.5, 0.5), 0.0);
            let at = |t: f64| {
                vec![
                    c + Vector3::new(
                        rad * (phase + w * t).cos(),
                        rad * (phase + w * t).sin(),
                        0.0,
                    ),
                ]
            };
            let truth = (0..=1000)
                .map(|k| s.min_barrier_on(0, &at(dt * k as f64 / 1000.0)))
                .fold(f64::INFINITY, f64::min);
            let ok = s.certify(&at(0.0), &at(dt), &[w * w * rad], dt);
            if ok {
                passed += 1;
                assert!(truth >= -1e-12, "certified a step reaching {truth}");
            }
            if truth > 0.01 {
                clear += 1;
            }
        }
        assert!(passed > clear / 2, "{passed} certified of {clear} clear");
        // a NaN at either end of the step fails it, the other end well inside
        let inside = vec![Vector3::new(0.2, 0.0, 0.0)];
        let nan = vec![Vector3::new(f64::NAN, 0.0, 0.0)];
        assert!(s.certify(&inside, &inside, &[0.0], 0.1));
        assert!(!s.certify(&nan, &inside, &[0.0], 0.1));
        assert!(!s.certify(&inside, &nan, &[0.0], 0.1));
    }

    /// Rows follow the group's set of the segment in force; a member of group 1 has none
    /// while far from its faces; switching needs every member inside its next set.
    #[test]
    fn rows_follow_the_segment_and_switching_needs_every_group_inside() {
        let shifted =
            Polytope::from_box(&Vector3::new(0.5, -1.0, -1.0), &Vector3::new(3.0, 1.0, 1.0));
        let members = vec![
            Member {
                point: 0,
                group: 0,
                radius: 0.05,
            },
            Member {
                point: 1,
                group: 1,
                radius: 0.05,
            },
        ];
        let mut s = PerBodySets::new(
            members,
            vec![
                vec![unit_box(), unit_box()],
                vec![shifted.clone(), unit_box()],
            ],
        )
        .unwrap();
        s.activation = 0.2;
        let pts = [Vector3::new(0.9, 0.0, 0.0), Vector3::new(0.0, 0.0, 0.0)];
        assert!(s.update(&pts));
        // point 0 is 0.1 from the +x face less its radius: h = 0.05
        assert_eq!(s.rows(), 1);
        let (key, h, terms) = s.row(0);
        assert!((h - 0.05).abs() < 1e-12);
        assert_eq!(terms[0].point, 0);
        assert_eq!(terms[0].g, -Vector3::x());
        assert!(s.row_by_key(key).is_some());
        assert!(s.admits(1, &pts));
        assert!(!s.admits(1, &[Vector3::new(0.0, 0.0, 0.0), pts[1]]));
        assert!(!s.admits(2, &pts), "no segment 2");
        s.enter(1);
        assert_eq!(s.segment(), 1);
        assert!(
            s.row_by_key(key).is_none(),
            "rows of the old segment are gone"
        );
        assert!(s.update(&pts));
        // in the shifted box point 0 is 0.4 from its -x face: beyond the activation
        assert_eq!(s.rows(), 0);
        assert!(!s.update(&[Vector3::new(f64::NAN, 0.0, 0.0), pts[1]]));
    }

    #[test]
    fn a_member_without_a_set_is_an_error() {
        let m = vec![Member {
            point: 0,
            group: 2,
            radius: 0.0,
        }];
        assert!(PerBodySets::<3>::new(m, vec![vec![unit_box()]]).is_err());
    }
}
