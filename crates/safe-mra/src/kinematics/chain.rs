//! A general serial chain of revolute joints on a translating base: a physically consistent
//! model in which joint `j` turns every link after it.
//!
//! With `R_0 = I`, joint `j` (1-based) has axis `a_j` and link vector `l_j`, both given in the
//! frame of link `j-1` at zero angle:
//!
//! ```text
//! R_j     = R_{j-1} Rot(a_j, t_j)
//! x_{j+1} = x_j + R_j l_j
//! dx_i / dt_j = (R_{j-1} a_j) x (x_i - x_j)      for j < i
//! ```

use super::{Config, KinState, Kinematics};
use crate::error::{Error, Result};
use crate::geometry::Vector;
use nalgebra::{Matrix3, Unit, Vector3};

/// One revolute joint and the link after it.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Unit rotation axis in the previous link's frame.
    pub axis: Vector3<f64>,
    /// Link vector (from this joint's edge point to the next) at zero angle.
    pub link: Vector3<f64>,
}

/// A serial chain.
///
/// # Example
/// ```
/// use safe_mra::kinematics::{Chain, Config, Joint, Kinematics, KinState};
/// use nalgebra::Vector3;
/// // a vertical mast turning about z, then an elbow turning about the mast's y axis
/// let chain = Chain::new(vec![0, 1], vec![
///     Joint { axis: Vector3::z(), link: Vector3::new(0.0, 0.0, 1.0) },
///     Joint { axis: Vector3::y(), link: Vector3::new(0.5, 0.0, 0.0) },
/// ]).unwrap();
/// let q = Config::new(Vector3::zeros(), vec![std::f64::consts::FRAC_PI_2, 0.0]);
/// let mut s = KinState::for_robot(&chain);
/// chain.forward(&q, &mut s);
/// assert!((s.points[2] - Vector3::new(0.0, 0.5, 1.0)).norm() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    base_axes: Vec<usize>,
    joints: Vec<Joint>,
}

impl Chain {
    /// A chain whose base translates along `base_axes` (distinct workspace axes 0..3), with the
    /// given joints (axes are normalized; links must be non-zero).
    pub fn new(base_axes: Vec<usize>, joints: Vec<Joint>) -> Result<Self> {
        if joints.is_empty() {
            return Err(Error::invalid(
                "robot.joints",
                "needs at least one joint (N_ep >= 2)",
            ));
        }
        for (k, &a) in base_axes.iter().enumerate() {
            if a > 2 {
                return Err(Error::invalid(
                    format!("robot.base_axes[{k}]"),
                    format!("axis {a} does not exist (0 = x, 1 = y, 2 = z)"),
                ));
            }
            if base_axes[..k].contains(&a) {
                return Err(Error::invalid(
                    format!("robot.base_axes[{k}]"),
                    format!("axis {a} is listed twice"),
                ));
            }
        }
        let mut out = Vec::with_capacity(joints.len());
        for (j, jt) in joints.into_iter().enumerate() {
            let field = format!("robot.joints[{j}]");
            if jt.axis.iter().chain(jt.link.iter()).any(|v| !v.is_finite()) {
                return Err(Error::invalid(field, "axis and link must be finite"));
            }
            let n = jt.axis.norm();
            if n < 1e-9 {
                return Err(Error::invalid(
                    format!("{field}.axis"),
                    "axis must be non-zero",
                ));
            }
            if jt.link.norm() <= 0.0 {
                return Err(Error::invalid(
                    format!("{field}.link"),
                    "link must be non-zero",
                ));
            }
            out.push(Joint {
                axis: jt.axis / n,
                link: jt.link,
            });
        }
        Ok(Chain {
            base_axes,
            joints: out,
        })
    }

    /// The joints.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    pub(super) fn supports_dimension(&self, dim: usize) -> bool {
        match dim {
            3 => true,
            2 => {
                self.base_axes.iter().all(|&a| a < 2)
                    && self.joints.iter().all(|j| {
                        j.axis.x.abs() < 1e-12 && j.axis.y.abs() < 1e-12 && j.link.z == 0.0
                    })
            }
            _ => false,
        }
    }

    /// World positions, axes `R_{j-1} a_j` into `axes`, in 3D.
    #[inline]
    fn walk<const D: usize>(
        &self,
        q: &Config<D>,
        mut visit: impl FnMut(usize, &Vector3<f64>, &Vector3<f64>),
    ) {
        let mut p = Vector3::zeros();
        for k in 0..D.min(3) {
            p[k] = q.base[k];
        }
        let mut r = Matrix3::identity();
        for (j, jt) in self.joints.iter().enumerate() {
            let w = r * jt.axis;
            let rot =
                nalgebra::Rotation3::from_axis_angle(&Unit::new_unchecked(jt.axis), q.angles[j]);
            visit(j, &p, &w);
            r *= rot.matrix();
            p += r * jt.link;
        }
        visit(self.joints.len(), &p, &Vector3::zeros());
    }
}

impl<const D: usize> Kinematics<D> for Chain {
    fn edge_points(&self) -> usize {
        self.joints.len() + 1
    }
    fn base_axes(&self) -> &[usize] {
        &self.base_axes
    }
    fn link_lengths(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.link.norm()).collect()
    }
    fn positions(&self, q: &Config<D>, points: &mut [Vector<D>]) {
        self.walk(q, |i, p, _| {
            for k in 0..D {
                points[i][k] = p[k];
            }
        });
    }
    fn forward(&self, q: &Config<D>, st: &mut KinState<D>) {
        let m = st.m;
        let n1 = self.base_axes.len();
        let n_ep = self.joints.len() + 1;
        self.positions(q, &mut st.points);
        let blk = D * m;
        st.jac.fill(0.0);
        for i in 0..n_ep {
            for (k, &ax) in self.base_axes.iter().enumerate() {
                st.jac[i * blk + ax * m + k] = 1.0;
            }
        }
        let points = &st.points;
        let jac = &mut st.jac;
        self.walk(q, |j, xj, w| {
            if j + 1 >= n_ep {
                return;
            }
            for i in j + 1..n_ep {
                let mut d = Vector3::zeros();
                for k in 0..D {
                    d[k] = points[i][k] - xj[k];
                }
                let col = w.cross(&d);
                for r in 0..D {
                    jac[i * blk + r * m + n1 + j] = col[r];
                }
            }
        });
    }
}
