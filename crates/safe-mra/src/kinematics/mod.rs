//! Kinematics of the MRA as edge points joined by rigid links (paper eq. 9-11).
//!
//! A configuration `q = (base position, q_1 .. q_n)` holds the base (edge point 1) and the joint
//! coordinates (radians for revolute joints, metres for prismatic ones). The input is
//! `u = [v (one component per driven base axis), q_dot_1 .. q_dot_n]` (eq. 9); for every model
//! here the configuration moves linearly in `u` (`base[axis_k] += v_k dt`, `q += q_dot dt`),
//! nonlinearly in the workspace.
//!
//! A model provides two views of the same kinematics:
//!
//! - the **dense** view ([`Kinematics::forward`]): every edge point and its whole Jacobian
//!   `J_i = dx_i/du` into a [`KinState`]. This is `O(N_ep^2)` and is the reference the tests
//!   compare against;
//! - the **fast** view used by the control step: [`Kinematics::prepare`] evaluates each sin/cos
//!   once and caches per-joint vectors; [`Kinematics::velocities`] then gives every edge-point
//!   velocity `J_i u` for one input in `O(N_ep)` (a velocity recursion along the chain) and
//!   [`Kinematics::gradient_row`] one constraint row `g^T J_i` in `O(N_ep)`, without ever forming
//!   a Jacobian.
//!
//! Models: [`Rod`] (Sec. IV-A, 2D), [`Mra`] (Sec. IV-B, the paper's formula literally, 3D) and
//! [`Serial`] (a general serial chain of revolute and prismatic joints with fixed joint origins:
//! the `chain` of scenario files and URDF robots). [`Robot`] is the closed set of the three for
//! one workspace dimension; a model can only be put into a `Robot<D>` of a dimension it supports
//! (`Robot::<2>::rod`, `Robot::<3>::mra`, `Robot::serial` checks planarity for `D = 2`), so a
//! wrong combination is a compile error or an `Err`, never a panic.
//!
//! # The step-guard contract
//! [`Kinematics::acceleration_bounds`] bounds `|d^2 x_i / dt^2|` over one held step. The
//! sampled-data guard ([`StepGuard`](crate::control::StepGuard)) relies on nothing else, so a new
//! model is safe between samples exactly when this bound is right; `tests.rs` checks it against
//! the true motion of every model.

mod mra;
mod rod;
mod serial;
pub mod trig;

pub use mra::Mra;
pub use rod::Rod;
pub use serial::{Joint, JointKind, Serial, SerialJoint, SerialPoint};

use crate::error::{Error, Result};
use crate::geometry::Vector;
use nalgebra::Vector3;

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
    /// The unicycle of a two-wheeled base: inputs `(v, omega)`, the base moving at
    /// `v [cos yaw, sin yaw]` and turning at `omega`, never sideways ([`BaseDrive::Unicycle`]).
    DiffDrive,
}

/// How the base inputs move the base: the seam between a model's chain and its wheels.
///
/// - `Axes`: one input per driven axis of [`Kinematics::base_axes`], the base translating
///   along it (`base[axis_k] += v_k dt`): the paper's omnidirectional base.
/// - `Unicycle`: one input `v` along the heading. The heading is joint 0 of the chain (a
///   revolute joint about z at the base, `base_yaw`), whose rate is `omega`, so the inputs are
///   `u = (v, omega, q_dot_1 ..)`. An edge point moves at `v h(yaw) + omega e_z x (x - base) +
///   (arm)`, still linear in `u`, so the CBF rows (eq. 12) stay linear. Held for `dt` the base
///   moves on the exact arc ([`unicycle_chord`]); its velocity turns at `omega`, so every
///   point's acceleration bound gains `|v omega|`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseDrive {
    /// The base translates along its driven axes.
    Axes,
    /// A unicycle: forward speed along the heading (joint 0), and the heading's rate.
    Unicycle,
}

/// The displacement of a unicycle from heading `yaw` holding forward speed `v` and yaw rate
/// `omega` for `dt`: the chord of the arc, `v dt sinc(omega dt / 2)` along the mean heading
/// `yaw + omega dt / 2` (exact for every `omega`, a straight line when it is 0).
pub fn unicycle_chord(yaw: f64, v: f64, omega: f64, dt: f64) -> [f64; 2] {
    let half = 0.5 * omega * dt;
    let sinc = if half.abs() < 1e-4 {
        1.0 - half * half / 6.0
    } else {
        half.sin() / half
    };
    let len = v * dt * sinc;
    let (s, c) = (yaw + half).sin_cos();
    [len * c, len * s]
}

/// A configuration: base position (edge point 1) and joint coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Config<const D: usize> {
    /// Position of edge point 1 (the mobile base).
    pub base: Vector<D>,
    /// Joint coordinates `q_1 .. q_n` (radians or metres), in the model's joint order.
    pub joints: Vec<f64>,
}

impl<const D: usize> Config<D> {
    /// A configuration from its parts.
    pub fn new(base: Vector<D>, joints: Vec<f64>) -> Self {
        Config { base, joints }
    }

    /// Copies `other` into `self` without allocating (same number of joints).
    pub fn copy_from(&mut self, other: &Config<D>) {
        self.base = other.base;
        self.joints.copy_from_slice(&other.joints);
    }

    /// Whether every coordinate is finite.
    pub fn is_finite(&self) -> bool {
        self.base.iter().chain(&self.joints).all(|v| v.is_finite())
    }
}

/// Wraps an angle difference into `(-pi, pi]`.
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let mut r = a.rem_euclid(TAU);
    if r > PI {
        r -= TAU;
    }
    r
}

/// Edge points, their Jacobians (dense view) and the per-step cache of the fast view,
/// preallocated for one robot.
#[derive(Clone, Debug)]
pub struct KinState<const D: usize> {
    /// Edge point positions `x_1 .. x_{N_ep}`.
    pub points: Vec<Vector<D>>,
    jac: Vec<f64>,
    m: usize,
    /// Per-joint vectors of the velocity recursion, filled by [`Kinematics::prepare`]; what they
    /// hold is the model's business (a serial chain: world axis, pivot and frame origin of each
    /// joint; the mra: the derivatives of each link's direction).
    pub(crate) col_a: Vec<Vector3<f64>>,
    pub(crate) col_b: Vec<Vector3<f64>>,
    pub(crate) col_c: Vec<Vector3<f64>>,
}

impl<const D: usize> KinState<D> {
    /// Buffers for `n_ep` edge points, `m` inputs and up to `m` joints.
    pub fn new(n_ep: usize, m: usize) -> Self {
        let cols = m + n_ep;
        KinState {
            points: vec![Vector::<D>::zeros(); n_ep],
            jac: vec![0.0; n_ep * D * m],
            m,
            col_a: vec![Vector3::zeros(); cols],
            col_b: vec![Vector3::zeros(); cols],
            col_c: vec![Vector3::zeros(); cols],
        }
    }

    /// Buffers sized for `robot`.
    pub fn for_robot(robot: &impl Kinematics<D>) -> Self {
        Self::new(robot.edge_points(), robot.inputs())
    }

    /// Number of inputs `m`.
    pub fn inputs(&self) -> usize {
        self.m
    }

    /// `d x_i[r] / d u_j` (after [`Kinematics::forward`]).
    #[inline]
    pub fn jac(&self, i: usize, r: usize, j: usize) -> f64 {
        self.jac[(i * D + r) * self.m + j]
    }

    /// Row `r` of edge point `i`'s Jacobian (length m).
    #[inline]
    pub fn jac_row(&self, i: usize, r: usize) -> &[f64] {
        let s = (i * D + r) * self.m;
        &self.jac[s..s + self.m]
    }

    /// All Jacobian entries (point-major, then row, then input).
    pub fn jac_all_mut(&mut self) -> &mut [f64] {
        &mut self.jac
    }
}

/// A kinematic model of an MRA in `D` dimensions.
pub trait Kinematics<const D: usize> {
    /// `N_ep`, the number of edge points.
    fn edge_points(&self) -> usize;
    /// The number of joint coordinates `n` (the length of [`Config::joints`]).
    fn joint_count(&self) -> usize;
    /// The workspace axes the base translates along (`n_1` of them); the first `n_1` inputs are
    /// their velocities.
    fn base_axes(&self) -> &[usize];
    /// How the base inputs move the base ([`BaseDrive`]).
    fn base_drive(&self) -> BaseDrive {
        BaseDrive::Axes
    }
    /// The number of base inputs `n_1`: one per driven axis, or the unicycle's `v`.
    fn base_inputs(&self) -> usize {
        match self.base_drive() {
            BaseDrive::Axes => self.base_axes().len(),
            BaseDrive::Unicycle => 1,
        }
    }
    /// The number of inputs `m = n_1 + n`.
    fn inputs(&self) -> usize {
        self.base_inputs() + self.joint_count()
    }
    /// An upper bound on the distance from the base to any edge point (the arm's reach).
    fn reach(&self) -> f64;
    /// Whether joint `j` is an unbounded angle, so that the nominal controller may turn it the
    /// short way round (false for prismatic joints and joints with position limits).
    fn joint_wraps(&self, j: usize) -> bool;
    /// Position limits `[lower, upper]` of joint `j` (infinite where there is none).
    fn joint_limits(&self, j: usize) -> [f64; 2] {
        let _ = j;
        [f64::NEG_INFINITY, f64::INFINITY]
    }
    /// The largest rate `|q_dot_j|` joint `j` allows (URDF `<limit velocity>`; infinite where
    /// there is none). The simulator's input box uses it.
    fn joint_rate_limit(&self, j: usize) -> f64 {
        let _ = j;
        f64::INFINITY
    }
    /// Whether any joint has a finite position limit (lets the control step skip the limit
    /// rows of models that have none).
    fn has_joint_limits(&self) -> bool {
        (0..self.joint_count()).any(|j| {
            let [lo, hi] = self.joint_limits(j);
            lo.is_finite() || hi.is_finite()
        })
    }
    /// How far edge point `i` must stay inside the safe set, in metres: the radius of the
    /// largest body ending at it *beyond* the margin the regions already keep from obstacles
    /// (0 for a robot whose bodies all share one radius, as in the paper). The filter's rows,
    /// the step guard, the switching rule and the transition states all keep point `i` this
    /// deep inside; see [`SafeSet::barrier_margin`](crate::geometry::SafeSet::barrier_margin)
    /// for why that keeps every body clear.
    fn point_radius(&self, i: usize) -> f64 {
        let _ = i;
        0.0
    }
    /// Positions of every edge point into `points` (length N_ep).
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]);
    /// Dense view: positions and every Jacobian `dx_i/du` into `state`. Does not allocate.
    fn forward(&self, q: &Config<D>, state: &mut KinState<D>);
    /// Fast view: positions and the per-step cache for [`velocities`](Self::velocities) and
    /// [`gradient_row`](Self::gradient_row), one sin/cos per joint. Does not allocate.
    fn prepare(&self, q: &Config<D>, state: &mut KinState<D>);
    /// Every edge-point velocity `J_i u` for input `u`, from a prepared state, in `O(N_ep)`.
    fn velocities(&self, state: &KinState<D>, u: &[f64], out: &mut [Vector<D>]);
    /// The row `g^T J_i` (length m) of edge point `i` for workspace vector `g`, from a prepared
    /// state, in `O(N_ep)`.
    fn gradient_row(&self, state: &KinState<D>, i: usize, g: &Vector<D>, out: &mut [f64]);
    /// Bounds `A_i >= max |d^2 x_i/dt^2|` over holding `u` for `dt` from `q` (the step guard's
    /// contract; see the module docs).
    fn acceleration_bounds(&self, q: &Config<D>, u: &[f64], dt: f64, out: &mut [f64]);
    /// Moves `q` by `u` held for `dt`, exactly: the configuration is linear in `u` for a base
    /// on axes; a unicycle's base moves on the arc ([`unicycle_chord`]) before its heading
    /// (joint 0) turns.
    fn integrate(&self, q: &mut Config<D>, u: &[f64], dt: f64) {
        let n1 = match self.base_drive() {
            BaseDrive::Axes => {
                let axes = self.base_axes();
                for (k, &ax) in axes.iter().enumerate() {
                    q.base[ax] += u[k] * dt;
                }
                axes.len()
            }
            BaseDrive::Unicycle => {
                let [dx, dy] = unicycle_chord(q.joints[0], u[0], u[1], dt);
                q.base[0] += dx;
                q.base[1] += dy;
                1
            }
        };
        for (j, v) in q.joints.iter_mut().enumerate() {
            *v += u[n1 + j] * dt;
        }
    }
}

/// The model inside a [`Robot`].
#[derive(Clone, Debug, PartialEq)]
pub enum Model {
    /// The 2D rigid rod (Sec. IV-A).
    Rod(Rod),
    /// The paper's 3D MRA (Sec. IV-B), literally.
    Mra(Mra),
    /// A serial chain (`chain` in scenario files, URDF robots).
    Serial(Serial),
}

/// One of the models, valid for a `D`-dimensional workspace.
///
/// # Example
/// ```
/// use safe_mra::kinematics::{Kinematics, Mra, Robot};
/// let r = Robot::<3>::mra(Mra::new(vec![1.0, 0.6]).unwrap());
/// assert_eq!(r.inputs(), 4);
/// assert_eq!(r.model_name(), "mra");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Robot<const D: usize> {
    model: Model,
    /// [`Kinematics::point_radius`] per edge point (empty: all 0).
    point_radius: Vec<f64>,
}

impl Robot<2> {
    /// The rod in the plane.
    pub fn rod(rod: Rod) -> Self {
        Robot {
            model: Model::Rod(rod),
            point_radius: Vec::new(),
        }
    }
}

impl Robot<3> {
    /// The paper's MRA in space.
    pub fn mra(mra: Mra) -> Self {
        Robot {
            model: Model::Mra(mra),
            point_radius: Vec::new(),
        }
    }
}

impl<const D: usize> Robot<D> {
    /// The robot with its base on axes: a unicycle's omnidirectional twin (the same
    /// configurations and edge points, the base free to move sideways), the robot itself
    /// otherwise. The planner plans with it; the controller drives the unicycle.
    pub fn holonomic_twin(&self) -> Self {
        let mut r = self.clone();
        if let Model::Serial(s) = &self.model {
            r.model = Model::Serial(s.holonomic_twin());
        }
        r
    }

    /// Whether edge point `i` moves rigidly with the base at a fixed height
    /// ([`Serial::carried_by_base`]; never for the paper's models, whose bodies all keep the
    /// floor).
    pub fn carried_by_base(&self, i: usize) -> bool {
        match &self.model {
            Model::Serial(s) => s.carried_by_base(i),
            _ => false,
        }
    }

    /// Any model, checked against the dimension: the rod needs a 2D workspace, the mra a 3D one,
    /// a serial chain is checked by [`serial`](Self::serial).
    pub fn new(model: Model) -> Result<Self> {
        match model {
            Model::Rod(_) if D != 2 => Err(Error::invalid(
                "robot.model",
                "the rod model is planar: it needs a 2D workspace",
            )),
            Model::Mra(_) if D != 3 => Err(Error::invalid(
                "robot.model",
                "the mra model needs a 3D workspace",
            )),
            Model::Serial(s) => Self::serial(s),
            model => Ok(Robot {
                model,
                point_radius: Vec::new(),
            }),
        }
    }

    /// A serial chain; in 2D it must be planar (every revolute axis along z, every joint origin,
    /// prismatic axis and edge-point offset in the xy plane, base axes 0 or 1).
    pub fn serial(chain: Serial) -> Result<Self> {
        const { assert!(D == 2 || D == 3, "workspaces are 2D or 3D") };
        if D == 2 && !chain.is_planar() {
            return Err(Error::invalid(
                "robot",
                "this chain does not fit a 2D workspace (in 2D every revolute axis must be \
                 [0, 0, +-1], every joint origin, prismatic axis and point offset must have z = 0 \
                 and the base axes must be 0 or 1)",
            ));
        }
        if let Some(&a) = chain.base_axes().iter().find(|&&a| a >= D) {
            return Err(Error::invalid(
                "robot.base_axes",
                format!("axis {a} does not exist in a {D}D workspace"),
            ));
        }
        Ok(Robot {
            model: Model::Serial(chain),
            point_radius: Vec::new(),
        })
    }

    /// Gives every edge point its own depth inside the safe set ([`Kinematics::point_radius`]):
    /// one finite value `>= 0` per edge point, in metres.
    pub fn with_point_radii(mut self, radii: Vec<f64>) -> Result<Self> {
        let n = Kinematics::<D>::edge_points(&self);
        if radii.len() != n {
            return Err(Error::invalid(
                "robot",
                format!("{} point radii for {n} edge points", radii.len()),
            ));
        }
        if let Some(i) = radii.iter().position(|r| !(r.is_finite() && *r >= 0.0)) {
            return Err(Error::invalid(
                format!("robot.point_radius[{i}]"),
                "must be a finite number >= 0",
            ));
        }
        self.point_radius = if radii.iter().all(|r| *r == 0.0) {
            Vec::new()
        } else {
            radii
        };
        Ok(self)
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The model name as scenario files spell it.
    pub fn model_name(&self) -> &'static str {
        match &self.model {
            Model::Rod(_) => "rod",
            Model::Mra(_) => "mra",
            Model::Serial(s) => s.model_name(),
        }
    }
}

/// The models' kinematics for any `D`, used through [`Kinematics`] on the dimension a model
/// supports (and by [`Robot`]'s dispatch, whose constructors only pair a model with such a `D`).
pub(crate) trait AnyDim<const D: usize> {
    fn edge_points(&self) -> usize;
    fn joint_count(&self) -> usize;
    fn base_axes(&self) -> &[usize];
    fn base_drive(&self) -> BaseDrive {
        BaseDrive::Axes
    }
    fn reach(&self) -> f64;
    fn joint_wraps(&self, j: usize) -> bool;
    fn joint_limits(&self, j: usize) -> [f64; 2];
    fn has_joint_limits(&self) -> bool;
    fn joint_rate_limit(&self, j: usize) -> f64;
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]);
    fn forward(&self, q: &Config<D>, state: &mut KinState<D>);
    fn prepare(&self, q: &Config<D>, state: &mut KinState<D>);
    fn velocities(&self, state: &KinState<D>, u: &[f64], out: &mut [Vector<D>]);
    fn gradient_row(&self, state: &KinState<D>, i: usize, g: &Vector<D>, out: &mut [f64]);
    fn acceleration_bounds(&self, q: &Config<D>, u: &[f64], dt: f64, out: &mut [f64]);
}

macro_rules! kinematics_via_any_dim {
    ($ty:ty, $d:literal) => {
        impl Kinematics<$d> for $ty {
            fn edge_points(&self) -> usize {
                AnyDim::<$d>::edge_points(self)
            }
            fn joint_count(&self) -> usize {
                AnyDim::<$d>::joint_count(self)
            }
            fn base_axes(&self) -> &[usize] {
                AnyDim::<$d>::base_axes(self)
            }
            fn base_drive(&self) -> $crate::kinematics::BaseDrive {
                AnyDim::<$d>::base_drive(self)
            }
            fn reach(&self) -> f64 {
                AnyDim::<$d>::reach(self)
            }
            fn joint_wraps(&self, j: usize) -> bool {
                AnyDim::<$d>::joint_wraps(self, j)
            }
            fn joint_limits(&self, j: usize) -> [f64; 2] {
                AnyDim::<$d>::joint_limits(self, j)
            }
            fn has_joint_limits(&self) -> bool {
                AnyDim::<$d>::has_joint_limits(self)
            }
            fn joint_rate_limit(&self, j: usize) -> f64 {
                AnyDim::<$d>::joint_rate_limit(self, j)
            }
            fn positions(&self, q: &Config<$d>, p: &mut [Vector<$d>]) {
                AnyDim::<$d>::positions(self, q, p)
            }
            fn forward(&self, q: &Config<$d>, s: &mut KinState<$d>) {
                AnyDim::<$d>::forward(self, q, s)
            }
            fn prepare(&self, q: &Config<$d>, s: &mut KinState<$d>) {
                AnyDim::<$d>::prepare(self, q, s)
            }
            fn velocities(&self, s: &KinState<$d>, u: &[f64], out: &mut [Vector<$d>]) {
                AnyDim::<$d>::velocities(self, s, u, out)
            }
            fn gradient_row(&self, s: &KinState<$d>, i: usize, g: &Vector<$d>, out: &mut [f64]) {
                AnyDim::<$d>::gradient_row(self, s, i, g, out)
            }
            fn acceleration_bounds(&self, q: &Config<$d>, u: &[f64], dt: f64, out: &mut [f64]) {
                AnyDim::<$d>::acceleration_bounds(self, q, u, dt, out)
            }
        }
    };
}
pub(crate) use kinematics_via_any_dim;

macro_rules! dispatch {
    ($self:ident, $r:ident => $e:expr) => {
        match &$self.model {
            Model::Rod($r) => $e,
            Model::Mra($r) => $e,
            Model::Serial($r) => $e,
        }
    };
}

impl<const D: usize> Kinematics<D> for Robot<D> {
    fn edge_points(&self) -> usize {
        dispatch!(self, r => AnyDim::<D>::edge_points(r))
    }
    fn joint_count(&self) -> usize {
        dispatch!(self, r => AnyDim::<D>::joint_count(r))
    }
    fn base_axes(&self) -> &[usize] {
        dispatch!(self, r => AnyDim::<D>::base_axes(r))
    }
    fn base_drive(&self) -> BaseDrive {
        dispatch!(self, r => AnyDim::<D>::base_drive(r))
    }
    fn reach(&self) -> f64 {
        dispatch!(self, r => AnyDim::<D>::reach(r))
    }
    fn joint_wraps(&self, j: usize) -> bool {
        dispatch!(self, r => AnyDim::<D>::joint_wraps(r, j))
    }
    fn joint_limits(&self, j: usize) -> [f64; 2] {
        dispatch!(self, r => AnyDim::<D>::joint_limits(r, j))
    }
    fn has_joint_limits(&self) -> bool {
        dispatch!(self, r => AnyDim::<D>::has_joint_limits(r))
    }
    fn joint_rate_limit(&self, j: usize) -> f64 {
        dispatch!(self, r => AnyDim::<D>::joint_rate_limit(r, j))
    }
    #[inline]
    fn point_radius(&self, i: usize) -> f64 {
        self.point_radius.get(i).copied().unwrap_or(0.0)
    }
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]) {
        dispatch!(self, r => AnyDim::<D>::positions(r, q, points))
    }
    fn forward(&self, q: &Config<D>, state: &mut KinState<D>) {
        dispatch!(self, r => AnyDim::<D>::forward(r, q, state))
    }
    fn prepare(&self, q: &Config<D>, state: &mut KinState<D>) {
        dispatch!(self, r => AnyDim::<D>::prepare(r, q, state))
    }
    fn velocities(&self, state: &KinState<D>, u: &[f64], out: &mut [Vector<D>]) {
        dispatch!(self, r => AnyDim::<D>::velocities(r, state, u, out))
    }
    fn gradient_row(&self, state: &KinState<D>, i: usize, g: &Vector<D>, out: &mut [f64]) {
        dispatch!(self, r => AnyDim::<D>::gradient_row(r, state, i, g, out))
    }
    fn acceleration_bounds(&self, q: &Config<D>, u: &[f64], dt: f64, out: &mut [f64]) {
        dispatch!(self, r => AnyDim::<D>::acceleration_bounds(r, q, u, dt, out))
    }
}

/// The first `min(D, 3)` components of `v` as a `D`-vector (a 3D model's point in a `D`-space).
#[inline]
pub(crate) fn from3<const D: usize>(v: &Vector3<f64>) -> Vector<D> {
    Vector::<D>::from_fn(|k, _| if k < 3 { v[k] } else { 0.0 })
}

/// `v` embedded in 3D (zero beyond its dimension).
#[inline]
pub(crate) fn to3<const D: usize>(v: &Vector<D>) -> Vector3<f64> {
    Vector3::from_fn(|k, _| if k < D { v[k] } else { 0.0 })
}

pub(crate) fn check_links(links: &[f64]) -> Result<()> {
    if links.is_empty() {
        return Err(Error::invalid(
            "robot.links",
            "needs at least one link (N_ep >= 2)",
        ));
    }
    for (i, l) in links.iter().enumerate() {
        if !l.is_finite() || *l <= 0.0 {
            return Err(Error::invalid(
                format!("robot.links[{i}]"),
                format!("link length must be a positive finite number, got {l}"),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
