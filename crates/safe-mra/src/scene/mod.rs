//! The scene: an axis-aligned workspace box and convex obstacles (boxes or polytopes given by
//! vertices), exact geometry written once for 2D and 3D.

pub mod cloud;
pub mod map;
pub mod scan;
pub mod voxel;

use crate::error::{Error, Result};
use crate::geometry::{Polytope, Vector};
use mra_qp::{Problem, QpWorkspace, Status};

/// One convex obstacle: its vertices and its facets.
#[derive(Clone, Debug, PartialEq)]
pub struct Obstacle<const D: usize> {
    /// Vertices (for a box: its 2^D corners).
    pub vertices: Vec<Vector<D>>,
    /// Facets `{x : a_i x <= b_i}`.
    pub polytope: Polytope<D>,
    /// Axis-aligned bounding box (lower corner).
    pub lower: Vector<D>,
    /// Axis-aligned bounding box (upper corner).
    pub upper: Vector<D>,
    /// Whether it was given as an axis-aligned box.
    pub is_box: bool,
}

/// The workspace and its obstacles.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene<const D: usize> {
    /// Lower corner of the workspace.
    pub lower: Vector<D>,
    /// Upper corner of the workspace.
    pub upper: Vector<D>,
    /// The obstacles.
    pub obstacles: Vec<Obstacle<D>>,
}

fn aabb<const D: usize>(v: &[Vector<D>]) -> (Vector<D>, Vector<D>) {
    let mut lo = v[0];
    let mut hi = v[0];
    for p in v {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    (lo, hi)
}

impl<const D: usize> Scene<D> {
    /// An empty workspace `[lower, upper]` (non-empty in every axis).
    pub fn new(lower: Vector<D>, upper: Vector<D>) -> Result<Self> {
        const { assert!(D == 2 || D == 3, "scenes are 2D or 3D") };
        for k in 0..D {
            if !lower[k].is_finite() || !upper[k].is_finite() {
                return Err(Error::invalid("workspace", "bounds must be finite numbers"));
            }
            if lower[k] >= upper[k] {
                return Err(Error::invalid(
                    format!("workspace.max[{k}]"),
                    format!(
                        "must exceed workspace.min[{k}] ({} >= {})",
                        lower[k], upper[k]
                    ),
                ));
            }
        }
        Ok(Scene {
            lower,
            upper,
            obstacles: Vec::new(),
        })
    }

    /// The workspace as a polytope.
    pub fn workspace_polytope(&self) -> Polytope<D> {
        Polytope::from_box(&self.lower, &self.upper)
    }

    /// Size of the workspace (its diagonal).
    pub fn extent(&self) -> f64 {
        (self.upper - self.lower).norm()
    }

    fn check_inside(&self, lo: &Vector<D>, hi: &Vector<D>, field: &str) -> Result<()> {
        let tol = 1e-9 * self.extent();
        for k in 0..D {
            if lo[k] < self.lower[k] - tol || hi[k] > self.upper[k] + tol {
                return Err(Error::invalid(
                    field,
                    format!(
                        "obstacle spans [{}, {}] on axis {k}, outside the workspace [{}, {}]",
                        lo[k], hi[k], self.lower[k], self.upper[k]
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Adds the box `[lo, hi]` (`field` names it in errors).
    pub fn add_box(&mut self, lo: Vector<D>, hi: Vector<D>, field: &str) -> Result<()> {
        for k in 0..D {
            if !lo[k].is_finite() || !hi[k].is_finite() {
                return Err(Error::invalid(field, "bounds must be finite numbers"));
            }
            if lo[k] >= hi[k] {
                return Err(Error::invalid(
                    format!("{field}.max[{k}]"),
                    format!("must exceed min[{k}] ({} >= {})", lo[k], hi[k]),
                ));
            }
        }
        self.check_inside(&lo, &hi, field)?;
        let mut vertices = Vec::with_capacity(1 << D);
        for mask in 0..(1usize << D) {
            let v = Vector::<D>::from_fn(|k, _| if mask >> k & 1 == 1 { hi[k] } else { lo[k] });
            vertices.push(v);
        }
        self.obstacles.push(Obstacle {
            vertices,
            polytope: Polytope::from_box(&lo, &hi),
            lower: lo,
            upper: hi,
            is_box: true,
        });
        Ok(())
    }

    /// Adds the convex hull of `vertices`.
    pub fn add_polytope(&mut self, vertices: Vec<Vector<D>>, field: &str) -> Result<()> {
        for (i, v) in vertices.iter().enumerate() {
            if v.iter().any(|x| !x.is_finite()) {
                return Err(Error::invalid(
                    format!("{field}.vertices[{i}]"),
                    "must be finite",
                ));
            }
        }
        let polytope = Polytope::hull(&vertices).map_err(|e| e.within(field))?;
        let (lo, hi) = aabb(&vertices);
        self.check_inside(&lo, &hi, field)?;
        self.obstacles.push(Obstacle {
            vertices,
            polytope,
            lower: lo,
            upper: hi,
            is_box: false,
        });
        Ok(())
    }

    /// Exact Euclidean distance from `x` to obstacle `i` (0 inside), by a small QP.
    pub fn distance_to_obstacle(&self, i: usize, x: &Vector<D>, qp: &mut QpWorkspace) -> f64 {
        let p = &self.obstacles[i].polytope;
        if p.contains(x, 0.0) {
            return 0.0;
        }
        // min 1/2 |y - x|^2  s.t.  -a_j y >= -b_j
        let mut a = Vec::with_capacity(p.len() * D);
        for n in &p.normals {
            a.extend(n.iter().map(|v| -v));
        }
        let b: Vec<f64> = p.offsets.iter().map(|v| -v).collect();
        let mut y = [0.0; 3];
        match qp.solve(&Problem::new(x.as_slice(), &a, &b), &mut y[..D]) {
            Ok(Status::Optimal) => (Vector::<D>::from_column_slice(&y[..D]) - x).norm(),
            _ => 0.0,
        }
    }

    /// Whether the capsule of `radius` around the segment `[a, b]` is inside the workspace and
    /// clear of every obstacle (exact: the segment-to-polytope distance by a small QP).
    pub fn segment_is_free(&self, a: &Vector<D>, b: &Vector<D>, radius: f64) -> bool {
        for k in 0..D {
            let (lo, hi) = (a[k].min(b[k]), a[k].max(b[k]));
            if lo - radius < self.lower[k] || hi + radius > self.upper[k] {
                return false;
            }
        }
        let d = b - a;
        let mut qp = QpWorkspace::new(D + 1, 2 * D + 2);
        let mut rows = Vec::new();
        let mut rhs = Vec::new();
        for ob in &self.obstacles {
            // bounding boxes farther apart than the radius: clear
            let gap = (0..D)
                .map(|k| {
                    let g = (ob.lower[k] - a[k].max(b[k])).max(a[k].min(b[k]) - ob.upper[k]);
                    g.max(0.0)
                })
                .map(|g| g * g)
                .sum::<f64>()
                .sqrt();
            if gap > radius {
                continue;
            }
            // variables (t, z) with the obstacle point y = z + t d: min |a - z|^2 (+ eps t^2)
            // s.t. A (z + t d) <= b_o, 0 <= t <= 1; the distance is |a - z|
            rows.clear();
            rhs.clear();
            for (n, off) in ob.polytope.normals.iter().zip(&ob.polytope.offsets) {
                rows.push(-n.dot(&d));
                rows.extend(n.iter().map(|v| -v));
                rhs.push(-off);
            }
            let mut target = [0.0; 4];
            let mut w = [1.0; 4];
            w[0] = 1e-12;
            target[1..=D].copy_from_slice(a.as_slice());
            let (lo, hi) = (
                [0.0, f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY],
                [1.0, f64::INFINITY, f64::INFINITY, f64::INFINITY],
            );
            let mut x = [0.0; 4];
            let p = Problem::new(&target[..=D], &rows, &rhs)
                .with_weights(&w[..=D])
                .with_bounds(&lo[..=D], &hi[..=D]);
            match qp.solve(&p, &mut x[..=D]) {
                Ok(Status::Optimal) => {
                    let z = Vector::<D>::from_column_slice(&x[1..=D]);
                    if (a - z).norm() <= radius {
                        return false;
                    }
                }
                _ => return false,
            }
        }
        true
    }

    /// Whether the ball of `radius` around `x` is inside the workspace and clear of every
    /// obstacle; on failure, a description of what it hits.
    pub fn point_clearance(&self, x: &Vector<D>, radius: f64) -> std::result::Result<(), String> {
        for k in 0..D {
            if x[k] - radius < self.lower[k] || x[k] + radius > self.upper[k] {
                return Err(format!(
                    "{:?} is outside the workspace (or within {radius} m, the regions' margin (the smallest body radius), of its boundary)",
                    x.as_slice()
                ));
            }
        }
        let mut qp = QpWorkspace::new(D, 2 * D);
        for i in 0..self.obstacles.len() {
            // a facet plane farther than the radius proves clearance without the QP
            if self.obstacles[i].polytope.max_violation(x) > radius {
                continue;
            }
            let d = self.distance_to_obstacle(i, x, &mut qp);
            if d <= radius {
                return Err(format!(
                    "{:?} is inside obstacle {i} (or within {radius} m, the regions' margin (the smallest body radius), of it)",
                    x.as_slice()
                ));
            }
        }
        Ok(())
    }
}
