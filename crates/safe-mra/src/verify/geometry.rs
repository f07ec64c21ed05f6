//! The verifier's own view of a URDF robot: its own forward kinematics from the URDF's joint
//! tree and the **true collision geometry** (every `<collision>` element: a box's corners, a
//! cylinder's circumscribed 16-gon prism, a sphere or capsule as a point or segment with its
//! radius, a mesh as its vertices, i.e. its convex hull), never the fitted bodies the
//! controller keeps in its safe sets. It shares no kinematics with the planner or the
//! controller: the chain model, the fitted capsules, the edge points and the acceleration
//! bounds are not used here. (It reads mesh files with the same reader, [`mesh`].)
//!
//! # Forward kinematics
//! `base_link` is placed at the recorded base position (and turned by the recorded `base_yaw`
//! about z); every other link is reached through the joint tree, down a joint
//! `T_child = T_parent O_j M_j(q_j)` and up one `T_parent = T_child (O_j M_j(q_j))^-1`, with
//! `O_j` the joint's `<origin>` and `M_j` a rotation about (revolute, continuous) or a
//! translation along (prismatic) its axis. A joint the recorded configuration does not name
//! is held at 0 (as the robot holds it), a `<mimic>` joint follows its master.
//!
//! # Clearance
//! An element's clearance to an obstacle is `dist(conv(element), conv(obstacle)) - radius`,
//! the distance a certified lower bound ([`hull_pair_distance`]); a certified distance of 0
//! (contact or overlap) is a collision, reported as a clearance of `-max(radius, 1e-9)` (the
//! depth is not measured). A bounding sphere per element is the broad phase: its gap, itself a
//! lower bound, stands for the clearance where it exceeds the cutoff (0.25 m in runs), so
//! clearances above the cutoff are lower bounds, below it exact.
//!
//! # Between samples
//! With `u` held the configuration moves linearly between two samples `q_a -> q_b`. A point of
//! element `e` then travels at most `s_e = |Δbase| + Σ_j |Δq_j| R_je` (`R_je` bounds the
//! distance from joint `j` to any point of `e` whatever the configuration: the lengths of the
//! joint origins between them, the prismatic strokes, and `e`'s own extent), so its clearance
//! at any time is at least `(c_a + c_b - s_e) / 2` (clearance is 1-Lipschitz and the point is
//! within `t` of `x_a` and `s_e - t` of `x_b` along its path). For a pair of elements the
//! distance between them counts only the joints on one element's path and not the other's (a
//! rigid motion of both, the base's included, does not change it). Where that bound is negative
//! the interval is bisected (the clearance at the midpoint computed exactly), to a depth of
//! [`MAX_BISECTIONS`]; a bound still negative there is reported as it is: not certified.

use super::hull_pair_distance;
use crate::import::mesh;
use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Bisections of one step at most (1,024 sub-intervals). Only an item whose bound is negative
/// is bisected, and each level halves its travel: a body passing 0.1 mm from a shelf at a
/// centimetre a step needs about 50 sub-intervals (at 64, two of the 700 Panda runs with the
/// benchmark's speeds were not certified).
pub const MAX_BISECTIONS: usize = 10;

/// The clearance reported for an element that touches or overlaps an obstacle (m, negated):
/// a certified distance of 0 is a contact, and its depth is not measured.
const CONTACT: f64 = 1e-9;

/// Sides of the polygon circumscribing a cylinder's circles.
const CYLINDER_SIDES: usize = 16;

/// One collision element in its link's frame: the convex hull of `vertices`, swept by
/// `radius`.
#[derive(Clone, Debug)]
struct Element {
    link: usize,
    vertices: Vec<Vector3<f64>>,
    radius: f64,
    /// bounding sphere in the link frame
    centre: Vector3<f64>,
    extent: f64,
    /// `link name collision k`, for reports
    name: String,
}

#[derive(Clone, Debug)]
enum Motion {
    Fixed,
    Revolute(Unit<Vector3<f64>>),
    Prismatic(Unit<Vector3<f64>>),
}

#[derive(Clone, Debug)]
struct TreeJoint {
    parent: usize,
    child: usize,
    origin: Isometry3<f64>,
    motion: Motion,
    /// where its value comes from: the recorded coordinate, a master joint, or nothing (0)
    source: Source,
    /// position limits (prismatic strokes bound the reach)
    stroke: f64,
}

#[derive(Clone, Copy, Debug)]
enum Source {
    Held,
    Coordinate(usize),
    Mimic {
        master: usize,
        multiplier: f64,
        offset: f64,
    },
}

/// A URDF robot as the verifier sees it.
#[derive(Clone, Debug)]
pub struct TrueGeometry {
    links: Vec<String>,
    base: usize,
    /// joints in the order a walk from `base_link` meets them: (joint, walking down?)
    order: Vec<(usize, bool)>,
    joints: Vec<TreeJoint>,
    elements: Vec<Element>,
    /// the recorded coordinate of the base's yaw, if any
    yaw: Option<usize>,
    /// per element, per joint on its path (joint index, reach bound `R_je`)
    reach: Vec<Vec<(usize, f64)>>,
    /// per element, reach bound from `base_link`'s origin (for the yaw)
    base_reach: Vec<f64>,
    /// element pairs checked against each other (self-collision)
    self_pairs: Vec<(usize, usize)>,
    /// without an SRDF, pairs in contact at the first sample are exempt too
    exempt_at_start: bool,
    /// the base is a unicycle: it moves on arcs between samples ([`TrueGeometry::with_unicycle`])
    unicycle: bool,
    /// the floor's height, if the robot stands on one ([`TrueGeometry::with_floor`])
    floor: Option<f64>,
    /// per element: its link is carried by the base at a fixed height (exempt from the floor)
    on_floor: Vec<bool>,
}

/// A URDF `<origin>` as an isometry. (The importer has the same three lines; the verifier
/// keeps its own on purpose: it shares no code with what it checks.)
fn pose(p: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = p.xyz.0;
    let [r, pi, ya] = p.rpy.0;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, pi, ya),
    )
}

fn box_vertices(half: Vector3<f64>, t: &Isometry3<f64>, out: &mut Vec<Vector3<f64>>) {
    for m in 0..8 {
        let c = Vector3::from_fn(|k, _| if m >> k & 1 == 1 { half[k] } else { -half[k] });
        out.push((t * Point3::from(c)).coords);
    }
}

impl TrueGeometry {
    /// The robot of URDF `text` (`file` names it and locates relative meshes), with
    /// `base_link` at the recorded base and `coordinates` the names of the recorded joint
    /// coordinates in order (`base_yaw` for the base's yaw).
    pub fn from_urdf(
        text: &str,
        file: &Path,
        base_link: &str,
        package_dirs: &[PathBuf],
        coordinates: &[String],
        disabled: Option<&[(String, String)]>,
    ) -> Result<Self, String> {
        crate::input::check_xml_depth(text, crate::input::MAX_XML_DEPTH)?;
        let robot =
            urdf_rs::read_from_string(text).map_err(|e| format!("not a valid URDF: {e}"))?;
        let links: Vec<String> = robot.links.iter().map(|l| l.name.clone()).collect();
        let index: HashMap<&str, usize> = links
            .iter()
            .enumerate()
            .map(|(i, n)| (n.as_str(), i))
            .collect();
        let base = *index
            .get(base_link)
            .ok_or_else(|| format!("base_link {base_link:?} is not a link"))?;
        let jindex: HashMap<&str, usize> = robot
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| (j.name.as_str(), i))
            .collect();
        let mut joints = Vec::with_capacity(robot.joints.len());
        for j in &robot.joints {
            let parent = *index
                .get(j.parent.link.as_str())
                .ok_or_else(|| format!("joint {:?}: no parent link", j.name))?;
            let child = *index
                .get(j.child.link.as_str())
                .ok_or_else(|| format!("joint {:?}: no child link", j.name))?;
            let axis = Vector3::from(j.axis.xyz.0);
            let unit = || {
                Unit::try_new(axis, 1e-12).ok_or_else(|| format!("joint {:?}: zero axis", j.name))
            };
            let motion = match j.joint_type {
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                    Motion::Revolute(unit()?)
                }
                urdf_rs::JointType::Prismatic => Motion::Prismatic(unit()?),
                _ => Motion::Fixed,
            };
            let source = match (&j.mimic, coordinates.iter().position(|c| *c == j.name)) {
                (_, Some(k)) => Source::Coordinate(k),
                (Some(m), None) => match jindex.get(m.joint.as_str()) {
                    Some(&master) => Source::Mimic {
                        master,
                        multiplier: m.multiplier.unwrap_or(1.0),
                        offset: m.offset.unwrap_or(0.0),
                    },
                    None => Source::Held,
                },
                _ => Source::Held,
            };
            let stroke = match motion {
                Motion::Prismatic(_) => j.limit.lower.abs().max(j.limit.upper.abs()),
                _ => 0.0,
            };
            joints.push(TreeJoint {
                parent,
                child,
                origin: pose(&j.origin),
                motion,
                source,
                stroke: if stroke.is_finite() {
                    stroke
                } else {
                    f64::INFINITY
                },
            });
        }
        // a walk over the tree from base_link, down and up
        let mut order = Vec::new();
        let mut seen = vec![false; links.len()];
        seen[base] = true;
        let mut stack = vec![base];
        // per link: the joints on its path from base_link
        let mut path: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
        while let Some(l) = stack.pop() {
            for (k, j) in joints.iter().enumerate() {
                let (next, down) = if j.parent == l {
                    (j.child, true)
                } else if j.child == l {
                    (j.parent, false)
                } else {
                    continue;
                };
                if seen[next] {
                    continue;
                }
                seen[next] = true;
                order.push((k, down));
                let mut p = path[l].clone();
                p.push(k);
                path[next] = p;
                stack.push(next);
            }
        }
        // the elements
        let mut elements = Vec::new();
        for (li, link) in robot.links.iter().enumerate() {
            if !seen[li] {
                continue; // not connected to base_link: not part of this robot
            }
            for (k, c) in link.collision.iter().enumerate() {
                let t = pose(&c.origin);
                let name = format!("link {:?} collision {k}", link.name);
                let mut v = Vec::new();
                let mut radius = 0.0;
                match &c.geometry {
                    urdf_rs::Geometry::Box { size } => {
                        box_vertices(Vector3::from(size.0) * 0.5, &t, &mut v)
                    }
                    urdf_rs::Geometry::Cylinder { radius: r, length } => {
                        // the circumscribed polygon holds the circle
                        let rc = r / (std::f64::consts::PI / CYLINDER_SIDES as f64).cos();
                        for s in 0..CYLINDER_SIDES {
                            let a = std::f64::consts::TAU * s as f64 / CYLINDER_SIDES as f64;
                            for z in [-length / 2.0, length / 2.0] {
                                let p = Point3::new(rc * a.cos(), rc * a.sin(), z);
                                v.push((t * p).coords);
                            }
                        }
                    }
                    urdf_rs::Geometry::Capsule { radius: r, length } => {
                        for z in [-length / 2.0, length / 2.0] {
                            v.push((t * Point3::new(0.0, 0.0, z)).coords);
                        }
                        radius = *r;
                    }
                    urdf_rs::Geometry::Sphere { radius: r } => {
                        v.push(t.translation.vector);
                        radius = *r;
                    }
                    urdf_rs::Geometry::Mesh { filename, scale } => {
                        let path = crate::import::urdf::resolve_mesh(filename, file, package_dirs)
                            .map_err(|e| format!("{name}: {e}"))?;
                        let s = scale.as_ref().map_or([1.0; 3], |s| s.0);
                        if !s.iter().all(|x| x.is_finite() && *x > 0.0) {
                            return Err(format!("{name}: mesh scale {s:?} must be positive"));
                        }
                        for p in mesh::vertices(&path)? {
                            let p = Point3::new(p.x * s[0], p.y * s[1], p.z * s[2]);
                            v.push((t * p).coords);
                        }
                        radius = 1e-6; // f32 rounding of mesh files
                    }
                }
                if v.is_empty() || !v.iter().all(|p| p.iter().all(|x| x.is_finite())) {
                    return Err(format!("{name}: no finite geometry"));
                }
                if !(radius >= 0.0 && f64::is_finite(radius)) {
                    return Err(format!("{name}: radius {radius}"));
                }
                let centre = v.iter().sum::<Vector3<f64>>() / v.len() as f64;
                let extent = v.iter().map(|p| (p - centre).norm()).fold(0.0, f64::max) + radius;
                elements.push(Element {
                    link: li,
                    vertices: v,
                    radius,
                    centre,
                    extent,
                    name,
                });
            }
        }
        // reach bounds: from each joint on an element's path to any point of the element
        let mut reach = Vec::with_capacity(elements.len());
        let mut base_reach = Vec::with_capacity(elements.len());
        for e in &elements {
            let p = &path[e.link];
            let own = e.centre.norm() + e.extent;
            let mut per = Vec::with_capacity(p.len());
            for (i, &j) in p.iter().enumerate() {
                let after: f64 = p[i + 1..]
                    .iter()
                    .map(|&k| joints[k].origin.translation.vector.norm() + joints[k].stroke)
                    .sum();
                per.push((
                    j,
                    after + joints[j].origin.translation.vector.norm() + joints[j].stroke + own,
                ));
            }
            let all: f64 = p
                .iter()
                .map(|&k| joints[k].origin.translation.vector.norm() + joints[k].stroke)
                .sum();
            base_reach.push(all + own);
            reach.push(per);
        }
        // self-collision pairs: elements of different links, except the SRDF's disabled pairs
        // or, without an SRDF, links joined by a joint (and, later, pairs touching at the start)
        let mut allowed = std::collections::HashSet::new();
        match disabled {
            Some(pairs) => {
                for (a, b) in pairs {
                    if let (Some(&i), Some(&j)) = (index.get(a.as_str()), index.get(b.as_str())) {
                        allowed.insert((i.min(j), i.max(j)));
                    }
                }
            }
            None => {
                for j in &joints {
                    allowed.insert((j.parent.min(j.child), j.parent.max(j.child)));
                }
            }
        }
        let mut self_pairs = Vec::new();
        for a in 0..elements.len() {
            for b in a + 1..elements.len() {
                let (la, lb) = (elements[a].link, elements[b].link);
                if la != lb && !allowed.contains(&(la.min(lb), la.max(lb))) {
                    self_pairs.push((a, b));
                }
            }
        }
        Ok(TrueGeometry {
            links,
            base,
            order,
            joints,
            elements,
            yaw: coordinates.iter().position(|c| c == "base_yaw"),
            reach,
            base_reach,
            self_pairs,
            exempt_at_start: disabled.is_none(),
            unicycle: false,
            floor: None,
            on_floor: Vec::new(),
        })
    }

    /// The same robot standing on a floor at height `level`: every element but those of
    /// `base_link` and the links joined to it through fixed joints only (which may reach below
    /// the floor they stand on) is checked against the half space below it like an obstacle
    /// (reported with the obstacles, index one past the last).
    pub fn with_floor(mut self, level: f64) -> Self {
        let mut carried = vec![false; self.links.len()];
        carried[self.base] = true;
        for &(k, down) in &self.order {
            let j = &self.joints[k];
            let (from, to) = if down {
                (j.parent, j.child)
            } else {
                (j.child, j.parent)
            };
            if carried[from]
                && (matches!(j.motion, Motion::Fixed) || matches!(j.source, Source::Held))
            {
                carried[to] = true;
            }
        }
        self.on_floor = self.elements.iter().map(|e| carried[e.link]).collect();
        self.floor = Some(level);
        self
    }

    /// The same robot on a two-wheeled base: between two samples the base moves on the
    /// unicycle's arc (constant speed and turn rate), not on the chord. The arc's length is
    /// `|chord| phi / sin(phi)` with `phi` half the recorded yaw change, which bounds the
    /// travel; its midpoint is where bisection looks. The chord of such an arc lies along the
    /// mean heading, which [`GeometryChecker::check`] checks (`sideways_steps`): a base that
    /// moved sideways broke the assumption, and the run is not verified.
    pub fn with_unicycle(mut self) -> Self {
        self.unicycle = true;
        self
    }

    /// The base's path between two samples: its length and its midpoint (straight, or the
    /// unicycle's arc, see [`with_unicycle`](Self::with_unicycle)).
    fn base_path(
        &self,
        da: &Vector3<f64>,
        db: &Vector3<f64>,
        qa: &[f64],
        qb: &[f64],
    ) -> (f64, Vector3<f64>) {
        let chord = db - da;
        let yaw = match self.yaw {
            Some(i) if self.unicycle => Some((qa[i], qb[i] - qa[i])),
            _ => None,
        };
        let Some((yaw_a, turn)) = yaw else {
            return (chord.norm(), (da + db) * 0.5);
        };
        let sinc = |x: f64| {
            if x.abs() < 1e-6 {
                1.0 - x * x / 6.0
            } else {
                x.sin() / x
            }
        };
        let phi = 0.5 * turn;
        if phi.abs() >= std::f64::consts::FRAC_PI_2 {
            // more than half a turn in one step: the samples do not fix the arc
            return (f64::INFINITY, (da + db) * 0.5);
        }
        let mean = yaw_a + phi;
        let along = chord.x * mean.cos() + chord.y * mean.sin();
        // signed arc length, and the arc's point at half time: a chord of half the turn
        let arc = along / sinc(phi);
        let half = 0.5 * arc * sinc(0.5 * phi);
        let dir = yaw_a + 0.5 * phi;
        let mid = da + Vector3::new(half * dir.cos(), half * dir.sin(), 0.5 * chord.z);
        (arc.abs().max(chord.norm()), mid)
    }

    /// A bound on how much the distance between elements `a` and `b` changes from `q_a` to
    /// `q_b` (straight in configuration space). The distance between two bodies does not change
    /// under a rigid motion of both, and the base's motion and every joint on both elements'
    /// paths from `base_link` (the path to their lowest common link) move both rigidly. So only
    /// the joints on one path and not the other count, each with its reach bound: `sum_j
    /// |dq_j| R_je` over the two paths' difference.
    fn pair_motion_bound(&self, terms: &[(usize, f64)], m: &StepMotion) -> f64 {
        // NaN stays NaN (the interval bound then fails closed)
        if !m.finite {
            return f64::NAN;
        }
        joint_travel(terms, m)
    }

    /// How far the base moved across its mean heading between two samples (m): 0 for a
    /// unicycle's arc.
    pub fn sideways(&self, da: &Vector3<f64>, db: &Vector3<f64>, qa: &[f64], qb: &[f64]) -> f64 {
        match self.yaw {
            Some(i) => {
                let mean = 0.5 * (qa[i] + qb[i]);
                let c = db - da;
                (-c.x * mean.sin() + c.y * mean.cos()).abs()
            }
            None => 0.0,
        }
    }

    /// The index of link `name` in [`link_poses`](Self::link_poses)' output.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l == name)
    }

    /// The pairs of link names joined by a joint of the file (any type): without an SRDF, the
    /// pairs both the verifier and the controller leave out of self-collision.
    pub fn joined_links(&self) -> Vec<(String, String)> {
        self.joints
            .iter()
            .map(|j| (self.links[j.parent].clone(), self.links[j.child].clone()))
            .collect()
    }

    /// The number of collision elements.
    pub fn element_count(&self) -> usize {
        self.elements.len()
    }

    /// The name of element `e`.
    pub fn element_name(&self, e: usize) -> &str {
        &self.elements[e].name
    }

    /// Element `e` as the verifier holds it: its link (an index into
    /// [`link_poses`](Self::link_poses)' output), the vertices in that link's frame whose
    /// convex hull it is, and the radius that hull is swept by.
    pub fn element(&self, e: usize) -> (usize, &[Vector3<f64>], f64) {
        let el = &self.elements[e];
        (el.link, &el.vertices, el.radius)
    }

    /// The name of link `l` (an index into [`link_poses`](Self::link_poses)' output).
    pub fn link_name(&self, l: usize) -> &str {
        &self.links[l]
    }

    fn joint_value(&self, k: usize, q: &[f64]) -> f64 {
        match self.joints[k].source {
            Source::Held => 0.0,
            Source::Coordinate(i) => q.get(i).copied().unwrap_or(f64::NAN),
            Source::Mimic {
                master,
                multiplier,
                offset,
            } => match self.joints[master].source {
                Source::Coordinate(i) => {
                    q.get(i).copied().unwrap_or(f64::NAN) * multiplier + offset
                }
                _ => offset,
            },
        }
    }

    /// Every link's world pose at base position `base` and joint coordinates `q`.
    pub fn link_poses(&self, base: &Vector3<f64>, q: &[f64], out: &mut Vec<Isometry3<f64>>) {
        out.clear();
        out.resize(self.links.len(), Isometry3::identity());
        let yaw = self.yaw.map_or(0.0, |i| q[i]);
        out[self.base] = Isometry3::from_parts(
            Translation3::from(*base),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
        );
        for &(k, down) in &self.order {
            let j = &self.joints[k];
            let v = self.joint_value(k, q);
            let m = match &j.motion {
                Motion::Fixed => Isometry3::identity(),
                Motion::Revolute(a) => Isometry3::from_parts(
                    Translation3::identity(),
                    UnitQuaternion::from_axis_angle(a, v),
                ),
                Motion::Prismatic(a) => Isometry3::from_parts(
                    Translation3::from(a.into_inner() * v),
                    UnitQuaternion::identity(),
                ),
            };
            let t = j.origin * m;
            if down {
                out[j.child] = out[j.parent] * t;
            } else {
                out[j.parent] = out[j.child] * t.inverse();
            }
        }
    }

    /// The joints whose motion moves element `e` (joint, reach bound `R_je`): its travel
    /// bound's terms (module docs).
    fn element_terms(&self, e: usize) -> Vec<(usize, f64)> {
        self.reach[e].clone()
    }

    /// The joints whose motion changes the distance between elements `a` and `b`: those on
    /// one element's path from `base_link` and not on the other's (see
    /// [`pair_motion_bound`](Self::pair_motion_bound)).
    fn pair_terms(&self, a: usize, b: usize) -> Vec<(usize, f64)> {
        let (ra, rb) = (&self.reach[a], &self.reach[b]);
        let mut out = Vec::new();
        for (mine, other) in [(ra, rb), (rb, ra)] {
            out.extend(
                mine.iter()
                    .filter(|&&(k, _)| !other.iter().any(|&(j, _)| j == k)),
            );
        }
        out
    }

    /// The straight configuration-space step from `(base_a, q_a)` to `(base_b, q_b)`, as the
    /// travel bounds need it: the base's path length, the yaw's change and every joint's.
    fn step_motion(
        &self,
        da: &Vector3<f64>,
        db: &Vector3<f64>,
        qa: &[f64],
        qb: &[f64],
        out: &mut StepMotion,
    ) {
        out.base = self.base_path(da, db, qa, qb).0;
        out.yaw = self.yaw.map_or(0.0, |i| (qb[i] - qa[i]).abs());
        out.joints.clear();
        out.joints.extend(
            (0..self.joints.len())
                .map(|k| (self.joint_value(k, qb) - self.joint_value(k, qa)).abs()),
        );
        out.finite = qa.iter().chain(qb).all(|v| v.is_finite());
    }

    /// A bound on how far any point of element `e` (its joints `terms`) travels over the step
    /// `m` (module docs).
    fn element_travel(&self, e: usize, terms: &[(usize, f64)], m: &StepMotion) -> f64 {
        let mut s = m.base;
        if self.yaw.is_some() {
            s += m.yaw * self.base_reach[e];
        }
        s + joint_travel(terms, m)
    }
}

/// How a straight configuration-space step moves the robot ([`TrueGeometry::step_motion`]).
#[derive(Clone, Debug, Default)]
struct StepMotion {
    /// the base's path length (m)
    base: f64,
    /// `|yaw_b - yaw_a|`
    yaw: f64,
    /// per joint: `|q_b - q_a|`
    joints: Vec<f64>,
    /// every coordinate of both ends finite
    finite: bool,
}

/// `sum |dq_k| R_k` over the joints `terms` of a travel bound.
fn joint_travel(terms: &[(usize, f64)], m: &StepMotion) -> f64 {
    let mut s = 0.0;
    for &(k, r) in terms {
        let d = m.joints[k];
        if d > 0.0 {
            s += d * r;
        }
    }
    s
}

/// An obstacle as the geometry check sees it: vertices and bounding box.
#[derive(Clone, Debug)]
pub struct GeometryObstacle {
    vertices: Vec<Vector3<f64>>,
    lo: Vector3<f64>,
    hi: Vector3<f64>,
}

impl GeometryObstacle {
    /// From the obstacle's raw vertices.
    pub fn new(vertices: Vec<Vector3<f64>>) -> Self {
        let lo = vertices
            .iter()
            .fold(Vector3::repeat(f64::INFINITY), |a, v| a.inf(v));
        let hi = vertices
            .iter()
            .fold(Vector3::repeat(f64::NEG_INFINITY), |a, v| a.sup(v));
        GeometryObstacle { vertices, lo, hi }
    }
}

/// What the geometry check found.
#[derive(Clone, Debug, PartialEq)]
pub struct GeometryVerdict {
    /// The smallest clearance of any element at any sample (negative: penetration).
    pub min_clearance: f64,
    /// The certified lower bound between samples (module docs).
    pub min_clearance_continuous: f64,
    /// Samples where some element meets some obstacle.
    pub colliding_steps: usize,
    /// Where the smallest sample clearance was: (step, element name, obstacle).
    pub worst: Option<(usize, String, usize)>,
    /// Samples where two elements of the robot that may not touch (not disabled by the SRDF;
    /// without one, not joined by a joint and not touching at the start) meet.
    pub self_collision_steps: usize,
    /// The smallest clearance between such a pair at the samples (infinite: no pair).
    pub min_self_clearance: f64,
    /// Its certified lower bound between samples.
    pub min_self_clearance_continuous: f64,
    /// The element pairs checked.
    pub self_pairs: usize,
    /// Steps where a unicycle's base moved more than [`SIDEWAYS_TOLERANCE`] across its mean
    /// heading: motion it cannot drive, and outside the arcs the travel bound assumes.
    pub sideways_steps: usize,
    /// The largest such sideways motion (m).
    pub max_sideways: f64,
}

/// How far across its mean heading a unicycle's base may move in one step (m): rounding.
pub const SIDEWAYS_TOLERANCE: f64 = 1e-9;

/// One thing whose clearance is tracked: an element against every obstacle, or a pair of
/// elements against each other.
#[derive(Clone, Copy, Debug)]
enum Item {
    Element(usize),
    Pair(usize, usize),
}

/// The geometry check of one run, step by step.
///
/// Each item's clearance is computed exactly where it matters and bounded cheaply elsewhere,
/// always from below: the broad phase (bounding spheres) where it exceeds the cutoff, and
/// between exact evaluations the last exact value less the travel bound since (clearance is
/// 1-Lipschitz in every point's position), refreshed whenever that bound falls below the
/// refresh level. Bisection between samples runs per item.
#[derive(Clone, Debug)]
pub struct GeometryChecker<'a> {
    geometry: &'a TrueGeometry,
    obstacles: &'a [GeometryObstacle],
    items: Vec<Item>,
    /// per item: the joints of its travel bound (joint, reach)
    terms: Vec<Vec<(usize, f64)>>,
    /// the step being checked (scratch), and each item's travel bound over it
    motion: StepMotion,
    travels: Vec<f64>,
    /// per item: a certified lower bound at the last sample
    last: Vec<f64>,
    /// per item: the bound carried forward (exact value less travel since)
    carried: Vec<f64>,
    poses: Vec<Isometry3<f64>>,
    world: Vec<Vector3<f64>>,
    world_b: Vec<Vector3<f64>>,
    verdict: GeometryVerdict,
    cutoff: f64,
    started: bool,
    prev: Option<(Vector3<f64>, Vec<f64>)>,
    /// the last sample: smallest obstacle clearance, smallest self clearance and its pair
    sample: (f64, f64, Option<(usize, usize)>),
}

impl<'a> GeometryChecker<'a> {
    /// A check of `geometry` against `obstacles`; clearances beyond `cutoff` are taken from
    /// the broad phase (a lower bound) without the exact distance.
    pub fn new(geometry: &'a TrueGeometry, obstacles: &'a [GeometryObstacle], cutoff: f64) -> Self {
        let mut items: Vec<Item> = (0..geometry.elements.len()).map(Item::Element).collect();
        items.extend(geometry.self_pairs.iter().map(|&(a, b)| Item::Pair(a, b)));
        let n = items.len();
        let terms = items
            .iter()
            .map(|i| match *i {
                Item::Element(e) => geometry.element_terms(e),
                Item::Pair(a, b) => geometry.pair_terms(a, b),
            })
            .collect();
        GeometryChecker {
            geometry,
            obstacles,
            items,
            terms,
            motion: StepMotion::default(),
            travels: vec![0.0; n],
            last: vec![f64::NAN; n],
            carried: vec![f64::NEG_INFINITY; n],
            poses: Vec::new(),
            world: Vec::new(),
            world_b: Vec::new(),
            verdict: GeometryVerdict {
                min_clearance: f64::INFINITY,
                min_clearance_continuous: f64::INFINITY,
                colliding_steps: 0,
                worst: None,
                self_collision_steps: 0,
                min_self_clearance: f64::INFINITY,
                min_self_clearance_continuous: f64::INFINITY,
                self_pairs: geometry.self_pairs.len(),
                sideways_steps: 0,
                max_sideways: 0.0,
            },
            cutoff,
            started: false,
            prev: None,
            sample: (f64::INFINITY, f64::INFINITY, None),
        }
    }

    fn place(&self, e: usize, out: &mut Vec<Vector3<f64>>) -> Vector3<f64> {
        let el = &self.geometry.elements[e];
        let t = &self.poses[el.link];
        out.clear();
        out.extend(el.vertices.iter().map(|v| (t * Point3::from(*v)).coords));
        (t * Point3::from(el.centre)).coords
    }

    /// The clearance of `item` at the poses in `self.poses` (a certified lower bound; exact
    /// below the cutoff), and the obstacle of an element's smallest.
    fn clearance(&mut self, item: Item) -> (f64, usize) {
        let g = self.geometry;
        let mut world = std::mem::take(&mut self.world);
        let out = match item {
            Item::Element(e) => {
                let el = &g.elements[e];
                let c = {
                    let t = &self.poses[el.link];
                    (t * Point3::from(el.centre)).coords
                };
                if !c.iter().all(|v| v.is_finite()) {
                    (f64::NEG_INFINITY, 0)
                } else {
                    let mut placed = false;
                    let mut best = (f64::INFINITY, 0);
                    for (oi, o) in self.obstacles.iter().enumerate() {
                        let gap = (0..3)
                            .map(|k| (o.lo[k] - c[k]).max(c[k] - o.hi[k]).max(0.0).powi(2))
                            .sum::<f64>()
                            .sqrt()
                            - el.extent;
                        let lb = if gap > self.cutoff {
                            gap
                        } else {
                            if !placed {
                                self.place(e, &mut world);
                                placed = true;
                            }
                            contact_closed(hull_pair_distance(&world, &o.vertices), el.radius)
                        };
                        if lb < best.0 {
                            best = (lb, oi);
                        }
                    }
                    // the floor, for an element the base does not carry: its lowest vertex
                    // less its radius (index: one past the obstacles)
                    if let Some(level) = g.floor
                        && !g.on_floor[e]
                    {
                        let low = c[2] - el.extent - level;
                        let lb = if low > self.cutoff {
                            low
                        } else {
                            if !placed {
                                self.place(e, &mut world);
                            }
                            let z = world.iter().map(|v| v[2]).fold(f64::INFINITY, f64::min);
                            let h = z - level;
                            if h > 0.0 {
                                h - el.radius
                            } else {
                                -(el.radius.max(CONTACT))
                            }
                        };
                        if !(lb >= best.0) {
                            best = (lb, self.obstacles.len());
                        }
                    }
                    best
                }
            }
            Item::Pair(a, b) => {
                let mut wb = std::mem::take(&mut self.world_b);
                let ca = self.place(a, &mut world);
                let cb = self.place(b, &mut wb);
                let (ea, eb) = (&g.elements[a], &g.elements[b]);
                let gap = (ca - cb).norm() - ea.extent - eb.extent;
                let c = if gap > self.cutoff {
                    gap
                } else {
                    contact_closed(hull_pair_distance(&world, &wb), ea.radius + eb.radius)
                };
                self.world_b = wb;
                (c, 0)
            }
        };
        self.world = world;
        (
            if out.0.is_nan() {
                f64::NEG_INFINITY
            } else {
                out.0
            },
            out.1,
        )
    }

    /// The travel bound of item `k` over the step `m`.
    fn travel(&self, k: usize, m: &StepMotion) -> f64 {
        match self.items[k] {
            Item::Element(e) => self.geometry.element_travel(e, &self.terms[k], m),
            Item::Pair(..) => self.geometry.pair_motion_bound(&self.terms[k], m),
        }
    }

    /// Checks the sample `step` at `(base, q)`, and the motion from the previous checked
    /// sample to it (`moved`: whether the robot was commanded to move in between).
    pub fn check(&mut self, step: usize, moved: bool, base: &Vector3<f64>, q: &[f64]) {
        self.geometry.link_poses(base, q, &mut self.poses);
        let prev = self.prev.take().filter(|_| moved);
        if self.geometry.unicycle
            && let Some((pb, pq)) = &prev
        {
            let side = self.geometry.sideways(pb, base, pq, q);
            if !(side <= SIDEWAYS_TOLERANCE) {
                self.verdict.sideways_steps += 1;
            }
            self.verdict.max_sideways = self.verdict.max_sideways.max(side);
        }
        let mut now = vec![0.0; self.items.len()];
        let mut worst_element = (f64::INFINITY, 0usize, 0usize);
        let mut motion = std::mem::take(&mut self.motion);
        if let Some((pb, pq)) = &prev {
            self.geometry.step_motion(pb, base, pq, q, &mut motion);
        }
        for k in 0..self.items.len() {
            let item = self.items[k];
            // the carried bound: the last exact value less the travel since
            let carried = match &prev {
                Some(_) => {
                    self.travels[k] = self.travel(k, &motion);
                    self.carried[k] - self.travels[k]
                }
                None => f64::NEG_INFINITY,
            };
            let (c, o) = if carried > REFRESH {
                (carried, 0)
            } else {
                self.clearance(item)
            };
            self.carried[k] = c;
            now[k] = c;
            if let Item::Element(e) = item
                && c < worst_element.0
            {
                worst_element = (c, e, o);
            }
        }
        if !self.started {
            self.started = true;
            if self.geometry.exempt_at_start {
                // without an SRDF, pairs touching at the start are taken as always in contact
                let keep: Vec<bool> = self
                    .items
                    .iter()
                    .zip(&now)
                    .map(|(i, c)| matches!(i, Item::Element(_)) || *c > 0.0)
                    .collect();
                let mut it = keep.iter();
                self.items.retain(|_| *it.next().expect("one per item"));
                let mut it = keep.iter();
                self.terms.retain(|_| *it.next().expect("one per item"));
                for v in [
                    &mut now,
                    &mut self.last,
                    &mut self.carried,
                    &mut self.travels,
                ] {
                    let mut it = keep.iter();
                    v.retain(|_| *it.next().expect("one per item"));
                }
                self.verdict.self_pairs = self
                    .items
                    .iter()
                    .filter(|i| matches!(i, Item::Pair(..)))
                    .count();
            }
        }
        let (mut min_obs, mut min_self, mut pair) = (f64::INFINITY, f64::INFINITY, None);
        for (item, c) in self.items.iter().zip(&now) {
            match item {
                Item::Element(_) => min_obs = min_obs.min(*c),
                Item::Pair(a, b) => {
                    if !(*c >= min_self) {
                        min_self = *c;
                        pair = Some((*a, *b));
                    }
                }
            }
        }
        self.sample = (min_obs, min_self, pair);
        if min_obs < 0.0 {
            self.verdict.colliding_steps += 1;
        }
        if min_self < 0.0 {
            self.verdict.self_collision_steps += 1;
        }
        if min_obs < self.verdict.min_clearance {
            self.verdict.min_clearance = min_obs;
            self.verdict.worst = Some((
                step,
                self.geometry.elements[worst_element.1].name.clone(),
                worst_element.2,
            ));
        }
        self.verdict.min_self_clearance = self.verdict.min_self_clearance.min(min_self);
        if let Some((pb, pq)) = &prev {
            for k in 0..self.items.len() {
                let item = self.items[k];
                let (ends, travel) = ((pb, pq.as_slice(), self.last[k]), (base, q, now[k]));
                let bound = self.interval(k, &motion, self.travels[k], ends, travel, 0);
                match item {
                    Item::Element(_) => {
                        self.verdict.min_clearance_continuous =
                            self.verdict.min_clearance_continuous.min(bound)
                    }
                    Item::Pair(..) => {
                        self.verdict.min_self_clearance_continuous =
                            self.verdict.min_self_clearance_continuous.min(bound)
                    }
                }
            }
            // the poses of this sample again (bisection moved them)
            self.geometry.link_poses(base, q, &mut self.poses);
        }
        self.motion = motion;
        self.last = now;
        self.prev = Some((*base, q.to_vec()));
    }

    /// The certified clearance of item `k` over the straight motion `m` (its travel bound
    /// `travel`) from `(ba, qa)` (clearance `ca`) to `(bb, qb)` (`cb`), bisecting where the
    /// bound is negative.
    fn interval(
        &mut self,
        k: usize,
        m: &StepMotion,
        travel: f64,
        (ba, qa, ca): (&Vector3<f64>, &[f64], f64),
        (bb, qb, cb): (&Vector3<f64>, &[f64], f64),
        depth: usize,
    ) -> f64 {
        let bound = 0.5 * (ca + cb - travel);
        let bound = if bound.is_nan() {
            f64::NEG_INFINITY
        } else {
            bound
        };
        if bound >= 0.0 || depth >= MAX_BISECTIONS || ca < 0.0 || cb < 0.0 {
            return bound.min(ca).min(cb);
        }
        let bm = self.geometry.base_path(ba, bb, qa, qb).1;
        let qm: Vec<f64> = qa.iter().zip(qb).map(|(a, b)| 0.5 * (a + b)).collect();
        self.geometry.link_poses(&bm, &qm, &mut self.poses);
        let (cm, _) = self.clearance(self.items[k]);
        let mut left = m.clone();
        self.geometry.step_motion(ba, &bm, qa, &qm, &mut left);
        let mut right = m.clone();
        self.geometry.step_motion(&bm, bb, &qm, qb, &mut right);
        let (tl, tr) = (self.travel(k, &left), self.travel(k, &right));
        let mid = (&bm, qm.as_slice(), cm);
        let l = self.interval(k, &left, tl, (ba, qa, ca), mid, depth + 1);
        let r = self.interval(k, &right, tr, mid, (bb, qb, cb), depth + 1);
        l.min(r)
    }

    /// The last checked sample: the smallest clearance of an element to an obstacle (or the
    /// floor), the smallest clearance between a checked pair of elements, and that pair
    /// (element indices; infinite and `None` without pairs).
    pub fn sample(&self) -> (f64, f64, Option<(usize, usize)>) {
        self.sample
    }

    /// The verdict so far.
    pub fn verdict(&self) -> GeometryVerdict {
        let mut v = self.verdict.clone();
        v.min_clearance_continuous = v.min_clearance_continuous.min(v.min_clearance);
        v.min_self_clearance_continuous = v.min_self_clearance_continuous.min(v.min_self_clearance);
        v
    }
}

/// A carried lower bound above this (m) stands for the clearance; at or below it the exact
/// clearance is computed again.
const REFRESH: f64 = 0.05;

/// `d - radius` for a certified distance `d`; a distance of 0 (contact or overlap, depth not
/// measured) is a collision, `-max(radius, CONTACT)`; NaN is a collision too.
fn contact_closed(d: f64, radius: f64) -> f64 {
    if d > 0.0 {
        d - radius
    } else {
        -(radius.max(CONTACT))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A base box, a swinging arm (revolute about y at the box's top) and a forearm box at its
    /// end: swung down by pi the forearm passes through the base.
    const ARM: &str = r#"<robot name="t">
  <link name="base"><collision><origin xyz="0 0 0.25"/><geometry><box size="0.5 0.5 0.5"/></geometry></collision></link>
  <link name="arm"><collision><origin xyz="0 0 0.3"/><geometry><cylinder radius="0.05" length="0.6"/></geometry></collision></link>
  <link name="hand"><collision><geometry><sphere radius="0.08"/></geometry></collision></link>
  <joint name="swing" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0.4 0 0.6"/><axis xyz="0 1 0"/><limit lower="-4" upper="4" velocity="1" effort="1"/></joint>
  <joint name="wrist" type="fixed"><parent link="arm"/><child link="hand"/><origin xyz="0 0 0.6"/></joint>
</robot>"#;

    fn geometry(disabled: Option<&[(String, String)]>) -> TrueGeometry {
        TrueGeometry::from_urdf(
            ARM,
            Path::new("t.urdf"),
            "base",
            &[],
            &["swing".to_string()],
            disabled,
        )
        .unwrap()
    }

    /// [`ARM`] on a base that turns (`base_yaw`, then `swing`).
    fn on_a_turning_base() -> TrueGeometry {
        TrueGeometry::from_urdf(
            ARM,
            Path::new("t.urdf"),
            "base",
            &[],
            &["base_yaw".to_string(), "swing".to_string()],
            None,
        )
        .unwrap()
    }

    /// One obstacle far from everything.
    fn far_away() -> [GeometryObstacle; 1] {
        [GeometryObstacle::new(vec![
            Vector3::new(9.0, 9.0, 9.0),
            Vector3::new(9.5, 9.0, 9.0),
            Vector3::new(9.0, 9.5, 9.0),
        ])]
    }

    /// On a two-wheeled base a step along the mean heading passes, one sideways is counted;
    /// the arc's length (not the chord's) bounds the travel.
    #[test]
    fn a_unicycle_moving_sideways_is_caught_and_its_arc_bounds_the_travel() {
        let g = on_a_turning_base().with_unicycle();
        let far = far_away();
        let mut c = GeometryChecker::new(&g, &far, 0.25);
        c.check(0, false, &Vector3::zeros(), &[0.0, 0.0]);
        // an arc turning by 0.4 rad: the chord lies along the mean heading 0.2
        let chord = 0.3 * Vector3::new(0.2f64.cos(), 0.2f64.sin(), 0.0);
        c.check(1, true, &chord, &[0.4, 0.0]);
        assert_eq!(c.verdict().sideways_steps, 0);
        // the same displacement with no turn is 0.06 m sideways
        c.check(2, true, &(chord * 2.0), &[0.4, 0.0]);
        let v = c.verdict();
        assert_eq!(v.sideways_steps, 1, "{v:?}");
        assert!((v.max_sideways - 0.3 * 0.2f64.sin()).abs() < 1e-12, "{v:?}");
        // the arc is longer than its chord by phi / sin(phi)
        let (len, mid) = g.base_path(&Vector3::zeros(), &chord, &[0.0, 0.0], &[0.4, 0.0]);
        assert!((len - 0.3 * 0.2 / 0.2f64.sin()).abs() < 1e-12, "{len}");
        // the arc's midpoint: half the arc, turning by 0.1 on the way
        let half = 0.5 * len * (0.1f64.sin() / 0.1);
        assert!((mid - half * Vector3::new(0.1f64.cos(), 0.1f64.sin(), 0.0)).norm() < 1e-12);
    }

    /// Between samples a pair's distance bound counts only the joints that move one element
    /// relative to the other: the base driving both (a metre in one step) leaves a pair 5 mm
    /// apart certified at 5 mm, where adding both elements' full travel would not certify it.
    #[test]
    fn a_pair_carried_together_by_the_base_keeps_its_distance_between_samples() {
        let g = on_a_turning_base();
        let far = far_away();
        // swing the hand down until it is 2 to 8 mm from the base box
        let mut c = GeometryChecker::new(&g, &far, 0.25);
        let swing = (0..4000)
            .map(|k| k as f64 * 0.001)
            .find(|&a| {
                c.check(0, false, &Vector3::zeros(), &[0.0, a]);
                (0.002..0.008).contains(&c.sample().1)
            })
            .expect("a swing angle with the hand just above the base");
        let mut c = GeometryChecker::new(&g, &far, 0.25);
        c.check(0, false, &Vector3::zeros(), &[0.0, swing]);
        let near = c.sample().1;
        // the base drives a metre and turns: the pair moves rigidly
        c.check(1, true, &Vector3::new(1.0, 0.0, 0.0), &[0.5, swing]);
        let v = c.verdict();
        assert!((v.min_self_clearance - near).abs() < 1e-9, "{v:?}");
        assert!(
            (v.min_self_clearance_continuous - near).abs() < 1e-9,
            "the rigid motion cost the pair's bound: {v:?}"
        );
        // the swing moving it does count
        c.check(2, true, &Vector3::new(1.0, 0.0, 0.0), &[0.5, swing + 0.05]);
        assert!(c.verdict().min_self_clearance_continuous < near - 1e-4);
    }

    #[test]
    fn a_hand_swung_into_the_base_is_a_self_collision_unless_the_srdf_disables_it() {
        let far = [GeometryObstacle::new(vec![
            Vector3::new(9.0, 9.0, 9.0),
            Vector3::new(9.5, 9.0, 9.0),
            Vector3::new(9.0, 9.5, 9.0),
            Vector3::new(9.0, 9.0, 9.5),
        ])];
        let g = geometry(None);
        // base-arm is joined by a joint (exempt); arm-hand too; base-hand is checked
        assert_eq!(g.self_pairs.len(), 1);
        let mut c = GeometryChecker::new(&g, &far, 0.25);
        let zero = Vector3::zeros();
        c.check(0, false, &zero, &[0.0]);
        assert_eq!(c.verdict().self_collision_steps, 0);
        // swinging down by ~pi: the hand (0.08 sphere at 0.6 from the pivot) enters the box
        let mut hit = 0;
        for k in 1..=60 {
            c.check(k, true, &zero, &[k as f64 * 0.06]);
            if c.verdict().self_collision_steps > hit {
                hit = c.verdict().self_collision_steps;
            }
        }
        let v = c.verdict();
        assert!(
            v.self_collision_steps > 0 && v.min_self_clearance < 0.0,
            "{v:?}"
        );
        assert!(v.min_self_clearance_continuous < 0.0);
        // the verdict at q = pi/2 (arm horizontal, hand 1.0 from the base's side): clear
        let mut c = GeometryChecker::new(&g, &far, 0.25);
        c.check(0, false, &zero, &[std::f64::consts::FRAC_PI_2]);
        assert_eq!(c.verdict().self_collision_steps, 0);
        assert!(c.verdict().min_self_clearance > 0.0);
        // an SRDF that disables base-hand: nothing checked
        let pairs = [("hand".to_string(), "base".to_string())];
        let g = geometry(Some(&pairs));
        // with an SRDF, adjacency is the SRDF's business: base-arm and arm-hand are checked now
        assert_eq!(g.self_pairs.len(), 2);
        assert!(!g.self_pairs.iter().any(|&(a, b)| {
            let l = |e: usize| g.links[g.elements[e].link].as_str();
            (l(a), l(b)) == ("base", "hand") || (l(a), l(b)) == ("hand", "base")
        }));
    }

    #[test]
    fn the_geometry_check_sees_the_true_shapes_with_its_own_fk() {
        let g = geometry(None);
        let mut poses = Vec::new();
        g.link_poses(
            &Vector3::new(1.0, 2.0, 0.0),
            &[std::f64::consts::FRAC_PI_2],
            &mut poses,
        );
        // the hand: pivot (1.4, 2, 0.6), arm turned +90 degrees about y: 0.6 along +x
        let hand = g.link_index("hand").unwrap();
        assert!((poses[hand].translation.vector - Vector3::new(2.0, 2.0, 0.6)).norm() < 1e-12);
        // an obstacle just beyond the hand's sphere: 0.01 clear, then 0.01 into it
        for (gap, colliding) in [(0.01, false), (-0.01, true)] {
            let x = 2.0 + 0.08 + gap;
            let ob = [GeometryObstacle::new(vec![
                Vector3::new(x, 1.0, 0.0),
                Vector3::new(x + 1.0, 1.0, 0.0),
                Vector3::new(x, 3.0, 0.0),
                Vector3::new(x, 1.0, 1.2),
            ])];
            let mut c = GeometryChecker::new(&g, &ob, 0.25);
            c.check(
                0,
                false,
                &Vector3::new(1.0, 2.0, 0.0),
                &[std::f64::consts::FRAC_PI_2],
            );
            let v = c.verdict();
            assert_eq!(v.colliding_steps > 0, colliding, "{gap}: {v:?}");
            if !colliding {
                assert!((v.min_clearance - gap).abs() < 1e-9, "{v:?}");
            }
        }
    }
}
