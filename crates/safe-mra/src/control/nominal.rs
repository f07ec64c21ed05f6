//! The paper's predefined controller: a proportional gain times the configuration error towards
//! the next waypoint (Sec. IV-A/B), in input coordinates.

use crate::kinematics::{Config, Kinematics, wrap_angle};

/// `K = gain * (target - q)` in input coordinates: one component per driven base axis, then one
/// per joint; the difference of an unbounded angle ([`Kinematics::joint_wraps`]) is wrapped
/// into `(-pi, pi]` so the joint never turns the long way round, while limited and prismatic
/// joints move straight to the target value. Writes into `out` (length m).
///
/// # Example
/// ```
/// use safe_mra::control::proportional;
/// use safe_mra::kinematics::{Config, Rod};
/// use nalgebra::Vector2;
/// let rod = Rod::new(1.0).unwrap();
/// let q = Config::new(Vector2::new(0.0, 0.0), vec![3.0]);
/// let t = Config::new(Vector2::new(1.0, 2.0), vec![-3.0]);
/// let mut k = [0.0; 3];
/// proportional(&rod, &q, &t, 2.0, &mut k);
/// assert_eq!(&k[..2], &[2.0, 4.0]);
/// assert!((k[2] - 2.0 * (2.0 * std::f64::consts::PI - 6.0)).abs() < 1e-12);
/// ```
pub fn proportional<const D: usize>(
    robot: &impl Kinematics<D>,
    q: &Config<D>,
    target: &Config<D>,
    gain: f64,
    out: &mut [f64],
) {
    let axes = robot.base_axes();
    let n1 = axes.len();
    for (k, &ax) in axes.iter().enumerate() {
        out[k] = gain * (target.base[ax] - q.base[ax]);
    }
    for j in 0..q.joints.len() {
        let d = target.joints[j] - q.joints[j];
        out[n1 + j] = gain
            * if robot.joint_wraps(j) {
                wrap_angle(d)
            } else {
                d
            };
    }
}
