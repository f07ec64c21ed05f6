//! The paper's predefined controller: a proportional gain times the configuration error towards
//! the next waypoint (Sec. IV-A/B), in input coordinates.

use crate::kinematics::{Config, wrap_angle};

/// `K = gain * (target - q)` in input coordinates: one component per driven base axis, then one
/// per joint with the angle difference wrapped into `(-pi, pi]` (so a joint never turns the long
/// way round). Writes into `out` (length m).
///
/// # Example
/// ```
/// use safe_mra::control::proportional;
/// use safe_mra::kinematics::Config;
/// use nalgebra::Vector2;
/// let q = Config::new(Vector2::new(0.0, 0.0), vec![3.0]);
/// let t = Config::new(Vector2::new(1.0, 2.0), vec![-3.0]);
/// let mut k = [0.0; 3];
/// proportional(&q, &t, &[0, 1], 2.0, &mut k);
/// assert_eq!(&k[..2], &[2.0, 4.0]);
/// assert!((k[2] - 2.0 * (2.0 * std::f64::consts::PI - 6.0)).abs() < 1e-12);
/// ```
pub fn proportional<const D: usize>(
    q: &Config<D>,
    target: &Config<D>,
    base_axes: &[usize],
    gain: f64,
    out: &mut [f64],
) {
    let n1 = base_axes.len();
    for (k, &ax) in base_axes.iter().enumerate() {
        out[k] = gain * (target.base[ax] - q.base[ax]);
    }
    for j in 0..q.angles.len() {
        out[n1 + j] = gain * wrap_angle(target.angles[j] - q.angles[j]);
    }
}
