//! A general serial chain on a translating base: revolute and prismatic joints with fixed joint
//! origins (as in a URDF), edge points attached to any link frame. Joint `k` turns or slides
//! every frame after it, so this is a physically consistent arm (the `chain` of scenario files
//! and imported URDF robots).
//!
//! Frame 0 is the base frame (origin at the base position, axes along the world axes). Joint
//! `k` (1-based) sits at its pivot `p_k = o_{k-1} + R_{k-1} t_k` with fixed rotation `S_k`
//! and unit axis `a_k` in its own frame, so its world axis is `w_k = R_{k-1} S_k a_k`, and
//!
//! ```text
//! revolute:  R_k = R_{k-1} S_k Rot(a_k, q_k),  o_k = p_k
//! prismatic: R_k = R_{k-1} S_k,                o_k = p_k + w_k q_k
//! ```
//!
//! An edge point attached to frame `f` with offset `r` is `x = o_f + R_f r`, and
//! `dx/dq_k = w_k x (x - p_k)` (revolute) or `w_k` (prismatic) for `k <= f`.
//!
//! # The fast view
//! Velocities come from the recursion `V_k = V_{k-1} + Omega_{k-1} x (o_k - o_{k-1})
//! (+ q_dot_k w_k, prismatic)`, `Omega_k = Omega_{k-1} (+ q_dot_k w_k, revolute)`, and a point's
//! `v = V_f + Omega_f x (x - o_f)`: `O(N_ep + n)` for all of them. A row `g^T J_x` has
//! `w_k . ((x - p_k) x g)` (revolute) or `g . w_k` (prismatic) per joint: `O(n)`.
//!
//! # Acceleration bound (step guard)
//! With `u` held, every rotation runs at a constant rate, so for a vector `c` fixed in frame
//! `k`, `|(R_k c)''| <= W_k^2 |c|` with `W_k` the sum of `|q_dot|` of the revolute joints up to
//! `k` (the second derivative of a product of rotations at constant rates expands into pairs of
//! rates). Summing the pieces of `x = base + sum_k R_{k-1} (t_k + S_k a_k q_k) + R_f r` gives
//! `A = sum_k [W_{k-1}^2 |t_k| + (prismatic) W_{k-1}^2 max|q_k| + 2 W_{k-1} |q_dot_k|] +
//! W_f^2 |r|`.

use super::{AnyDim, BaseDrive, Config, KinState, Kinematics, from3, kinematics_via_any_dim, to3};
use crate::error::{Error, Result};
use crate::geometry::Vector;
use nalgebra::{Matrix3, Vector3};

/// Revolute or prismatic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Turns about its axis (radians).
    Revolute,
    /// Slides along its axis (metres).
    Prismatic,
}

/// One actuated joint of a [`Serial`] chain.
#[derive(Clone, Debug, PartialEq)]
pub struct SerialJoint {
    /// Name (URDF joint name, or `joint_<k>`).
    pub name: String,
    /// The pivot in the previous joint's frame (metres).
    pub origin: Vector3<f64>,
    /// Fixed rotation of this joint's frame relative to the previous joint's frame.
    pub rotation: Matrix3<f64>,
    /// Unit axis in this joint's frame.
    pub axis: Vector3<f64>,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Position limits `[lower, upper]`, if any.
    pub limits: Option<[f64; 2]>,
}

impl SerialJoint {
    /// The base's yaw: a revolute joint about z at the base's origin, no limits. The URDF
    /// importer puts it in front of the chain of a turning base; a unicycle's heading is its
    /// value ([`Serial::with_unicycle`]).
    pub fn base_yaw() -> Self {
        SerialJoint {
            name: "base_yaw".into(),
            origin: Vector3::zeros(),
            rotation: Matrix3::identity(),
            axis: Vector3::z(),
            kind: JointKind::Revolute,
            limits: None,
        }
    }
}

/// An edge point: a point fixed in the frame after joint `frame` (0 = the base frame).
#[derive(Clone, Debug, PartialEq)]
pub struct SerialPoint {
    /// The frame it is attached to (0 = base, k = after joint k).
    pub frame: usize,
    /// Its position in that frame.
    pub offset: Vector3<f64>,
}

/// A revolute joint and the link after it, the legacy `chain` description: axis in the
/// previous link's frame and the link vector at zero angle.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Unit rotation axis in the previous link's frame.
    pub axis: Vector3<f64>,
    /// Link vector (from this joint's edge point to the next) at zero angle.
    pub link: Vector3<f64>,
}

/// A serial chain.
///
/// # Example
/// ```
/// use safe_mra::kinematics::{Config, Joint, Kinematics, KinState, Robot, Serial};
/// use nalgebra::Vector3;
/// // a vertical mast turning about z, then an elbow turning about the mast's y axis
/// let chain = Serial::chain(vec![0, 1], vec![
///     Joint { axis: Vector3::z(), link: Vector3::new(0.0, 0.0, 1.0) },
///     Joint { axis: Vector3::y(), link: Vector3::new(0.5, 0.0, 0.0) },
/// ]).unwrap();
/// let robot = Robot::<3>::serial(chain).unwrap();
/// let q = Config::new(Vector3::zeros(), vec![std::f64::consts::FRAC_PI_2, 0.0]);
/// let mut s = KinState::for_robot(&robot);
/// robot.forward(&q, &mut s);
/// assert!((s.points[2] - Vector3::new(0.0, 0.5, 1.0)).norm() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Serial {
    name: &'static str,
    base_axes: Vec<usize>,
    joints: Vec<SerialJoint>,
    points: Vec<SerialPoint>,
    /// Each revolute joint's `S Rot(a, q) = A + cos(q) B + sin(q) C` (Rodrigues' formula
    /// `Rot(a, q) = a a^T + cos q (I - a a^T) + sin q [a]x` with the joint's fixed rotation `S`
    /// multiplied in once): `[A, B, C]` per joint.
    turns: Vec<[Matrix3<f64>; 3]>,
    /// `S a`: the joint's axis in its parent's frame.
    parent_axis: Vec<Vector3<f64>>,
    reach: f64,
    /// `|q_dot_j|` at most (empty: none).
    rate_limits: Vec<f64>,
    /// The base is a unicycle ([`Serial::with_unicycle`]).
    unicycle: bool,
    /// `frame_ends[f]`: how many edge points hang on frames `0..=f` (they come in chain order),
    /// so each frame's points are one index range, not a scan of the points' frames
    frame_ends: Vec<usize>,
}

fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

impl Serial {
    /// A chain whose base translates along `base_axes` (distinct axes 0..3), with `joints` in
    /// order and edge `points` attached to their frames in chain order. `name` is the model
    /// name reported (`"chain"`, `"urdf"`).
    pub fn new(
        name: &'static str,
        base_axes: Vec<usize>,
        joints: Vec<SerialJoint>,
        points: Vec<SerialPoint>,
    ) -> Result<Self> {
        for (k, &a) in base_axes.iter().enumerate() {
            if a > 2 {
                return Err(Error::invalid(
                    format!("robot.base_axes[{k}]"),
                    format!("axis {a} does not exist (0 = x, 1 = y, 2 = z)"),
                ));
            }
            if base_axes[..k].contains(&a) {
                return Err(Error::invalid(
                    format!("robot.base_axes[{k}]"),
                    format!("axis {a} is listed twice"),
                ));
            }
        }
        if points.len() < 2 {
            return Err(Error::invalid(
                "robot",
                "a chain needs at least two edge points",
            ));
        }
        let mut turns = Vec::with_capacity(joints.len());
        let mut parent_axis = Vec::with_capacity(joints.len());
        let mut out = Vec::with_capacity(joints.len());
        for (k, mut j) in joints.into_iter().enumerate() {
            let field = format!("robot.joints[{k}] ({})", j.name);
            let finite = j
                .origin
                .iter()
                .chain(j.rotation.iter())
                .chain(j.axis.iter())
                .all(|v| v.is_finite());
            if !finite {
                return Err(Error::invalid(
                    field,
                    "origin, rotation and axis must be finite",
                ));
            }
            let n = j.axis.norm();
            if n < 1e-9 {
                return Err(Error::invalid(
                    format!("{field}.axis"),
                    "axis must be non-zero",
                ));
            }
            j.axis /= n;
            if (j.rotation.transpose() * j.rotation - Matrix3::identity()).norm() > 1e-9
                || j.rotation.determinant() < 0.0
            {
                return Err(Error::invalid(
                    format!("{field}.rotation"),
                    "must be a rotation matrix",
                ));
            }
            if let Some([lo, hi]) = j.limits
                && (lo.is_nan() || hi.is_nan() || lo > hi)
            {
                return Err(Error::invalid(
                    format!("{field}.limits"),
                    format!("lower {lo} must not exceed upper {hi}"),
                ));
            }
            if j.kind == JointKind::Prismatic
                && !j
                    .limits
                    .is_some_and(|[lo, hi]| lo.is_finite() && hi.is_finite())
            {
                return Err(Error::invalid(
                    format!("{field}.limits"),
                    "a prismatic joint needs finite position limits",
                ));
            }
            let outer = j.axis * j.axis.transpose();
            turns.push([
                j.rotation * outer,
                j.rotation * (Matrix3::identity() - outer),
                j.rotation * skew(&j.axis),
            ]);
            parent_axis.push(j.rotation * j.axis);
            out.push(j);
        }
        let mut last = 0;
        for (i, p) in points.iter().enumerate() {
            if p.frame > out.len() || p.frame < last {
                return Err(Error::invalid(
                    format!("robot.points[{i}]"),
                    "edge points must be attached to existing frames in chain order",
                ));
            }
            if p.offset.iter().any(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    format!("robot.points[{i}]"),
                    "offset must be finite",
                ));
            }
            last = p.frame;
        }
        // reach: every fixed offset and prismatic stroke, end to end
        let mut reach: f64 = out
            .iter()
            .map(|j| {
                j.origin.norm()
                    + match (j.kind, j.limits) {
                        (JointKind::Prismatic, Some([lo, hi])) => lo.abs().max(hi.abs()),
                        _ => 0.0,
                    }
            })
            .sum();
        reach += points.iter().map(|p| p.offset.norm()).fold(0.0, f64::max);
        let frame_ends = (0..=out.len())
            .map(|f| points.partition_point(|p| p.frame <= f))
            .collect();
        Ok(Serial {
            name,
            base_axes,
            frame_ends,
            joints: out,
            points,
            turns,
            parent_axis,
            reach,
            rate_limits: Vec::new(),
            unicycle: false,
        })
    }

    /// The same chain on a two-wheeled base ([`BaseDrive::Unicycle`]): the base translates in
    /// x and y only along its heading, joint 0. Needs a base on axes `[0, 1]` and joint 0 a
    /// revolute joint about z at the base's origin with no fixed rotation (`base_yaw`, as the
    /// URDF importer puts in front of the chain), so that its value is the heading.
    pub fn with_unicycle(mut self) -> Result<Self> {
        let yaw_ok = self.joints.first().is_some_and(|j| {
            j.kind == JointKind::Revolute
                && j.origin.norm() == 0.0
                && (j.rotation - Matrix3::identity()).norm() == 0.0
                && (j.axis - Vector3::z()).norm() < 1e-12
        });
        if self.base_axes != [0, 1] || !yaw_ok {
            return Err(Error::invalid(
                "robot.base",
                "a unicycle base needs a base moving in x and y and a first joint turning about z at the base (base_yaw)",
            ));
        }
        self.unicycle = true;
        Ok(self)
    }

    /// The same chain with its base on axes (a unicycle's omnidirectional twin: the same
    /// configurations, with the base free to move sideways). The planner plans with it; the
    /// controller then drives the unicycle between its waypoints.
    pub fn holonomic_twin(&self) -> Self {
        let mut s = self.clone();
        s.unicycle = false;
        s
    }

    /// Whether edge point `i` moves rigidly with the base in a plane, its height fixed: the base
    /// does not move along z and every joint before its frame turns about a vertical axis
    /// (`base_yaw`). Such points (a base's own bodies) may reach below the floor they stand on.
    pub fn carried_by_base(&self, i: usize) -> bool {
        if self.base_axes.contains(&2) {
            return false;
        }
        let mut upright = Matrix3::identity();
        for j in self.joints.iter().take(self.points[i].frame) {
            upright *= j.rotation;
            let axis = upright * j.axis;
            let vertical = axis.x.abs() < 1e-12 && axis.y.abs() < 1e-12;
            let keeps_z = (upright * Vector3::z() - Vector3::z()).norm() < 1e-12;
            if j.kind != JointKind::Revolute || !vertical || !keeps_z {
                return false;
            }
        }
        true
    }

    /// The number of base inputs (the unicycle's `v`, or one per driven axis).
    fn n1(&self) -> usize {
        if self.unicycle {
            1
        } else {
            self.base_axes.len()
        }
    }

    /// The same chain with joint rate limits `|q_dot_j| <= limits[j]` (infinite for none).
    pub fn with_rate_limits(mut self, limits: Vec<f64>) -> Result<Self> {
        if limits.len() != self.joints.len() {
            return Err(Error::invalid(
                "robot.joints",
                format!(
                    "{} rate limits for {} joints",
                    limits.len(),
                    self.joints.len()
                ),
            ));
        }
        if let Some(i) = limits.iter().position(|v| !(*v > 0.0)) {
            return Err(Error::invalid(
                format!("robot.joints[{i}]"),
                "a rate limit must be positive",
            ));
        }
        self.rate_limits = limits;
        Ok(self)
    }

    /// The legacy `chain`: revolute joints, each followed by its link; edge points at the base
    /// and at the end of every link.
    pub fn chain(base_axes: Vec<usize>, joints: Vec<Joint>) -> Result<Self> {
        if joints.is_empty() {
            return Err(Error::invalid(
                "robot.joints",
                "needs at least one joint (N_ep >= 2)",
            ));
        }
        let mut sj = Vec::with_capacity(joints.len());
        let mut points = vec![SerialPoint {
            frame: 0,
            offset: Vector3::zeros(),
        }];
        for (k, j) in joints.iter().enumerate() {
            let field = format!("robot.joints[{k}]");
            if j.axis.iter().chain(j.link.iter()).any(|v| !v.is_finite()) {
                return Err(Error::invalid(field, "axis and link must be finite"));
            }
            if !(j.link.norm() > 0.0) {
                return Err(Error::invalid(
                    format!("{field}.link"),
                    "link must be non-zero",
                ));
            }
            sj.push(SerialJoint {
                name: format!("joint_{}", k + 1),
                origin: if k == 0 {
                    Vector3::zeros()
                } else {
                    joints[k - 1].link
                },
                rotation: Matrix3::identity(),
                axis: j.axis,
                kind: JointKind::Revolute,
                limits: None,
            });
            points.push(SerialPoint {
                frame: k + 1,
                offset: j.link,
            });
        }
        Serial::new("chain", base_axes, sj, points)
    }

    /// The joints.
    pub fn joints(&self) -> &[SerialJoint] {
        &self.joints
    }

    /// The edge points.
    pub fn points(&self) -> &[SerialPoint] {
        &self.points
    }

    /// The base axes.
    pub fn base_axes(&self) -> &[usize] {
        &self.base_axes
    }

    /// The model name reported.
    pub fn model_name(&self) -> &'static str {
        self.name
    }

    /// Whether the chain stays in the xy plane (see [`Robot::serial`](super::Robot::serial)).
    pub fn is_planar(&self) -> bool {
        let flat = |v: &Vector3<f64>| v.z.abs() < 1e-12;
        self.base_axes.iter().all(|&a| a < 2)
            && self.joints.iter().all(|j| {
                let about_z = (j.rotation[(2, 2)] - 1.0).abs() < 1e-12;
                let axis_ok = match j.kind {
                    JointKind::Revolute => j.axis.x.abs() < 1e-12 && j.axis.y.abs() < 1e-12,
                    JointKind::Prismatic => flat(&j.axis),
                };
                about_z && axis_ok && flat(&j.origin)
            })
            && self.points.iter().all(|p| flat(&p.offset))
    }

    /// `R_{k-1} S_k Rot(a_k, q)` by Rodrigues' formula in the joint's own frame, with `S_k`
    /// multiplied in beforehand (one 3x3 product per joint, not two).
    #[inline]
    fn turn(&self, k: usize, r: &Matrix3<f64>, q: f64) -> Matrix3<f64> {
        let (s, c) = super::trig::sin_cos(q);
        let [a, b, cs] = &self.turns[k];
        r * (a + b * c + cs * s)
    }

    /// The indices of the edge points on frame `f` (0 = the base, `k` = after joint `k`).
    #[inline]
    fn frame_points(&self, f: usize) -> std::ops::Range<usize> {
        let start = if f == 0 { 0 } else { self.frame_ends[f - 1] };
        start..self.frame_ends[f]
    }

    /// Walks the chain: `visit_joint(k, w_k, p_k, o_k)` per joint and `visit_point(i, x)` per
    /// edge point.
    #[inline]
    fn walk<const D: usize>(
        &self,
        q: &Config<D>,
        mut visit_joint: impl FnMut(usize, &Vector3<f64>, &Vector3<f64>, &Vector3<f64>),
        mut visit_point: impl FnMut(usize, &Vector3<f64>),
    ) {
        let mut r = Matrix3::identity();
        let mut o = to3(&q.base);
        for i in self.frame_points(0) {
            visit_point(i, &(o + self.points[i].offset));
        }
        for (k, j) in self.joints.iter().enumerate() {
            let p = o + r * j.origin;
            let w = r * self.parent_axis[k];
            match j.kind {
                JointKind::Revolute => {
                    r = self.turn(k, &r, q.joints[k]);
                    o = p;
                }
                JointKind::Prismatic => {
                    r *= j.rotation;
                    o = p + w * q.joints[k];
                }
            }
            visit_joint(k, &w, &p, &o);
            for i in self.frame_points(k + 1) {
                visit_point(i, &(o + r * self.points[i].offset));
            }
        }
    }
}

kinematics_via_any_dim!(Serial, 3);

impl<const D: usize> AnyDim<D> for Serial {
    fn edge_points(&self) -> usize {
        self.points.len()
    }
    fn joint_count(&self) -> usize {
        self.joints.len()
    }
    fn base_axes(&self) -> &[usize] {
        &self.base_axes
    }
    fn base_drive(&self) -> BaseDrive {
        if self.unicycle {
            BaseDrive::Unicycle
        } else {
            BaseDrive::Axes
        }
    }
    fn reach(&self) -> f64 {
        self.reach
    }
    fn joint_wraps(&self, j: usize) -> bool {
        self.joints[j].kind == JointKind::Revolute && self.joints[j].limits.is_none()
    }
    fn joint_limits(&self, j: usize) -> [f64; 2] {
        self.joints[j]
            .limits
            .unwrap_or([f64::NEG_INFINITY, f64::INFINITY])
    }
    fn has_joint_limits(&self) -> bool {
        self.joints.iter().any(|j| j.limits.is_some())
    }
    fn joint_rate_limit(&self, j: usize) -> f64 {
        self.rate_limits.get(j).copied().unwrap_or(f64::INFINITY)
    }
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]) {
        self.walk(q, |_, _, _, _| {}, |i, x| points[i] = from3(x));
    }
    fn forward(&self, q: &Config<D>, st: &mut KinState<D>) {
        AnyDim::<D>::prepare(self, q, st);
        let m = st.inputs();
        let n1 = self.n1();
        let blk = D * m;
        let heading = st.col_b[self.joints.len()];
        let jac = &mut st.jac;
        jac.fill(0.0);
        for (i, pt) in self.points.iter().enumerate() {
            if self.unicycle {
                for r in 0..D.min(2) {
                    jac[i * blk + r * m] = heading[r];
                }
            } else {
                for (k, &ax) in self.base_axes.iter().enumerate() {
                    jac[i * blk + ax * m + k] = 1.0;
                }
            }
            let x = to3(&st.points[i]);
            for k in 0..pt.frame {
                let w = st.col_a[k];
                let col = match self.joints[k].kind {
                    JointKind::Revolute => w.cross(&(x - st.col_b[k])),
                    JointKind::Prismatic => w,
                };
                for r in 0..D.min(3) {
                    jac[i * blk + r * m + n1 + k] = col[r];
                }
            }
        }
    }
    fn prepare(&self, q: &Config<D>, st: &mut KinState<D>) {
        // the base frame's origin after the joints' frame origins, and the unicycle's heading
        st.col_c[self.joints.len()] = to3(&q.base);
        if self.unicycle {
            let (s, c) = super::trig::sin_cos(q.joints[0]);
            st.col_b[self.joints.len()] = Vector3::new(c, s, 0.0);
        }
        let (ca, cb, cc, pts) = (&mut st.col_a, &mut st.col_b, &mut st.col_c, &mut st.points);
        self.walk(
            q,
            |k, w, p, o| {
                ca[k] = *w;
                cb[k] = *p;
                cc[k] = *o;
            },
            |i, x| pts[i] = from3(x),
        );
    }
    fn velocities(&self, st: &KinState<D>, u: &[f64], out: &mut [Vector<D>]) {
        let n1 = self.n1();
        let mut v = Vector3::zeros();
        if self.unicycle {
            v = st.col_b[self.joints.len()] * u[0];
        } else {
            for (k, &ax) in self.base_axes.iter().enumerate() {
                v[ax] = u[k];
            }
        }
        let mut omega = Vector3::zeros();
        let mut o_prev = st.col_c[self.joints.len()];
        let np = self.points.len();
        let (out, points) = (&mut out[..np], &st.points[..np]);
        out[self.frame_points(0)].fill(from3(&v));
        for (k, j) in self.joints.iter().enumerate() {
            let o = st.col_c[k];
            v += omega.cross(&(o - o_prev));
            let rate = u[n1 + k];
            match j.kind {
                JointKind::Revolute => omega += st.col_a[k] * rate,
                JointKind::Prismatic => v += st.col_a[k] * rate,
            }
            o_prev = o;
            let frame = self.frame_points(k + 1);
            for (vi, x) in out[frame.clone()].iter_mut().zip(&points[frame]) {
                *vi = from3(&(v + omega.cross(&(to3(x) - o))));
            }
        }
    }
    fn gradient_row(&self, st: &KinState<D>, i: usize, g: &Vector<D>, out: &mut [f64]) {
        let n1 = self.n1();
        let g3 = to3(g);
        if self.unicycle {
            out[0] = st.col_b[self.joints.len()].dot(&g3);
        } else {
            for (k, &ax) in self.base_axes.iter().enumerate() {
                out[k] = g3[ax];
            }
        }
        let f = self.points[i].frame;
        let x = to3(&st.points[i]);
        for (k, j) in self.joints.iter().enumerate().take(f) {
            let w = &st.col_a[k];
            out[n1 + k] = match j.kind {
                JointKind::Revolute => w.dot(&(x - st.col_b[k]).cross(&g3)),
                JointKind::Prismatic => w.dot(&g3),
            };
        }
        for v in out[n1 + f..].iter_mut() {
            *v = 0.0;
        }
    }
    fn acceleration_bounds(&self, q: &Config<D>, u: &[f64], dt: f64, out: &mut [f64]) {
        let n1 = self.n1();
        let mut w = 0.0f64; // sum of |rates| of the revolute joints so far
        // bound for the current frame origin: a unicycle's base velocity `v h(yaw)` turns at
        // `omega` (joint 0's rate), so the base accelerates at `|v omega|`
        let mut a = if self.unicycle {
            (u[0] * u[1]).abs()
        } else {
            0.0f64
        };
        out[self.frame_points(0)].fill(a);
        for (k, j) in self.joints.iter().enumerate() {
            let rate = u[n1 + k];
            a += w * w * j.origin.norm();
            match j.kind {
                JointKind::Revolute => w += rate.abs(),
                JointKind::Prismatic => {
                    let q0 = q.joints[k];
                    let stroke = q0.abs().max((q0 + rate * dt).abs());
                    a += w * w * stroke + 2.0 * w * rate.abs();
                }
            }
            for i in self.frame_points(k + 1) {
                out[i] = a + w * w * self.points[i].offset.norm();
            }
        }
    }
}
