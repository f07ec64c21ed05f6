//! The MRA CBF-QP (paper Sec. III-C):
//!
//! ```text
//! u* = argmin 1/2 (u - K)^T W (u - K)
//!      s.t.   grad H_k(x_i)^T J_i(q) u >= -alpha(H_k(x_i))    for every edge point i   (eq. 12)
//!             lo <= u <= hi                                   (optional input limits)
//! ```
//!
//! `J_i = dx_i/du` comes from the kinematic model, `H_k(x) = 1 - (x-c)^T B (x-c)` is the current
//! ellipsoid, `alpha(h) = a h` (the paper uses `a = 1`). One linear constraint per edge point; the
//! single edge-point CBF-QP (EP CBF-QP) is the `N_ep = 1` special case of the same code.

use crate::error::{Error, Result};
use crate::geometry::SafeSet;
use crate::kinematics::{Config, KinState, Kinematics};
use mra_qp::{Constraint, Problem, QpWorkspace, Status};

/// The per-call parameters of the filter.
#[derive(Clone, Copy, Debug)]
pub struct FilterParams<'a> {
    /// Gain `a` of the class-K function `alpha(h) = a h` (> 0).
    pub alpha: f64,
    /// Diagonal weights `W` (length m), `None` for the identity (as in the paper).
    pub weights: Option<&'a [f64]>,
    /// Input lower bounds (length m, may be `-inf`), or `None`.
    pub lower: Option<&'a [f64]>,
    /// Input upper bounds (length m, may be `+inf`), or `None`.
    pub upper: Option<&'a [f64]>,
}

impl Default for FilterParams<'_> {
    fn default() -> Self {
        FilterParams {
            alpha: 1.0,
            weights: None,
            lower: None,
            upper: None,
        }
    }
}

/// What one filter call produced (borrowed from the filter's buffers).
#[derive(Debug)]
pub struct FilterOutput<'a> {
    /// The safe input `u*` (length m). On an infeasible QP it is the last iterate and must not
    /// be applied as is; see [`status`](Self::status).
    pub u: &'a [f64],
    /// `H_k(x_i)` at every edge point (the smallest over the set's barriers).
    pub barrier: &'a [f64],
    /// Indices of the edge points whose CBF constraint is active at `u*`.
    pub active: &'a [usize],
    /// The QP status.
    pub status: Status,
}

/// Buffers of the safety filter for one robot; reused every control step without allocation.
///
/// # Example
/// ```
/// use safe_mra::control::{FilterParams, SafetyFilter};
/// use safe_mra::geometry::Ellipsoid;
/// use safe_mra::kinematics::{Config, Rod};
/// use nalgebra::{Matrix2, Vector2};
/// let rod = Rod::new(1.0).unwrap();
/// let ell = Ellipsoid::new(Vector2::new(0.0, 0.5), Matrix2::identity() * 0.25).unwrap();
/// let q = Config::new(Vector2::new(0.0, 0.0), vec![0.0]); // rod along +y
/// let mut f = SafetyFilter::new(&rod);
/// // the nominal input pushes the base far down-left; the filter slows it at the boundary
/// let out = f.filter(&rod, &q, &ell, &[-5.0, -5.0, 0.0], &FilterParams::default()).unwrap();
/// assert_eq!(out.status, mra_qp::Status::Optimal);
/// assert!(out.barrier.iter().all(|h| *h >= 0.0));
/// ```
#[derive(Clone, Debug)]
pub struct SafetyFilter<const D: usize> {
    kin: KinState<D>,
    a: Vec<f64>,
    b: Vec<f64>,
    h: Vec<f64>,
    u: Vec<f64>,
    active: Vec<usize>,
    qp: QpWorkspace,
}

impl<const D: usize> SafetyFilter<D> {
    /// Buffers sized for `robot`.
    pub fn new(robot: &impl Kinematics<D>) -> Self {
        let n = robot.edge_points();
        let m = robot.inputs();
        SafetyFilter {
            kin: KinState::new(n, m),
            a: vec![0.0; n * m],
            b: vec![0.0; n],
            h: vec![0.0; n],
            u: vec![0.0; m],
            active: Vec::with_capacity(n),
            qp: QpWorkspace::new(m, n),
        }
    }

    /// The kinematic state (edge points and Jacobians) of the last call.
    pub fn kinematics(&self) -> &KinState<D> {
        &self.kin
    }

    /// The constraint matrix `A` (row-major, one row per edge point) and right-hand side `b` of
    /// the last call: `A u >= b`.
    pub fn constraints(&self) -> (&[f64], &[f64]) {
        (&self.a, &self.b)
    }

    /// The QP workspace (iterations, multipliers of the last solve).
    pub fn qp(&self) -> &QpWorkspace {
        &self.qp
    }

    /// Solves the MRA CBF-QP at configuration `q` against the safe set `ell` (an ellipsoid as in
    /// the paper, or any [`SafeSet`]: one constraint per edge point and barrier) with nominal input
    /// `nominal` (length m). Bad input (wrong lengths, non-finite numbers, alpha <= 0) is an
    /// error; an infeasible QP is a status.
    pub fn filter(
        &mut self,
        robot: &impl Kinematics<D>,
        q: &Config<D>,
        ell: &impl SafeSet<D>,
        nominal: &[f64],
        params: &FilterParams<'_>,
    ) -> Result<FilterOutput<'_>> {
        let n = robot.edge_points();
        let m = robot.inputs();
        if self.kin.points.len() != n || self.kin.inputs() != m {
            return Err(Error::invalid(
                "robot",
                "the filter was built for a different robot",
            ));
        }
        crate::error::check_len("nominal", nominal.len(), m)?;
        crate::error::check_len("angles", q.angles.len(), n - 1)?;
        crate::error::check_finite("nominal", nominal)?;
        crate::error::check_finite("angles", &q.angles)?;
        crate::error::check_finite("base", q.base.as_slice())?;
        if !(params.alpha > 0.0) || !params.alpha.is_finite() {
            return Err(Error::invalid("alpha", "must be a positive finite number"));
        }
        robot.forward(q, &mut self.kin);
        self.assemble(ell, params.alpha);
        let mut problem = Problem::new(nominal, &self.a, &self.b);
        problem.weights = params.weights;
        problem.lower = params.lower;
        problem.upper = params.upper;
        let status = self
            .qp
            .solve(&problem, &mut self.u)
            .map_err(|e| Error::invalid("qp", e.to_string()))?;
        self.active.clear();
        let per_point = ell.barriers();
        for c in self.qp.active() {
            if let Constraint::Row(r) = c {
                let i = r / per_point;
                if !self.active.contains(&i) {
                    self.active.push(i);
                }
            }
        }
        Ok(FilterOutput {
            u: &self.u,
            barrier: &self.h,
            active: &self.active,
            status,
        })
    }

    /// Row `(i, j)`: `a = grad H_j(x_i)^T J_i`, `b = -alpha H_j(x_i)` (eq. 12), for every edge
    /// point `i` and barrier `j` of the safe set. Buffers grow only when a set has more barriers
    /// than any before.
    fn assemble(&mut self, ell: &impl SafeSet<D>, alpha: f64) {
        let m = self.kin.inputs();
        let n = self.kin.points.len();
        let k = ell.barriers();
        if self.b.len() != n * k {
            self.a.resize(n * k * m, 0.0);
            self.b.resize(n * k, 0.0);
        }
        for i in 0..n {
            let x = self.kin.points[i];
            let mut hmin = f64::INFINITY;
            for j in 0..k {
                let g = ell.gradient_at(j, &x);
                let h = ell.barrier_at(j, &x);
                hmin = hmin.min(h);
                let r = i * k + j;
                self.b[r] = -alpha * h;
                let row = &mut self.a[r * m..(r + 1) * m];
                row.fill(0.0);
                for ax in 0..D {
                    let gr = g[ax];
                    if gr == 0.0 {
                        continue;
                    }
                    let jr = self.kin.jac_row(i, ax);
                    for c in 0..m {
                        row[c] += gr * jr[c];
                    }
                }
            }
            self.h[i] = hmin;
        }
    }
}
