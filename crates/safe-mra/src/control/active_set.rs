//! A dual active-set QP solver that only ever touches the rows of its active set, for QPs whose
//! constraints are cheap to *evaluate* all at once but expensive to *write down*:
//!
//! ```text
//!   minimize 1/2 (u - K)^T W (u - K)   subject to   a_c . u >= b_c   for every constraint c
//! ```
//!
//! with `W` diagonal and positive. The method is Goldfarb and Idnani's (Math. Programming 27,
//! 1983) in the form DAQP uses (Arnström, Bemporad, Axehill, IEEE TAC 2022): for the active set
//! `S` it keeps the Gram matrix `G = A_S W^{-1} A_S^T` (k x k, k = |S|, usually 1 or 2 here) and
//! its Cholesky factor, so that the primal point is `u = K + W^{-1} A_S^T lambda` with
//! `G lambda = b_S - A_S K`. A constraint row is built only when the constraint enters `S`;
//! which constraint is most violated is asked of an [`Oracle`], which for the MRA CBF-QP answers
//! with one `O(N_ep)` velocity pass (every slack is `grad H . v_i(u) + alpha H`).
//!
//! Adding a row `a_p` needs `r = G^{-1} c` with `c = A_S W^{-1} a_p` for the dual step; the
//! forward half of that solve, `d = L^{-1} c`, is the factor's new row, and
//! `a_p^T W^{-1} a_p - |d|^2` both the primal direction's curvature and the new diagonal
//! squared, so the factor grows by what the step has already computed.
//!
//! Every iterate is dual feasible (`lambda >= 0`), and the first primal feasible one is optimal.
//! A constraint that is violated but linearly dependent on the active rows, with no active
//! constraint left to drop, proves infeasibility exactly as in the dense solver.
//!
//! **Warm start.** The previous solve's active set is loaded first: its Gram system is solved,
//! constraints with negative multipliers are dropped until the rest is dual feasible, and the
//! iteration starts from that (dual feasible, primal on the face) point. In a control loop where
//! the same 1-2 edge points stay active, the first velocity pass then usually finds nothing
//! violated.

/// Multipliers (as forces `lambda |a|_W`) above this many times the data's scale prove
/// infeasibility numerically.
const MULTIPLIER_BOUND: f64 = 1e10;

/// What the solver needs to know about the constraints.
pub(crate) trait Oracle {
    /// A constraint's identity (stable across solves, for the warm start).
    type Id: Copy + PartialEq;
    /// The most violated constraint at `u` that is not in `active`, with its slack
    /// `a.u - b < 0`, or `None` if `u` satisfies every constraint (to the oracle's tolerance).
    fn most_violated(&mut self, u: &[f64], active: &[Self::Id]) -> Option<(Self::Id, f64)>;
    /// Writes the row `a_c` into `row` (length n) and returns `b_c`; `None` if `c` does not
    /// exist in this problem (a stale warm-start id).
    fn row(&mut self, c: Self::Id, row: &mut [f64]) -> Option<f64>;
}

/// How a solve ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Outcome<I> {
    Optimal,
    Infeasible(I),
    IterationLimit,
    NumericalFailure,
}

/// Buffers of the solver, sized once for `n` variables (at most `n` rows are ever active).
#[derive(Clone, Debug)]
pub(crate) struct ActiveSet<I> {
    n: usize,
    k: usize,
    ids: Vec<I>,
    prev: Vec<I>,
    /// A pool of `n + 1` rows `a` and `W^{-1} a` (each n long). Active row `s` is in slot
    /// `slot[s]`; slot `slot[k]` holds the row being added (`a_p`), written there by the
    /// oracle, so adding it moves no numbers and removing a row moves only slot indices.
    rows: Vec<f64>,
    wrows: Vec<f64>,
    slot: Vec<usize>,
    rhs: Vec<f64>,
    /// `a_s . K` per active row (its part of the face multipliers, fixed while it is active)
    ak: Vec<f64>,
    lam: Vec<f64>,
    lam0: Vec<f64>,
    /// `L^{-1} (b_S - A_S K)`, the forward half of `lambda0`'s solve; its first `y_valid`
    /// entries belong to the current factor (row `i` of a forward substitution depends only on
    /// the factor's rows up to `i`, which adding a row leaves alone)
    y: Vec<f64>,
    y_valid: usize,
    gram: Vec<f64>,
    chol: Vec<f64>,
    /// `1 / chol[i][i]`: the substitutions multiply by it (a division's latency, chained
    /// through every row of a substitution, was most of its time)
    inv_diag: Vec<f64>,
    /// `sqrt(G_ss) = |a_s|_W` per active row (the multiplier bound's force scale)
    norms: Vec<f64>,
    /// `c = A_S W^{-1} a_p`, `d = L^{-1} c` (the new row of the factor if `p` joins) and
    /// `r = G^{-1} c`
    c: Vec<f64>,
    d: Vec<f64>,
    r: Vec<f64>,
    winv: Vec<f64>,
    iterations: usize,
    /// `lam0` belongs to the current active set.
    lam0_valid: bool,
    /// Relative tolerance of the dependence test `a_p^T W^{-1} a_p - c^T G^{-1} c`.
    pub dependence_tol: f64,
}

impl<I: Copy + PartialEq> ActiveSet<I> {
    pub(crate) fn new(n: usize) -> Self {
        ActiveSet {
            n,
            k: 0,
            ids: Vec::with_capacity(n),
            prev: Vec::with_capacity(n),
            rows: vec![0.0; (n + 1) * n],
            wrows: vec![0.0; (n + 1) * n],
            slot: (0..=n).collect(),
            rhs: vec![0.0; n],
            ak: vec![0.0; n],
            lam: vec![0.0; n],
            lam0: vec![0.0; n],
            y: vec![0.0; n],
            y_valid: 0,
            gram: vec![0.0; n * n],
            chol: vec![0.0; n * n],
            inv_diag: vec![0.0; n],
            norms: vec![0.0; n],
            c: vec![0.0; n],
            d: vec![0.0; n],
            r: vec![0.0; n],
            winv: vec![1.0; n],
            iterations: 0,
            lam0_valid: false,
            dependence_tol: 1e-12,
        }
    }

    /// The active constraints of the last solve.
    pub(crate) fn active(&self) -> &[I] {
        &self.ids
    }

    /// Their multipliers.
    pub(crate) fn multipliers(&self) -> &[f64] {
        &self.lam[..self.k]
    }

    /// Additions and removals of the last solve.
    pub(crate) fn iterations(&self) -> usize {
        self.iterations
    }

    /// Forgets the previous active set.
    pub(crate) fn reset_warm_start(&mut self) {
        self.prev.clear();
    }

    #[inline]
    fn dot(a: &[f64], b: &[f64]) -> f64 {
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    }

    /// The Cholesky factor of the leading k x k Gram block into `chol`, rows `0..from` of it
    /// kept; false if not positive definite. Row `i` of a Cholesky factor depends only on the
    /// Gram matrix's first `i + 1` rows and the factor's rows before it, so after appending a
    /// constraint only the last row is new, and after removing one only the rows from it on
    /// (the same numbers as factoring afresh).
    fn factor_from(&mut self, from: usize) -> bool {
        let (n, k) = (self.n, self.k);
        self.y_valid = self.y_valid.min(from);
        for i in from..k {
            for j in 0..=i {
                let mut s = self.gram[i * n + j];
                for l in 0..j {
                    s -= self.chol[i * n + l] * self.chol[j * n + l];
                }
                if i == j {
                    if !(s > 0.0) {
                        return false;
                    }
                    self.set_diagonal(i, s);
                } else {
                    self.chol[i * n + j] = s * self.inv_diag[j];
                }
            }
        }
        true
    }

    fn set_diagonal(&mut self, i: usize, square: f64) {
        let d = square.sqrt();
        self.chol[i * self.n + i] = d;
        self.inv_diag[i] = 1.0 / d;
    }

    /// The factor after [`push`](Self::push): its last row only.
    fn factor_last(&mut self) -> bool {
        self.factor_from(self.k.saturating_sub(1))
    }

    /// The factor's last row after [`push`](Self::push) of the constraint whose `d = L^{-1} c`
    /// the iteration has just solved for: that is the row's off-diagonal part, and
    /// `curv = a_p^T W^{-1} a_p - |d|^2` its squared diagonal. The same operations in the same
    /// order as [`factor_last`](Self::factor_last), so the same numbers, without doing them
    /// twice.
    fn factor_last_from_d(&mut self, curv: f64) -> bool {
        let (n, i) = (self.n, self.k - 1);
        self.chol[i * n..i * n + i].copy_from_slice(&self.d[..i]);
        if !(curv > 0.0) {
            return false;
        }
        self.set_diagonal(i, curv);
        true
    }

    /// `x = L^{-1} x` for entries `from..k` (the entries before `from` already solved).
    fn forward(chol: &[f64], inv_diag: &[f64], n: usize, from: usize, k: usize, x: &mut [f64]) {
        for i in from..k {
            let mut s = x[i];
            for l in 0..i {
                s -= chol[i * n + l] * x[l];
            }
            x[i] = s * inv_diag[i];
        }
    }

    /// `x = L^{-T} x` (first k entries).
    fn backward(chol: &[f64], inv_diag: &[f64], n: usize, k: usize, x: &mut [f64]) {
        for i in (0..k).rev() {
            let mut s = x[i];
            for l in i + 1..k {
                s -= chol[l * n + i] * x[l];
            }
            x[i] = s * inv_diag[i];
        }
    }

    /// Where the row of active constraint `s` (or, for `s = k`, of the one being added) starts
    /// in the pools.
    #[inline]
    fn at(&self, s: usize) -> usize {
        self.slot[s] * self.n
    }

    /// Asks the oracle for constraint `id`'s row into the slot of the row being added, with
    /// its `W^{-1} a`; returns `b`.
    fn load_row<O: Oracle<Id = I>>(&mut self, oracle: &mut O, id: I) -> Option<f64> {
        let (n, o) = (self.n, self.at(self.k));
        let b = oracle.row(id, &mut self.rows[o..o + n])?;
        for j in 0..n {
            self.wrows[o + j] = self.rows[o + j] * self.winv[j];
        }
        Some(b)
    }

    /// Appends constraint `id`, whose row [`load_row`](Self::load_row) has put in place, with
    /// right-hand side `b` and multiplier `mu`, filling its Gram row (taken from `self.c`,
    /// where the iteration has just computed `A_S W^{-1} a_p`, when `c_is_gram_row`).
    fn push(&mut self, id: I, b: f64, mu: f64, target: &[f64], c_is_gram_row: bool) {
        let (n, k) = (self.n, self.k);
        let o = self.at(k);
        for s in 0..k {
            let g = if c_is_gram_row {
                self.c[s]
            } else {
                let w = self.at(s);
                Self::dot(&self.wrows[w..w + n], &self.rows[o..o + n])
            };
            self.gram[k * n + s] = g;
            self.gram[s * n + k] = g;
        }
        let g = Self::dot(&self.rows[o..o + n], &self.wrows[o..o + n]);
        self.gram[k * n + k] = g;
        self.norms[k] = g.sqrt();
        self.ids.push(id);
        self.rhs[k] = b;
        self.ak[k] = Self::dot(&self.rows[o..o + n], &target[..n]);
        self.lam[k] = mu;
        self.k = k + 1;
        self.lam0_valid = false;
    }

    /// Removes active constraint `pos` and refactors. Its slot becomes the one after the
    /// active rows' (the row being added, if any, moves down with them).
    fn remove(&mut self, pos: usize) -> bool {
        let (n, k) = (self.n, self.k);
        self.ids.remove(pos);
        let freed = self.slot[pos];
        self.slot.copy_within(pos + 1..=k, pos);
        self.slot[k] = freed;
        for s in pos..k - 1 {
            self.rhs[s] = self.rhs[s + 1];
            self.ak[s] = self.ak[s + 1];
            self.lam[s] = self.lam[s + 1];
            self.norms[s] = self.norms[s + 1];
        }
        // delete row and column `pos` of the Gram matrix
        for i in 0..k {
            for j in pos..k - 1 {
                self.gram[i * n + j] = self.gram[i * n + j + 1];
            }
        }
        for i in pos..k - 1 {
            for j in 0..k - 1 {
                self.gram[i * n + j] = self.gram[(i + 1) * n + j];
            }
        }
        self.k = k - 1;
        self.lam0_valid = false;
        self.factor_from(pos)
    }

    /// `u = K + sum_s lambda_s W^{-1} a_s`.
    fn primal(&self, target: &[f64], u: &mut [f64]) {
        let n = self.n;
        u[..n].copy_from_slice(&target[..n]);
        for s in 0..self.k {
            let (l, w) = (self.lam[s], self.at(s));
            for (ui, w) in u.iter_mut().zip(&self.wrows[w..w + n]) {
                *ui += l * w;
            }
        }
    }

    /// Loads the previous active set into a dual feasible start; returns false on numerical
    /// trouble (then the solve starts cold).
    fn warm_start<O: Oracle<Id = I>>(&mut self, oracle: &mut O, target: &[f64]) -> bool {
        let n = self.n;
        for pi in 0..self.prev.len() {
            if self.k >= n {
                break;
            }
            let id = self.prev[pi];
            let Some(b) = self.load_row(oracle, id) else {
                continue;
            };
            self.push(id, b, 0.0, target, false);
            if !self.factor_last() {
                // dependent on the rows before it
                let last = self.k - 1;
                if !self.remove(last) {
                    return false;
                }
            }
        }
        // lambda = G^{-1} (b_S - A_S K), dropping negative multipliers until none is left
        loop {
            let k = self.k;
            if k == 0 {
                return true;
            }
            self.face_multipliers();
            self.lam[..k].copy_from_slice(&self.lam0[..k]);
            let (pos, min) = (0..k)
                .map(|s| (s, self.lam[s]))
                .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
            if !min.is_finite() {
                return false;
            }
            if min >= 0.0 {
                return true;
            }
            if !self.remove(pos) {
                return false;
            }
        }
    }

    /// Solves the QP with target `target` (length n) and weights `weights` (or the identity),
    /// writing the solution into `u`.
    pub(crate) fn solve<O: Oracle<Id = I>>(
        &mut self,
        oracle: &mut O,
        target: &[f64],
        weights: Option<&[f64]>,
        u: &mut [f64],
    ) -> Outcome<I> {
        let n = self.n;
        match weights {
            Some(w) => {
                for j in 0..n {
                    self.winv[j] = 1.0 / w[j];
                }
            }
            None => self.winv[..n].fill(1.0),
        }
        self.k = 0;
        self.ids.clear();
        self.iterations = 0;
        self.lam0_valid = false;
        self.y_valid = 0;
        if !self.prev.is_empty() && !self.warm_start(oracle, target) {
            self.k = 0;
            self.ids.clear();
            self.y_valid = 0;
        }
        self.primal(target, u);
        let out = self.iterate(oracle, target, u);
        self.prev.clear();
        if out == Outcome::Optimal {
            self.prev.extend_from_slice(&self.ids);
        }
        out
    }

    /// `lambda0 = G^{-1} (b_S - A_S K)`: the multipliers of the face of the active set, solved
    /// afresh (no drift from incremental updates; each `a_s . K` is computed once, when `s`
    /// joins). Only the forward entries of rows that joined since the last solve are new.
    fn face_multipliers(&mut self) {
        if self.lam0_valid {
            return;
        }
        self.lam0_valid = true;
        let (n, k) = (self.n, self.k);
        for s in self.y_valid..k {
            self.y[s] = self.rhs[s] - self.ak[s];
        }
        Self::forward(&self.chol, &self.inv_diag, n, self.y_valid, k, &mut self.y);
        self.y_valid = k;
        self.lam0[..k].copy_from_slice(&self.y[..k]);
        Self::backward(&self.chol, &self.inv_diag, n, k, &mut self.lam0);
    }

    /// The Goldfarb-Idnani iteration. Every primal point is recomputed from the active set and
    /// the multiplier `mu` of the constraint being added (`u = K + W^{-1} (A_S^T lambda +
    /// mu a_p)` with `lambda = lambda0 - mu r`), never accumulated step by step, so rounding
    /// cannot make the active constraints drift off their face when the Gram matrix is badly
    /// conditioned.
    fn iterate<O: Oracle<Id = I>>(
        &mut self,
        oracle: &mut O,
        target: &[f64],
        u: &mut [f64],
    ) -> Outcome<I> {
        let n = self.n;
        let max_iter = 50 * n + 100;
        // |K|_W: forces of feasible problems stay far below `scale`
        let knorm: f64 = (0..n)
            .map(|j| target[j] * target[j] / self.winv[j])
            .sum::<f64>()
            .sqrt();
        let mut scale = MULTIPLIER_BOUND * (1.0 + knorm);
        loop {
            let Some((p, _)) = oracle.most_violated(u, &self.ids) else {
                return Outcome::Optimal;
            };
            let Some(bp) = self.load_row(oracle, p) else {
                return Outcome::NumericalFailure;
            };
            let o = self.at(self.k);
            let app = Self::dot(&self.rows[o..o + n], &self.wrows[o..o + n]);
            if !(app > 0.0) {
                // a zero row that is violated: 0 >= b > 0
                return Outcome::Infeasible(p);
            }
            let app_norm = app.sqrt();
            // a constraint far from K legitimately needs a large force
            scale = scale.max(MULTIPLIER_BOUND * bp.abs() / app_norm);
            let mut mu = 0.0; // multiplier of p so far
            let mut u_on_face = true; // u is the primal point of the current face
            let mut force_dependent = false; // the Gram factor rejected p as numerically dependent
            loop {
                self.iterations += 1;
                if self.iterations > max_iter {
                    return Outcome::IterationLimit;
                }
                let k = self.k;
                // `a_p`'s slot moves down when a row before it is removed
                let o = self.at(k);
                self.face_multipliers();
                // c = A_S W^{-1} a_p, d = L^{-1} c, r = G^{-1} c
                for s in 0..k {
                    let w = self.at(s);
                    self.c[s] = Self::dot(&self.rows[w..w + n], &self.wrows[o..o + n]);
                }
                self.d[..k].copy_from_slice(&self.c[..k]);
                Self::forward(&self.chol, &self.inv_diag, n, 0, k, &mut self.d);
                self.r[..k].copy_from_slice(&self.d[..k]);
                Self::backward(&self.chol, &self.inv_diag, n, k, &mut self.r);
                for s in 0..k {
                    self.lam[s] = self.lam0[s] - mu * self.r[s];
                }
                // a multiplier beyond any force the data can explain: the dual is running off to
                // infinity, i.e. the problem is infeasible (rounding hides the exact dependence)
                if (0..k).any(|s| self.lam[s] * self.norms[s] > scale) || mu * app_norm > scale {
                    return Outcome::Infeasible(p);
                }
                // a_p^T z for the primal direction z = W^{-1} (a_p - A_S^T r): the Schur
                // complement `a_p^T W^{-1} a_p - |d|^2`, which is also the factor's next
                // diagonal squared
                let mut curv = app;
                for s in 0..k {
                    curv -= self.d[s] * self.d[s];
                }
                // dual step length to the first active multiplier that reaches zero
                let mut t1 = f64::INFINITY;
                let mut drop = usize::MAX;
                for s in 0..k {
                    if self.r[s] > 0.0 {
                        let t = self.lam[s].max(0.0) / self.r[s];
                        if t < t1 {
                            t1 = t;
                            drop = s;
                        }
                    }
                }
                // with n rows active any further row is dependent, whatever rounding says
                let dependent = force_dependent || k >= n || !(curv > self.dependence_tol * app);
                let t2 = if dependent {
                    f64::INFINITY
                } else {
                    // the current point on the face, and p's slack there (u already is it
                    // before the first step of this constraint)
                    if mu != 0.0 || !u_on_face {
                        self.primal_with(target, mu, u);
                    }
                    u_on_face = mu == 0.0;
                    let slack = Self::dot(&self.rows[o..o + n], &u[..n]) - bp;
                    (-slack / curv).max(0.0)
                };
                if t1.is_infinite() && t2.is_infinite() {
                    return Outcome::Infeasible(p);
                }
                let t = t1.min(t2);
                if t2 <= t1 {
                    self.push(p, bp, mu + t, target, true);
                    if self.factor_last_from_d(curv) {
                        break;
                    }
                    // numerically dependent after all: undo (the rows before it are
                    // untouched) and take the dual step instead
                    self.ids.pop();
                    self.k -= 1;
                    self.lam0_valid = false;
                    force_dependent = true;
                    continue;
                }
                mu += t;
                u_on_face = false;
                if !self.remove(drop) {
                    return Outcome::NumericalFailure;
                }
            }
            // the new face: multipliers and primal point afresh
            self.face_multipliers();
            let k = self.k;
            self.lam[..k].copy_from_slice(&self.lam0[..k]);
            self.primal(target, u);
            if u[..n].iter().any(|v| !v.is_finite()) {
                return Outcome::NumericalFailure;
            }
        }
    }

    /// `u = K + W^{-1} (A_S^T lambda + mu a_p)` with the current `lambda` and `p` in the slot
    /// after the active rows.
    fn primal_with(&self, target: &[f64], mu: f64, u: &mut [f64]) {
        self.primal(target, u);
        let o = self.at(self.k);
        for (uj, w) in u.iter_mut().zip(&self.wrows[o..o + self.n]) {
            *uj += mu * w;
        }
    }
}

#[cfg(test)]
mod tests {
    //! The solver against Clarabel (an interior-point method, `mra_qp::reference`) on dense
    //! QPs built to stress the active set: duplicated and scaled copies of rows (dependent
    //! rows), more violated rows than variables, weights, warm starts from another problem's
    //! active set, and infeasible pairs of rows.
    use super::*;
    use crate::rng::SplitMix;
    use mra_qp::{Problem, reference};

    /// Explicit rows `a u >= b` (row-major, `n` columns).
    struct Dense<'a> {
        n: usize,
        a: &'a [f64],
        b: &'a [f64],
    }

    impl Oracle for Dense<'_> {
        type Id = usize;
        fn most_violated(&mut self, u: &[f64], active: &[usize]) -> Option<(usize, f64)> {
            let mut worst: Option<(usize, f64)> = None;
            for (r, (row, b)) in self.a.chunks_exact(self.n).zip(self.b).enumerate() {
                let au: f64 = row.iter().zip(u).map(|(x, y)| x * y).sum();
                let s = au - b;
                let violated = s < -1e-11 * (1.0 + au.abs() + b.abs());
                if violated && !active.contains(&r) && worst.is_none_or(|w| s < w.1) {
                    worst = Some((r, s));
                }
            }
            worst
        }
        fn row(&mut self, c: usize, row: &mut [f64]) -> Option<f64> {
            let r = self.a.get(c * self.n..(c + 1) * self.n)?;
            row.copy_from_slice(r);
            Some(self.b[c])
        }
    }

    /// A feasible problem: rows through a point `u0` (slack 0 for some, so they bind), with
    /// copies and positive multiples of earlier rows among them.
    fn problem(rng: &mut SplitMix, n: usize, rows: usize) -> (Vec<f64>, Vec<f64>) {
        let u0: Vec<f64> = (0..n).map(|_| rng.range(-1.0, 1.0)).collect();
        let mut a: Vec<f64> = Vec::with_capacity(rows * n);
        let mut b = Vec::with_capacity(rows);
        for r in 0..rows {
            let row: Vec<f64> = if r > 0 && rng.uniform() < 0.3 {
                // a copy of an earlier row, scaled: dependent on the active rows
                let k = rng.int(0, r);
                let s = if rng.uniform() < 0.5 {
                    1.0
                } else {
                    rng.range(0.1, 10.0)
                };
                a[k * n..(k + 1) * n].iter().map(|v| v * s).collect()
            } else {
                (0..n).map(|_| rng.range(-1.0, 1.0)).collect()
            };
            let au0: f64 = row.iter().zip(&u0).map(|(x, y)| x * y).sum();
            let slack = if rng.uniform() < 0.5 {
                0.0
            } else {
                rng.range(0.0, 0.5)
            };
            a.extend_from_slice(&row);
            b.push(au0 - slack);
        }
        (a, b)
    }

    fn check_against_clarabel(
        qp: &mut ActiveSet<usize>,
        a: &[f64],
        b: &[f64],
        target: &[f64],
        w: Option<&[f64]>,
        what: &str,
    ) {
        let n = target.len();
        let mut u = vec![0.0; n];
        let out = qp.solve(&mut Dense { n, a, b }, target, w, &mut u);
        let p = Problem::new(target, a, b);
        let p = match w {
            Some(w) => p.with_weights(w),
            None => p,
        };
        let r = reference::solve(&p);
        let want = r
            .solution
            .unwrap_or_else(|| panic!("{what}: Clarabel {}", r.status));
        assert_eq!(out, Outcome::Optimal, "{what}");
        for (j, (x, y)) in u.iter().zip(&want).enumerate() {
            assert!(
                (x - y).abs() < 1e-6,
                "{what}: u[{j}] {x} against Clarabel's {y}"
            );
        }
        for (row, bi) in a.chunks_exact(n).zip(b) {
            let au: f64 = row.iter().zip(&u).map(|(x, y)| x * y).sum();
            assert!(au - bi > -1e-9 * (1.0 + bi.abs()), "{what}: a row violated");
        }
    }

    #[test]
    fn dependent_and_crowded_rows_solve_as_clarabel_does_cold_and_warm() {
        let mut rng = SplitMix::new(24);
        for case in 0..300 {
            let n = rng.int(2, 9);
            let rows = rng.int(1, 4 * n + 2);
            let (a, b) = problem(&mut rng, n, rows);
            // a target far out, so that many rows are violated at it
            let target: Vec<f64> = (0..n).map(|_| rng.range(-6.0, 6.0)).collect();
            let w: Vec<f64> = (0..n).map(|_| rng.range(0.2, 5.0)).collect();
            let w = (case % 3 == 0).then_some(&w[..]);
            let mut qp = ActiveSet::new(n);
            check_against_clarabel(&mut qp, &a, &b, &target, w, &format!("case {case} cold"));
            // warm: the same rows, another target, the last solve's active set loaded first
            let near: Vec<f64> = target.iter().map(|t| t + rng.range(-2.0, 2.0)).collect();
            check_against_clarabel(&mut qp, &a, &b, &near, w, &format!("case {case} warm"));
        }
    }

    #[test]
    fn contradicting_rows_are_infeasible() {
        let mut rng = SplitMix::new(7);
        for _ in 0..100 {
            let n = rng.int(2, 7);
            let (mut a, mut b) = problem(&mut rng, n, n);
            // row 0 and its negation shifted: a u >= b0 and -a u >= -b0 + 1
            let neg: Vec<f64> = a[..n].iter().map(|v| -v).collect();
            a.extend_from_slice(&neg);
            b.push(1.0 - b[0]);
            let target: Vec<f64> = (0..n).map(|_| rng.range(-3.0, 3.0)).collect();
            let mut u = vec![0.0; n];
            let out =
                ActiveSet::new(n).solve(&mut Dense { n, a: &a, b: &b }, &target, None, &mut u);
            assert!(matches!(out, Outcome::Infeasible(_)), "{out:?}");
            assert!(reference::solve(&Problem::new(&target, &a, &b)).infeasible);
        }
    }
}
