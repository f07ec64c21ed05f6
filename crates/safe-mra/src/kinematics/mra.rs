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
//! opposite senses. [`Chain`](super::Chain) models a physically consistent arm.

use super::{Config, KinState, Kinematics};
use crate::error::Result;
use crate::geometry::Vector;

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

    /// Unit direction of link `k` (0-based, so link `l_{k+1}`), given `c1, s1` and the running
    /// angle sum `phi` (t2 for k = 1, t2 + .. + t_{k+1} for k >= 2).
    #[inline]
    fn direction(k: usize, c1: f64, s1: f64, phi: f64) -> [f64; 3] {
        let (s, c) = phi.sin_cos();
        match k {
            0 => [0.0, 0.0, 1.0],
            1 => [s * c1, s * s1, c],
            _ => [c * c1, c * s1, s],
        }
    }
}

impl<const D: usize> Kinematics<D> for Mra {
    fn edge_points(&self) -> usize {
        self.links.len() + 1
    }
    fn base_axes(&self) -> &[usize] {
        &AXES
    }
    fn link_lengths(&self) -> Vec<f64> {
        self.links.clone()
    }
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]) {
        let (s1, c1) = q.angles[0].sin_cos();
        points[0] = q.base;
        let mut phi = 0.0;
        for k in 0..self.links.len() {
            if k >= 1 {
                phi += q.angles[k];
            }
            let d = Self::direction(k, c1, s1, phi);
            let mut p = points[k];
            for r in 0..3 {
                p[r] += self.links[k] * d[r];
            }
            points[k + 1] = p;
        }
    }
    fn forward(&self, q: &Config<D>, st: &mut KinState<D>) {
        let m = Kinematics::<D>::inputs(self);
        let (s1, c1) = q.angles[0].sin_cos();
        self.positions(q, &mut st.points);
        let jac = st.jac_all_mut();
        // edge point 1: x/vx = 1, y/vy = 1
        let blk = D * m;
        jac[..blk].fill(0.0);
        jac[0] = 1.0;
        jac[m + 1] = 1.0;
        let mut phi = 0.0;
        for k in 0..self.links.len() {
            if k >= 1 {
                phi += q.angles[k];
            }
            // point k+1 = point k + l_k dir_k
            jac.copy_within(k * blk..(k + 1) * blk, (k + 1) * blk);
            if k == 0 {
                continue;
            }
            let l = self.links[k];
            let (s, c) = phi.sin_cos();
            let b = (k + 1) * blk;
            // derivative with respect to t1 (input column 2)
            let d1 = if k == 1 {
                [-s * s1, s * c1, 0.0]
            } else {
                [-c * s1, c * c1, 0.0]
            };
            // derivative with respect to each of t2 .. t_{k+1} (columns 3 .. k+2)
            let dphi = if k == 1 {
                [c * c1, c * s1, -s]
            } else {
                [-s * c1, -s * s1, c]
            };
            for r in 0..3 {
                jac[b + r * m + 2] += l * d1[r];
                for col in 3..=k + 2 {
                    jac[b + r * m + col] += l * dphi[r];
                }
            }
        }
    }
}
