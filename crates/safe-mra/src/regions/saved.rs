//! Saved regions (`regions.json`, as `safe-mra regions` writes it) read back for reuse
//! (`safe-mra run --regions`): every region is checked against the scene before it is trusted,
//! since the CBF's guarantee rests on `ellipsoid ⊂ polytope ⊂ free space`.
//!
//! Checks, each a clear error naming `regions[k]` and the problem:
//! - shapes: `D`-vectors, as many offsets as normals, finite numbers, a symmetric positive
//!   definite ellipsoid matrix;
//! - the ellipsoid lies in its polytope (`a.c + |L^T a| <= b` per face, `L L^T = B^-1`) and in
//!   the workspace shrunk by the margin;
//! - with `margin = 0`, the polytope shrunk by 1e-7 m meets no obstacle (IRIS planes pass
//!   through obstacle vertices, so touching is expected); with a margin,
//! - the polytope keeps `margin` (the link radius) from every obstacle: the exact distance
//!   between the two convex sets, a QP in `(z, y)` with `z = x - y`, `x` in the polytope and `y`
//!   in the obstacle (`min |z|^2`; `y` carries a weight of 1e-10 so the problem is strictly
//!   convex, which can over-state the distance by at most `1e-10 |y - y_0|^2 / (2 d)`: below a
//!   micrometre in a 100 m scene). An intersecting pair is infeasible, hence an error too.

use super::Region;
use crate::error::{Error, Result};
use crate::geometry::{Ellipsoid, Matrix, Polytope, Vector};
use crate::scene::Scene;
use mra_qp::{Problem, QpWorkspace, Status};
use serde_json::Value;

/// At most this many regions in one file.
pub const MAX_SAVED_REGIONS: usize = 10_000;
/// At most this many faces per region.
pub const MAX_FACES: usize = 10_000;

/// Slack of the containment and clearance checks (m).
const TOL: f64 = 1e-7;

fn numbers<const D: usize>(v: &Value, field: &str) -> Result<Vector<D>> {
    let a = v
        .as_array()
        .filter(|a| a.len() == D)
        .ok_or_else(|| Error::invalid(field, format!("must be a list of {D} numbers")))?;
    let mut out = Vector::<D>::zeros();
    for (k, x) in a.iter().enumerate() {
        out[k] = x
            .as_f64()
            .filter(|x| x.is_finite())
            .ok_or_else(|| Error::invalid(format!("{field}[{k}]"), "must be a finite number"))?;
    }
    Ok(out)
}

/// The keys a region of `regions.json` has ([`report::region_json`](crate::report::region_json)).
const REGION_KEYS: [&str; 6] = [
    "seed",
    "halfspaces",
    "ellipsoid",
    "time_ms",
    "iterations",
    "mvie_gap",
];

/// Refuses a key of `v` not in `known` (a misspelt `halfspace` must not be read as "none").
fn known_keys(v: &Value, known: &[&str], field: &str) -> Result<()> {
    if v.is_null() {
        // missing: the field's own check says so
        return Ok(());
    }
    let obj = v
        .as_object()
        .ok_or_else(|| Error::invalid(field, "must be an object"))?;
    match obj.keys().find(|k| !known.contains(&k.as_str())) {
        Some(k) => Err(Error::invalid(
            format!("{field}.{k}"),
            format!("unknown key (expected one of {})", known.join(", ")),
        )),
        None => Ok(()),
    }
}

fn region_of<const D: usize>(v: &Value, field: &str) -> Result<Region<D>> {
    known_keys(v, &REGION_KEYS, field)?;
    known_keys(
        &v["halfspaces"],
        &["a", "b"],
        &format!("{field}.halfspaces"),
    )?;
    known_keys(
        &v["ellipsoid"],
        &["center", "matrix"],
        &format!("{field}.ellipsoid"),
    )?;
    let h = &v["halfspaces"];
    let normals = h["a"]
        .as_array()
        .ok_or_else(|| Error::invalid(format!("{field}.halfspaces.a"), "must be a list"))?;
    let offsets = h["b"]
        .as_array()
        .ok_or_else(|| Error::invalid(format!("{field}.halfspaces.b"), "must be a list"))?;
    if normals.len() != offsets.len() {
        return Err(Error::invalid(
            format!("{field}.halfspaces"),
            format!("{} normals but {} offsets", normals.len(), offsets.len()),
        ));
    }
    if normals.is_empty() || normals.len() > MAX_FACES {
        return Err(Error::invalid(
            format!("{field}.halfspaces"),
            format!("{} faces; 1 to {MAX_FACES}", normals.len()),
        ));
    }
    let mut poly = Polytope::new();
    for (i, (a, b)) in normals.iter().zip(offsets).enumerate() {
        let a = numbers::<D>(a, &format!("{field}.halfspaces.a[{i}]"))?;
        let b = b.as_f64().filter(|b| b.is_finite()).ok_or_else(|| {
            Error::invalid(
                format!("{field}.halfspaces.b[{i}]"),
                "must be a finite number",
            )
        })?;
        let n = a.norm();
        if n == 0.0 {
            return Err(Error::invalid(
                format!("{field}.halfspaces.a[{i}]"),
                "is the zero vector",
            ));
        }
        poly.push(a / n, b / n);
    }
    let e = &v["ellipsoid"];
    let center = numbers::<D>(&e["center"], &format!("{field}.ellipsoid.center"))?;
    let rows = e["matrix"]
        .as_array()
        .filter(|r| r.len() == D)
        .ok_or_else(|| {
            Error::invalid(
                format!("{field}.ellipsoid.matrix"),
                format!("must be {D} rows"),
            )
        })?;
    let mut m = Matrix::<D>::zeros();
    for (i, r) in rows.iter().enumerate() {
        let r = numbers::<D>(r, &format!("{field}.ellipsoid.matrix[{i}]"))?;
        for j in 0..D {
            m[(i, j)] = r[j];
        }
    }
    let asym = (m - m.transpose()).abs().max();
    if asym > 1e-9 * m.abs().max() {
        return Err(Error::invalid(
            format!("{field}.ellipsoid.matrix"),
            "is not symmetric",
        ));
    }
    let m = (m + m.transpose()) * 0.5;
    let inv = m.try_inverse().and_then(|i| i.cholesky()).ok_or_else(|| {
        Error::invalid(
            format!("{field}.ellipsoid.matrix"),
            "is not positive definite",
        )
    })?;
    let l = inv.l();
    let ellipsoid =
        Ellipsoid::from_shape(&l, center).map_err(|e| e.within(&format!("{field}.ellipsoid")))?;
    let seed = match v["seed"].as_array() {
        Some(s) if !s.is_empty() => s
            .iter()
            .enumerate()
            .map(|(i, p)| numbers::<D>(p, &format!("{field}.seed[{i}]")))
            .collect::<Result<Vec<_>>>()?,
        _ => vec![center],
    };
    Ok(Region {
        seed,
        polytope: poly,
        ellipsoid,
        shape: (l, center),
        mvie_gap: v["mvie_gap"].as_f64().unwrap_or(0.0),
        iterations: v["iterations"].as_u64().unwrap_or(0) as usize,
        time_ms: 0.0,
    })
}

/// What a QP check of two convex sets found. A solver that gives up (iteration limit,
/// rounding) is [`Probe::Inconclusive`], which every caller refuses: fail closed.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Probe {
    /// The sets are apart by this distance (0 for [`overlaps`]' "no common point").
    Apart(f64),
    /// They have a common point.
    Meet,
    /// The solver could not tell.
    Inconclusive,
}

/// The exact distance between polytope `p` and obstacle `o` ([`Probe::Meet`]: they
/// intersect).
fn distance<const D: usize>(
    p: &Polytope<D>,
    o: &Polytope<D>,
    y0: &Vector<D>,
    qp: &mut QpWorkspace,
) -> Probe {
    // variables (z, y): a (z + y) <= b for p's faces, c y <= d for o's; min |z|^2 + eps |y - y0|^2
    let n = 2 * D;
    let mut a = Vec::with_capacity((p.offsets.len() + o.offsets.len()) * n);
    let mut b = Vec::with_capacity(p.offsets.len() + o.offsets.len());
    for (f, off) in p.normals.iter().zip(&p.offsets) {
        a.extend(f.iter().map(|v| -v));
        a.extend(f.iter().map(|v| -v));
        b.push(-off);
    }
    for (f, off) in o.normals.iter().zip(&o.offsets) {
        a.extend(std::iter::repeat_n(0.0, D));
        a.extend(f.iter().map(|v| -v));
        b.push(-off);
    }
    let mut target = vec![0.0; n];
    target[D..].copy_from_slice(y0.as_slice());
    let mut w = vec![1.0; n];
    w[D..].fill(1e-10);
    let mut x = vec![0.0; n];
    qp.reset_warm_start();
    match qp.solve(&Problem::new(&target, &a, &b).with_weights(&w), &mut x) {
        Ok(Status::Optimal) => {
            let d = x[..D].iter().map(|v| v * v).sum::<f64>().sqrt();
            if d.is_finite() {
                Probe::Apart(d)
            } else {
                Probe::Inconclusive
            }
        }
        Ok(Status::Infeasible { .. }) => Probe::Meet,
        _ => Probe::Inconclusive,
    }
}

/// Whether `p` shrunk by [`TOL`] and `o` have a common point: a QP feasibility test
/// (`min |x - y0|^2` over both sets; the solver detects infeasibility exactly). Infeasible is
/// [`Probe::Apart`], a solution [`Probe::Meet`].
fn overlaps<const D: usize>(
    p: &Polytope<D>,
    o: &Polytope<D>,
    y0: &Vector<D>,
    qp: &mut QpWorkspace,
) -> Probe {
    let mut a = Vec::with_capacity((p.offsets.len() + o.offsets.len()) * D);
    let mut b = Vec::with_capacity(p.offsets.len() + o.offsets.len());
    for (f, off) in p.normals.iter().zip(&p.offsets) {
        a.extend(f.iter().map(|v| -v));
        b.push(-(off - TOL));
    }
    for (f, off) in o.normals.iter().zip(&o.offsets) {
        a.extend(f.iter().map(|v| -v));
        b.push(-off);
    }
    let mut x = [0.0; 3];
    qp.reset_warm_start();
    match qp.solve(&Problem::new(y0.as_slice(), &a, &b), &mut x[..D]) {
        Ok(Status::Optimal) => Probe::Meet,
        Ok(Status::Infeasible { .. }) => Probe::Apart(0.0),
        _ => Probe::Inconclusive,
    }
}

/// The error for a check the solver could not decide.
fn inconclusive(field: &str, what: &str) -> Error {
    Error::invalid(
        field,
        format!(
            "the solver could not decide whether {what} (iteration limit or rounding); refused, since an undecided check is not a pass"
        ),
    )
}

/// Checks `r` against `scene` with clearance `margin`; `field` names it in errors.
pub fn check_region<const D: usize>(
    r: &Region<D>,
    scene: &Scene<D>,
    margin: f64,
    field: &str,
    qp: &mut QpWorkspace,
) -> Result<()> {
    let (l, c) = &r.shape;
    for (i, (a, b)) in r
        .polytope
        .normals
        .iter()
        .zip(&r.polytope.offsets)
        .enumerate()
    {
        let reach = a.dot(c) + (l.transpose() * a).norm();
        if reach > b + TOL {
            return Err(Error::invalid(
                field,
                format!(
                    "its ellipsoid crosses face {i} of its polytope by {:.3e} m",
                    reach - b
                ),
            ));
        }
    }
    for k in 0..D {
        let half = l.row(k).norm();
        if c[k] - half < scene.lower[k] + margin - TOL
            || c[k] + half > scene.upper[k] - margin + TOL
        {
            return Err(Error::invalid(
                field,
                format!(
                    "its ellipsoid leaves the workspace (shrunk by the link radius {margin}) along axis {k}"
                ),
            ));
        }
    }
    // the polytope itself stays in the workspace shrunk by the margin (a region that lost a
    // workspace face is unbounded: a polytope safe set would let the arm out)
    for k in 0..D {
        for upper in [false, true] {
            let mut beyond = Polytope::new();
            let mut e = Vector::<D>::zeros();
            // {x : x_k >= upper_k - margin + 2 TOL} or {x : x_k <= lower_k + margin - 2 TOL}
            let (n, b) = if upper {
                e[k] = -1.0;
                (e, -(scene.upper[k] - margin + 2.0 * TOL))
            } else {
                e[k] = 1.0;
                (e, scene.lower[k] + margin - 2.0 * TOL)
            };
            beyond.push(n, b);
            let side = if upper { "upper" } else { "lower" };
            match overlaps(&r.polytope, &beyond, c, qp) {
                Probe::Apart(_) => {}
                Probe::Meet => {
                    return Err(Error::invalid(
                        field,
                        format!(
                            "its polytope reaches past the workspace's {side} face along axis {k} (shrunk by the link radius {margin}): a workspace face is missing"
                        ),
                    ));
                }
                Probe::Inconclusive => {
                    return Err(inconclusive(
                        field,
                        &format!(
                            "its polytope stays inside the workspace's {side} face along axis {k}"
                        ),
                    ));
                }
            }
        }
    }
    for (j, o) in scene.obstacles.iter().enumerate() {
        let y0 =
            o.vertices.iter().fold(Vector::<D>::zeros(), |s, v| s + v) / o.vertices.len() as f64;
        if margin <= TOL {
            // no clearance asked: IRIS planes pass through obstacle vertices, so the sets may
            // share boundary points; what is refused is an overlap deeper than TOL
            match overlaps(&r.polytope, &o.polytope, &y0, qp) {
                Probe::Apart(_) => {}
                Probe::Meet => {
                    return Err(Error::invalid(
                        field,
                        format!("its polytope overlaps obstacle {j}"),
                    ));
                }
                Probe::Inconclusive => {
                    return Err(inconclusive(
                        field,
                        &format!("its polytope overlaps obstacle {j}"),
                    ));
                }
            }
            continue;
        }
        match distance(&r.polytope, &o.polytope, &y0, qp) {
            Probe::Inconclusive => {
                return Err(inconclusive(
                    field,
                    &format!("its polytope keeps the link radius from obstacle {j}"),
                ));
            }
            Probe::Apart(d) if d <= TOL => {
                return Err(Error::invalid(
                    field,
                    format!("its polytope touches obstacle {j}"),
                ));
            }
            Probe::Meet => {
                return Err(Error::invalid(
                    field,
                    format!("its polytope touches obstacle {j}"),
                ));
            }
            Probe::Apart(d) if d < margin - TOL => {
                return Err(Error::invalid(
                    field,
                    format!(
                        "its polytope is {d:.4} m from obstacle {j}, closer than the link radius {margin}"
                    ),
                ));
            }
            _ => {}
        }
    }
    Ok(())
}

/// Reads the `regions` of a `regions.json` text (`safe-mra regions` output, with or without
/// `--seeds`) and checks each against `scene` with clearance `margin`.
pub fn read_regions<const D: usize>(
    text: &str,
    scene: &Scene<D>,
    margin: f64,
) -> Result<Vec<Region<D>>> {
    let v: Value = serde_json::from_str(text)
        .map_err(|e| Error::invalid("", format!("malformed JSON: {e}")))?;
    if let Some(d) = v["dim"].as_u64()
        && d as usize != D
    {
        return Err(Error::invalid(
            "dim",
            format!("the regions are {d}D, the scene is {D}D"),
        ));
    }
    let list = v["regions"]
        .as_array()
        .ok_or_else(|| Error::invalid("regions", "must be a list"))?;
    if list.is_empty() || list.len() > MAX_SAVED_REGIONS {
        return Err(Error::invalid(
            "regions",
            format!("{} regions; 1 to {MAX_SAVED_REGIONS}", list.len()),
        ));
    }
    let mut qp = QpWorkspace::new(2 * D, 64);
    let mut out = Vec::with_capacity(list.len());
    for (k, r) in list.iter().enumerate() {
        let field = format!("regions[{k}]");
        let region = region_of::<D>(r, &field)?;
        check_region(&region, scene, margin, &field, &mut qp)?;
        out.push(region);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regions::{Inflator, IrisSettings};
    use crate::report::region_json;
    use serde_json::json;

    fn scene() -> Scene<2> {
        let mut s = Scene::new(Vector::<2>::zeros(), Vector::<2>::repeat(10.0)).unwrap();
        s.add_box(Vector::<2>::new(4.0, 0.0), Vector::<2>::new(5.0, 6.0), "o")
            .unwrap();
        s
    }

    fn saved(r: &[Region<2>]) -> String {
        json!({"dim": 2, "regions": r.iter().map(region_json).collect::<Vec<_>>()}).to_string()
    }

    #[test]
    fn regions_round_trip_and_pass_their_checks() {
        let s = scene();
        let settings = IrisSettings {
            margin: 0.2,
            ..IrisSettings::default()
        };
        let mut inf = Inflator::<2>::new();
        let r: Vec<_> = [[2.0, 3.0], [7.0, 8.0], [4.5, 8.0]]
            .iter()
            .map(|p| {
                inf.inflate(&s, &[Vector::<2>::from(*p)], &settings)
                    .unwrap()
            })
            .collect();
        let back = read_regions::<2>(&saved(&r), &s, 0.2).unwrap();
        assert_eq!(back.len(), 3);
        for (a, b) in r.iter().zip(&back) {
            assert!((a.ellipsoid.matrix() - b.ellipsoid.matrix()).abs().max() < 1e-9);
            assert_eq!(a.polytope.offsets, b.polytope.offsets);
        }
        // the same regions are too close for a thicker robot
        let e = read_regions::<2>(&saved(&r), &s, 0.3)
            .unwrap_err()
            .to_string();
        assert!(e.contains("link radius 0.3"), "{e}");
    }

    #[test]
    fn regions_without_margin_touch_obstacles_and_pass() {
        // margin 0: the planes pass through the box's vertices, so polytope and box share
        // boundary points; that is not an overlap
        let s = scene();
        let mut inf = Inflator::<2>::new();
        let r: Vec<_> = [[2.0, 3.0], [7.0, 3.0], [4.5, 8.0]]
            .iter()
            .map(|p| {
                inf.inflate(&s, &[Vector::<2>::from(*p)], &IrisSettings::default())
                    .unwrap()
            })
            .collect();
        assert_eq!(read_regions::<2>(&saved(&r), &s, 0.0).unwrap().len(), 3);
    }

    #[test]
    fn a_region_over_an_obstacle_is_refused() {
        let s = scene();
        let mut inf = Inflator::<2>::new();
        let mut r = inf
            .inflate(&s, &[Vector::<2>::new(2.0, 3.0)], &IrisSettings::default())
            .unwrap();
        // the workspace alone as its polytope: the ellipsoid is still inside, the box is too
        r.polytope = s.workspace_polytope();
        let e = read_regions::<2>(&saved(&[r]), &s, 0.0)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("regions[0]") && e.contains("overlaps obstacle 0"),
            "{e}"
        );
    }

    #[test]
    fn malformed_files_name_the_field() {
        let s = scene();
        for (text, needle) in [
            ("{", "malformed JSON"),
            (r#"{"dim": 3, "regions": []}"#, "3D"),
            (r#"{"regions": []}"#, "0 regions"),
            (
                r#"{"regions": [{"halfspaces": {"a": [[1, 0]], "b": [1, 2]}}]}"#,
                "1 normals but 2 offsets",
            ),
            (
                r#"{"regions": [{"halfspaces": {"a": [[1, 0, 0]], "b": [1]}}]}"#,
                "regions[0].halfspaces.a[0]",
            ),
            (
                r#"{"regions": [{"halfspaces": {"a": [[1, 0]], "b": [1]}, "ellipsoid": {"center": [1, 1], "matrix": [[1, 0], [0, -1]]}}]}"#,
                "not positive definite",
            ),
            (
                r#"{"regions": [{"halfspaces": {"a": [[1, 0]], "b": [1]}, "ellipsoid": {"center": [1, 1], "matrix": [[4, 0], [0, 4]]}}]}"#,
                "crosses face 0",
            ),
        ] {
            let e = read_regions::<2>(text, &s, 0.0).unwrap_err().to_string();
            assert!(e.contains(needle), "{text}: {e}");
        }
    }

    /// A solver that gives up was counted as "no overlap" (margin 0) and as "touching" with
    /// a margin: both must be refused as undecided.
    #[test]
    fn an_undecided_solver_refuses_the_region() {
        let s = scene();
        let mut inf = Inflator::<2>::new();
        for margin in [0.0, 0.2] {
            let settings = IrisSettings {
                margin,
                ..IrisSettings::default()
            };
            let r = inf
                .inflate(&s, &[Vector::<2>::new(2.0, 3.0)], &settings)
                .unwrap();
            let mut qp = QpWorkspace::new(4, 64);
            assert!(check_region(&r, &s, margin, "regions[0]", &mut qp).is_ok());
            qp.settings.max_iterations = Some(0);
            let e = check_region(&r, &s, margin, "regions[0]", &mut qp)
                .unwrap_err()
                .to_string();
            assert!(e.contains("could not decide"), "{margin}: {e}");
        }
    }

    #[test]
    fn unknown_keys_and_a_missing_workspace_face_are_refused() {
        let s = scene();
        let mut inf = Inflator::<2>::new();
        let r = inf
            .inflate(&s, &[Vector::<2>::new(2.0, 3.0)], &IrisSettings::default())
            .unwrap();
        let mut v: Value = serde_json::from_str(&saved(std::slice::from_ref(&r))).unwrap();
        v["regions"][0]["halfspace"] = json!({"a": [[1, 0]], "b": [1]});
        let e = read_regions::<2>(&v.to_string(), &s, 0.0)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("regions[0].halfspace") && e.contains("unknown key"),
            "{e}"
        );
        let mut v: Value = serde_json::from_str(&saved(std::slice::from_ref(&r))).unwrap();
        v["regions"][0]["ellipsoid"]["centre"] = json!([1, 1]);
        let e = read_regions::<2>(&v.to_string(), &s, 0.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("ellipsoid.centre"), "{e}");
        // drop the region's face on the workspace's lower x side
        let mut cut = r.clone();
        let keep: Vec<usize> = (0..cut.polytope.offsets.len())
            .filter(|&i| {
                !(cut.polytope.normals[i][0] < -0.999 && cut.polytope.offsets[i].abs() < 1e-9)
            })
            .collect();
        assert!(
            keep.len() < cut.polytope.offsets.len(),
            "the region has no x = 0 face"
        );
        let mut p = Polytope::new();
        for i in keep {
            p.push(cut.polytope.normals[i], cut.polytope.offsets[i]);
        }
        cut.polytope = p;
        let e = read_regions::<2>(&saved(&[cut]), &s, 0.0)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("workspace face is missing") && e.contains("lower"),
            "{e}"
        );
    }
}
