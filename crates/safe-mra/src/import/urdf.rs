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
//! Every link's collision elements (box, cylinder, capsule, sphere, binary and ASCII STL, OBJ
//! and COLLADA meshes) are taken in the frame of the chain link they are rigidly attached to,
//! and **each element becomes its own bodies** (so a spherized URDF gives exactly its
//! spheres): the capsule around the chain segment from the frame's edge point to the next one,
//! with the smallest radius that covers the element (the largest distance of a vertex, or
//! sphere, to the segment: the distance to a segment is convex, so its maximum over a convex
//! shape is at a vertex; cylinders are covered through their bounding boxes; when the next
//! joint is prismatic the segment's far end moves linearly and its travel is sampled), when that
//! capsule is at most 1.15 times the volume of the free fit; otherwise the free fit of
//! [`super::fit::pieces`] (one to four capsules or spheres on extra edge points of the frame).
//! The CBF keeps every edge point inside the safe set by its own body's radius beyond the
//! regions' margin (the smallest radius), the set is convex, so every body is inside and clear
//! (see [`crate::geometry::SafeSet::barrier_margin`]). `[robot] radius` overrides the fitted
//! bodies (plain capsules of that radius along the chain).

use crate::error::{Error, Result};
use crate::kinematics::{BaseModel, JointKind, Serial, SerialJoint, SerialPoint};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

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
    /// The farthest a fitted body may reach beyond its collision element's convex hull
    /// ([`super::bounded_fit`]); `None`: the smallest-volume fit of [`super::fit::pieces`].
    pub max_excess: Option<f64>,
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
    /// Per body: the chain frame it moves with (bodies of one frame never move relative to
    /// each other) and the names of the links whose geometry it covers (for the SRDF's
    /// disabled self-collision pairs).
    pub body_links: Vec<(usize, Vec<String>)>,
    /// The base model.
    pub base: BaseModel,
    /// The edge point at the origin of `tip_link`'s frame.
    pub tip: usize,
    /// What the file says that a user should know but that does not stop loading: links of
    /// the chain drawn (`<visual>`) without collision geometry (nothing checks them), joints
    /// off the chain held at 0 outside their limits.
    pub warnings: Vec<String>,
}

/// The warnings of [`UrdfRobot::warnings`] for `robot` with the chain `path`.
fn warnings_of(robot: &urdf_rs::Robot, path: &[&urdf_rs::Joint], base_link: &str) -> Vec<String> {
    let mut out = Vec::new();
    let on_chain: std::collections::HashSet<&str> = std::iter::once(base_link)
        .chain(path.iter().map(|j| j.child.link.as_str()))
        .collect();
    for l in &robot.links {
        // a frame link (neither visual nor collision) is normal; a body drawn but not
        // collision-modelled is a body nothing checks
        if on_chain.contains(l.name.as_str()) && l.collision.is_empty() && !l.visual.is_empty() {
            out.push(format!(
                "link {:?} on the chain has <visual> but no <collision> geometry: no body covers it and nothing checks it",
                l.name
            ));
        }
    }
    let chain_joints: std::collections::HashSet<&str> =
        path.iter().map(|j| j.name.as_str()).collect();
    for j in &robot.joints {
        let limited = matches!(
            j.joint_type,
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Prismatic
        );
        if limited
            && !chain_joints.contains(j.name.as_str())
            && !(j.limit.lower <= 0.0 && 0.0 <= j.limit.upper)
        {
            out.push(format!(
                "joint {:?} is off the chain and held at 0, outside its limits [{}, {}]",
                j.name, j.limit.lower, j.limit.upper
            ));
        }
    }
    out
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
pub(crate) fn resolve_mesh(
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
        // and above the file's real location (robot packages are often reached by symlinks)
        if let Ok(real) = dir.canonicalize() {
            roots.extend(real.ancestors().map(Path::to_path_buf));
        }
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
use super::fit::{Items, seg_dist};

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

/// Sides of the polygon a cylinder's circles are circumscribed by: its prism holds the
/// cylinder and exceeds it by `1 / cos(pi / 16) - 1`, under 2 % of the radius (a box would add
/// 41 % at its corners).
const CYLINDER_SIDES: usize = 16;

/// The corners of the prism on the polygon of [`CYLINDER_SIDES`] sides circumscribing a
/// cylinder of `radius` and `length` along z, placed by `t`.
fn cylinder_corners(radius: f64, length: f64, t: &Isometry3<f64>, out: &mut Items) {
    let rc = radius / (std::f64::consts::PI / CYLINDER_SIDES as f64).cos();
    for s in 0..CYLINDER_SIDES {
        let a = std::f64::consts::TAU * s as f64 / CYLINDER_SIDES as f64;
        for z in [-length / 2.0, length / 2.0] {
            out.push(((t * Point3::new(rc * a.cos(), rc * a.sin(), z)).coords, 0.0));
        }
    }
}

/// The collision element `k` of `link` as items in the frame `t` maps the link into.
fn element_items(
    link: &urdf_rs::Link,
    k: usize,
    t: &Isometry3<f64>,
    file: &Path,
    package_dirs: &[PathBuf],
    out: &mut Items,
) -> Result<()> {
    if let Some(c) = link.collision.get(k) {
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
                cylinder_corners(*radius, *length, &tc, out);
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
                if !s.iter().all(|v| v.is_finite() && *v > 0.0) {
                    return Err(err(
                        file,
                        format!("{what}: mesh scale {s:?} must be three positive finite numbers"),
                    ));
                }
                mesh_items(&path, s, &tc, out).map_err(|e| err(file, format!("{what}: {e}")))?;
            }
        }
    }
    Ok(())
}

/// Samples of a prismatic segment end's travel: the distance to a segment is 1-Lipschitz in
/// its end point, so the largest distance at samples `delta` apart, plus `delta / 2`, bounds it
/// over the whole travel.
const PRISMATIC_SAMPLES: usize = 33;

/// The smallest radius of a capsule around the chain segment from `a` to the end `ends[0]`
/// (a revolute joint's origin or the tip), or to any point between `ends[0]` and `ends[1]`
/// (a prismatic joint's travel), that covers every item.
fn chain_radius(items: &Items, a: &Vector3<f64>, ends: &[Vector3<f64>]) -> f64 {
    let cover = |e: &Vector3<f64>| {
        items
            .iter()
            .map(|(c, r)| seg_dist(c, a, e) + r)
            .fold(0.0, f64::max)
    };
    match ends {
        [e] => cover(e),
        [lo, hi] => {
            let k = PRISMATIC_SAMPLES - 1;
            let delta = (hi - lo).norm() / k as f64;
            (0..=k)
                .map(|i| cover(&lo.lerp(hi, i as f64 / k as f64)))
                .fold(0.0, f64::max)
                + delta / 2.0
        }
        _ => f64::INFINITY,
    }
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
    let text =
        crate::input::read_text(file, crate::input::Kind::Robot).map_err(|e| err(file, e))?;
    load_text(&text, opt)
}

/// Loads the robot from URDF `text` (`opt.file` names it in errors, and relative mesh paths
/// are relative to it).
pub fn load_text(text: &str, opt: &UrdfOptions) -> Result<UrdfRobot> {
    let file = &opt.file;
    let code = without_comments(text);
    if code.contains("<xacro:") || code.contains("${") {
        return Err(err(
            file,
            "is an unexpanded xacro file (it has <xacro:...> elements or ${...}); expand it first: xacro FILE.xacro > FILE.urdf",
        ));
    }
    crate::input::check_xml_depth(text, crate::input::MAX_XML_DEPTH).map_err(|e| err(file, e))?;
    let robot =
        urdf_rs::read_from_string(text).map_err(|e| err(file, format!("not a valid URDF: {e}")))?;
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
    let yaw = matches!(opt.base, BaseModel::HolonomicYaw | BaseModel::DiffDrive);
    let mut joints: Vec<SerialJoint> = Vec::new();
    let mut names: Vec<String> = Vec::new();
    let mut velocity: Vec<f64> = Vec::new();
    if yaw {
        joints.push(SerialJoint::base_yaw());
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
        // (in the file's link order: the same numbers on every run)
        robot
            .links
            .iter()
            .find_map(|l| {
                let &(g, off) = frame_of.get(l.name.as_str())?;
                (g == f).then(|| pose0[l.name.as_str()] * off.inverse())
            })
            .unwrap_or_else(Isometry3::identity)
    };
    let mut attach: Vec<(usize, Isometry3<f64>, &urdf_rs::Link)> = Vec::new();
    for link in &robot.links {
        let name = &link.name.as_str();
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
    let mut extra_body: Vec<(usize, usize, f64)> = Vec::new(); // (ends in extra, radius)
    let mut chain_links: Vec<(usize, Vec<String>)> = Vec::new();
    let mut extra_links: Vec<(usize, Vec<String>)> = Vec::new();
    if let Some(e) = opt.max_excess
        && !(e.is_finite() && e > 0.0)
    {
        return Err(Error::invalid(
            "robot.max_excess",
            format!("must be a finite number of metres > 0 (got {e})"),
        ));
    }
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
            chain_links.push((points[i].frame, Vec::new()));
        }
    } else {
        for f in 0..=n {
            for (g, t, link) in &attach {
                if *g != f {
                    continue;
                }
                // every collision element its own body (or bodies)
                for k in 0..link.collision.len() {
                    let mut items: Items = Vec::new();
                    element_items(link, k, t, file, &opt.package_dirs, &mut items)?;
                    if items.is_empty() {
                        continue;
                    }
                    let covered = vec![link.name.clone()];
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
                    let free = match opt.max_excess {
                        Some(e) => super::bounded_fit::bounded_pieces(&items, e),
                        None => super::fit::pieces(&items),
                    };
                    let free_volume: f64 = free.iter().map(super::fit::Piece::volume).sum();
                    // the chain's own segment, when about as tight: no new edge points
                    let on_chain = b_idx.and_then(|b| {
                        let rs = chain_radius(&items, &a, &ends);
                        let seg = super::fit::Piece {
                            p: a,
                            q: ends[0],
                            radius: rs,
                        };
                        let tight_enough = match opt.max_excess {
                            Some(e) => {
                                super::bounded_fit::reach_beyond(&items, &[seg])
                                    <= e.max(super::bounded_fit::reach_beyond(&items, &free))
                            }
                            None => seg.volume() <= 1.15 * free_volume,
                        };
                        tight_enough.then_some((b, rs))
                    });
                    if let Some((b, rs)) = on_chain {
                        bodies.push(CollisionBody {
                            a: point_of[f],
                            b,
                            radius: rs,
                        });
                        chain_links.push((f, covered));
                        continue;
                    }
                    for piece in free {
                        extra.push(SerialPoint {
                            frame: f,
                            offset: piece.p,
                        });
                        if (piece.q - piece.p).norm() > 1e-12 {
                            extra.push(SerialPoint {
                                frame: f,
                                offset: piece.q,
                            });
                            extra_body.push((extra.len() - 2, extra.len() - 1, piece.radius));
                        } else {
                            extra_body.push((extra.len() - 1, extra.len() - 1, piece.radius));
                        }
                        extra_links.push((f, covered.clone()));
                    }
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
    let base_count = all.iter().filter(|p| p.1.is_none()).count();
    for b in bodies.iter_mut() {
        b.a = new_index[b.a];
        b.b = new_index[b.b];
    }
    for (ka, kb, r) in extra_body {
        bodies.push(CollisionBody {
            a: new_index[base_count + ka],
            b: new_index[base_count + kb],
            radius: r,
        });
    }
    let points: Vec<SerialPoint> = order.iter().map(|&i| all[i].0.clone()).collect();
    // only the points a body uses (and the base's and the tip's) are edge points: a frame
    // origin no body ends at adds a CBF row that protects nothing
    let tip = new_index[tip];
    let mut used = vec![false; points.len()];
    used[0] = true;
    used[tip] = true;
    for b in &bodies {
        used[b.a] = true;
        used[b.b] = true;
    }
    let mut renumber = vec![usize::MAX; points.len()];
    let mut kept = Vec::with_capacity(points.len());
    for (i, p) in points.into_iter().enumerate() {
        if used[i] {
            renumber[i] = kept.len();
            kept.push(p);
        }
    }
    for b in bodies.iter_mut() {
        b.a = renumber[b.a];
        b.b = renumber[b.b];
    }
    let tip = renumber[tip];
    let points = kept;
    if points.len() > crate::scenario::MAX_EDGE_POINTS {
        return Err(err(
            file,
            format!(
                "the robot's collision bodies end at {} edge points; at most {} are supported{}",
                points.len(),
                crate::scenario::MAX_EDGE_POINTS,
                match opt.max_excess {
                    Some(e) => format!(
                        " (robot.max_excess = {e} cuts the meshes into that many pieces: a larger bound gives fewer)"
                    ),
                    None => " (give robot.radius for one capsule per link)".into(),
                }
            ),
        ));
    }
    let axes = match opt.base {
        BaseModel::Fixed => vec![],
        BaseModel::Holonomic | BaseModel::HolonomicYaw | BaseModel::DiffDrive => vec![0, 1],
    };
    let serial = Serial::new("urdf", axes, joints, points)
        .and_then(|s| s.with_rate_limits(velocity.clone()))
        .and_then(|s| {
            if opt.base == BaseModel::DiffDrive {
                s.with_unicycle()
            } else {
                Ok(s)
            }
        })
        .map_err(|e| err(file, e))?;
    chain_links.extend(extra_links);
    Ok(UrdfRobot {
        serial,
        joint_names: names,
        velocity_limits: velocity,
        bodies,
        body_links: chain_links,
        base: opt.base,
        tip,
        warnings: warnings_of(robot, &path, &opt.base_link),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Config, Kinematics, Model, Robot};
    use nalgebra::Rotation3;

    /// A small mobile manipulator: a base box, a prismatic torso with a tall off-axis box and
    /// a head sphere, a shoulder with a rotated cylinder, an elbow with a box, a fixed hand.
    const ARM: &str = r#"<robot name="t">
  <link name="base_link"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.4 0.4 0.2"/></geometry></collision></link>
  <link name="torso">
    <collision><origin xyz="0.1 0 0.4"/><geometry><box size="0.2 0.2 0.8"/></geometry></collision>
    <collision><origin xyz="0 0 0.9"/><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <link name="upper"><collision><origin xyz="0.25 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="fore"><collision><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.08 0.08"/></geometry></collision></link>
  <link name="hand"><collision><origin xyz="0.03 0 0"/><geometry><sphere radius="0.06"/></geometry></collision></link>
  <joint name="lift" type="prismatic"><parent link="base_link"/><child link="torso"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/><limit lower="0" upper="0.3" velocity="0.1" effort="1"/></joint>
  <joint name="shoulder" type="revolute"><parent link="torso"/><child link="upper"/><origin xyz="0.2 0 0.6"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="wrist" type="fixed"><parent link="fore"/><child link="hand"/><origin xyz="0.4 0 0"/></joint>
</robot>"#;

    fn write(name: &str, text: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("safe-mra-urdf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    fn opts(file: PathBuf) -> UrdfOptions {
        UrdfOptions {
            file,
            base_link: "base_link".into(),
            tip_link: "hand".into(),
            base: BaseModel::Fixed,
            package_dirs: vec![],
            radius: None,
            max_excess: None,
        }
    }

    /// Points on the surface of every collision shape of `ARM`, as (frame, offset): the test's
    /// own reading of the geometry, not the fitting's.
    fn surface_samples(rng: &mut crate::rng::SplitMix) -> Vec<SerialPoint> {
        let mut out = Vec::new();
        let mut push = |frame: usize, v: Vector3<f64>| out.push(SerialPoint { frame, offset: v });
        let boxes = [
            (0, Vector3::new(0.0, 0.0, 0.1), Vector3::new(0.2, 0.2, 0.1)),
            (1, Vector3::new(0.1, 0.0, 0.4), Vector3::new(0.1, 0.1, 0.4)),
            (
                3,
                Vector3::new(0.2, 0.0, 0.0),
                Vector3::new(0.2, 0.04, 0.04),
            ),
        ];
        for (f, c, h) in boxes {
            for _ in 0..200 {
                let mut v = Vector3::from_fn(|k, _| rng.range(-h[k], h[k]));
                let k = rng.int(0, 3);
                v[k] = if rng.uniform() < 0.5 { -h[k] } else { h[k] };
                push(f, c + v);
            }
        }
        let sphere = |rng: &mut crate::rng::SplitMix| {
            let v = Vector3::new(rng.normal(), rng.normal(), rng.normal());
            v / v.norm()
        };
        for _ in 0..200 {
            push(1, Vector3::new(0.0, 0.0, 0.9) + sphere(rng) * 0.1);
            push(3, Vector3::new(0.43, 0.0, 0.0) + sphere(rng) * 0.06);
            // the cylinder's rims, rotated about y by 1.5708
            let a = rng.range(0.0, std::f64::consts::TAU);
            let z = if rng.uniform() < 0.5 { -0.25 } else { 0.25 };
            // the URDF's own rpy value, not pi/2
            #[allow(clippy::approx_constant)]
            let rot = Rotation3::from_euler_angles(0.0, 1.5708, 0.0);
            push(
                2,
                Vector3::new(0.25, 0.0, 0.0)
                    + rot * Vector3::new(0.05 * a.cos(), 0.05 * a.sin(), z),
            );
        }
        out.sort_by_key(|p| p.frame);
        out
    }

    #[test]
    fn fitted_bodies_cover_every_collision_shape_at_every_configuration() {
        let smallest = load(&opts(write("arm.urdf", ARM))).unwrap();
        let bounded = load(&UrdfOptions {
            max_excess: Some(0.01),
            ..opts(write("arm.urdf", ARM))
        })
        .unwrap();
        // the boxes cut into more pieces where one reaches more than 1 cm beyond them
        assert!(
            bounded.bodies.len() > smallest.bodies.len() + 2,
            "{} bodies bounded, {} not",
            bounded.bodies.len(),
            smallest.bodies.len()
        );
        for u in [smallest, bounded] {
            covers_every_shape(&u);
        }
    }

    fn covers_every_shape(u: &UrdfRobot) {
        assert_eq!(u.joint_names, ["lift", "shoulder", "elbow"]);
        let robot = Robot::<3>::new(Model::Serial(u.serial.clone())).unwrap();
        let mut rng = crate::rng::SplitMix::new(3);
        let samples = surface_samples(&mut rng);
        let shapes = Robot::<3>::new(Model::Serial(
            Serial::new("shapes", vec![], u.serial.joints().to_vec(), samples).unwrap(),
        ))
        .unwrap();
        let mut body_pts = vec![Vector3::zeros(); robot.edge_points()];
        let mut shape_pts = vec![Vector3::zeros(); shapes.edge_points()];
        for _ in 0..200 {
            let q = Config::new(
                Vector3::zeros(),
                vec![
                    rng.range(0.0, 0.3),
                    rng.range(-1.0, 1.0),
                    rng.range(-2.0, 2.0),
                ],
            );
            robot.positions(&q, &mut body_pts);
            shapes.positions(&q, &mut shape_pts);
            for p in &shape_pts {
                let inside = u
                    .bodies
                    .iter()
                    .any(|b| seg_dist(p, &body_pts[b.a], &body_pts[b.b]) <= b.radius + 1e-9);
                assert!(inside, "{p:?} is outside every body at {:?}", q.joints);
            }
        }
        // the tall torso gets a capsule of its own: far tighter than a sphere around it
        let torso = u.bodies.iter().map(|b| b.radius).fold(0.0, f64::max);
        assert!(torso < 0.3, "largest body radius {torso}");
    }

    #[test]
    fn a_max_excess_that_is_not_a_positive_length_is_refused() {
        for e in [f64::NAN, 0.0, -0.01, f64::INFINITY] {
            let err = load(&UrdfOptions {
                max_excess: Some(e),
                ..opts(write("arm_excess.urdf", ARM))
            })
            .unwrap_err()
            .to_string();
            assert!(err.contains("robot.max_excess"), "{err}");
        }
    }

    fn error_of(name: &str, text: &str) -> String {
        let f = write(name, text);
        let e = load(&opts(f.clone())).unwrap_err().to_string();
        assert!(e.contains(&f.display().to_string()), "{e}");
        e
    }

    #[test]
    fn malformed_files_are_errors_naming_the_element() {
        let e = error_of(
            "x.urdf",
            &ARM.replace(
                "<link name=\"hand\">",
                "<xacro:property name=\"a\" value=\"1\"/><link name=\"hand\">",
            ),
        );
        assert!(e.contains("xacro"), "{e}");
        let e = error_of(
            "missing.urdf",
            &ARM.replace("<child link=\"fore\"/>", "<child link=\"forearm\"/>"),
        );
        assert!(
            e.contains("joint \"elbow\"") && e.contains("\"forearm\""),
            "{e}"
        );
        let e = error_of(
            "loop.urdf",
            &ARM.replace(
                "</robot>",
                r#"<joint name="back" type="fixed"><parent link="hand"/><child link="torso"/></joint></robot>"#,
            ),
        );
        assert!(e.contains("torso") && e.contains("loop"), "{e}");
        let e = error_of(
            "mimic.urdf",
            &ARM.replace(
                "<axis xyz=\"0 0 1\"/><limit lower=\"-2\"",
                "<axis xyz=\"0 0 1\"/><mimic joint=\"shoulder\"/><limit lower=\"-2\"",
            ),
        );
        assert!(e.contains("joint \"elbow\"") && e.contains("mimic"), "{e}");
        let e = error_of(
            "mesh.urdf",
            &ARM.replace(
                "<sphere radius=\"0.06\"/>",
                "<mesh filename=\"package://nowhere/hand.stl\"/>",
            ),
        );
        assert!(
            e.contains("link \"hand\" collision 0") && e.contains("nowhere"),
            "{e}"
        );
        let e = error_of(
            "obj.urdf",
            &ARM.replace("<sphere radius=\"0.06\"/>", "<mesh filename=\"hand.obj\"/>"),
        );
        assert!(e.contains("hand.obj"), "{e}");
        let e = error_of(
            "limits.urdf",
            &ARM.replace("lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\""),
        );
        assert!(
            e.contains("joint \"shoulder\"") && e.contains("limit"),
            "{e}"
        );
        write("tri.obj", "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nf 1 2 3\n");
        for scale in ["nan 1 1", "1 0 1", "1 -1 1"] {
            let e = error_of(
                "scale.urdf",
                &ARM.replace(
                    "<sphere radius=\"0.06\"/>",
                    &format!("<mesh filename=\"tri.obj\" scale=\"{scale}\"/>"),
                ),
            );
            assert!(e.contains("mesh scale"), "{scale}: {e}");
        }
        // an OBJ collision mesh loads
        let f = write(
            "obj_ok.urdf",
            &ARM.replace("<sphere radius=\"0.06\"/>", "<mesh filename=\"tri.obj\"/>"),
        );
        assert!(load(&opts(f)).is_ok());
        // nesting that would overflow a recursive parser is refused before it runs
        let deep = ARM.replace(
            "</robot>",
            &format!("{}{}</robot>", "<x>".repeat(20_000), "</x>".repeat(20_000)),
        );
        let e = error_of("deep.urdf", &deep);
        assert!(e.contains("nested more than"), "{e}");
        let e = error_of("bad.urdf", "<robot name=\"t\"><link name=");
        assert!(e.contains("not a valid URDF"), "{e}");
        let mut o = opts(write("arm2.urdf", ARM));
        o.tip_link = "gripper".into();
        let e = load(&o).unwrap_err().to_string();
        assert!(e.contains("\"gripper\""), "{e}");
        o.base_link = "hand".into();
        o.tip_link = "torso".into();
        let e = load(&o).unwrap_err().to_string();
        assert!(e.contains("not below"), "{e}");
    }

    #[test]
    fn links_without_geometry_and_off_chain_joints_outside_their_limits_are_warned() {
        let u = load(&opts(write("warn0.urdf", ARM))).unwrap();
        assert!(u.warnings.is_empty(), "{:?}", u.warnings);
        let text = ARM
            .replace(
                "<link name=\"fore\"><collision><origin xyz=\"0.2 0 0\"/><geometry><box size=\"0.4 0.08 0.08\"/></geometry></collision></link>",
                "<link name=\"fore\"><visual><geometry><box size=\"0.4 0.08 0.08\"/></geometry></visual></link>",
            )
            .replace(
                "</robot>",
                r#"<link name="head"/><joint name="tilt" type="revolute"><parent link="torso"/><child link="head"/><axis xyz="0 1 0"/><limit lower="0.2" upper="1" velocity="1" effort="1"/></joint></robot>"#,
            );
        let u = load(&opts(write("warn1.urdf", &text))).unwrap();
        assert_eq!(u.warnings.len(), 2, "{:?}", u.warnings);
        assert!(u.warnings[0].contains("\"fore\"") && u.warnings[0].contains("no <collision>"));
        assert!(u.warnings[1].contains("\"tilt\"") && u.warnings[1].contains("outside its limits"));
    }

    #[test]
    fn joint_limits_rates_and_radius_override() {
        let mut o = opts(write("arm3.urdf", ARM));
        o.radius = Some(0.02);
        let u = load(&o).unwrap();
        assert!(u.bodies.iter().all(|b| b.radius == 0.02));
        assert_eq!(u.velocity_limits, [0.1, 1.0, 1.0]);
        let r = Robot::<3>::new(Model::Serial(u.serial)).unwrap();
        assert_eq!(r.joint_limits(0), [0.0, 0.3]);
        assert_eq!(r.joint_limits(2), [-2.0, 2.0]);
        assert_eq!(r.joint_rate_limit(0), 0.1);
        o.base = BaseModel::DiffDrive;
        let u = load(&o).unwrap();
        assert_eq!(u.joint_names[0], "base_yaw");
        let r = Robot::<3>::new(Model::Serial(u.serial)).unwrap();
        assert_eq!(r.base_drive(), crate::kinematics::BaseDrive::Unicycle);
        assert_eq!(r.inputs(), 1 + r.joint_count());
        o.base = BaseModel::HolonomicYaw;
        o.radius = None;
        let u = load(&o).unwrap();
        assert_eq!(u.joint_names[0], "base_yaw");
        let r = Robot::<3>::new(Model::Serial(u.serial)).unwrap();
        assert_eq!(r.inputs(), 2 + 4);
    }
}
