//! URDF robots: the serial chain `base_link -> tip_link` as a [`Serial`] model, joint limits, and
//! collision bodies fitted to the file's `<collision>` geometry. This is loading, done once; the
//! per-step path only sees the resulting chain.
//!
//! # The chain
//! Revolute, continuous and prismatic joints on the path from `base_link` to `tip_link` are
//! actuated (limits from `<limit lower upper>`; continuous joints are unbounded angles); fixed
//! joints are merged into the next actuated joint's origin; `mimic` joints on the path, and
//! floating or planar ones, are rejected. Joints off the path (a head, wheels, grippers) are held
//! at 0 and their links move with the chain link they hang from. The base moves the
//! `base_link` frame: `fixed` (no input), `holonomic` (x, y), `holonomic_yaw` (x, y and a yaw
//! joint about z, a revolute joint `base_yaw` in front of the chain).
//!
//! # Collision bodies
//! Every link's collision shapes (box, cylinder, capsule, sphere, binary and ASCII STL meshes)
//! are taken in the frame of the chain link they are rigidly attached to. Each frame's geometry
//! becomes one body: the capsule around the chain segment from the frame's edge point to the
//! next one, with the smallest radius that covers every shape (the largest distance of a shape's
//! vertex, or sphere, to the segment: the distance to a segment is convex, so its maximum over a
//! convex shape is at a vertex; cylinders and capsules are covered through their bounding
//! boxes; when the next joint is prismatic the segment's far end moves linearly and the
//! maximum over its two extreme positions is taken); when a sphere around the geometry is
//! tighter (the segment is short or absent, e.g. at the tip, or the geometry sits far to one
//! side), a sphere body on an extra edge point instead. The CBF keeps every edge point inside the
//! safe set, the set is convex, so every segment is inside; the regions keep `margin` from every
//! obstacle, with the largest body radius as `margin` every body is clear. `[robot] radius`
//! overrides the fitted bodies (plain capsules of that radius along the chain).

use super::serial::{JointKind, Serial, SerialJoint, SerialPoint};
use crate::error::{Error, Result};
use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// How the mobile base moves `base_link`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BaseModel {
    /// The base does not move.
    Fixed,
    /// The base translates in x and y.
    Holonomic,
    /// The base translates in x and y and turns about z.
    HolonomicYaw,
}

/// Where to find the robot and which part of it to actuate.
#[derive(Clone, Debug)]
pub struct UrdfOptions {
    /// The URDF file.
    pub file: PathBuf,
    /// The link the mobile base moves.
    pub base_link: String,
    /// The end of the actuated chain.
    pub tip_link: String,
    /// The base's motion.
    pub base: BaseModel,
    /// Folders holding package folders, for `package://NAME/...` mesh paths (tried before
    /// `ROS_PACKAGE_PATH` and the folders above the URDF).
    pub package_dirs: Vec<PathBuf>,
    /// A link radius that replaces the fitted collision bodies.
    pub radius: Option<f64>,
}

/// One collision body: a capsule around the segment between edge points `a` and `b` (a sphere
/// when `a == b`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionBody {
    /// First edge point.
    pub a: usize,
    /// Second edge point.
    pub b: usize,
    /// Radius (m).
    pub radius: f64,
}

/// An imported robot.
#[derive(Clone, Debug)]
pub struct UrdfRobot {
    /// The chain (model name `urdf`).
    pub serial: Serial,
    /// The name of each joint coordinate (`base_yaw` for the base's yaw, then URDF names).
    pub joint_names: Vec<String>,
    /// `<limit velocity>` of each joint (infinite where none is given).
    pub velocity_limits: Vec<f64>,
    /// The collision bodies.
    pub bodies: Vec<CollisionBody>,
    /// The base model.
    pub base: BaseModel,
}

fn err(file: &Path, what: impl std::fmt::Display) -> Error {
    Error::invalid(file.display().to_string(), what.to_string())
}

fn pose(p: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = p.xyz.0;
    let [r, pi, ya] = p.rpy.0;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, pi, ya),
    )
}

/// Resolves a mesh path: `package://NAME/rest` against the package folders, then
/// `ROS_PACKAGE_PATH`, then every folder above the URDF; `file://` and relative paths against
/// the URDF's folder.
fn resolve_mesh(
    name: &str,
    urdf: &Path,
    package_dirs: &[PathBuf],
) -> std::result::Result<PathBuf, String> {
    let dir = urdf.parent().unwrap_or(Path::new("."));
    if let Some(rest) = name.strip_prefix("package://") {
        let (pkg, rel) = rest
            .split_once('/')
            .ok_or_else(|| format!("mesh path {name:?} has no file after the package"))?;
        let mut roots: Vec<PathBuf> = package_dirs.to_vec();
        if let Ok(p) = std::env::var("ROS_PACKAGE_PATH") {
            roots.extend(std::env::split_paths(&p));
        }
        roots.extend(dir.ancestors().map(Path::to_path_buf));
        for root in &roots {
            let cand = root.join(pkg).join(rel);
            if cand.is_file() {
                return Ok(cand);
            }
            // a package root itself named like the package
            if root.file_name().is_some_and(|f| f == pkg) && root.join(rel).is_file() {
                return Ok(root.join(rel));
            }
        }
        return Err(format!(
            "mesh {name:?}: package {pkg:?} not found in [robot] package_dirs, ROS_PACKAGE_PATH or the folders above the URDF"
        ));
    }
    let p = Path::new(name.strip_prefix("file://").unwrap_or(name));
    let p = if p.is_absolute() {
        p.to_path_buf()
    } else {
        dir.join(p)
    };
    if p.is_file() {
        Ok(p)
    } else {
        Err(format!("mesh {name:?}: no such file {}", p.display()))
    }
}

/// A shape as points and spheres in some frame: `(centre, radius)`.
type Items = Vec<(Vector3<f64>, f64)>;

/// Every vertex of the mesh at `path`, scaled and placed by `t`. Mesh files hold f32
/// coordinates: a micrometre of slack per vertex covers their rounding.
fn mesh_items(
    path: &Path,
    scale: [f64; 3],
    t: &Isometry3<f64>,
    out: &mut Items,
) -> std::result::Result<(), String> {
    for v in super::mesh::vertices(path)? {
        let p = Vector3::new(v.x * scale[0], v.y * scale[1], v.z * scale[2]);
        out.push(((t * Point3::from(p)).coords, 1e-6));
    }
    Ok(())
}

fn box_corners(half: [f64; 3], t: &Isometry3<f64>, out: &mut Items) {
    for m in 0..8 {
        let c = Vector3::new(
            if m & 1 == 1 { half[0] } else { -half[0] },
            if m & 2 == 2 { half[1] } else { -half[1] },
            if m & 4 == 4 { half[2] } else { -half[2] },
        );
        out.push(((t * Point3::from(c)).coords, 0.0));
    }
}

/// The collision geometry of `link` as items in the frame `t` maps the link into.
fn link_items(
    link: &urdf_rs::Link,
    t: &Isometry3<f64>,
    file: &Path,
    package_dirs: &[PathBuf],
    out: &mut Items,
) -> Result<()> {
    for (k, c) in link.collision.iter().enumerate() {
        let tc = t * pose(&c.origin);
        let what = format!("link {:?} collision {k}", link.name);
        match &c.geometry {
            urdf_rs::Geometry::Box { size } => {
                let s = size.0;
                if s.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
                    return Err(err(
                        file,
                        format!("{what}: box size must be finite and >= 0"),
                    ));
                }
                box_corners([s[0] / 2.0, s[1] / 2.0, s[2] / 2.0], &tc, out);
            }
            urdf_rs::Geometry::Cylinder { radius, length } => {
                if !(radius.is_finite() && length.is_finite() && *radius >= 0.0 && *length >= 0.0) {
                    return Err(err(
                        file,
                        format!("{what}: cylinder radius and length must be finite and >= 0"),
                    ));
                }
                box_corners([*radius, *radius, length / 2.0], &tc, out);
            }
            urdf_rs::Geometry::Capsule { radius, length } => {
                if !(radius.is_finite() && length.is_finite() && *radius >= 0.0 && *length >= 0.0) {
                    return Err(err(
                        file,
                        format!("{what}: capsule radius and length must be finite and >= 0"),
                    ));
                }
                for z in [-length / 2.0, length / 2.0] {
                    out.push(((tc * Point3::new(0.0, 0.0, z)).coords, *radius));
                }
            }
            urdf_rs::Geometry::Sphere { radius } => {
                if !(radius.is_finite() && *radius >= 0.0) {
                    return Err(err(
                        file,
                        format!("{what}: sphere radius must be finite and >= 0"),
                    ));
                }
                out.push((tc.translation.vector, *radius));
            }
            urdf_rs::Geometry::Mesh { filename, scale } => {
                let path = resolve_mesh(filename, file, package_dirs)
                    .map_err(|e| err(file, format!("{what}: {e}")))?;
                let s = scale.as_ref().map_or([1.0; 3], |s| s.0);
                mesh_items(&path, s, &tc, out).map_err(|e| err(file, format!("{what}: {e}")))?;
            }
        }
    }
    Ok(())
}

/// Distance from `p` to the segment `[a, b]`.
fn seg_dist(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let d = b - a;
    let l2 = d.norm_squared();
    let t = if l2 > 0.0 {
        ((p - a).dot(&d) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + d * t)).norm()
}

/// `text` without its XML comments (generated URDFs keep xacro in comments).
fn without_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find("<!--") {
        out.push_str(&rest[..start]);
        match rest[start + 4..].find("-->") {
            Some(end) => rest = &rest[start + 4 + end + 3..],
            None => {
                rest = "";
                break;
            }
        }
    }
    out.push_str(rest);
    out
}

/// Loads the robot.
pub fn load(opt: &UrdfOptions) -> Result<UrdfRobot> {
    let file = &opt.file;
    let text = std::fs::read_to_string(file).map_err(|e| err(file, format!("cannot read: {e}")))?;
    let code = without_comments(&text);
    if code.contains("<xacro:") || code.contains("${") {
        return Err(err(
            file,
            "is an unexpanded xacro file (it has <xacro:...> elements or ${...}); expand it first: xacro FILE.xacro > FILE.urdf",
        ));
    }
    let robot = urdf_rs::read_from_string(&text)
        .map_err(|e| err(file, format!("not a valid URDF: {e}")))?;
    from_urdf(&robot, opt)
}

/// Builds the robot from a parsed URDF (mesh files are still read, relative to `opt.file`).
pub fn from_urdf(robot: &urdf_rs::Robot, opt: &UrdfOptions) -> Result<UrdfRobot> {
    let file = &opt.file;
    let links: HashMap<&str, &urdf_rs::Link> =
        robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
    if links.len() != robot.links.len() {
        return Err(err(file, "two links have the same name"));
    }
    // the parent joint of every link
    let mut parent: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
    for j in &robot.joints {
        for l in [&j.parent.link, &j.child.link] {
            if !links.contains_key(l.as_str()) {
                return Err(err(
                    file,
                    format!("joint {:?}: link {:?} does not exist", j.name, l),
                ));
            }
        }
        if parent.insert(j.child.link.as_str(), j).is_some() {
            return Err(err(
                file,
                format!(
                    "link {:?} has two parent joints: the joints form a loop, not a tree",
                    j.child.link
                ),
            ));
        }
    }
    for name in [&opt.base_link, &opt.tip_link] {
        if !links.contains_key(name.as_str()) {
            return Err(err(
                file,
                format!("link {name:?} (robot.base_link / robot.tip_link) does not exist"),
            ));
        }
    }
    // the path tip -> base, then reversed
    let mut path: Vec<&urdf_rs::Joint> = Vec::new();
    let mut at = opt.tip_link.as_str();
    let mut seen = std::collections::HashSet::new();
    while at != opt.base_link {
        if !seen.insert(at) {
            return Err(err(
                file,
                format!("the joints above link {at:?} form a loop"),
            ));
        }
        let Some(j) = parent.get(at) else {
            return Err(err(
                file,
                format!(
                    "tip_link {:?} is not below base_link {:?}",
                    opt.tip_link, opt.base_link
                ),
            ));
        };
        path.push(j);
        at = j.parent.link.as_str();
    }
    path.reverse();
    // every link's pose at q = 0 from the root (for off-chain links)
    let mut pose0: HashMap<&str, Isometry3<f64>> = HashMap::new();
    fn pose_of<'a>(
        l: &'a str,
        parent: &HashMap<&'a str, &'a urdf_rs::Joint>,
        memo: &mut HashMap<&'a str, Isometry3<f64>>,
        depth: usize,
    ) -> Option<Isometry3<f64>> {
        if let Some(p) = memo.get(l) {
            return Some(*p);
        }
        if depth > 10_000 {
            return None;
        }
        let p = match parent.get(l) {
            None => Isometry3::identity(),
            Some(j) => pose_of(j.parent.link.as_str(), parent, memo, depth + 1)? * pose(&j.origin),
        };
        memo.insert(l, p);
        Some(p)
    }
    for l in links.keys() {
        if pose_of(l, &parent, &mut pose0, 0).is_none() {
            return Err(err(
                file,
                format!("the joints above link {l:?} form a loop"),
            ));
        }
    }
    // the chain
    let yaw = opt.base == BaseModel::HolonomicYaw;
    let mut joints: Vec<SerialJoint> = Vec::new();
    let mut names: Vec<String> = Vec::new();
    let mut velocity: Vec<f64> = Vec::new();
    if yaw {
        joints.push(SerialJoint {
            name: "base_yaw".into(),
            origin: Vector3::zeros(),
            rotation: Matrix3::identity(),
            axis: Vector3::z(),
            kind: JointKind::Revolute,
            limits: None,
        });
        names.push("base_yaw".into());
        velocity.push(f64::INFINITY);
    }
    // frame of each chain link, and the fixed transform from that frame to the link
    let mut frame_of: HashMap<&str, (usize, Isometry3<f64>)> = HashMap::new();
    let base_frame = joints.len();
    frame_of.insert(opt.base_link.as_str(), (base_frame, Isometry3::identity()));
    let mut pending = Isometry3::identity();
    for j in &path {
        if j.mimic.is_some() {
            return Err(err(
                file,
                format!(
                    "joint {:?} is a mimic joint; mimic joints on the chain are not supported",
                    j.name
                ),
            ));
        }
        let t = pending * pose(&j.origin);
        let kind = match j.joint_type {
            urdf_rs::JointType::Fixed => {
                pending = t;
                let f = joints.len();
                frame_of.insert(j.child.link.as_str(), (f, pending));
                continue;
            }
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointKind::Revolute,
            urdf_rs::JointType::Prismatic => JointKind::Prismatic,
            ref other => {
                return Err(err(
                    file,
                    format!(
                        "joint {:?}: type {other:?} is not supported on the chain (revolute, continuous, prismatic, fixed)",
                        j.name
                    ),
                ));
            }
        };
        let axis = Vector3::from(j.axis.xyz.0);
        if !(axis.norm() > 0.0) {
            return Err(err(
                file,
                format!("joint {:?}: axis must be non-zero", j.name),
            ));
        }
        let limits = match j.joint_type {
            urdf_rs::JointType::Continuous => None,
            _ => {
                let (lo, hi) = (j.limit.lower, j.limit.upper);
                if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                    return Err(err(
                        file,
                        format!(
                            "joint {:?}: <limit lower upper> must be finite with lower <= upper",
                            j.name
                        ),
                    ));
                }
                Some([lo, hi])
            }
        };
        joints.push(SerialJoint {
            name: j.name.clone(),
            origin: t.translation.vector,
            rotation: *t.rotation.to_rotation_matrix().matrix(),
            axis: axis.normalize(),
            kind,
            limits,
        });
        names.push(j.name.clone());
        velocity.push(if j.limit.velocity > 0.0 && j.limit.velocity.is_finite() {
            j.limit.velocity
        } else {
            f64::INFINITY
        });
        pending = Isometry3::identity();
        frame_of.insert(j.child.link.as_str(), (joints.len(), Isometry3::identity()));
    }
    let n = joints.len();
    if n == 0 {
        return Err(err(
            file,
            format!(
                "no revolute, continuous or prismatic joint between {:?} and {:?}",
                opt.base_link, opt.tip_link
            ),
        ));
    }
    if n + 2 > crate::scenario::MAX_EDGE_POINTS {
        return Err(err(file, "the chain has too many joints"));
    }
    // every other link: rigidly attached to the frame of its nearest chain ancestor (joints off
    // the chain held at 0), or to base_link's frame if it is above or beside base_link
    let frame_pose0 = |f: usize| -> Isometry3<f64> {
        // the pose at q = 0 of frame f: the pose of a link on the chain with that frame, less its offset
        frame_of
            .iter()
            .find(|(_, (g, _))| *g == f)
            .map(|(l, (_, off))| pose0[l] * off.inverse())
            .unwrap_or_else(Isometry3::identity)
    };
    let mut attach: Vec<(usize, Isometry3<f64>, &urdf_rs::Link)> = Vec::new();
    for (name, link) in &links {
        let (f, t) = match frame_of.get(name) {
            Some(&(f, off)) => (f, off),
            None => {
                let mut a = *name;
                let mut found = None;
                while let Some(j) = parent.get(a) {
                    a = j.parent.link.as_str();
                    if let Some(&(f, _)) = frame_of.get(a) {
                        found = Some(f);
                        break;
                    }
                }
                let f = found.unwrap_or(base_frame);
                (f, frame_pose0(f).inverse() * pose0[name])
            }
        };
        attach.push((f, t, link));
    }
    attach.sort_by_key(|a| a.0);
    // edge points: each distinct frame origin, then the tip
    let mut points: Vec<SerialPoint> = vec![SerialPoint {
        frame: 0,
        offset: Vector3::zeros(),
    }];
    let mut point_of = vec![0usize; n + 1];
    for k in 1..=n {
        let j = &joints[k - 1];
        let same = j.kind == JointKind::Revolute && j.origin.norm() < 1e-12;
        if same {
            point_of[k] = point_of[k - 1];
        } else {
            points.push(SerialPoint {
                frame: k,
                offset: Vector3::zeros(),
            });
            point_of[k] = points.len() - 1;
        }
    }
    let tip_offset = pending.translation.vector;
    let tip = if tip_offset.norm() > 1e-12 {
        points.push(SerialPoint {
            frame: n,
            offset: tip_offset,
        });
        points.len() - 1
    } else {
        point_of[n]
    };
    // collision bodies
    let mut bodies: Vec<CollisionBody> = Vec::new();
    let mut extra: Vec<SerialPoint> = Vec::new();
    let mut extra_body: Vec<(usize, f64)> = Vec::new(); // (index into extra, radius)
    if let Some(r) = opt.radius {
        if !(r.is_finite() && r >= 0.0) {
            return Err(Error::invalid(
                "robot.radius",
                "must be a finite number >= 0",
            ));
        }
        for i in 0..points.len().saturating_sub(1) {
            bodies.push(CollisionBody {
                a: i,
                b: i + 1,
                radius: r,
            });
        }
    } else {
        for f in 0..=n {
            let mut items: Items = Vec::new();
            for (g, t, link) in &attach {
                if *g == f {
                    link_items(link, t, file, &opt.package_dirs, &mut items)?;
                }
            }
            if items.is_empty() {
                continue;
            }
            // the chain segment of this frame, in its own coordinates
            let a = points[point_of[f]].offset;
            let (ends, b_idx): (Vec<Vector3<f64>>, Option<usize>) = if f < n {
                let next = &joints[f];
                match next.kind {
                    JointKind::Revolute if point_of[f + 1] != point_of[f] => {
                        (vec![next.origin], Some(point_of[f + 1]))
                    }
                    JointKind::Prismatic => {
                        let w = next.rotation * next.axis;
                        let [lo, hi] = next.limits.expect("prismatic joints have limits");
                        (
                            vec![next.origin + w * lo, next.origin + w * hi],
                            Some(point_of[f + 1]),
                        )
                    }
                    _ => (vec![], None),
                }
            } else if tip != point_of[n] {
                (vec![tip_offset], Some(tip))
            } else {
                (vec![], None)
            };
            let (lo, hi) = items.iter().fold(
                (
                    Vector3::repeat(f64::INFINITY),
                    Vector3::repeat(f64::NEG_INFINITY),
                ),
                |(lo, hi), (c, r)| {
                    (
                        lo.inf(&(c - Vector3::repeat(*r))),
                        hi.sup(&(c + Vector3::repeat(*r))),
                    )
                },
            );
            let centre = (lo + hi) * 0.5;
            let r_sph = items
                .iter()
                .map(|(c, r)| (c - centre).norm() + r)
                .fold(0.0, f64::max);
            let r_seg = b_idx.map(|_| {
                ends.iter()
                    .map(|e| {
                        items
                            .iter()
                            .map(|(c, r)| seg_dist(c, &a, e) + r)
                            .fold(0.0, f64::max)
                    })
                    .fold(0.0, f64::max)
            });
            match (b_idx, r_seg) {
                (Some(b), Some(rs)) if rs <= 1.25 * r_sph => {
                    bodies.push(CollisionBody {
                        a: point_of[f],
                        b,
                        radius: rs,
                    });
                }
                _ => {
                    extra.push(SerialPoint {
                        frame: f,
                        offset: centre,
                    });
                    extra_body.push((extra.len() - 1, r_sph));
                }
            }
        }
    }
    // merge the sphere points into the chain's points, in frame order
    let mut all: Vec<(SerialPoint, Option<usize>)> =
        points.into_iter().map(|p| (p, None)).collect();
    for (k, p) in extra.into_iter().enumerate() {
        all.push((p, Some(k)));
    }
    let mut order: Vec<usize> = (0..all.len()).collect();
    order.sort_by_key(|&i| (all[i].0.frame, i));
    let mut new_index = vec![0usize; all.len()];
    for (pos, &i) in order.iter().enumerate() {
        new_index[i] = pos;
    }
    let base_count = all.len() - extra_body.len();
    for b in bodies.iter_mut() {
        b.a = new_index[b.a];
        b.b = new_index[b.b];
    }
    for (k, r) in extra_body {
        let i = new_index[base_count + k];
        bodies.push(CollisionBody {
            a: i,
            b: i,
            radius: r,
        });
    }
    let points: Vec<SerialPoint> = order.iter().map(|&i| all[i].0.clone()).collect();
    if points.len() > crate::scenario::MAX_EDGE_POINTS {
        return Err(err(file, "the robot has too many collision bodies"));
    }
    let axes = match opt.base {
        BaseModel::Fixed => vec![],
        BaseModel::Holonomic | BaseModel::HolonomicYaw => vec![0, 1],
    };
    let serial = Serial::new("urdf", axes, joints, points)
        .and_then(|s| s.with_rate_limits(velocity.clone()))
        .map_err(|e| err(file, e))?;
    Ok(UrdfRobot {
        serial,
        joint_names: names,
        velocity_limits: velocity,
        bodies,
        base: opt.base,
    })
}
