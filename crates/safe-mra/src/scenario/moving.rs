//! `[[obstacles]]` that move (issue 24): `sphere = { center, radius }`,
//! `capsule = { a, b, radius }` (a person, another arm), or a box `min`/`max` that has a
//! `motion` (a box sliding across a table), with
//! `motion = { velocity = [vx, vy(, vz)] }` or `motion = { path = [[t, x, y(, z)], ...] }`
//! (the shape translated by the path's offset from its first point, held before the first time
//! and after the last; in 3D a velocity or path point without `z` keeps the height). Without `motion` the shape stands still. These shapes are kept away by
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

/// A motion's vector: `D` entries, or in 3D also two (`[x, y]`, the height unchanged: a
/// person walking, a box sliding on a table).
fn motion_vector<const D: usize>(v: &[f64], field: &str) -> Result<Vector<D>> {
    if D == 3 && v.len() == 2 {
        check_finite(field, v)?;
        return Ok(Vector::<D>::from_fn(|k, _| {
            v.get(k).copied().unwrap_or(0.0)
        }));
    }
    vector::<D>(v, field)
}

fn motion<const D: usize>(m: &MotionSpec, field: &str) -> Result<Motion<D>> {
    match (&m.velocity, &m.path) {
        (Some(v), None) => Ok(Motion::Velocity(motion_vector::<D>(
            v,
            &format!("{field}.velocity"),
        )?)),
        (None, Some(p)) => {
            let mut pts = Vec::with_capacity(p.len());
            for (k, row) in p.iter().enumerate() {
                let f = format!("{field}.path[{k}]");
                let Some((t, x)) = row.split_first() else {
                    return Err(Error::invalid(f, "needs a time and a position"));
                };
                if k > 0 && row.len() != p[0].len() {
                    return Err(Error::invalid(
                        f,
                        format!("has {} entries, the first point {}", row.len(), p[0].len()),
                    ));
                }
                check_finite(&f, &[*t])?;
                pts.push((*t, motion_vector::<D>(x, &f)?));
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

/// Whether the entry is a box (`min`, `max`) with a `motion`.
fn is_moving_box(o: &ObstacleSpec) -> bool {
    o.motion.is_some() && (o.min.is_some() || o.max.is_some())
}

/// The spheres and capsules of `obstacles` and the boxes with a `motion`, with their motions.
/// Any other key beside them, or a `motion` on another kind of obstacle, is an error naming the
/// entry.
pub fn moving_obstacles<const D: usize>(
    obstacles: &[ObstacleSpec],
) -> Result<Vec<MovingObstacle<D>>> {
    let mut out = Vec::new();
    for (i, o) in obstacles.iter().enumerate() {
        let field = format!("obstacles[{i}]");
        if is_moving_box(o) && !is_moving_shape(o) {
            out.push(moving_box::<D>(o, &field)?);
            continue;
        }
        if !is_moving_shape(o) {
            if o.motion.is_some() {
                return Err(Error::invalid(
                    format!("{field}.motion"),
                    "only a `sphere`, a `capsule` or a box (`min`, `max`) moves",
                ));
            }
            continue;
        }
        if o.min.is_some()
            || o.max.is_some()
            || has_static_keys(o)
            || (o.sphere.is_some() && o.capsule.is_some())
        {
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
        out.push(MovingObstacle::capsule(a, b, r, motion));
    }
    Ok(out)
}

/// Whether the entry has a key of the static obstacles other than `min` and `max` (none of
/// them may stand beside a moving shape).
fn has_static_keys(o: &ObstacleSpec) -> bool {
    o.vertices.is_some()
        || o.cloud.is_some()
        || o.map.is_some()
        || o.moveit.is_some()
        || o.voxel.is_some()
        || o.transform.is_some()
        || o.height.is_some()
}

/// A box `min`/`max` with a `motion`: nothing else beside them, `min < max` on every axis.
fn moving_box<const D: usize>(o: &ObstacleSpec, field: &str) -> Result<MovingObstacle<D>> {
    if has_static_keys(o) {
        return Err(Error::invalid(
            field,
            "a moving box takes only `min`, `max` and `motion`",
        ));
    }
    let (Some(mn), Some(mx), Some(m)) = (&o.min, &o.max, &o.motion) else {
        return Err(Error::invalid(field, "a box needs both `min` and `max`"));
    };
    let lo = vector::<D>(mn, &format!("{field}.min"))?;
    let hi = vector::<D>(mx, &format!("{field}.max"))?;
    if let Some(k) = (0..D).find(|&k| !(lo[k] < hi[k])) {
        return Err(Error::invalid(
            format!("{field}.max"),
            format!(
                "must exceed `min` on every axis (axis {k}: {} <= {})",
                hi[k], lo[k]
            ),
        ));
    }
    Ok(MovingObstacle::aabb(
        lo,
        hi,
        motion::<D>(m, &format!("{field}.motion"))?,
    ))
}

#[cfg(test)]
mod tests {
    use crate::control::MovingShape;
    use crate::scenario::{Scenario, parse};

    /// A 3D scene with the room's walls and `extra` as its last obstacle.
    fn scene(extra: &str) -> crate::error::Result<Scenario> {
        parse(&format!(
            r#"
[workspace]
min = [0.0, 0.0, 0.0]
max = [4.0, 4.0, 2.0]
[[obstacles]]
{extra}
[robot]
model = "mra"
links = [0.3, 0.3]
[start]
base = [1.0, 1.0, 0.2]
angles = [0.0, 0.0]
[goal]
base = [3.0, 3.0, 0.2]
angles = [0.0, 0.0]
"#
        ))
    }

    #[test]
    fn a_box_with_a_motion_moves_and_its_planar_path_keeps_the_height() {
        let s = scene(
            "min = [2.0, 0.5, 0.0]\nmax = [2.3, 0.8, 0.3]\nmotion = { path = [[0.0, 2.0, 0.5], [2.0, 2.0, 2.5]] }",
        )
        .unwrap();
        let Scenario::D3(p) = s else { panic!("3D") };
        assert_eq!(p.moving.len(), 1);
        assert!(matches!(p.moving[0].shape, MovingShape::Box { .. }));
        let (lo, hi) = p.moving[0].core_at(1.0);
        assert_eq!((lo.y, lo.z, hi.z), (1.5, 0.0, 0.3));
    }

    #[test]
    fn bad_moving_obstacles_are_errors_naming_the_field() {
        for (extra, field, what) in [
            (
                "vertices = [[2.0, 0.5, 0.0], [2.3, 0.5, 0.0], [2.0, 0.8, 0.0], [2.0, 0.5, 0.3]]\nmotion = { velocity = [0.1, 0.0] }",
                "obstacles[0].motion",
                "only a `sphere`",
            ),
            (
                "min = [2.0, 0.5, 0.0]\nmax = [2.0, 0.8, 0.3]\nmotion = { velocity = [0.1, 0.0] }",
                "obstacles[0].max",
                "must exceed",
            ),
            (
                "sphere = { center = [2.0, 2.0, 1.0], radius = 0.0 }",
                "obstacles[0].sphere.radius",
                "> 0",
            ),
            (
                "capsule = { a = [2.0, 2.0, 0.0], b = [2.0, 2.0, 1.0], radius = 0.2 }\nmotion = { path = [[0.0, 2.0, 2.0], [1.0, 2.0, 3.0, 0.0]] }",
                "obstacles[0].motion.path[1]",
                "entries",
            ),
            (
                "sphere = { center = [2.0, 2.0, 1.0], radius = 0.2 }\nmotion = { path = [[1.0, 2.0, 2.0], [1.0, 2.0, 3.0]] }",
                "obstacles[0].motion",
                "does not follow",
            ),
        ] {
            let Err(e) = scene(extra) else {
                panic!("{extra}: accepted")
            };
            let e = e.to_string();
            assert!(e.contains(field) && e.contains(what), "{extra}: {e}");
        }
    }
}
