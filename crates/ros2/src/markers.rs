//! `/safe_mra/regions`: the route's safe sets as RViz markers: an ellipsoid as a `SPHERE`
//! scaled to its semi-axes and turned to its principal axes, a polytope as the `LINE_LIST` of
//! its edges. The set in force is drawn opaque green, the others translucent blue.

use crate::msg::{ColorRgba, Header, Marker, MarkerArray, Point, Pose, Quaternion, Vector3};
use safe_mra::geometry::{Ellipsoid, Polytope, Vector};
use safe_mra::online::RouteSet;

const SPHERE: i32 = 2;
const LINE_LIST: i32 = 5;
const DELETE_ALL: i32 = 3;

fn point<const D: usize>(v: &Vector<D>) -> Point {
    Point {
        x: v[0],
        y: if D > 1 { v[1] } else { 0.0 },
        z: if D > 2 { v[2] } else { 0.0 },
    }
}

/// The quaternion of a rotation matrix with columns `r` (Shepperd's method).
fn quaternion(r: &nalgebra::Matrix3<f64>) -> Quaternion {
    let q = nalgebra::UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix(r));
    Quaternion {
        x: q.i,
        y: q.j,
        z: q.k,
        w: q.w,
    }
}

fn ellipsoid<const D: usize>(e: &Ellipsoid<D>, m: &mut Marker) {
    let axes = e.semi_axes();
    let (_, vecs) = e.eigen();
    let mut r = nalgebra::Matrix3::<f64>::identity();
    let mut scale = [0.02; 3]; // a 2D set: a thin disc
    for c in 0..D {
        for k in 0..D {
            r[(k, c)] = vecs[(k, c)];
        }
        scale[c] = 2.0 * axes[c];
    }
    if r.determinant() < 0.0 {
        for k in 0..3 {
            r[(k, 0)] = -r[(k, 0)];
        }
    }
    m.kind = SPHERE;
    m.pose = Pose {
        position: point(e.center()),
        orientation: quaternion(&r),
    };
    m.scale = Vector3 {
        x: scale[0],
        y: scale[1],
        z: scale[2],
    };
}

/// The polytope's edges: vertex pairs sharing `D - 1` faces tight at both.
fn polytope<const D: usize>(p: &Polytope<D>, m: &mut Marker) {
    let verts = p.vertices();
    let tight: Vec<Vec<usize>> = verts
        .iter()
        .map(|v| {
            (0..p.len())
                .filter(|&f| {
                    let (a, b) = (&p.normals[f], p.offsets[f]);
                    (a.dot(v) - b).abs() <= 1e-7 * (1.0 + b.abs())
                })
                .collect()
        })
        .collect();
    for i in 0..verts.len() {
        for j in i + 1..verts.len() {
            let shared = tight[i].iter().filter(|f| tight[j].contains(f)).count();
            if shared + 1 >= D {
                m.points.push(point(&verts[i]));
                m.points.push(point(&verts[j]));
            }
        }
    }
    m.kind = LINE_LIST;
    m.scale.x = 0.01;
}

const CURRENT: ColorRgba = ColorRgba {
    r: 0.1,
    g: 0.8,
    b: 0.2,
    a: 0.6,
};
const OTHER: ColorRgba = ColorRgba {
    r: 0.2,
    g: 0.4,
    b: 0.9,
    a: 0.25,
};

/// Colours `markers` (from [`regions`]) for set `current` in force: the geometry is computed
/// once per route, the colours on every switch.
pub fn highlight(markers: &mut MarkerArray, current: usize) {
    for m in markers.markers.iter_mut().skip(1) {
        m.color = if m.id as usize == current {
            CURRENT
        } else {
            OTHER
        };
    }
}

/// The markers of `sets` in `frame`, set `current` highlighted; the first clears earlier ones.
pub fn regions<const D: usize>(sets: &[RouteSet<D>], current: usize, frame: &str) -> MarkerArray {
    let header = Header {
        frame_id: frame.to_string(),
        ..Default::default()
    };
    let mut markers = vec![Marker {
        header: header.clone(),
        ns: "safe_mra_regions".into(),
        action: DELETE_ALL,
        ..Default::default()
    }];
    for (k, s) in sets.iter().enumerate() {
        let mut m = Marker {
            header: header.clone(),
            ns: "safe_mra_regions".into(),
            id: k as i32,
            color: if k == current { CURRENT } else { OTHER },
            ..Default::default()
        };
        match s {
            RouteSet::Ellipsoid(e) => ellipsoid(e, &mut m),
            RouteSet::Polytope(p) => polytope(p, &mut m),
        }
        markers.push(m);
    }
    MarkerArray { markers }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_has_twelve_edges_and_an_ellipsoid_its_axes() {
        let lo = Vector::<3>::new(0.0, 0.0, 0.0);
        let hi = Vector::<3>::new(1.0, 2.0, 3.0);
        let sets = [
            RouteSet::Polytope(Polytope::from_box(&lo, &hi)),
            RouteSet::Ellipsoid(
                Ellipsoid::from_shape(
                    &nalgebra::Matrix3::from_diagonal(&Vector::<3>::new(0.5, 1.0, 1.5)),
                    Vector::<3>::new(0.5, 1.0, 1.5),
                )
                .unwrap(),
            ),
        ];
        let a = regions(&sets, 1, "odom");
        assert_eq!(a.markers.len(), 3);
        assert_eq!(a.markers[0].action, DELETE_ALL);
        assert_eq!(a.markers[1].points.len(), 24, "12 edges of a box");
        let e = &a.markers[2];
        let mut s = [e.scale.x, e.scale.y, e.scale.z];
        s.sort_by(f64::total_cmp);
        for (got, want) in s.iter().zip([1.0, 2.0, 3.0]) {
            assert!((got - want).abs() < 1e-9, "{s:?}");
        }
        assert!(e.color.g > e.color.b, "the set in force is green");
        let mut b = a.clone();
        highlight(&mut b, 0);
        assert_eq!(b.markers[1].color, CURRENT);
        assert_eq!(b.markers[2].color, OTHER);
        assert_eq!(b.markers[1].points, a.markers[1].points);
    }
}
