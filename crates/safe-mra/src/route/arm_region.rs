//! A region whose ellipsoid holds a whole arm configuration (the start and the goal of
//! Algorithm 1 must lie inside their first and last safe sets).
//!
//! The region is inflated from the arm's edge points as one seed, so its polytope contains the
//! arm's convex hull. When the polytope's MVIE does not contain every edge point, a containing
//! ellipsoid is built inside the polytope: with a shape `S` (the MVIE's, or a ball), in the
//! coordinates `y = S^{-1} x` the ellipsoid is a ball; its center maximizes the concave function
//! "inscribed radius of the polytope at c minus enclosing radius of the points at c" (compass
//! search), and its radius is the inscribed one. The polytope is then intersected with the
//! parallelepiped circumscribing that ellipsoid along its axes, whose MVIE is the ellipsoid
//! itself (affine image of a cube and its inscribed ball), so the pair is again an exact
//! polytope-and-MVIE region.

use crate::error::{PlanError, Result};
use crate::geometry::{Ellipsoid, Matrix, Polytope, SafeSet, Vector, linalg::lower_inverse};
use crate::kinematics::{Config, Kinematics};
use crate::regions::{Inflator, IrisSettings, Region};
use crate::scene::Scene;

/// Inflates a region around configuration `q` whose ellipsoid holds every edge point with
/// `H >= margin` (with `margin = None`, only its polytope must hold the arm, which it does by
/// construction).
pub fn arm_region<const D: usize>(
    inflator: &mut Inflator<D>,
    scene: &Scene<D>,
    robot: &impl Kinematics<D>,
    q: &Config<D>,
    iris: &IrisSettings,
    margin: Option<f64>,
    what: &'static str,
) -> Result<Region<D>> {
    let mut pts = vec![Vector::<D>::zeros(); robot.edge_points()];
    robot.positions(q, &mut pts);
    // each edge point holds its own body (its radius beyond the regions' margin)
    let radii: Vec<f64> = (0..pts.len()).map(|i| robot.point_radius(i)).collect();
    let radii = if radii.iter().all(|r| *r == 0.0) {
        &[][..]
    } else {
        &radii[..]
    };
    let radius = |i: usize| radii.get(i).copied().unwrap_or(0.0);
    let region = inflator.inflate_bodies(scene, &pts, radii, iris)?;
    let Some(margin) = margin else {
        // polytope safe sets (no margin asked of the ellipsoid): the separating planes hold the
        // seed's hull by construction, but a height cap on the region (`iris.bounds`) can cut
        // an arm that reaches above it; then the region is inflated without the cap
        let slack = 1e-9 * scene.extent();
        let inside = |r: &Region<D>| {
            pts.iter()
                .enumerate()
                .all(|(i, p)| r.polytope.slack(p, radius(i)) >= -slack)
        };
        if inside(&region) || iris.bounds.is_none() {
            return Ok(region);
        }
        let uncapped = IrisSettings {
            bounds: None,
            ..*iris
        };
        let region = inflator.inflate_bodies(scene, &pts, radii, &uncapped)?;
        if !inside(&region) {
            return Err(PlanError::ArmDoesNotFit {
                what,
                point: None,
                radius: iris.margin,
            }
            .into());
        }
        return Ok(region);
    };
    let holds = |e: &Ellipsoid<D>, i: usize, p: &Vector<D>| e.slack(p, radius(i)) >= margin;
    if pts
        .iter()
        .enumerate()
        .all(|(i, p)| holds(&region.ellipsoid, i, p))
    {
        return Ok(region);
    }
    let (l, _) = region.shape;
    let scale = (0..D)
        .map(|k| l[(k, k)].abs())
        .product::<f64>()
        .powf(1.0 / D as f64);
    let mut best: Option<(f64, Matrix<D>, Vector<D>)> = None;
    for shape in [l, Matrix::<D>::identity() * scale] {
        if let Some((score, ls, ds)) = containing_ball(&region.polytope, &pts, &shape)
            && best.as_ref().is_none_or(|b| score > b.0)
        {
            best = Some((score, ls, ds));
        }
    }
    let (_, ls, ds) = best.ok_or(PlanError::ArmDoesNotFit {
        what,
        point: None,
        radius: iris.margin,
    })?;
    let ellipsoid = Ellipsoid::from_shape(&ls, ds)?;
    if let Some(i) = (0..pts.len()).find(|&i| !holds(&ellipsoid, i, &pts[i])) {
        return Err(PlanError::ArmDoesNotFit {
            what,
            point: Some((i + 1, pts[i].as_slice().to_vec())),
            radius: iris.margin,
        }
        .into());
    }
    let mut polytope = region.polytope.clone();
    let rinv = lower_inverse(&ls);
    for k in 0..D {
        let r = rinv.row(k).transpose();
        let rd = r.dot(&ds);
        polytope.push(r, 1.0 + rd);
        polytope.push(-r, 1.0 - rd);
    }
    Ok(Region {
        polytope,
        ellipsoid,
        shape: (ls, ds),
        mvie_gap: 0.0,
        ..region
    })
}

/// Compass-search rounds at most in [`containing_ball`].
const COMPASS_ROUNDS: usize = 20_000;

/// In `y = S^{-1} x` coordinates: the best ball center, its radius, as `(score, L, d)` of the
/// ellipsoid `{L w + d}` in `x`, or `None` if the points do not fit.
fn containing_ball<const D: usize>(
    poly: &Polytope<D>,
    pts: &[Vector<D>],
    s: &Matrix<D>,
) -> Option<(f64, Matrix<D>, Vector<D>)> {
    let sinv = s.try_inverse()?;
    let ys: Vec<Vector<D>> = pts.iter().map(|p| sinv * p).collect();
    let faces: Vec<(Vector<D>, f64)> = poly
        .normals
        .iter()
        .zip(&poly.offsets)
        .map(|(a, b)| {
            let at = s.transpose() * a;
            let n = at.norm();
            (at / n, b / n)
        })
        .collect();
    let inscribed = |c: &Vector<D>| {
        faces
            .iter()
            .map(|(a, b)| b - a.dot(c))
            .fold(f64::INFINITY, f64::min)
    };
    let enclosing = |c: &Vector<D>| ys.iter().map(|y| (y - c).norm()).fold(0.0, f64::max);
    let score = |c: &Vector<D>| inscribed(c) - enclosing(c);
    let mut c = ys.iter().fold(Vector::<D>::zeros(), |a, y| a + y) / ys.len() as f64;
    let mut f = score(&c);
    let mut h = ys
        .iter()
        .map(|y| (y - c).norm())
        .fold(0.0, f64::max)
        .max(1e-3);
    // a compass search creeps along a diagonal ridge of this nonsmooth score one axis step
    // at a time, d / h steps to move d (a field of the seed-1000 suite spent 4.9 s here); any
    // centre with a positive score gives a valid ball, so the search is cut off
    let mut rounds = 0;
    while h > 1e-10 && rounds < COMPASS_ROUNDS {
        rounds += 1;
        let mut improved = false;
        for k in 0..D {
            for sgn in [1.0, -1.0] {
                let mut cn = c;
                cn[k] += sgn * h;
                let fnew = score(&cn);
                if fnew > f {
                    c = cn;
                    f = fnew;
                    improved = true;
                }
            }
        }
        if !improved {
            h *= 0.5;
        }
    }
    if f <= 0.0 {
        return None;
    }
    let sigma = inscribed(&c);
    Some((f / sigma, s * sigma, s * c))
}
