//! The 2D rigid rod of Sec. IV-A: `x2 = x1 + l1 [sin t1, cos t1]`, `u = [vx, vy, t1_dot]`.

use super::{Config, KinState, Kinematics};
use crate::error::Result;
use crate::geometry::Vector;

/// A rod of length `l` whose first end point translates in the plane.
///
/// # Example
/// ```
/// use safe_mra::kinematics::{Config, Kinematics, KinState, Rod};
/// use nalgebra::Vector2;
/// let rod = Rod::new(1.0).unwrap();
/// let q = Config::new(Vector2::new(1.0, 1.0), vec![std::f64::consts::FRAC_PI_2]);
/// let mut s = KinState::for_robot(&rod);
/// rod.forward(&q, &mut s);
/// assert!((s.points[1] - Vector2::new(2.0, 1.0)).norm() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Rod {
    length: f64,
}

const AXES: [usize; 2] = [0, 1];

impl Rod {
    /// A rod of length `l > 0`.
    pub fn new(l: f64) -> Result<Self> {
        super::check_links(&[l])?;
        Ok(Rod { length: l })
    }

    /// The rod length `l_1`.
    pub fn length(&self) -> f64 {
        self.length
    }
}

impl<const D: usize> Kinematics<D> for Rod {
    fn edge_points(&self) -> usize {
        2
    }
    fn base_axes(&self) -> &[usize] {
        &AXES
    }
    fn link_lengths(&self) -> Vec<f64> {
        vec![self.length]
    }
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]) {
        let (s, c) = q.angles[0].sin_cos();
        points[0] = q.base;
        points[1] = q.base;
        points[1][0] += self.length * s;
        points[1][1] += self.length * c;
    }
    fn forward(&self, q: &Config<D>, st: &mut KinState<D>) {
        let (s, c) = q.angles[0].sin_cos();
        self.positions(q, &mut st.points);
        let jac = st.jac_all_mut();
        jac.fill(0.0);
        // m = 3: rows (point, axis) -> [vx, vy, t1_dot]
        jac[0] = 1.0; // x1.x / vx
        jac[3 + 1] = 1.0; // x1.y / vy
        let p1 = D * 3;
        jac[p1] = 1.0;
        jac[p1 + 2] = self.length * c;
        jac[p1 + 3 + 1] = 1.0;
        jac[p1 + 3 + 2] = -self.length * s;
    }
}
