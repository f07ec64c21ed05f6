//! The maximum-volume ellipsoid inscribed in a polytope (MVIE), for D = 2 and 3.
//!
//! With `E = {L w + d : |w| <= 1}`, `L` lower triangular with positive diagonal, `E` lies in
//! `{x : a_i x <= b_i}` iff `|L^T a_i| + a_i d <= b_i`, and `log vol E = log det L + const`:
//!
//! ```text
//! maximize  sum_k log L_kk    s.t.  s_i = b_i - a_i d - |L^T a_i| > 0
//! ```
//!
//! a convex problem in the `D(D+1)/2 + D` unknowns (5 in 2D, 9 in 3D). It is solved by a
//! log-barrier path-following Newton method: minimize `-t sum log L_kk - sum log s_i` for
//! increasing `t`. Every iterate is strictly feasible (the line search never leaves the domain),
//! so the ellipsoid never pokes out of its polytope, and the barrier's central point at `t` is
//! within `m / t` of the optimal `log det` (the standard duality-gap bound for convex
//! constraints), which is the stopping rule. `lambda_i = 1 / (t s_i)` are the dual multipliers.

use crate::error::{Error, PlanError, Result};
use crate::geometry::{Ellipsoid, Matrix, Polytope, Vector};

const PMAX: usize = 9;

/// The result of an MVIE solve.
#[derive(Clone, Debug)]
pub struct Mvie<const D: usize> {
    /// Lower-triangular shape factor `L`.
    pub l: Matrix<D>,
    /// Center `d`.
    pub d: Vector<D>,
    /// `log det L` (log volume up to the unit-ball constant).
    pub log_det: f64,
    /// Upper bound on `optimal log det - log_det` (the barrier duality gap `m / t`).
    pub gap: f64,
    /// Newton steps taken.
    pub newton_steps: usize,
    /// Dual multipliers, one per halfspace.
    pub multipliers: Vec<f64>,
}

impl<const D: usize> Mvie<D> {
    /// The ellipsoid `{L w + d}` as `H(x) = 1 - (x-d)^T (L L^T)^{-1} (x-d)`.
    pub fn ellipsoid(&self) -> Result<Ellipsoid<D>> {
        Ellipsoid::from_shape(&self.l, self.d)
    }
}

/// Indices `(j, k)`, `j >= k`, of the entries of `L` in the unknown vector, and how many. A
/// `const fn`: the solver's loops then run over compile-time counts (5 or 9 unknowns), which
/// the compiler unrolls (their runtime bounds were most of a Newton step's time).
const fn tri_index<const D: usize>() -> ([(usize, usize); 6], usize) {
    let mut idx = [(0, 0); 6];
    let mut n = 0;
    let mut k = 0;
    while k < D {
        let mut j = k;
        while j < D {
            idx[n] = (j, k);
            n += 1;
            j += 1;
        }
        k += 1;
    }
    (idx, n)
}

struct Problem<'a, const D: usize> {
    poly: &'a Polytope<D>,
}

impl<const D: usize> Problem<'_, D> {
    fn unpack(&self, x: &[f64; PMAX]) -> (Matrix<D>, Vector<D>) {
        let (idx, nl) = const { tri_index::<D>() };
        let mut l = Matrix::<D>::zeros();
        for (p, &(j, k)) in idx[..nl].iter().enumerate() {
            l[(j, k)] = x[p];
        }
        let d = Vector::<D>::from_fn(|i, _| x[nl + i]);
        (l, d)
    }

    /// Barrier value, or `None` outside the domain. The logarithms are taken of products of
    /// the slacks ([`LogSum`]): one `ln` per call instead of one per halfspace, which were
    /// most of the line search's time.
    fn value(&self, x: &[f64; PMAX], t: f64) -> Option<f64> {
        let (l, d) = self.unpack(x);
        let mut diag = LogSum::new();
        for k in 0..D {
            if !(l[(k, k)] > 0.0) {
                return None;
            }
            diag.add(l[(k, k)]);
        }
        let mut logs = LogSum::new();
        for (a, b) in self.poly.normals.iter().zip(&self.poly.offsets) {
            let s = b - a.dot(&d) - (l.transpose() * a).norm();
            if !(s > 0.0) {
                return None;
            }
            logs.add(s);
        }
        Some(-t * diag.total() - logs.total())
    }

    /// Gradient and Hessian of the barrier at `x` (inside the domain).
    fn derivatives(
        &self,
        x: &[f64; PMAX],
        t: f64,
        g: &mut [f64; PMAX],
        h: &mut [[f64; PMAX]; PMAX],
    ) {
        let (idx, nl) = const { tri_index::<D>() };
        let np = nl + D;
        let (l, d) = self.unpack(x);
        *g = [0.0; PMAX];
        *h = [[0.0; PMAX]; PMAX];
        for (p, &(j, k)) in idx[..nl].iter().enumerate() {
            if j == k {
                g[p] -= t / l[(k, k)];
                h[p][p] += t / (l[(k, k)] * l[(k, k)]);
            }
        }
        let mut gs = [0.0; PMAX];
        for (a, b) in self.poly.normals.iter().zip(&self.poly.offsets) {
            let v = l.transpose() * a;
            let n = v.norm();
            let s = b - a.dot(&d) - n;
            let (inv_n, inv_s) = (1.0 / n, 1.0 / s);
            for (p, &(j, k)) in idx[..nl].iter().enumerate() {
                gs[p] = -a[j] * v[k] * inv_n;
            }
            for i in 0..D {
                gs[nl + i] = -a[i];
            }
            for p in 0..np {
                g[p] -= gs[p] * inv_s;
            }
            // upper triangle only; mirrored below
            for p in 0..np {
                let gp = gs[p] * inv_s * inv_s;
                for q in p..np {
                    h[p][q] += gp * gs[q];
                }
            }
            // Hessian of |L^T a| (L block): a_j a_l (delta_km - v_k v_m / n^2) / n, divided by
            // s: the products of `c a a^T` and `I - v v^T / n^2`, each formed once
            let c = inv_s * inv_n;
            let vn = v * inv_n;
            let mut aa = [[0.0; 3]; 3];
            let mut proj = [[0.0; 3]; 3];
            for j in 0..D {
                for jj in 0..D {
                    aa[j][jj] = c * a[j] * a[jj];
                    proj[j][jj] = if j == jj { 1.0 } else { 0.0 } - vn[j] * vn[jj];
                }
            }
            for (p, &(j, k)) in idx[..nl].iter().enumerate() {
                for (q, &(jj, m)) in idx[..nl].iter().enumerate().skip(p) {
                    h[p][q] += aa[j][jj] * proj[k][m];
                }
            }
        }
        for p in 0..np {
            for q in 0..p {
                h[p][q] = h[q][p];
            }
        }
    }
}

/// A sum of logarithms of positive numbers, taken as the logarithm of their running product:
/// a factor within `[1e-100, 1e100]` joins the product, which is flushed into the sum once it
/// leaves `[1e-200, 1e200]` (so it never under- or overflows); any other factor's logarithm is
/// added on its own.
struct LogSum {
    logs: f64,
    product: f64,
}

impl LogSum {
    fn new() -> Self {
        LogSum {
            logs: 0.0,
            product: 1.0,
        }
    }

    fn add(&mut self, v: f64) {
        if (1e-100..=1e100).contains(&v) {
            self.product *= v;
            if !(1e-200..=1e200).contains(&self.product) {
                self.logs += self.product.ln();
                self.product = 1.0;
            }
        } else {
            self.logs += v.ln();
        }
    }

    fn total(&self) -> f64 {
        self.logs + self.product.ln()
    }
}

/// Solves `H dx = -g` by Cholesky (H is positive definite); returns false if it is not.
fn newton_direction<const D: usize>(
    h: &[[f64; PMAX]; PMAX],
    g: &[f64; PMAX],
    dx: &mut [f64; PMAX],
) -> bool {
    let np = const { tri_index::<D>().1 + D };
    let mut c = [[0.0; PMAX]; PMAX];
    for j in 0..np {
        let mut s = h[j][j];
        for k in 0..j {
            s -= c[j][k] * c[j][k];
        }
        if !(s > 0.0) {
            return false;
        }
        c[j][j] = s.sqrt();
        for i in j + 1..np {
            let mut t = h[i][j];
            for k in 0..j {
                t -= c[i][k] * c[j][k];
            }
            c[i][j] = t / c[j][j];
        }
    }
    let mut y = [0.0; PMAX];
    for i in 0..np {
        let mut s = -g[i];
        for k in 0..i {
            s -= c[i][k] * y[k];
        }
        y[i] = s / c[i][i];
    }
    for i in (0..np).rev() {
        let mut s = y[i];
        for k in i + 1..np {
            s -= c[k][i] * dx[k];
        }
        dx[i] = s / c[i][i];
    }
    true
}

/// Settings of the MVIE solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MvieSettings {
    /// Stop when the duality gap bound on `log det` is below this.
    pub gap_tol: f64,
    /// Factor by which `t` grows between centerings.
    pub mu: f64,
    /// Newton steps at most (all centerings together).
    pub max_newton: usize,
}

impl Default for MvieSettings {
    fn default() -> Self {
        MvieSettings {
            gap_tol: 1e-6,
            mu: 30.0,
            max_newton: 1000,
        }
    }
}

/// The MVIE of `poly`, starting from the ball of half the slack around `interior` (which must be
/// strictly inside), or from `warm` (an ellipsoid shape `(L, d)` with `d` strictly inside, shrunk
/// until strictly feasible).
pub fn mvie<const D: usize>(
    poly: &Polytope<D>,
    interior: &Vector<D>,
    warm: Option<(&Matrix<D>, &Vector<D>)>,
    settings: &MvieSettings,
) -> Result<Mvie<D>> {
    if !(2..=3).contains(&D) {
        return Err(Error::invalid(
            "dimension",
            "the MVIE solver handles 2D and 3D",
        ));
    }
    let (idx, nl) = const { tri_index::<D>() };
    let pb = Problem { poly };
    let slack = |d: &Vector<D>| -> f64 {
        poly.normals
            .iter()
            .zip(&poly.offsets)
            .map(|(a, b)| b - a.dot(d))
            .fold(f64::INFINITY, f64::min)
    };
    let mut start: Option<(Matrix<D>, Vector<D>)> = None;
    if let Some((l0, d0)) = warm
        && slack(d0) > 0.0
    {
        let mut gamma: f64 = 1.0;
        for (a, b) in poly.normals.iter().zip(&poly.offsets) {
            let n = (l0.transpose() * a).norm();
            if n > 0.0 {
                gamma = gamma.min(0.9 * (b - a.dot(d0)) / n);
            }
        }
        if gamma > 1e-6 {
            start = Some((l0 * gamma, *d0));
        }
    }
    let (l0, d0) = match start {
        Some(s) => s,
        None => {
            let s = slack(interior);
            if !(s > 0.0) {
                return Err(PlanError::Inflation(
                    "MVIE: the start point is not strictly inside the polytope".into(),
                )
                .into());
            }
            (Matrix::<D>::identity() * (0.5 * s), *interior)
        }
    };
    let mut x = [0.0; PMAX];
    for (p, &(j, k)) in idx[..nl].iter().enumerate() {
        x[p] = l0[(j, k)];
    }
    for i in 0..D {
        x[nl + i] = d0[i];
    }
    let t = 1.0;
    // Scale L to the barrier's best size first: maximize t D log g + sum log(c_i - g n_i) over g,
    // which saves the long damped Newton phase from a tiny or oversized start.
    {
        let c: Vec<(f64, f64)> = poly
            .normals
            .iter()
            .zip(&poly.offsets)
            .map(|(a, b)| (b - a.dot(&d0), (l0.transpose() * a).norm()))
            .collect();
        let gmax = c
            .iter()
            .filter(|x| x.1 > 0.0)
            .map(|x| x.0 / x.1)
            .fold(f64::INFINITY, f64::min);
        if gmax.is_finite() && gmax > 0.0 {
            let dphi = |g: f64| {
                t * D as f64 / g - c.iter().map(|(ci, ni)| ni / (ci - g * ni)).sum::<f64>()
            };
            let (mut lo, mut hi) = (0.0, gmax);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if dphi(mid) > 0.0 { lo = mid } else { hi = mid }
            }
            let g = 0.5 * (lo + hi);
            for p in 0..nl {
                x[p] *= g;
            }
        }
    }
    let (x, t, steps) = follow(&pb, x, t, settings)?;
    finish(&pb, &x, t, steps)
}

/// Continues the barrier path of `prev` (a solve of the same polytope at a looser tolerance)
/// down to `settings.gap_tol`: cheaper than a cold solve, since `prev` is already centered.
pub fn refine<const D: usize>(
    poly: &Polytope<D>,
    prev: &Mvie<D>,
    settings: &MvieSettings,
) -> Result<Mvie<D>> {
    let (idx, nl) = const { tri_index::<D>() };
    let pb = Problem { poly };
    let mut x = [0.0; PMAX];
    for (p, &(j, k)) in idx[..nl].iter().enumerate() {
        x[p] = prev.l[(j, k)];
    }
    for i in 0..D {
        x[nl + i] = prev.d[i];
    }
    let t = poly.len() as f64 / prev.gap;
    let (x, t, steps) = follow(&pb, x, t, settings)?;
    let mut out = finish(&pb, &x, t, steps)?;
    out.newton_steps += prev.newton_steps;
    Ok(out)
}

/// Path following from a strictly feasible `x` at barrier parameter `t`.
fn follow<const D: usize>(
    pb: &Problem<'_, D>,
    mut x: [f64; PMAX],
    mut t: f64,
    settings: &MvieSettings,
) -> Result<([f64; PMAX], f64, usize)> {
    let np = const { tri_index::<D>().1 + D };
    let m = pb.poly.len();
    let (mut g, mut h) = ([0.0; PMAX], [[0.0; PMAX]; PMAX]);
    let mut dx = [0.0; PMAX];
    let mut steps = 0;
    // the last point known to be centered, and its t
    let mut centered: Option<([f64; PMAX], f64)> = None;
    'outer: loop {
        let mut inner = 0;
        // the barrier's value at `x` for this `t` (carried from the accepted line-search point)
        let Some(mut f0) = pb.value(&x, t) else {
            // every iterate is strictly feasible by the line search; refuse rather than go on
            return Err(PlanError::Inflation("MVIE: an iterate left the polytope".into()).into());
        };
        loop {
            if steps >= settings.max_newton || inner >= 80 {
                // rounding stalls Newton at very large t: fall back to the last centered point
                match centered {
                    Some((xc, tc)) if (m as f64) / tc <= 1e-3 => {
                        x = xc;
                        t = tc;
                        break 'outer;
                    }
                    _ => {
                        return Err(PlanError::Inflation(
                            "MVIE: Newton iteration limit reached".into(),
                        )
                        .into());
                    }
                }
            }
            steps += 1;
            inner += 1;
            pb.derivatives(&x, t, &mut g, &mut h);
            if !newton_direction::<D>(&h, &g, &mut dx) {
                return Err(PlanError::Inflation("MVIE: singular Newton system".into()).into());
            }
            let dec: f64 = -(0..np).map(|p| g[p] * dx[p]).sum::<f64>();
            // dec/2 estimates the barrier's suboptimality; it costs about dec/(2t) in log det
            if dec * 0.5 <= 1e-9 {
                break;
            }
            let mut alpha = 1.0;
            let mut moved = false;
            for _ in 0..60 {
                let mut xn = x;
                for p in 0..np {
                    xn[p] += alpha * dx[p];
                }
                if let Some(f1) = pb.value(&xn, t)
                    && f1 <= f0 - 0.25 * alpha * dec
                {
                    x = xn;
                    f0 = f1;
                    moved = true;
                    break;
                }
                alpha *= 0.5;
            }
            if !moved {
                break; // no progress possible at this precision: centered
            }
        }
        centered = Some((x, t));
        if (m as f64) / t <= settings.gap_tol {
            break;
        }
        t *= settings.mu;
    }
    Ok((x, t, steps))
}

fn finish<const D: usize>(
    pb: &Problem<'_, D>,
    x: &[f64; PMAX],
    t: f64,
    steps: usize,
) -> Result<Mvie<D>> {
    let poly = pb.poly;
    let m = poly.len();
    let (l, d) = pb.unpack(x);
    let log_det = (0..D).map(|k| l[(k, k)].ln()).sum();
    let multipliers = poly
        .normals
        .iter()
        .zip(&poly.offsets)
        .map(|(a, b)| 1.0 / (t * (b - a.dot(&d) - (l.transpose() * a).norm())))
        .collect();
    Ok(Mvie {
        l,
        d,
        log_det,
        gap: m as f64 / t,
        newton_steps: steps,
        multipliers,
    })
}
