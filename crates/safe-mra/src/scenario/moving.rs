//! `[[obstacles]]` that move (issue 24): `sphere = { center, radius }` or
//! `capsule = { a, b, radius }` (a person, another arm), with
//! `motion = { velocity = [vx, vy(, vz)] }` or `motion = { path = [[t, x, y(, z)], ...] }`
//! (the shape translated by the path's offset from its first point, held before the first time
//! and after the last). Without `motion` the shape stands still. These shapes are kept away by
//! the controller's time-varying rows ([`crate::control::moving`]), not by the regions: the
//! regions exclude the static obstacles only.

use super::ObstacleSpec;
use crate::control::{Motion, MovingObstacle};
use crate::error::{Error, Result, check_finite};
use crate::geometry::Vector;
use serde::{Deserialize, Serialize};

/// `sphere = { center, radius }`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SphereSpec {
    /// Centre at time 0.
    pub center: Vec<f64>,
    /// Radius (m).
    pub radius: f64,
}

/// `capsule = { a, b, radius }`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CapsuleSpec {
    /// One end of the axis at time 0.
    pub a: Vec<f64>,
    /// The other end.
    pub b: Vec<f64>,
    /// Radius (m).
    pub radius: f64,
}

/// `motion = { velocity = [...] }` or `motion = { path = [[t, x, y(, z)], ...] }`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionSpec {
    /// A constant velocity (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<Vec<f64>>,
    /// Times and positions of a reference point: the shape moves by their offset from the
    /// first.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<Vec<Vec<f64>>>,
}

fn vector<const D: usize>(v: &[f64], field: &str) -> Result<Vector<D>> {
    crate::error::check_len(field, v.len(), D)?;
    check_finite(field, v)?;
    Ok(Vector::<D>::from_column_slice(v))
}

fn radius(r: f64, field: &str) -> Result<f64> {
    if !(r > 0.0 && r.is_finite()) {
        return Err(Error::invalid(field, format!("must be > 0 m, got {r}")));
    }
    Ok(r)
}

fn motion<const D: usize>(m: &MotionSpec, field: &str) -> Result<Motion<D>> {
    match (&m.velocity, &m.path) {
        (Some(v), None) => Ok(Motion::Velocity(vector::<D>(
            v,
            &format!("{field}.velocity"),
        )?)),
        (None, Some(p)) => {
            let mut pts = Vec::with_capacity(p.len());
            for (k, row) in p.iter().enumerate() {
                let f = format!("{field}.path[{k}]");
                crate::error::check_len(&f, row.len(), D + 1)?;
                check_finite(&f, row)?;
                pts.push((row[0], Vector::<D>::from_column_slice(&row[1..])));
            }
            let first = pts.first().map(|p| p.1).unwrap_or_else(Vector::<D>::zeros);
            for p in pts.iter_mut() {
                p.1 -= first;
            }
            Motion::path(pts).map_err(|e| e.within(field))
        }
        _ => Err(Error::invalid(
            field,
            "give either `velocity = [...]` or `path = [[t, x, y, ...], ...]`",
        )),
    }
}

/// Whether the entry is a sphere or capsule (a shape [`moving_obstacles`] takes).
pub(crate) fn is_moving_shape(o: &ObstacleSpec) -> bool {
    o.sphere.is_some() || o.capsule.is_some()
}

/// The spheres and capsules of `obstacles`, with their motions. Any other key beside them,
/// or a `motion` on another kind of obstacle, is an error naming the entry.
pub fn moving_obstacles<const D: usize>(
    obstacles: &[ObstacleSpec],
) -> Result<Vec<MovingObstacle<D>>> {
    let mut out = Vec::new();
    for (i, o) in obstacles.iter().enumerate() {
        let field = format!("obstacles[{i}]");
        if !is_moving_shape(o) {
            if o.motion.is_some() {
                return Err(Error::invalid(
                    format!("{field}.motion"),
                    "only a `sphere` or a `capsule` moves",
                ));
            }
            continue;
        }
        let others = o.min.is_some()
            || o.max.is_some()
            || o.vertices.is_some()
            || o.cloud.is_some()
            || o.map.is_some()
            || o.moveit.is_some()
            || o.voxel.is_some()
            || o.transform.is_some()
            || o.height.is_some();
        if others || (o.sphere.is_some() && o.capsule.is_some()) {
            return Err(Error::invalid(
                field,
                "a `sphere` or a `capsule` takes only `motion` beside it",
            ));
        }
        let (a, b, r) = match (&o.sphere, &o.capsule) {
            (Some(s), None) => {
                let c = vector::<D>(&s.center, &format!("{field}.sphere.center"))?;
                (c, c, radius(s.radius, &format!("{field}.sphere.radius"))?)
            }
            (None, Some(c)) => (
                vector::<D>(&c.a, &format!("{field}.capsule.a"))?,
                vector::<D>(&c.b, &format!("{field}.capsule.b"))?,
                radius(c.radius, &format!("{field}.capsule.radius"))?,
            ),
            _ => unreachable!("one of the two, checked above"),
        };
        let motion = match &o.motion {
            Some(m) => motion::<D>(m, &format!("{field}.motion"))?,
            None => Motion::Velocity(Vector::<D>::zeros()),
        };
        out.push(MovingObstacle {
            a,
            b,
            radius: r,
            motion,
        });
    }
    Ok(out)
}
