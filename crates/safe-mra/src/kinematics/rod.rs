//! The 2D rigid rod of Sec. IV-A: `x2 = x1 + l1 [sin t1, cos t1]`, `u = [vx, vy, t1_dot]`.

use super::{AnyDim, Config, KinState, Kinematics, kinematics_via_any_dim};
use crate::error::Result;
use crate::geometry::Vector;
use nalgebra::Vector3;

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

kinematics_via_any_dim!(Rod, 2);

impl<const D: usize> AnyDim<D> for Rod {
    fn edge_points(&self) -> usize {
        2
    }
    fn joint_count(&self) -> usize {
        1
    }
    fn base_axes(&self) -> &[usize] {
        &AXES
    }
    fn reach(&self) -> f64 {
        self.length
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
        let (s, c) = super::trig::sin_cos(q.joints[0]);
        points[0] = q.base;
        points[1] = q.base;
        points[1][0] += self.length * s;
        points[1][1] += self.length * c;
    }
    fn forward(&self, q: &Config<D>, st: &mut KinState<D>) {
        let (s, c) = q.joints[0].sin_cos();
        AnyDim::<D>::positions(self, q, &mut st.points);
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
    fn prepare(&self, q: &Config<D>, st: &mut KinState<D>) {
        let (s, c) = super::trig::sin_cos(q.joints[0]);
        st.points[0] = q.base;
        st.points[1] = q.base;
        st.points[1][0] += self.length * s;
        st.points[1][1] += self.length * c;
        // d x2 / d t1
        st.col_a[0] = Vector3::new(self.length * c, -self.length * s, 0.0);
    }
    fn velocities(&self, st: &KinState<D>, u: &[f64], out: &mut [Vector<D>]) {
        let d = &st.col_a[0];
        out[0] = Vector::<D>::zeros();
        out[0][0] = u[0];
        out[0][1] = u[1];
        out[1] = out[0];
        out[1][0] += d.x * u[2];
        out[1][1] += d.y * u[2];
    }
    fn gradient_row(&self, st: &KinState<D>, i: usize, g: &Vector<D>, out: &mut [f64]) {
        out[0] = g[0];
        out[1] = g[1];
        out[2] = if i == 1 {
            let d = &st.col_a[0];
            g[0] * d.x + g[1] * d.y
        } else {
            0.0
        };
    }
    /// `x2'' = l t1_dot^2` in norm (uniform circular motion about the moving base).
    fn acceleration_bounds(&self, _q: &Config<D>, u: &[f64], _dt: f64, out: &mut [f64]) {
        out[0] = 0.0;
        out[1] = self.length * u[2] * u[2];
    }
}
