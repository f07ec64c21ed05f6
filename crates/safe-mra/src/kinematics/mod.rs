//! Kinematics of the MRA as edge points joined by rigid links (paper eq. 9-11).
//!
//! A configuration `q = (base position, theta_1 .. theta_{N_ep-1})`; the input is
//! `u = [v (one component per driven base axis), theta_dot_1 .. theta_dot_{N_ep-1}]` (eq. 9), and
//! the configuration moves as `base[axis_k] += v_k dt`, `theta += theta_dot dt`: exactly linear in
//! configuration space, nonlinear in the workspace. A model fills the positions of all edge points
//! and their analytic Jacobians `dx_i/du` into a preallocated [`KinState`].
//!
//! Models: [`Rod`] (Sec. IV-A), [`Mra`] (Sec. IV-B, the paper's formula literally) and [`Chain`]
//! (a general, physically consistent serial chain of revolute joints). [`Robot`] is the closed set
//! of the three, which is what the scenario files and the CLI use.

mod chain;
mod mra;
mod rod;

pub use chain::{Chain, Joint};
pub use mra::Mra;
pub use rod::Rod;

use crate::error::{Error, Result};
use crate::geometry::Vector;

/// A configuration: base position (edge point 1) and joint angles.
#[derive(Clone, Debug, PartialEq)]
pub struct Config<const D: usize> {
    /// Position of edge point 1 (the mobile base).
    pub base: Vector<D>,
    /// `theta_1 .. theta_{N_ep-1}` in radians.
    pub angles: Vec<f64>,
}

impl<const D: usize> Config<D> {
    /// A configuration from its parts.
    pub fn new(base: Vector<D>, angles: Vec<f64>) -> Self {
        Config { base, angles }
    }

    /// Moves the configuration by `u` held for `dt` (exact: the configuration is linear in u).
    pub fn integrate(&mut self, base_axes: &[usize], u: &[f64], dt: f64) {
        let n1 = base_axes.len();
        for (k, &ax) in base_axes.iter().enumerate() {
            self.base[ax] += u[k] * dt;
        }
        for (j, a) in self.angles.iter_mut().enumerate() {
            *a += u[n1 + j] * dt;
        }
    }

    /// Copies `other` into `self` without allocating (same number of angles).
    pub fn copy_from(&mut self, other: &Config<D>) {
        self.base = other.base;
        self.angles.copy_from_slice(&other.angles);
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

/// Edge points and their Jacobians, preallocated for one robot.
#[derive(Clone, Debug)]
pub struct KinState<const D: usize> {
    /// Edge point positions `x_1 .. x_{N_ep}`.
    pub points: Vec<Vector<D>>,
    jac: Vec<f64>,
    m: usize,
}

impl<const D: usize> KinState<D> {
    /// Buffers for `n_ep` edge points and `m` inputs.
    pub fn new(n_ep: usize, m: usize) -> Self {
        KinState {
            points: vec![Vector::<D>::zeros(); n_ep],
            jac: vec![0.0; n_ep * D * m],
            m,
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

    /// `d x_i[r] / d u_j`.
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

    /// Mutable Jacobian rows of edge point `i` (D rows of length m, row-major).
    #[inline]
    pub fn jac_block_mut(&mut self, i: usize) -> &mut [f64] {
        let s = i * D * self.m;
        &mut self.jac[s..s + D * self.m]
    }

    /// All Jacobian entries (point-major, then row, then input).
    pub fn jac_all_mut(&mut self) -> &mut [f64] {
        &mut self.jac
    }

    /// Copies the Jacobian block of point `from` onto point `to`.
    #[inline]
    pub fn copy_block(&mut self, from: usize, to: usize) {
        let len = D * self.m;
        self.jac.copy_within(from * len..(from + 1) * len, to * len);
    }
}

/// A kinematic model of an MRA in `D` dimensions.
pub trait Kinematics<const D: usize> {
    /// `N_ep`, the number of edge points.
    fn edge_points(&self) -> usize;
    /// The workspace axes the base translates along (`n_1` of them).
    fn base_axes(&self) -> &[usize];
    /// The number of inputs `m = n_1 + N_ep - 1`.
    fn inputs(&self) -> usize {
        self.base_axes().len() + self.edge_points() - 1
    }
    /// `l_1 .. l_{N_ep-1}`.
    fn link_lengths(&self) -> Vec<f64>;
    /// Positions of every edge point into `points` (length N_ep).
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]);
    /// Positions and Jacobians `dx_i/du` into `state`. Does not allocate.
    fn forward(&self, q: &Config<D>, state: &mut KinState<D>);
}

/// The three models behind one type, as scenario files name them.
#[derive(Clone, Debug, PartialEq)]
pub enum Robot {
    /// The 2D rigid rod (Sec. IV-A).
    Rod(Rod),
    /// The paper's 3D MRA (Sec. IV-B), literally.
    Mra(Mra),
    /// A general serial chain.
    Chain(Chain),
}

impl Robot {
    /// The model name as scenario files spell it.
    pub fn model_name(&self) -> &'static str {
        match self {
            Robot::Rod(_) => "rod",
            Robot::Mra(_) => "mra",
            Robot::Chain(_) => "chain",
        }
    }

    /// Checks that the model works in `dim` dimensions: `rod` is 2D, `mra` is 3D, `chain` is 3D
    /// or planar (every axis along z, every link in the xy plane) in 2D.
    pub fn check_dimension(&self, dim: usize) -> Result<()> {
        let ok = match self {
            Robot::Rod(_) => dim == 2,
            Robot::Mra(_) => dim == 3,
            Robot::Chain(c) => c.supports_dimension(dim),
        };
        if ok {
            Ok(())
        } else {
            let why = match self {
                Robot::Rod(_) => "the rod model is planar: it needs a 2D workspace".to_string(),
                Robot::Mra(_) => "the mra model needs a 3D workspace".to_string(),
                Robot::Chain(_) => format!(
                    "this chain does not fit a {dim}D workspace (in 2D every joint axis must be \
                     [0, 0, +-1], every link must have z = 0 and the base axes must be 0 or 1)"
                ),
            };
            Err(Error::invalid("robot.model", why))
        }
    }
}

macro_rules! dispatch {
    ($self:ident, $r:ident => $e:expr) => {
        match $self {
            Robot::Rod($r) => $e,
            Robot::Mra($r) => $e,
            Robot::Chain($r) => $e,
        }
    };
}

impl<const D: usize> Kinematics<D> for Robot {
    fn edge_points(&self) -> usize {
        dispatch!(self, r => Kinematics::<D>::edge_points(r))
    }
    fn base_axes(&self) -> &[usize] {
        dispatch!(self, r => Kinematics::<D>::base_axes(r))
    }
    fn link_lengths(&self) -> Vec<f64> {
        dispatch!(self, r => Kinematics::<D>::link_lengths(r))
    }
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]) {
        dispatch!(self, r => r.positions(q, points))
    }
    fn forward(&self, q: &Config<D>, state: &mut KinState<D>) {
        dispatch!(self, r => r.forward(q, state))
    }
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
