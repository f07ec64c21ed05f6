//! The 3D MRA of Sec. IV-B, literally, for any `N_ep >= 2`:
//!
//! ```text
//! x2      = x1 + l1 e_z
//! x3      = x2 + l2 [s2 c1, s2 s1, c2]
//! x_{j+1} = x_j + l_j [C_j c1, C_j s1, S_j]      j >= 3,  C_j, S_j = cos, sin(t2 + ... + tj)
//! ```
//!
//! The base moves in x and y only (its z stays fixed): `u = [vx, vy, t1_dot .. t_{N_ep-1}_dot]`.
//! Note that this formula is not a physical serial chain: `t2` tilts link 2 towards the vertical
//! as it grows (`[sin t2, .., cos t2]`) but tilts links 3.. towards the horizontal plane
//! (`[cos, .., sin]` of a sum containing `t2`), so `t2` turns link 2 and the links after it in
//! opposite senses. [`Serial`](super::Serial) models a physically consistent arm.
//!
//! # The fast view
//! With `phi_k = t2 + .. + t_{k+1}` and link `k`'s direction `d_k(t1, phi_k)`,
//! `v_{k+1} = v_k + E_k t1_dot + F_k phi_k_dot` where `E_k = l_k dd_k/dt1` and
//! `F_k = l_k dd_k/dphi` are cached by `prepare`; `phi_k_dot` is a running sum of joint rates, so
//! all velocities cost `O(N_ep)`. A row `g^T J_i` has `g.E_k` summed over the links before `i` in
//! the `t1` column and suffix sums of `g.F_k` in the `t_j` columns, also `O(N_ep)`.

use super::{AnyDim, Config, KinState, Kinematics, from3, kinematics_via_any_dim};
use crate::error::Result;
use crate::geometry::Vector;
use nalgebra::Vector3;

/// The paper's MRA with links `l_1 .. l_{N_ep-1}`.
///
/// # Example
/// ```
/// use safe_mra::kinematics::{Config, Kinematics, KinState, Mra};
/// use nalgebra::Vector3;
/// let arm = Mra::new(vec![1.0, 0.6, 0.6, 0.6]).unwrap(); // N_ep = 5
/// let q = Config::new(Vector3::new(0.0, 0.0, 0.2), vec![0.0, 0.0, 0.0, 0.0]);
/// let mut s = KinState::for_robot(&arm);
/// arm.forward(&q, &mut s);
/// // link 2 points straight up at t2 = 0, links 3 and 4 horizontally along x
/// assert!((s.points[4] - Vector3::new(1.2, 0.0, 1.8)).norm() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Mra {
    links: Vec<f64>,
}

const AXES: [usize; 2] = [0, 1];

impl Mra {
    /// An MRA with the given link lengths (`N_ep = links.len() + 1`).
    pub fn new(links: Vec<f64>) -> Result<Self> {
        super::check_links(&links)?;
        Ok(Mra { links })
    }

    /// `l_1 .. l_{N_ep-1}`.
    pub fn links(&self) -> &[f64] {
        &self.links
    }

    /// Unit direction of link `k` (0-based, so link `l_{k+1}`), given `c1, s1` and `sin, cos` of
    /// the running angle sum `phi` (t2 for k = 1, t2 + .. + t_{k+1} for k >= 2).
    #[inline]
    fn direction(k: usize, c1: f64, s1: f64, s: f64, c: f64) -> Vector3<f64> {
        match k {
            0 => Vector3::z(),
            1 => Vector3::new(s * c1, s * s1, c),
            _ => Vector3::new(c * c1, c * s1, s),
        }
    }

    /// `l_k dd_k/dt1` and `l_k dd_k/dphi` of link `k >= 1`.
    #[inline]
    fn derivatives(
        &self,
        k: usize,
        c1: f64,
        s1: f64,
        s: f64,
        c: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let l = self.links[k];
        if k == 1 {
            (
                Vector3::new(-s * s1, s * c1, 0.0) * l,
                Vector3::new(c * c1, c * s1, -s) * l,
            )
        } else {
            (
                Vector3::new(-c * s1, c * c1, 0.0) * l,
                Vector3::new(-s * c1, -s * s1, c) * l,
            )
        }
    }
}

kinematics_via_any_dim!(Mra, 3);

impl<const D: usize> AnyDim<D> for Mra {
    fn edge_points(&self) -> usize {
        self.links.len() + 1
    }
    fn joint_count(&self) -> usize {
        self.links.len()
    }
    fn base_axes(&self) -> &[usize] {
        &AXES
    }
    fn reach(&self) -> f64 {
        self.links.iter().sum()
    }
    fn joint_wraps(&self, _j: usize) -> bool {
        true
    }
    fn joint_limits(&self, _j: usize) -> [f64; 2] {
        [f64::NEG_INFINITY, f64::INFINITY]
    }
    fn has_joint_limits(&self) -> bool {
        false
    }
    fn joint_rate_limit(&self, _j: usize) -> f64 {
        f64::INFINITY
    }
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]) {
        let (s1, c1) = super::trig::sin_cos(q.joints[0]);
        points[0] = q.base;
        let mut p = super::to3(&q.base);
        let mut phi = 0.0;
        for k in 0..self.links.len() {
            if k >= 1 {
                phi += q.joints[k];
            }
            let (s, c) = super::trig::sin_cos(phi);
            p += Self::direction(k, c1, s1, s, c) * self.links[k];
            points[k + 1] = from3(&p);
        }
    }
    fn forward(&self, q: &Config<D>, st: &mut KinState<D>) {
        let m = AnyDim::<D>::joint_count(self) + 2;
        let (s1, c1) = q.joints[0].sin_cos();
        AnyDim::<D>::positions(self, q, &mut st.points);
        let jac = st.jac_all_mut();
        // edge point 1: x/vx = 1, y/vy = 1
        let blk = D * m;
        jac[..blk].fill(0.0);
        jac[0] = 1.0;
        jac[m + 1] = 1.0;
        let mut phi = 0.0;
        for k in 0..self.links.len() {
            if k >= 1 {
                phi += q.joints[k];
            }
            // point k+1 = point k + l_k dir_k
            jac.copy_within(k * blk..(k + 1) * blk, (k + 1) * blk);
            if k == 0 {
                continue;
            }
            let (s, c) = phi.sin_cos();
            let (d1, dphi) = self.derivatives(k, c1, s1, s, c);
            let b = (k + 1) * blk;
            // t1 (input column 2), then each of t2 .. t_{k+1} (columns 3 .. k+2)
            for r in 0..D.min(3) {
                jac[b + r * m + 2] += d1[r];
                for col in 3..=k + 2 {
                    jac[b + r * m + col] += dphi[r];
                }
            }
        }
    }
    fn prepare(&self, q: &Config<D>, st: &mut KinState<D>) {
        let (s1, c1) = super::trig::sin_cos(q.joints[0]);
        let links = self.links.len();
        st.points[0] = q.base;
        let mut p = super::to3(&q.base);
        p.z += self.links[0];
        st.points[1] = from3(&p);
        if links < 2 {
            return;
        }
        // link 2: [s2 c1, s2 s1, c2]
        let mut phi = q.joints[1];
        let (s, c) = super::trig::sin_cos(phi);
        let l = self.links[1];
        p += Vector3::new(s * c1, s * s1, c) * l;
        st.points[2] = from3(&p);
        st.col_a[1] = Vector3::new(-s * s1, s * c1, 0.0) * l;
        st.col_b[1] = Vector3::new(c * c1, c * s1, -s) * l;
        // links 3..: [C c1, C s1, S] of the running sum
        let rest = self.links[2..].iter().zip(&q.joints[2..links]);
        let cache = st.col_a[2..links].iter_mut().zip(&mut st.col_b[2..links]);
        for (((l, qk), (ca, cb)), pt) in rest.zip(cache).zip(&mut st.points[3..=links]) {
            phi += qk;
            let (s, c) = super::trig::sin_cos(phi);
            let (cc, cs) = (c * c1, c * s1);
            p += Vector3::new(cc, cs, s) * *l;
            *pt = from3(&p);
            *ca = Vector3::new(-cs, cc, 0.0) * *l;
            *cb = Vector3::new(-s * c1, -s * s1, c) * *l;
        }
    }
    fn velocities(&self, st: &KinState<D>, u: &[f64], out: &mut [Vector<D>]) {
        let mut v = Vector3::new(u[0], u[1], 0.0);
        out[0] = from3(&v);
        out[1] = out[0];
        let t1 = u[2];
        let mut phi_dot = 0.0;
        let links = self.links.len();
        let cols = st.col_a[1..links].iter().zip(&st.col_b[1..links]);
        for ((o, rate), (e, f)) in out[2..].iter_mut().zip(&u[3..]).zip(cols) {
            phi_dot += rate;
            v += e * t1 + f * phi_dot;
            *o = from3(&v);
        }
    }
    fn gradient_row(&self, st: &KinState<D>, i: usize, g: &Vector<D>, out: &mut [f64]) {
        let g3 = super::to3(g);
        out[0] = g3.x;
        out[1] = g3.y;
        let mut t1 = 0.0;
        let mut acc = 0.0;
        // links k < i move point i: columns 2 + k (k >= 1) take the suffix sums of g.F
        for k in (1..i).rev() {
            t1 += g3.dot(&st.col_a[k]);
            acc += g3.dot(&st.col_b[k]);
            out[2 + k] = acc;
        }
        out[2] = t1;
        for v in out.iter_mut().skip(2 + i.max(1)) {
            *v = 0.0;
        }
    }
    /// Link `k`'s direction is `Rz(t1) Ry(-+phi_k) e`, a product of two rotations at constant
    /// rates, so `|d_k''| <= (|t1_dot| + |phi_k_dot|)^2 <= (sum_{j <= k+1} |t_j_dot|)^2`; the
    /// base translates at constant velocity.
    fn acceleration_bounds(&self, _q: &Config<D>, u: &[f64], _dt: f64, out: &mut [f64]) {
        out[0] = 0.0;
        let mut rate_sum = 0.0;
        let mut acc = 0.0;
        for k in 0..self.links.len() {
            rate_sum += u[2 + k].abs();
            if k >= 1 {
                acc += self.links[k] * rate_sum * rate_sum;
            }
            out[k + 1] = acc;
        }
    }
}
