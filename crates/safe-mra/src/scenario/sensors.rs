//! `[[obstacles]]` from sensor data: a point cloud (`cloud`, `voxel`, `transform`) or a ROS
//! map (`map`, `height`), turned into merged boxes ([`crate::scene::voxel`]) that cover every
//! occupied voxel or cell, clipped to the workspace.

use super::ObstacleSpec;
use crate::error::{Error, Result};
use crate::geometry::Vector;
use crate::scene::{cloud, map, voxel};
use nalgebra::{Rotation3, Vector3};
use std::path::{Path, PathBuf};

/// An obstacle shape for the scene.
pub(crate) enum Shape<const D: usize> {
    Box(Vector<D>, Vector<D>),
    Hull(Vec<Vector<D>>),
}

fn resolve(dir: Option<&Path>, file: &str) -> PathBuf {
    match dir {
        Some(d) => d.join(file),
        None => PathBuf::from(file),
    }
}

fn boxes_of<const D: usize>(boxes: Vec<(Vector<D>, Vector<D>)>) -> Vec<Shape<D>> {
    boxes.into_iter().map(|(a, c)| Shape::Box(a, c)).collect()
}

/// The obstacles of a `cloud` or `map` entry.
pub(crate) fn obstacles<const D: usize>(
    o: &ObstacleSpec,
    field: &str,
    dir: Option<&Path>,
    lo: &Vector<D>,
    hi: &Vector<D>,
) -> Result<Vec<Shape<D>>> {
    if o.cloud.is_some() && o.map.is_some() {
        return Err(Error::invalid(
            field,
            "give either `cloud` or `map`, not both",
        ));
    }
    if let Some(file) = &o.cloud {
        if o.height.is_some() {
            return Err(Error::invalid(
                format!("{field}.height"),
                "belongs to a `map`",
            ));
        }
        let v = o.voxel.ok_or_else(|| {
            Error::invalid(
                format!("{field}.voxel"),
                "a cloud needs `voxel`: each point is an occupied cube of this side (m)",
            )
        })?;
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::invalid(
                format!("{field}.voxel"),
                "must be a positive number of metres",
            ));
        }
        let path = resolve(dir, file);
        let mut pts =
            cloud::read(&path).map_err(|e| Error::invalid(format!("{field}.cloud"), e))?;
        if let Some(t) = &o.transform {
            if !t.translation.iter().chain(&t.rpy).all(|v| v.is_finite()) {
                return Err(Error::invalid(
                    format!("{field}.transform"),
                    "must be finite",
                ));
            }
            let r = Rotation3::from_euler_angles(t.rpy[0], t.rpy[1], t.rpy[2]);
            let d = Vector3::from(t.translation);
            for p in pts.iter_mut() {
                let q = r * Vector3::from(*p) + d;
                *p = [q.x, q.y, q.z];
            }
        }
        let boxes = voxel::cloud_boxes(&pts, v, lo, hi)
            .map_err(|e| Error::invalid(format!("{field}.voxel"), e))?;
        return Ok(boxes_of(boxes));
    }
    let file = o.map.as_ref().expect("a cloud or a map");
    if o.voxel.is_some() || o.transform.is_some() {
        return Err(Error::invalid(
            field,
            "`voxel` and `transform` belong to a `cloud`",
        ));
    }
    let z = match (D, o.height) {
        (3, Some(h)) => {
            if !(h.is_finite() && h > lo[2]) {
                return Err(Error::invalid(
                    format!("{field}.height"),
                    format!("must be above the workspace's floor (z = {})", lo[2]),
                ));
            }
            Some((lo[2], h.min(hi[2])))
        }
        (3, None) => {
            return Err(Error::invalid(
                format!("{field}.height"),
                "a map in a 3D scene needs `height` (the walls' top, m)",
            ));
        }
        (_, Some(_)) => {
            return Err(Error::invalid(
                format!("{field}.height"),
                "only for 3D scenes",
            ));
        }
        _ => None,
    };
    let path = resolve(dir, file);
    let m = map::read(&path).map_err(|e| Error::invalid(format!("{field}.map"), e))?;
    let mut cells: Vec<[u32; 3]> = m.occupied.iter().map(|c| [c[0], c[1], 0]).collect();
    let boxes = voxel::merge(&mut cells);
    let yaw = m.origin[2];
    if yaw == 0.0 {
        return Ok(boxes_of(voxel::cell_boxes(
            &boxes,
            [m.origin[0], m.origin[1], 0.0],
            m.resolution,
            z,
            lo,
            hi,
        )));
    }
    // a rotated map: each merged rectangle is a rotated polytope (not clipped: it must lie in
    // the workspace)
    let (s, c) = yaw.sin_cos();
    let r = m.resolution;
    Ok(boxes
        .iter()
        .map(|b| {
            let corners = [
                (b.lo[0] as f64 * r, b.lo[1] as f64 * r),
                ((b.hi[0] + 1) as f64 * r, b.lo[1] as f64 * r),
                ((b.hi[0] + 1) as f64 * r, (b.hi[1] + 1) as f64 * r),
                (b.lo[0] as f64 * r, (b.hi[1] + 1) as f64 * r),
            ];
            let mut v = Vec::new();
            for (x, y) in corners {
                let (wx, wy) = (m.origin[0] + c * x - s * y, m.origin[1] + s * x + c * y);
                match z {
                    Some((z0, z1)) => {
                        for zz in [z0, z1] {
                            v.push(Vector::<D>::from_fn(|k, _| [wx, wy, zz][k]));
                        }
                    }
                    None => v.push(Vector::<D>::from_fn(|k, _| [wx, wy, 0.0][k])),
                }
            }
            Shape::Hull(v)
        })
        .collect())
}

/// The boxes covering a live point cloud (world frame; cubes of side `voxel` around the
/// points, merged, clipped to the workspace `[lo, hi]`), as a sensor reports it while the
/// robot runs (the ROS 2 node's `/points`).
pub fn live_cloud_boxes<const D: usize>(
    points: &[[f64; 3]],
    voxel: f64,
    lo: &Vector<D>,
    hi: &Vector<D>,
) -> Result<Vec<(Vector<D>, Vector<D>)>> {
    voxel::cloud_boxes(points, voxel, lo, hi).map_err(|e| Error::invalid("cloud.voxel", e))
}

impl<const D: usize> super::Problem<D> {
    /// This problem with `boxes` (a live cloud's, [`live_cloud_boxes`]) as obstacles too, for
    /// the controller, the planner and the verifier alike, started from `start` (where the
    /// robot is): what a route is regrown for when a sensor sees something new. Saved regions
    /// and explicit seeds are dropped (neither was checked against the new obstacles); the
    /// route is seeded afresh.
    pub fn with_boxes(
        &self,
        boxes: &[(Vector<D>, Vector<D>)],
        start: crate::kinematics::Config<D>,
    ) -> Result<Self> {
        if self.verify_obstacles.len() + boxes.len() > super::MAX_OBSTACLES {
            return Err(Error::invalid(
                "cloud",
                format!(
                    "{} boxes with the scene's {} obstacles: at most {} in all",
                    boxes.len(),
                    self.verify_obstacles.len(),
                    super::MAX_OBSTACLES
                ),
            ));
        }
        let mut p = self.clone();
        for (k, (a, b)) in boxes.iter().enumerate() {
            p.scene.add_box(*a, *b, &format!("cloud.boxes[{k}]"))?;
            let v = crate::verify::VerifyObstacle::from_box(*a, *b);
            if let Some((_, obstacles)) = p.geometry.as_mut() {
                obstacles.push(crate::verify::geometry::GeometryObstacle::new(
                    v.vertices()
                        .iter()
                        .map(|x| Vector3::from_fn(|k, _| if k < D { x[k] } else { 0.0 }))
                        .collect(),
                ));
            }
            p.verify_obstacles.push(v);
        }
        p.start = start;
        p.regions = None;
        p.seeds = None;
        Ok(p)
    }
}
