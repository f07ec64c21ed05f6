//! Dense, strictly convex quadratic programs of the size a CBF safety filter solves every control
//! step (3 to a few hundred variables), solved exactly by the dual active-set method of
//! Goldfarb and Idnani (Math. Programming 27, 1983).
//!
//! The problem is
//!
//! ```text
//!   minimize    1/2 (u - K)^T W (u - K)
//!   subject to  A u >= b                 (m general rows)
//!               lo <= u <= hi            (optional, entries may be infinite)
//! ```
//!
//! with `W` diagonal and positive. With `z = W^{1/2} (u - K)` it becomes the minimum-norm point
//! of a polyhedron, `min 1/2 |z|^2` s.t. `N z >= c`, for which the dual method needs no
//! factorization of the Hessian: it starts at the unconstrained minimum `z = 0` and adds violated
//! constraints one at a time, keeping a QR factorization `J^T N_active = [R; 0]` of the active
//! normals up to date with Givens rotations. Every iterate is dual feasible; the first primal
//! feasible iterate is optimal. A constraint that cannot be added (its normal is a non-negative
//! combination of the active ones while it is still violated) proves infeasibility and is named in
//! the status.
//!
//! [`QpWorkspace`] owns every buffer. A solve with the same or smaller sizes as a previous one does
//! not allocate, and the previous active set is tried first (warm start), which is what a control
//! loop with slowly varying constraints wants.
//!
//! # Example
//! ```
//! use mra_qp::{Problem, QpWorkspace, Status};
//! // minimize 1/2 |u - (1, 1)|^2  s.t.  -u0 - u1 >= -1   (u0 + u1 <= 1)
//! let a = [-1.0, -1.0];
//! let b = [-1.0];
//! let mut ws = QpWorkspace::new(2, 1);
//! let mut u = [0.0; 2];
//! let status = ws.solve(&Problem::new(&[1.0, 1.0], &a, &b), &mut u).unwrap();
//! assert_eq!(status, Status::Optimal);
//! assert!((u[0] - 0.5).abs() < 1e-12 && (u[1] - 0.5).abs() < 1e-12);
//! assert_eq!(ws.active(), &[mra_qp::Constraint::Row(0)]);
//! ```
#![warn(missing_docs)]
// Index loops mirror the math (rows, columns, axes) in the numeric kernels.
#![allow(clippy::needless_range_loop)]
// `!(x > 0.0)` is deliberate: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::fmt;

/// One constraint of a [`Problem`]: a general row of `A u >= b` or one side of a bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Constraint {
    /// Row `i` of `A u >= b`.
    Row(usize),
    /// The lower bound `u_j >= lo_j`.
    Lower(usize),
    /// The upper bound `u_j <= hi_j`.
    Upper(usize),
}

impl fmt::Display for Constraint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Constraint::Row(i) => write!(f, "row {i} of A u >= b"),
            Constraint::Lower(j) => write!(f, "lower bound on u[{j}]"),
            Constraint::Upper(j) => write!(f, "upper bound on u[{j}]"),
        }
    }
}

/// How a solve ended. Bad input data is an [`QpError`] instead, never a status.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Status {
    /// The unique optimum was found; the output holds it.
    Optimal,
    /// No `u` satisfies all constraints. `constraint` is one that cannot be satisfied together
    /// with the constraints active at the moment it was tried.
    Infeasible {
        /// The constraint that proved infeasibility.
        constraint: Constraint,
    },
    /// The iteration limit was reached (cycling on a degenerate problem); the output holds the
    /// last iterate, which is not feasible.
    IterationLimit,
    /// Rounding destroyed the factorization; the output holds the last iterate.
    NumericalFailure,
}

/// Bad input data: the problem could not be posed.
#[derive(Clone, Debug, PartialEq)]
pub enum QpError {
    /// A slice has the wrong length.
    Dimension {
        /// Which argument.
        what: &'static str,
        /// The length it needs.
        expected: usize,
        /// The length it has.
        got: usize,
    },
    /// A number is NaN or infinite where a finite one is needed (bounds may be infinite).
    NonFinite {
        /// Which argument.
        what: &'static str,
        /// The index of the bad entry.
        index: usize,
    },
    /// A weight is not strictly positive.
    NonPositiveWeight {
        /// The index of the bad weight.
        index: usize,
    },
    /// `lo_j > hi_j`.
    InvertedBounds {
        /// The index of the bad pair.
        index: usize,
    },
}

impl fmt::Display for QpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QpError::Dimension {
                what,
                expected,
                got,
            } => {
                write!(f, "{what} has length {got}, expected {expected}")
            }
            QpError::NonFinite { what, index } => write!(f, "{what}[{index}] is not finite"),
            QpError::NonPositiveWeight { index } => {
                write!(f, "weight[{index}] must be strictly positive")
            }
            QpError::InvertedBounds { index } => {
                write!(f, "lower bound exceeds upper bound at index {index}")
            }
        }
    }
}

impl std::error::Error for QpError {}

/// A problem instance, borrowed from the caller's buffers.
#[derive(Clone, Copy, Debug)]
pub struct Problem<'a> {
    /// The target `K` (length n); n is taken from it.
    pub target: &'a [f64],
    /// Diagonal of `W` (length n), or `None` for the identity.
    pub weights: Option<&'a [f64]>,
    /// `A`, row-major, `m x n`.
    pub a: &'a [f64],
    /// `b`, length m.
    pub b: &'a [f64],
    /// Lower bounds (length n, `-inf` for none), or `None`.
    pub lower: Option<&'a [f64]>,
    /// Upper bounds (length n, `+inf` for none), or `None`.
    pub upper: Option<&'a [f64]>,
}

impl<'a> Problem<'a> {
    /// `min 1/2 |u - target|^2` s.t. `a u >= b` (`a` row-major with `target.len()` columns).
    pub fn new(target: &'a [f64], a: &'a [f64], b: &'a [f64]) -> Self {
        Problem {
            target,
            weights: None,
            a,
            b,
            lower: None,
            upper: None,
        }
    }

    /// Sets the diagonal weights `W`.
    pub fn with_weights(mut self, w: &'a [f64]) -> Self {
        self.weights = Some(w);
        self
    }

    /// Sets the box `lo <= u <= hi`.
    pub fn with_bounds(mut self, lo: &'a [f64], hi: &'a [f64]) -> Self {
        self.lower = Some(lo);
        self.upper = Some(hi);
        self
    }

    /// Number of variables.
    pub fn n(&self) -> usize {
        self.target.len()
    }

    /// Number of general rows.
    pub fn m(&self) -> usize {
        self.b.len()
    }

    fn validate(&self) -> Result<(), QpError> {
        let n = self.n();
        let m = self.m();
        check_len("a", self.a.len(), n * m)?;
        check_finite("target", self.target)?;
        check_finite("a", self.a)?;
        check_finite("b", self.b)?;
        if let Some(w) = self.weights {
            check_len("weights", w.len(), n)?;
            for (i, &wi) in w.iter().enumerate() {
                if wi.is_nan() || wi <= 0.0 || wi.is_infinite() {
                    return Err(QpError::NonPositiveWeight { index: i });
                }
            }
        }
        if let Some(lo) = self.lower {
            check_len("lower", lo.len(), n)?;
            for (i, v) in lo.iter().enumerate() {
                if v.is_nan() || *v == f64::INFINITY {
                    return Err(QpError::NonFinite {
                        what: "lower",
                        index: i,
                    });
                }
            }
        }
        if let Some(hi) = self.upper {
            check_len("upper", hi.len(), n)?;
            for (i, v) in hi.iter().enumerate() {
                if v.is_nan() || *v == f64::NEG_INFINITY {
                    return Err(QpError::NonFinite {
                        what: "upper",
                        index: i,
                    });
                }
            }
        }
        if let (Some(lo), Some(hi)) = (self.lower, self.upper) {
            for i in 0..n {
                if lo[i] > hi[i] {
                    return Err(QpError::InvertedBounds { index: i });
                }
            }
        }
        Ok(())
    }
}

/// Slack `n_i . z - c_i` of scaled constraint `i` (normals `nrm` row by row, `n` long), summed
/// in the order of `k`; the scan's four rows at a time keep that order (the same numbers).
#[inline]
fn slack_of(nrm: &[f64], c: &[f64], z: &[f64], n: usize, i: usize) -> f64 {
    let row = &nrm[i * n..(i + 1) * n];
    let mut s = -c[i];
    for k in 0..n {
        s += row[k] * z[k];
    }
    s
}

fn check_len(what: &'static str, got: usize, expected: usize) -> Result<(), QpError> {
    if got != expected {
        Err(QpError::Dimension {
            what,
            expected,
            got,
        })
    } else {
        Ok(())
    }
}

fn check_finite(what: &'static str, v: &[f64]) -> Result<(), QpError> {
    // `x * 0` is 0 for every finite `x` and NaN otherwise: four sums of them (independent, so
    // they run side by side) are all 0 exactly when every entry is finite
    let mut acc = [0.0f64; 4];
    let mut chunks = v.chunks_exact(4);
    for c in &mut chunks {
        for (a, x) in acc.iter_mut().zip(c) {
            *a += x * 0.0;
        }
    }
    let tail = chunks.remainder().iter().fold(0.0, |a, x| a + x * 0.0);
    if acc.iter().all(|&a| a == 0.0) && tail == 0.0 {
        return Ok(());
    }
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(QpError::NonFinite { what, index }),
        None => Ok(()),
    }
}

/// Tolerances of the solver (all in the scaled, unit-row space).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// A constraint counts as violated when its scaled slack is below `-feasibility_tol`.
    pub feasibility_tol: f64,
    /// A new normal whose component outside the active span is below this is dependent.
    pub dependence_tol: f64,
    /// Try the previous solve's active constraints first.
    pub warm_start: bool,
    /// Most additions and removals of active constraints in one solve, `None` for the default
    /// `20 (n + m) + 100`; past it the solve ends with [`Status::IterationLimit`].
    pub max_iterations: Option<usize>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            feasibility_tol: 1e-11,
            dependence_tol: 1e-11,
            warm_start: true,
            max_iterations: None,
        }
    }
}

/// Every buffer the solver needs, reused across solves.
#[derive(Clone, Debug)]
pub struct QpWorkspace {
    /// Solver settings (public so that a caller can tune them between solves).
    pub settings: Settings,
    n: usize,
    mt: usize,
    // scaled constraints: normal of constraint i at nrm[i*n..(i+1)*n], rhs c[i]
    nrm: Vec<f64>,
    c: Vec<f64>,
    id: Vec<Constraint>,
    scale: Vec<f64>, // factor from scaled to caller multipliers
    sqrt_w: Vec<f64>,
    // factorization: J column-major n x n, R column-major n x n (upper triangular, q columns)
    j: Vec<f64>,
    r: Vec<f64>,
    act: Vec<usize>,
    mult: Vec<f64>,
    is_active: Vec<bool>,
    hint: Vec<bool>,
    prev_active: Vec<Constraint>,
    active_ids: Vec<Constraint>,
    active_mult: Vec<f64>,
    z: Vec<f64>,
    d: Vec<f64>,
    zdir: Vec<f64>,
    rdir: Vec<f64>,
    act_len: usize,
    iterations: usize,
    objective: f64,
}

impl QpWorkspace {
    /// A workspace for up to `n` variables and `m` general rows (it grows if a larger problem
    /// comes; only then does a solve allocate).
    pub fn new(n: usize, m: usize) -> Self {
        let mut ws = QpWorkspace {
            settings: Settings::default(),
            n: 0,
            mt: 0,
            nrm: Vec::new(),
            c: Vec::new(),
            id: Vec::new(),
            scale: Vec::new(),
            sqrt_w: Vec::new(),
            j: Vec::new(),
            r: Vec::new(),
            act: Vec::new(),
            mult: Vec::new(),
            is_active: Vec::new(),
            hint: Vec::new(),
            prev_active: Vec::new(),
            active_ids: Vec::new(),
            active_mult: Vec::new(),
            z: Vec::new(),
            d: Vec::new(),
            zdir: Vec::new(),
            rdir: Vec::new(),
            act_len: 0,
            iterations: 0,
            objective: 0.0,
        };
        ws.reserve(n, m);
        ws
    }

    fn reserve(&mut self, n: usize, m: usize) {
        let mt = m + 2 * n;
        fn grow<T: Clone>(v: &mut Vec<T>, len: usize, fill: T) {
            if v.len() < len {
                v.resize(len, fill);
            }
        }
        grow(&mut self.nrm, mt * n, 0.0);
        grow(&mut self.c, mt, 0.0);
        grow(&mut self.id, mt, Constraint::Row(0));
        grow(&mut self.scale, mt, 1.0);
        grow(&mut self.sqrt_w, n, 1.0);
        grow(&mut self.j, n * n, 0.0);
        grow(&mut self.r, n * n, 0.0);
        grow(&mut self.act, n, 0);
        grow(&mut self.mult, n, 0.0);
        grow(&mut self.is_active, mt, false);
        grow(&mut self.hint, mt, false);
        grow(&mut self.z, n, 0.0);
        grow(&mut self.d, n, 0.0);
        grow(&mut self.zdir, n, 0.0);
        grow(&mut self.rdir, n, 0.0);
        if self.prev_active.capacity() < n {
            self.prev_active.reserve(n - self.prev_active.len());
            self.active_ids.reserve(n - self.active_ids.len());
            self.active_mult.reserve(n - self.active_mult.len());
        }
    }

    /// Constraints active at the last solution (in the order they were added).
    pub fn active(&self) -> &[Constraint] {
        &self.active_ids
    }

    /// Lagrange multipliers (>= 0) of [`active`](Self::active), for the constraints as the caller
    /// wrote them: at the optimum `W (u - K) = sum_i lambda_i a_i` over the active rows and bounds
    /// (a bound row is `e_j` for a lower bound and `-e_j` for an upper bound).
    pub fn multipliers(&self) -> &[f64] {
        &self.active_mult
    }

    /// Iterations (constraint additions and removals) of the last solve.
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// Objective `1/2 (u-K)^T W (u-K)` at the last solution.
    pub fn objective(&self) -> f64 {
        self.objective
    }

    /// Forgets the previous active set (the next solve starts cold).
    pub fn reset_warm_start(&mut self) {
        self.prev_active.clear();
    }

    /// Solves `problem`, writing the solution (or last iterate) into `u` (length n).
    pub fn solve(&mut self, problem: &Problem<'_>, u: &mut [f64]) -> Result<Status, QpError> {
        problem.validate()?;
        let n = problem.n();
        check_len("u", u.len(), n)?;
        self.reserve(n, problem.m());
        self.n = n;
        let status = self.load(problem);
        let status = match status {
            Some(s) => s,
            None => self.run(),
        };
        // map back: u = K + z / sqrt(w)
        for i in 0..n {
            u[i] = problem.target[i] + self.z[i] / self.sqrt_w[i];
        }
        self.active_ids.clear();
        self.active_mult.clear();
        let q = self.act_len;
        for k in 0..q {
            let i = self.act[k];
            self.active_ids.push(self.id[i]);
            self.active_mult.push(self.mult[k] * self.scale[i]);
        }
        if self.settings.warm_start {
            self.prev_active.clear();
            self.prev_active.extend_from_slice(&self.active_ids);
        }
        self.objective = 0.5 * self.z[..n].iter().map(|v| v * v).sum::<f64>();
        Ok(status)
    }
}

// The running count of active constraints is kept in a separate field to keep `run` readable.
impl QpWorkspace {
    #[allow(clippy::needless_range_loop)]
    fn load(&mut self, p: &Problem<'_>) -> Option<Status> {
        let n = self.n;
        for i in 0..n {
            self.sqrt_w[i] = p.weights.map_or(1.0, |w| w[i].sqrt());
        }
        // unit weights (`x / 1` is `x`): no division per entry
        let unit = self.sqrt_w[..n].iter().all(|&s| s == 1.0);
        let mut mt = 0;
        for row in 0..p.m() {
            let a = &p.a[row * n..(row + 1) * n];
            // scaled normal a_j / sqrt(w_j), rhs b - a.K
            let mut norm2 = 0.0;
            let mut ak = 0.0;
            for jx in 0..n {
                let v = if unit { a[jx] } else { a[jx] / self.sqrt_w[jx] };
                self.nrm[mt * n + jx] = v;
                norm2 += v * v;
                ak += a[jx] * p.target[jx];
            }
            let rhs = p.b[row] - ak;
            let norm = norm2.sqrt();
            let scale_ref = a.iter().fold(0.0f64, |s, v| s.max(v.abs())) + p.b[row].abs();
            if norm <= 1e-14 * scale_ref.max(1e-300) || norm == 0.0 {
                // a zero row: 0 >= rhs
                if rhs > self.settings.feasibility_tol * (1.0 + p.b[row].abs()) {
                    self.mt = 0;
                    self.act_len = 0;
                    self.z[..n].fill(0.0);
                    return Some(Status::Infeasible {
                        constraint: Constraint::Row(row),
                    });
                }
                continue;
            }
            for jx in 0..n {
                self.nrm[mt * n + jx] /= norm;
            }
            self.c[mt] = rhs / norm;
            self.scale[mt] = 1.0 / norm;
            self.id[mt] = Constraint::Row(row);
            mt += 1;
        }
        // the general rows end here: `id[..rows]` holds them in increasing order
        let rows = mt;
        for jx in 0..n {
            let k = p.target[jx];
            let sw = self.sqrt_w[jx];
            if let Some(lo) = p.lower
                && lo[jx].is_finite()
            {
                self.nrm[mt * n..(mt + 1) * n].fill(0.0);
                self.nrm[mt * n + jx] = 1.0;
                self.c[mt] = sw * (lo[jx] - k);
                self.scale[mt] = sw;
                self.id[mt] = Constraint::Lower(jx);
                mt += 1;
            }
            if let Some(hi) = p.upper
                && hi[jx].is_finite()
            {
                self.nrm[mt * n..(mt + 1) * n].fill(0.0);
                self.nrm[mt * n + jx] = -1.0;
                self.c[mt] = -sw * (hi[jx] - k);
                self.scale[mt] = sw;
                self.id[mt] = Constraint::Upper(jx);
                mt += 1;
            }
        }
        self.mt = mt;
        // warm-start hints: each constraint active at the last solve, found by its id (the
        // rows by bisection, they are in order; the few bounds one by one)
        self.is_active[..mt].fill(false);
        self.hint[..mt].fill(false);
        if self.settings.warm_start {
            for prev in &self.prev_active {
                let at = match prev {
                    Constraint::Row(r) => self.id[..rows]
                        .binary_search_by_key(r, |c| match c {
                            Constraint::Row(x) => *x,
                            _ => usize::MAX,
                        })
                        .ok(),
                    _ => self.id[rows..mt]
                        .iter()
                        .position(|c| c == prev)
                        .map(|i| rows + i),
                };
                if let Some(i) = at {
                    self.hint[i] = true;
                }
            }
        }
        None
    }
}

impl QpWorkspace {
    /// Slack `n_i . z - c_i` of scaled constraint `i`.
    #[inline]
    fn slack(&self, i: usize) -> f64 {
        slack_of(&self.nrm, &self.c, &self.z[..self.n], self.n, i)
    }

    /// The Goldfarb-Idnani iteration on the loaded, scaled problem.
    fn run(&mut self) -> Status {
        let n = self.n;
        let mt = self.mt;
        // z = 0, J = I, no active constraints
        self.z[..n].fill(0.0);
        self.j[..n * n].fill(0.0);
        for k in 0..n {
            self.j[k * n + k] = 1.0;
        }
        self.act_len = 0;
        self.iterations = 0;
        let tol = self.settings.feasibility_tol;
        let max_iter = self.settings.max_iterations.unwrap_or(20 * (n + mt) + 100);
        loop {
            // Step 1: choose a violated constraint (hinted ones first).
            let mut p = usize::MAX;
            let mut worst = -tol;
            let mut p_hint = usize::MAX;
            let mut worst_hint = -tol;
            let mut consider = |i: usize, s: f64| {
                if self.is_active[i] {
                    return;
                }
                if s < worst {
                    worst = s;
                    p = i;
                }
                if self.hint[i] && s < worst_hint {
                    worst_hint = s;
                    p_hint = i;
                }
            };
            // the slacks four rows at a time: each row's sum in the same order as
            // [`slack`](Self::slack) (the same numbers), the four sums independent of each
            // other (a lone row's sum waits on each addition before the next)
            let (nrm, c, z) = (&self.nrm, &self.c, &self.z[..n]);
            let blocks = mt / 4;
            for blk in 0..blocks {
                let i = 4 * blk;
                let rows = &nrm[i * n..(i + 4) * n];
                let (r0, rest) = rows.split_at(n);
                let (r1, rest) = rest.split_at(n);
                let (r2, r3) = rest.split_at(n);
                let mut s = [-c[i], -c[i + 1], -c[i + 2], -c[i + 3]];
                for k in 0..n {
                    let zk = z[k];
                    s[0] += r0[k] * zk;
                    s[1] += r1[k] * zk;
                    s[2] += r2[k] * zk;
                    s[3] += r3[k] * zk;
                }
                for (o, &sk) in s.iter().enumerate() {
                    consider(i + o, sk);
                }
            }
            for i in 4 * blocks..mt {
                consider(i, slack_of(nrm, c, z, n, i));
            }
            if p_hint != usize::MAX {
                p = p_hint;
            }
            if p == usize::MAX {
                return Status::Optimal;
            }
            // Step 2: move towards satisfying p, dropping active constraints as needed.
            let mut u_new = 0.0;
            loop {
                self.iterations += 1;
                if self.iterations > max_iter {
                    return Status::IterationLimit;
                }
                let q = self.act_len;
                // d = J^T n_p
                for col in 0..n {
                    let jc = &self.j[col * n..(col + 1) * n];
                    let np = &self.nrm[p * n..(p + 1) * n];
                    let mut s = 0.0;
                    for k in 0..n {
                        s += jc[k] * np[k];
                    }
                    self.d[col] = s;
                }
                // primal direction zdir = J2 d2
                let mut dd2 = 0.0;
                for k in q..n {
                    dd2 += self.d[k] * self.d[k];
                }
                self.zdir[..n].fill(0.0);
                for col in q..n {
                    let dc = self.d[col];
                    if dc != 0.0 {
                        for k in 0..n {
                            self.zdir[k] += dc * self.j[col * n + k];
                        }
                    }
                }
                // dual direction r = R^{-1} d1 (back substitution)
                for row in (0..q).rev() {
                    let mut s = self.d[row];
                    for col in row + 1..q {
                        s -= self.r[col * n + row] * self.rdir[col];
                    }
                    let diag = self.r[row * n + row];
                    if diag == 0.0 || !diag.is_finite() {
                        return Status::NumericalFailure;
                    }
                    self.rdir[row] = s / diag;
                }
                // partial step length t1 (dual), index kdrop
                let mut t1 = f64::INFINITY;
                let mut kdrop = usize::MAX;
                for k in 0..q {
                    if self.rdir[k] > 0.0 {
                        let t = self.mult[k] / self.rdir[k];
                        if t < t1 {
                            t1 = t;
                            kdrop = k;
                        }
                    }
                }
                let dependent = dd2.sqrt() <= self.settings.dependence_tol;
                let sp = self.slack(p);
                let t2 = if dependent {
                    f64::INFINITY
                } else {
                    (-sp / dd2).max(0.0)
                };
                if t1.is_infinite() && t2.is_infinite() {
                    return Status::Infeasible {
                        constraint: self.id[p],
                    };
                }
                if t2.is_infinite() {
                    // dual step only, then drop
                    for k in 0..q {
                        self.mult[k] -= t1 * self.rdir[k];
                    }
                    u_new += t1;
                    self.drop_active(kdrop);
                    continue;
                }
                let t = t1.min(t2);
                for k in 0..n {
                    self.z[k] += t * self.zdir[k];
                }
                for k in 0..q {
                    self.mult[k] -= t * self.rdir[k];
                }
                u_new += t;
                if t2 <= t1 {
                    if !self.add_active(p, u_new) {
                        return Status::NumericalFailure;
                    }
                    break;
                }
                self.drop_active(kdrop);
            }
            if self.z[..n].iter().any(|v| !v.is_finite()) {
                return Status::NumericalFailure;
            }
        }
    }

    /// Adds scaled constraint `p` with multiplier `mu`, rotating `d = J^T n_p` (already computed)
    /// into `R`'s new column.
    fn add_active(&mut self, p: usize, mu: f64) -> bool {
        let n = self.n;
        let q = self.act_len;
        if q >= n {
            return false;
        }
        // zero d[q+1..n] from the bottom, rotating the columns of J alongside
        for col in (q + 1..n).rev() {
            let b = self.d[col];
            if b == 0.0 {
                continue;
            }
            let a = self.d[col - 1];
            let h = a.hypot(b);
            let (cs, sn) = (a / h, b / h);
            self.d[col - 1] = h;
            self.d[col] = 0.0;
            let (lo, hi) = self.j.split_at_mut(col * n);
            let jl = &mut lo[(col - 1) * n..col * n];
            let jh = &mut hi[..n];
            for k in 0..n {
                let x = jl[k];
                let y = jh[k];
                jl[k] = cs * x + sn * y;
                jh[k] = -sn * x + cs * y;
            }
        }
        if self.d[q].abs() <= self.settings.dependence_tol {
            return false;
        }
        for row in 0..=q {
            self.r[q * n + row] = self.d[row];
        }
        self.act[q] = p;
        self.mult[q] = mu;
        self.is_active[p] = true;
        self.act_len = q + 1;
        true
    }

    /// Removes the active constraint at position `k`, restoring `R` to triangular form.
    fn drop_active(&mut self, k: usize) {
        let n = self.n;
        let q = self.act_len;
        let i = self.act[k];
        self.is_active[i] = false;
        for pos in k..q - 1 {
            self.act[pos] = self.act[pos + 1];
            self.mult[pos] = self.mult[pos + 1];
            for row in 0..n {
                self.r[pos * n + row] = self.r[(pos + 1) * n + row];
            }
        }
        // R is now upper Hessenberg in columns k..q-2: zero the subdiagonal
        for col in k..q - 1 {
            let a = self.r[col * n + col];
            let b = self.r[col * n + col + 1];
            if b == 0.0 {
                continue;
            }
            let h = a.hypot(b);
            let (cs, sn) = (a / h, b / h);
            for c2 in col..q - 1 {
                let x = self.r[c2 * n + col];
                let y = self.r[c2 * n + col + 1];
                self.r[c2 * n + col] = cs * x + sn * y;
                self.r[c2 * n + col + 1] = -sn * x + cs * y;
            }
            self.r[col * n + col + 1] = 0.0;
            let (lo, hi) = self.j.split_at_mut((col + 1) * n);
            let jl = &mut lo[col * n..(col + 1) * n];
            let jh = &mut hi[..n];
            for kk in 0..n {
                let x = jl[kk];
                let y = jh[kk];
                jl[kk] = cs * x + sn * y;
                jh[kk] = -sn * x + cs * y;
            }
        }
        self.act_len = q - 1;
    }
}

#[cfg(feature = "reference")]
pub mod reference;
