//! The MRA CBF-QP (paper Sec. III-C):
//!
//! ```text
//! u* = argmin 1/2 (u - K)^T W (u - K)
//!      s.t.   grad H_k(x_i)^T J_i(q) u >= -alpha(H_k(x_i))    for every edge point i   (eq. 12)
//!             lo <= u <= hi                                   (optional input limits)
//!             +-q_dot_j >= -alpha (q_j - lim_j)               (joint position limits, as CBFs)
//! ```
//!
//! `J_i = dx_i/du` comes from the kinematic model, `H_k(x) = 1 - (x-c)^T B (x-c)` is the current
//! ellipsoid (or one linear barrier per face of a polytope safe set), `alpha(h) = a h` (the paper
//! uses `a = 1`). Each edge point keeps its own body inside: `H_k` is taken less
//! [`SafeSet::barrier_margin`] of [`Kinematics::point_radius`] (0 when every body has the
//! regions' margin as its radius, the paper's case). One linear constraint per edge point and barrier; the single edge-point CBF-QP
//! (EP CBF-QP) is the `N_ep = 1` special case of the same code. Joint limits `h = q_j - lo_j`,
//! `h = hi_j - q_j` come from the model ([`Kinematics::joint_limits`]) and share `alpha`.
//!
//! # The O(N_ep) step
//! [`SafetyFilter`] never forms a Jacobian or the constraint matrix. The slack of every CBF row
//! at an input `u` is `grad H(x_i) . v_i(u) + alpha H(x_i)`, and all edge-point velocities
//! `v_i(u) = J_i u` come from one velocity recursion along the chain
//! ([`Kinematics::velocities`], `O(N_ep)`). The QP is solved by a dual active-set method on the
//! Gram matrix of the active rows only ([`active_set`](super::active_set)); a row
//! `grad H^T J_i` is built ([`Kinematics::gradient_row`], `O(N_ep)`) only when its constraint
//! enters the active set, and the previous step's active set is the warm start. With the 1-2
//! active constraints a CBF-QP has, a step costs a few `O(N_ep)` passes. A cold step adds 5-8
//! constraints, and each full pass keeps the rows it found most violated with their rows
//! written down ([`candidates`](super::candidates)): the next iterates are checked against
//! those first (a dot of length m each), and a full pass runs only when none of them is
//! violated, so a cold step takes about three passes instead of one per addition (the safe
//! set's rows and the limits; a provider's rows are found by full passes, as before). The last
//! full pass alone says "optimal".
//! [`DenseFilter`](super::DenseFilter) is the textbook path (dense Jacobians, dense QP) kept as
//! the reference the tests compare against.
//!
//! # Safety-first fallback
//! When the QP is infeasible (or the solver fails), the output `u` is zero: the arm stops. Every
//! barrier row is satisfied by `u = 0` when every `H >= 0` (its right-hand side is `-alpha H`),
//! so stopping is always safe for the safe set; it ignores an input box that excludes zero.
//!
//! # Scaling
//! The constraints are homogeneous in `(u, b)`, so a nominal input of enormous magnitude is
//! solved as `u = s u'` with target `K / s`, right-hand sides `b / s` and bounds `/ s`
//! (`s = max |K_j|` when it exceeds 1e8): `1e308` never overflows into a false "infeasible".

use super::active_set::{ActiveSet, Oracle, Outcome};
use super::candidates::Candidates;
use super::provider::{ConstraintProvider, Term};
use crate::error::{FilterError, Result};
use crate::geometry::{SafeSet, Vector};
use crate::kinematics::{Config, KinState, Kinematics};
use std::fmt;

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
    /// Barrier margin `h0 >= 0`: the CBF rows become `grad H . v >= -alpha (H - h0)`, so the arm
    /// settles at `H = h0` instead of on the boundary (default 0, the paper's eq. 12). A sampled
    /// controller needs a little: on the boundary of a strictly convex set every tangential
    /// step leaves it, so the step guard would stop the arm there for good.
    pub margin: f64,
}

impl Default for FilterParams<'_> {
    fn default() -> Self {
        FilterParams {
            alpha: 1.0,
            weights: None,
            lower: None,
            upper: None,
            margin: 0.0,
        }
    }
}

/// One constraint of the MRA CBF-QP.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FilterConstraint {
    /// The CBF row of edge point `point` (0-based) and barrier `barrier` of the safe set (0 for
    /// an ellipsoid, the face index for a polytope).
    Barrier {
        /// Edge point.
        point: usize,
        /// Barrier of the safe set.
        barrier: usize,
    },
    /// `u_j >= lower_j`.
    InputLower(usize),
    /// `u_j <= upper_j`.
    InputUpper(usize),
    /// The CBF of joint `j`'s lower position limit.
    JointLower(usize),
    /// The CBF of joint `j`'s upper position limit.
    JointUpper(usize),
    /// Row `key` of constraint provider `provider` (a self-collision pair, ...).
    Provided {
        /// Index of the provider in the call.
        provider: usize,
        /// The row's stable key in that provider.
        key: usize,
    },
}

impl fmt::Display for FilterConstraint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FilterConstraint::Barrier { point, barrier } => {
                write!(f, "the CBF of edge point {} (barrier {barrier})", point + 1)
            }
            FilterConstraint::InputLower(j) => write!(f, "lower input bound on u[{j}]"),
            FilterConstraint::InputUpper(j) => write!(f, "upper input bound on u[{j}]"),
            FilterConstraint::JointLower(j) => write!(f, "lower position limit of joint {j}"),
            FilterConstraint::JointUpper(j) => write!(f, "upper position limit of joint {j}"),
            FilterConstraint::Provided { provider, key } => {
                write!(f, "row {key} of constraint provider {provider}")
            }
        }
    }
}

/// How a filter call ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FilterStatus {
    /// `u` is the unique optimum of the CBF-QP.
    Optimal,
    /// No input satisfies every constraint; `constraint` is one that cannot be met together
    /// with those active when it was tried. `u` is the fallback (stop).
    Infeasible {
        /// The constraint that proved infeasibility.
        constraint: FilterConstraint,
    },
    /// The iteration limit was reached (degenerate cycling); `u` is the fallback (stop).
    IterationLimit,
    /// Rounding broke the factorization; `u` is the fallback (stop).
    NumericalFailure,
}

impl FilterStatus {
    /// The status as JSON and the CLI spell it.
    pub fn name(&self) -> &'static str {
        match self {
            FilterStatus::Optimal => "optimal",
            FilterStatus::Infeasible { .. } => "infeasible",
            FilterStatus::IterationLimit => "iteration_limit",
            FilterStatus::NumericalFailure => "numerical_failure",
        }
    }
}

/// What one filter call produced (borrowed from the filter's buffers).
#[derive(Debug)]
pub struct FilterOutput<'a> {
    /// The safe input `u*` (length m); the fallback `u = 0` (stop) unless the status is
    /// [`FilterStatus::Optimal`].
    pub u: &'a [f64],
    /// `H_k(x_i)` at every edge point (the smallest over the set's barriers), less the level
    /// that keeps the point's own body inside ([`SafeSet::slack`] with
    /// [`Kinematics::point_radius`]): `>= 0` exactly when the body is in the set.
    pub barrier: &'a [f64],
    /// Indices of the edge points whose CBF constraint is active at `u*`.
    pub active: &'a [usize],
    /// How the QP ended.
    pub status: FilterStatus,
}

/// Checks a filter call's inputs (lengths, finiteness, alpha, box) and returns the scaling `s`.
pub(crate) fn check_call<const D: usize>(
    robot: &impl Kinematics<D>,
    kin: &KinState<D>,
    q: &Config<D>,
    nominal: &[f64],
    params: &FilterParams<'_>,
) -> std::result::Result<f64, FilterError> {
    let n = robot.edge_points();
    let m = robot.inputs();
    if kin.points.len() != n || kin.inputs() != m {
        return Err(FilterError::WrongRobot);
    }
    let len = |what, got: usize, expected| {
        if got == expected {
            Ok(())
        } else {
            Err(FilterError::Length {
                what,
                got,
                expected,
            })
        }
    };
    let finite = |what, v: &[f64]| match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(FilterError::NotFinite { what, index }),
        None => Ok(()),
    };
    len("nominal", nominal.len(), m)?;
    len("joints", q.joints.len(), robot.joint_count())?;
    finite("nominal", nominal)?;
    finite("joints", &q.joints)?;
    finite("base", q.base.as_slice())?;
    if !(params.alpha > 0.0) || !params.alpha.is_finite() {
        return Err(FilterError::Alpha(params.alpha));
    }
    if !(params.margin >= 0.0) || !params.margin.is_finite() {
        return Err(FilterError::Margin(params.margin));
    }
    if let Some(w) = params.weights {
        len("weights", w.len(), m)?;
        if let Some(i) = w.iter().position(|v| !(*v > 0.0 && v.is_finite())) {
            return Err(FilterError::Weight(i));
        }
    }
    for (what, b, wrong) in [
        ("lower", params.lower, f64::INFINITY),
        ("upper", params.upper, f64::NEG_INFINITY),
    ] {
        if let Some(b) = b {
            len(what, b.len(), m)?;
            if let Some(index) = b.iter().position(|v| v.is_nan() || *v == wrong) {
                let problem = if b[index].is_nan() {
                    "is NaN"
                } else {
                    "is infinite on the wrong side"
                };
                return Err(FilterError::Bound {
                    what,
                    index,
                    problem,
                });
            }
        }
    }
    if let (Some(lo), Some(hi)) = (params.lower, params.upper)
        && let Some(index) = (0..m).find(|&i| lo[i] > hi[i])
    {
        return Err(FilterError::Inverted {
            index,
            lower: lo[index],
            upper: hi[index],
        });
    }
    let big = nominal.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    Ok(if big > 1e8 { big } else { 1.0 })
}

/// The constraints of one call, evaluated through the fast kinematic view.
struct Cbf<'a, 'p, const D: usize, R: Kinematics<D>> {
    robot: &'a R,
    kin: &'a KinState<D>,
    q: &'a Config<D>,
    /// right-hand sides `-alpha H / s` and gradients per (point, barrier)
    rhs: &'a [f64],
    grad: &'a [Vector<D>],
    per_point: usize,
    vel: &'a mut [Vector<D>],
    alpha: f64,
    inv_scale: f64,
    lower: Option<&'a [f64]>,
    upper: Option<&'a [f64]>,
    n1: usize,
    /// joints with a finite limit: (joint, `b` of the lower limit's row, `b` of the upper's),
    /// `b = -alpha h / s` (`-inf` for a side without a limit: never violated)
    limits: &'a [(usize, f64, f64)],
    /// rows beyond the safe set's, updated at this step's points
    providers: &'a [&'p mut dyn ConstraintProvider<D>],
    /// one row of length m, for summing a provided row's terms
    scratch: &'a mut [f64],
    /// the rows the last full pass found most violated, checked first
    candidates: &'a mut Candidates<FilterConstraint>,
    /// whether to keep candidates at all ([`worth_candidates`])
    use_candidates: bool,
}

/// Whether keeping candidates pays: a written row costs `O(m)` (a chain's row one term per
/// joint before its point, the mra's one per link), a full pass `O(N_ep k)`, and up to
/// [`CAPACITY`](super::candidates::CAPACITY) rows are written per pass. Measured (`bench`,
/// instruction counts and time): the TIAGo's 45 points on 10 inputs gain a fifth of the step,
/// the paper's mra with a link per point (`N_ep` rows on `N_ep + 2` inputs) lost 10-20 % at every
/// `N_ep`. Rows at least three times the inputs keep them.
fn worth_candidates(rows: usize, inputs: usize) -> bool {
    rows >= 3 * inputs
}

/// A constraint counts as violated when its slack is below `-TOL (1 + |a.u| + |b|)`
/// ([`violated`]).
const TOL: f64 = 1e-11;

impl<const D: usize, R: Kinematics<D>> Cbf<'_, '_, D, R> {
    /// `b` of joint `j`'s limit row (`-alpha h / s`), if that limit is finite.
    fn joint_rhs(&self, j: usize, upper: bool) -> Option<f64> {
        let &(_, lo, hi) = self.limits.iter().find(|l| l.0 == j)?;
        let b = if upper { hi } else { lo };
        b.is_finite().then_some(b)
    }
}

impl<const D: usize, R: Kinematics<D>> Oracle for Cbf<'_, '_, D, R> {
    type Id = FilterConstraint;

    fn most_violated(
        &mut self,
        u: &[f64],
        active: &[FilterConstraint],
    ) -> Option<(FilterConstraint, f64)> {
        if self.use_candidates {
            if let Some(hit) = self.candidates.most_violated(u, violated) {
                return Some(hit);
            }
            // none of the kept rows is violated: a full pass, which keeps the most violated rows
            self.candidates.clear();
        }
        let candidates = &mut *self.candidates;
        let mut worst: Option<(FilterConstraint, f64)> = None;
        let mut provided_min = f64::INFINITY;
        let keep = self.use_candidates;
        let mut consider = |id: FilterConstraint, au: f64, b: f64| {
            let s = au - b;
            // a provider's rows are never kept as candidates (see `candidates`), only noted
            if violated(au, b) && !active.contains(&id) {
                if matches!(id, FilterConstraint::Provided { .. }) {
                    provided_min = provided_min.min(s);
                } else if keep && candidates.would_keep(s) {
                    candidates.offer(id, s);
                }
                if worst.is_none_or(|w| s < w.1) {
                    worst = Some((id, s));
                }
            }
        };
        self.robot.velocities(self.kin, u, self.vel);
        let k = self.per_point;
        if k == 1 {
            // one barrier per point (an ellipsoid): a straight pass
            for (i, ((v, b), g)) in self.vel.iter().zip(self.rhs).zip(self.grad).enumerate() {
                let au = g.dot(v);
                if au < *b {
                    let id = FilterConstraint::Barrier {
                        point: i,
                        barrier: 0,
                    };
                    consider(id, au, *b);
                }
            }
        } else {
            for (i, v) in self.vel.iter().enumerate() {
                let (rhs, grad) = (
                    &self.rhs[i * k..(i + 1) * k],
                    &self.grad[i * k..(i + 1) * k],
                );
                for (j, (b, g)) in rhs.iter().zip(grad).enumerate() {
                    let au = g.dot(v);
                    // most constraints are satisfied: test the sign before anything else
                    if au < *b {
                        consider(
                            FilterConstraint::Barrier {
                                point: i,
                                barrier: j,
                            },
                            au,
                            *b,
                        );
                    }
                }
            }
        }
        if let Some(lo) = self.lower {
            for (j, &l) in lo.iter().enumerate() {
                if l.is_finite() {
                    consider(FilterConstraint::InputLower(j), u[j], l * self.inv_scale);
                }
            }
        }
        if let Some(hi) = self.upper {
            for (j, &h) in hi.iter().enumerate() {
                if h.is_finite() {
                    consider(FilterConstraint::InputUpper(j), -u[j], -h * self.inv_scale);
                }
            }
        }
        for &(j, b_lo, b_hi) in self.limits {
            let rate = u[self.n1 + j];
            if rate < b_lo {
                consider(FilterConstraint::JointLower(j), rate, b_lo);
            }
            if -rate < b_hi {
                consider(FilterConstraint::JointUpper(j), -rate, b_hi);
            }
        }
        for (pi, p) in self.providers.iter().enumerate() {
            // one call for all the rows where the provider keeps them in a slice
            if let Some(rows) = p.row_slice() {
                for r in rows {
                    let au: f64 = r.terms().iter().map(|t| t.g.dot(&self.vel[t.point])).sum();
                    let b = -self.alpha * r.h * self.inv_scale;
                    if au < b {
                        consider(
                            FilterConstraint::Provided {
                                provider: pi,
                                key: r.key,
                            },
                            au,
                            b,
                        );
                    }
                }
                continue;
            }
            for k in 0..p.rows() {
                let (key, h, terms) = p.row(k);
                let au: f64 = terms.iter().map(|t| t.g.dot(&self.vel[t.point])).sum();
                let b = -self.alpha * h * self.inv_scale;
                consider(FilterConstraint::Provided { provider: pi, key }, au, b);
            }
        }
        if let Some((id, s)) = worst
            && s < provided_min
            && self.use_candidates
        {
            let mut kept = std::mem::take(self.candidates);
            kept.write_rows(|id, a| self.build_row(id, a));
            kept.take(id);
            *self.candidates = kept;
        }
        worst
    }

    fn row(&mut self, c: FilterConstraint, row: &mut [f64]) -> Option<f64> {
        match self.candidates.row(c, row) {
            Some(b) => Some(b),
            None => self.build_row(c, row),
        }
    }
}

/// Whether a row with `a . u = au` and right-hand side `b` is violated: its slack is below
/// `-TOL (1 + |a.u| + |b|)`.
#[inline]
fn violated(au: f64, b: f64) -> bool {
    au - b < -TOL * (1.0 + au.abs() + b.abs())
}

impl<const D: usize, R: Kinematics<D>> Cbf<'_, '_, D, R> {
    /// Writes constraint `c`'s row `a` (length m) into `row` and returns its `b`.
    fn build_row(&mut self, c: FilterConstraint, row: &mut [f64]) -> Option<f64> {
        let unit = |row: &mut [f64], j: usize, v: f64| {
            row.fill(0.0);
            row[j] = v;
        };
        match c {
            FilterConstraint::Barrier { point, barrier } => {
                if point >= self.vel.len() || barrier >= self.per_point {
                    return None;
                }
                let r = point * self.per_point + barrier;
                self.robot.gradient_row(self.kin, point, &self.grad[r], row);
                Some(self.rhs[r])
            }
            FilterConstraint::InputLower(j) => {
                let l = self.lower?.get(j).copied().filter(|v| v.is_finite())?;
                unit(row, j, 1.0);
                Some(l * self.inv_scale)
            }
            FilterConstraint::InputUpper(j) => {
                let h = self.upper?.get(j).copied().filter(|v| v.is_finite())?;
                unit(row, j, -1.0);
                Some(-h * self.inv_scale)
            }
            FilterConstraint::JointLower(j) | FilterConstraint::JointUpper(j) => {
                if j >= self.q.joints.len() {
                    return None;
                }
                let upper = matches!(c, FilterConstraint::JointUpper(_));
                let b = self.joint_rhs(j, upper)?;
                unit(row, self.n1 + j, if upper { -1.0 } else { 1.0 });
                Some(b)
            }
            FilterConstraint::Provided { provider, key } => {
                let (h, terms) = self.providers.get(provider)?.row_by_key(key)?;
                row.fill(0.0);
                for Term { point, g } in terms {
                    if *point >= self.vel.len() {
                        return None;
                    }
                    self.robot
                        .gradient_row(self.kin, *point, g, &mut self.scratch[..]);
                    for (r, v) in row.iter_mut().zip(self.scratch.iter()) {
                        *r += v;
                    }
                }
                Some(-self.alpha * h * self.inv_scale)
            }
        }
    }
}

/// Buffers of the safety filter for one robot; reused every control step without allocation.
///
/// # Example
/// ```
/// use safe_mra::control::{FilterParams, FilterStatus, SafetyFilter};
/// use safe_mra::geometry::Ellipsoid;
/// use safe_mra::kinematics::{Config, Rod};
/// use nalgebra::{Matrix2, Vector2};
/// let rod = Rod::new(1.0).unwrap();
/// let ell = Ellipsoid::new(Vector2::new(0.0, 0.5), Matrix2::identity() * 0.25).unwrap();
/// let q = Config::new(Vector2::new(0.0, 0.0), vec![0.0]); // rod along +y
/// let mut f = SafetyFilter::new(&rod);
/// // the nominal input pushes the base far down-left; the filter slows it at the boundary
/// let out = f.filter(&rod, &q, &ell, &[-5.0, -5.0, 0.0], &FilterParams::default()).unwrap();
/// assert_eq!(out.status, FilterStatus::Optimal);
/// assert!(out.barrier.iter().all(|h| *h >= 0.0));
/// ```
#[derive(Clone, Debug)]
pub struct SafetyFilter<const D: usize> {
    kin: KinState<D>,
    h: Vec<f64>,
    grad: Vec<Vector<D>>,
    hmin: Vec<f64>,
    vel: Vec<Vector<D>>,
    target: Vec<f64>,
    limits: Vec<(usize, f64, f64)>,
    u: Vec<f64>,
    scratch: Vec<f64>,
    candidates: Candidates<FilterConstraint>,
    active: Vec<usize>,
    qp: ActiveSet<FilterConstraint>,
}

impl<const D: usize> SafetyFilter<D> {
    /// Buffers sized for `robot`.
    pub fn new(robot: &impl Kinematics<D>) -> Self {
        let n = robot.edge_points();
        let m = robot.inputs();
        SafetyFilter {
            kin: KinState::new(n, m),
            h: vec![0.0; n],
            grad: vec![Vector::<D>::zeros(); n],
            hmin: vec![0.0; n],
            vel: vec![Vector::<D>::zeros(); n],
            target: vec![0.0; m],
            limits: Vec::with_capacity(m),
            u: vec![0.0; m],
            scratch: vec![0.0; m],
            candidates: Candidates::new(m),
            active: Vec::with_capacity(n),
            qp: ActiveSet::new(m),
        }
    }

    /// The kinematic state (edge points and the fast view's cache) of the last call.
    pub fn kinematics(&self) -> &KinState<D> {
        &self.kin
    }

    /// Additions and removals of active constraints in the last call.
    pub fn iterations(&self) -> usize {
        self.qp.iterations()
    }

    /// The constraints active at the last solution and their multipliers.
    pub fn active_constraints(&self) -> (&[FilterConstraint], &[f64]) {
        (self.qp.active(), self.qp.multipliers())
    }

    /// Forgets the previous active set (the next call starts cold).
    pub fn reset_warm_start(&mut self) {
        self.qp.reset_warm_start();
    }

    /// Solves the MRA CBF-QP at configuration `q` against the safe set `set` (an ellipsoid as in
    /// the paper, or any [`SafeSet`]: one constraint per edge point and barrier) with nominal
    /// input `nominal` (length m). Bad input (wrong lengths, non-finite numbers, alpha <= 0, an
    /// inverted box) is an error; an infeasible QP is a status, with the fallback `u = 0`.
    /// Buffers grow only when a set has more barriers than any before.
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

    /// [`filter`](Self::filter) with the rows of constraint `providers` too (self-collision
    /// pairs, ...): each is updated at this step's edge points, and a provider that reports a
    /// non-finite or undefined barrier stops the arm ([`FilterStatus::NumericalFailure`]).
    pub fn filter_with(
        &mut self,
        robot: &impl Kinematics<D>,
        q: &Config<D>,
        set: &impl SafeSet<D>,
        providers: &mut [&mut dyn ConstraintProvider<D>],
        nominal: &[f64],
        params: &FilterParams<'_>,
    ) -> Result<FilterOutput<'_>> {
        let scale = check_call(robot, &self.kin, q, nominal, params)?;
        let n = robot.edge_points();
        let m = robot.inputs();
        robot.prepare(q, &mut self.kin);
        // rows of the previous call are not this call's
        self.candidates.clear();
        let mut provided = true;
        for p in providers.iter_mut() {
            provided &= p.update(&self.kin.points);
        }
        let k = set.barriers();
        if self.h.len() < n * k {
            self.h.resize(n * k, 0.0);
            self.grad.resize(n * k, Vector::<D>::zeros());
        }
        let inv = 1.0 / scale;
        let b_of_h = -params.alpha * inv;
        // `x * 0` is 0 for every finite `x` and NaN otherwise: one sum finds any non-finite
        // barrier or gradient exactly (no overflow), without a branch per number
        let mut non_finite = 0.0;
        // (radius, depth) of the point before: a body's points share its radius
        let mut last = (0.0, 0.0);
        for i in 0..n {
            let x = self.kin.points[i];
            // each body its own radius: point i stays `point_radius(i)` inside the set
            let r = robot.point_radius(i);
            if r != last.0 {
                last = (r, set.barrier_margin(r));
            }
            let depth = last.1;
            let mut hmin = f64::INFINITY;
            for j in 0..k {
                let (h, g) = set.barrier_and_gradient(j, &x);
                let h = h - depth;
                // the row's right-hand side `-alpha (H - h0) / s`
                self.h[i * k + j] = (h - params.margin) * b_of_h;
                self.grad[i * k + j] = g;
                non_finite += g.iter().fold(h * 0.0, |a, v| a + v * 0.0);
                if h < hmin {
                    hmin = h;
                }
            }
            self.hmin[i] = hmin;
        }
        if non_finite != 0.0 || !provided {
            // an overflowing barrier (a base or centre at 1e155, a link of 1e300) is no
            // constraint at all: fail closed
            return Ok(self.stopped(FilterStatus::NumericalFailure));
        }
        for j in 0..m {
            self.target[j] = nominal[j] * inv;
        }
        self.limits.clear();
        for j in 0..if robot.has_joint_limits() {
            robot.joint_count()
        } else {
            0
        } {
            let [lo, hi] = robot.joint_limits(j);
            if lo.is_finite() || hi.is_finite() {
                // `-alpha h / s` of each side, once per call (`-inf` where there is no limit)
                let qj = q.joints[j];
                let b = |h: f64| {
                    if h.is_finite() {
                        -params.alpha * h * inv
                    } else {
                        f64::NEG_INFINITY
                    }
                };
                self.limits.push((j, b(qj - lo), b(hi - qj)));
            }
        }
        // bounds and right-hand sides are scaled inside the oracle (b / s)
        let mut oracle = Cbf {
            robot,
            kin: &self.kin,
            q,
            rhs: &self.h[..n * k],
            grad: &self.grad[..n * k],
            per_point: k,
            vel: &mut self.vel,
            alpha: params.alpha,
            inv_scale: inv,
            lower: params.lower,
            upper: params.upper,
            n1: m - robot.joint_count(),
            limits: &self.limits,
            providers,
            scratch: &mut self.scratch,
            candidates: &mut self.candidates,
            use_candidates: worth_candidates(n * k, m),
        };
        let outcome = self
            .qp
            .solve(&mut oracle, &self.target, params.weights, &mut self.u);
        let status = match outcome {
            Outcome::Optimal => FilterStatus::Optimal,
            Outcome::Infeasible(c) => FilterStatus::Infeasible { constraint: c },
            Outcome::IterationLimit => FilterStatus::IterationLimit,
            Outcome::NumericalFailure => FilterStatus::NumericalFailure,
        };
        if status != FilterStatus::Optimal {
            return Ok(self.stopped(status));
        }
        for v in self.u.iter_mut() {
            *v *= scale;
        }
        if !self.u.iter().all(|v| v.is_finite()) {
            return Ok(self.stopped(FilterStatus::NumericalFailure));
        }
        self.active.clear();
        for c in self.qp.active() {
            if let FilterConstraint::Barrier { point, .. } = c
                && !self.active.contains(point)
            {
                self.active.push(*point);
            }
        }
        Ok(FilterOutput {
            u: &self.u,
            barrier: &self.hmin,
            active: &self.active,
            status,
        })
    }

    /// The safety-first fallback: `u = 0` (stop), no active edge point, with `status`.
    fn stopped(&mut self, status: FilterStatus) -> FilterOutput<'_> {
        self.u.fill(0.0);
        self.active.clear();
        FilterOutput {
            u: &self.u,
            barrier: &self.hmin,
            active: &self.active,
            status,
        }
    }
}
