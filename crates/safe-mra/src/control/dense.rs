//! The MRA CBF-QP the textbook way: every Jacobian from [`Kinematics::forward`], the whole
//! constraint matrix assembled, and the dense Goldfarb-Idnani solver of `mra-qp` (QR of the
//! active normals). It is `O(N_ep^2)` per step and shares no constraint code with the fast
//! [`SafetyFilter`](super::SafetyFilter), which is why the tests use it as the reference; the
//! `bench` command also hands its matrices to other QP solvers.

use super::filter::{FilterConstraint, FilterOutput, FilterParams, FilterStatus, check_call};
use crate::error::{Error, Result};
use crate::geometry::SafeSet;
use crate::kinematics::{Config, KinState, Kinematics};
use mra_qp::{Constraint, Problem, QpWorkspace, Status};

/// Buffers of the dense reference filter for one robot.
///
/// # Example
/// ```
/// use safe_mra::control::{DenseFilter, FilterParams, FilterStatus};
/// use safe_mra::geometry::Ellipsoid;
/// use safe_mra::kinematics::{Config, Rod};
/// use nalgebra::{Matrix2, Vector2};
/// let rod = Rod::new(1.0).unwrap();
/// let ell = Ellipsoid::new(Vector2::new(0.0, 0.5), Matrix2::identity() * 0.25).unwrap();
/// let q = Config::new(Vector2::new(0.0, 0.0), vec![0.0]);
/// let mut f = DenseFilter::new(&rod);
/// let out = f.filter(&rod, &q, &ell, &[-5.0, -5.0, 0.0], &FilterParams::default()).unwrap();
/// assert_eq!(out.status, FilterStatus::Optimal);
/// ```
#[derive(Clone, Debug)]
pub struct DenseFilter<const D: usize> {
    kin: KinState<D>,
    a: Vec<f64>,
    b: Vec<f64>,
    ids: Vec<FilterConstraint>,
    target: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    h: Vec<f64>,
    u: Vec<f64>,
    active: Vec<usize>,
    qp: QpWorkspace,
}

impl<const D: usize> DenseFilter<D> {
    /// Buffers sized for `robot`.
    pub fn new(robot: &impl Kinematics<D>) -> Self {
        let n = robot.edge_points();
        let m = robot.inputs();
        DenseFilter {
            kin: KinState::new(n, m),
            a: vec![0.0; n * m],
            b: vec![0.0; n],
            ids: Vec::with_capacity(n),
            target: vec![0.0; m],
            lo: vec![0.0; m],
            hi: vec![0.0; m],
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

    /// The constraint matrix `A` (row-major) and right-hand side `b` of the last call, `A u >= b`
    /// (the CBF rows of every edge point and barrier, then the joint-limit rows; the input box
    /// is separate, as [`FilterParams`] gives it).
    pub fn constraints(&self) -> (&[f64], &[f64]) {
        (&self.a, &self.b)
    }

    /// The dense QP workspace (iterations, multipliers of the last solve).
    pub fn qp(&self) -> &QpWorkspace {
        &self.qp
    }

    /// Same contract as [`SafetyFilter::filter`](super::SafetyFilter::filter).
    pub fn filter(
        &mut self,
        robot: &impl Kinematics<D>,
        q: &Config<D>,
        set: &impl SafeSet<D>,
        nominal: &[f64],
        params: &FilterParams<'_>,
    ) -> Result<FilterOutput<'_>> {
        self.filter_with(robot, q, set, &mut [], nominal, params)
    }

    /// Same contract as [`SafetyFilter::filter_with`](super::SafetyFilter::filter_with): the
    /// rows of every provider (after its `update` at the edge points) join the constraint
    /// matrix, each `sum_t g_t^T J_{i_t} u >= -alpha h` from the dense Jacobians, after the
    /// joint-limit rows. A provider that cannot give its rows stops the robot.
    pub fn filter_with(
        &mut self,
        robot: &impl Kinematics<D>,
        q: &Config<D>,
        set: &impl SafeSet<D>,
        providers: &mut [&mut dyn super::ConstraintProvider<D>],
        nominal: &[f64],
        params: &FilterParams<'_>,
    ) -> Result<FilterOutput<'_>> {
        let scale = check_call(robot, &self.kin, q, nominal, params)?;
        let inv = 1.0 / scale;
        let n = robot.edge_points();
        let m = robot.inputs();
        let n1 = m - robot.joint_count();
        robot.forward(q, &mut self.kin);
        self.a.clear();
        self.b.clear();
        self.ids.clear();
        let k = set.barriers();
        for i in 0..n {
            let x = self.kin.points[i];
            let depth = set.barrier_margin(robot.point_radius(i));
            let mut hmin = f64::INFINITY;
            for j in 0..k {
                let g = set.gradient_at(j, &x);
                let h = set.barrier_at(j, &x) - depth;
                hmin = hmin.min(h);
                for c in 0..m {
                    let mut v = 0.0;
                    for ax in 0..D {
                        v += g[ax] * self.kin.jac(i, ax, c);
                    }
                    self.a.push(v);
                }
                self.b.push(-params.alpha * (h - params.margin) * inv);
                self.ids.push(FilterConstraint::Barrier {
                    point: i,
                    barrier: j,
                });
            }
            self.h[i] = hmin;
        }
        for j in 0..robot.joint_count() {
            let [lo, hi] = robot.joint_limits(j);
            let qj = q.joints[j];
            for (upper, h) in [(false, qj - lo), (true, hi - qj)] {
                if h.is_finite() {
                    let at = self.a.len();
                    self.a.resize(at + m, 0.0);
                    self.a[at + n1 + j] = if upper { -1.0 } else { 1.0 };
                    self.b.push(-params.alpha * h * inv);
                    self.ids.push(if upper {
                        FilterConstraint::JointUpper(j)
                    } else {
                        FilterConstraint::JointLower(j)
                    });
                }
            }
        }
        let mut provided = true;
        for (pi, p) in providers.iter_mut().enumerate() {
            provided &= p.update(&self.kin.points);
            for r in 0..p.rows() {
                let (key, h, terms) = p.row(r);
                for c in 0..m {
                    let mut v = 0.0;
                    for t in terms {
                        for ax in 0..D {
                            v += t.g[ax] * self.kin.jac(t.point, ax, c);
                        }
                    }
                    self.a.push(v);
                }
                self.b.push(-params.alpha * h * inv);
                self.ids
                    .push(FilterConstraint::Provided { provider: pi, key });
            }
        }
        for j in 0..m {
            self.target[j] = nominal[j] * inv;
            self.lo[j] = params.lower.map_or(f64::NEG_INFINITY, |l| l[j] * inv);
            self.hi[j] = params.upper.map_or(f64::INFINITY, |h| h[j] * inv);
        }
        if !provided
            || !(self
                .a
                .iter()
                .chain(&self.b)
                .chain(&self.h)
                .all(|v| v.is_finite()))
        {
            // an overflowing barrier is no constraint: fail closed, as the fast path does
            self.u.fill(0.0);
            self.active.clear();
            return Ok(FilterOutput {
                u: &self.u,
                barrier: &self.h,
                active: &self.active,
                status: FilterStatus::NumericalFailure,
            });
        }
        let mut problem = Problem::new(&self.target, &self.a, &self.b);
        problem.weights = params.weights;
        if params.lower.is_some() || params.upper.is_some() {
            problem = problem.with_bounds(&self.lo, &self.hi);
        }
        let status = self
            .qp
            .solve(&problem, &mut self.u)
            .map_err(|e| Error::invalid("qp", e.to_string()))?;
        let map = |c: Constraint| match c {
            Constraint::Row(r) => self.ids[r],
            Constraint::Lower(j) => FilterConstraint::InputLower(j),
            Constraint::Upper(j) => FilterConstraint::InputUpper(j),
        };
        let status = match status {
            Status::Optimal => FilterStatus::Optimal,
            Status::Infeasible { constraint } => FilterStatus::Infeasible {
                constraint: map(constraint),
            },
            Status::IterationLimit => FilterStatus::IterationLimit,
            Status::NumericalFailure => FilterStatus::NumericalFailure,
        };
        self.active.clear();
        for &c in self.qp.active() {
            if let FilterConstraint::Barrier { point, .. } = map(c)
                && !self.active.contains(&point)
            {
                self.active.push(point);
            }
        }
        let mut status = status;
        if status == FilterStatus::Optimal {
            for v in self.u.iter_mut() {
                *v *= scale;
            }
            if !self.u.iter().all(|v| v.is_finite()) {
                status = FilterStatus::NumericalFailure;
            }
        }
        if status != FilterStatus::Optimal {
            self.u.fill(0.0);
            self.active.clear();
        }
        Ok(FilterOutput {
            u: &self.u,
            barrier: &self.h,
            active: &self.active,
            status,
        })
    }
}
