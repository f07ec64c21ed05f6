//! The paper's predefined controller: a proportional gain times the configuration error towards
//! the next waypoint (Sec. IV-A/B), in input coordinates.

use crate::kinematics::{BaseDrive, Config, Kinematics, wrap_angle};

/// Within this distance (m) of its target position a unicycle only turns to the target's
/// heading: the bearing of a point this close is not worth steering by.
pub const UNICYCLE_ARRIVE: f64 = 1e-4;

/// `K = gain * (target - q)` in input coordinates: one component per driven base axis, then one
/// per joint; the difference of an unbounded angle ([`Kinematics::joint_wraps`]) is wrapped
/// into `(-pi, pi]` so the joint never turns the long way round, while limited and prismatic
/// joints move straight to the target value. A unicycle's `(v, omega)` come from a drivable
/// posture controller instead (`unicycle_base`: turn to face the target, drive, turn to its
/// heading). Writes into `out` (length m).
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
    let n1 = robot.base_inputs();
    match robot.base_drive() {
        BaseDrive::Axes => {
            for (k, &ax) in robot.base_axes().iter().enumerate() {
                out[k] = gain * (target.base[ax] - q.base[ax]);
            }
        }
        BaseDrive::Unicycle => {}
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
    if robot.base_drive() == BaseDrive::Unicycle {
        unicycle_base(q, target, gain, out);
    }
}

/// The base part of [`proportional`] for a unicycle ([`BaseDrive::Unicycle`]): `out[0] = v`,
/// `out[1] = omega` (joint 0's rate), a drivable posture controller in place of the
/// omnidirectional `gain * (target - q)`.
///
/// The closed-loop steering of Aicardi, Casalino, Bicchi and Balestrino ("Closed loop steering
/// of unicycle-like vehicles via Lyapunov techniques", IEEE RAM 1995): with `rho` the distance
/// to the target position, `alpha` the bearing of the target from the heading and `theta` the
/// bearing's angle from the target heading,
///
/// ```text
/// v     = gain rho cos(alpha)
/// omega = gain (K_ALPHA alpha + cos(alpha) sin(alpha) / alpha (alpha + K_THETA theta))
/// ```
///
/// drives `(rho, alpha, theta)` to 0 from every pose: position and heading. A target behind
/// (`|alpha| > pi/2`) is approached backwards (the same law for the reversed heading), so the
/// base backs up rather than turning round. Within [`UNICYCLE_ARRIVE`] only the heading is
/// turned. It moves forward, backward and turns, never sideways; the filter has the last word.
fn unicycle_base<const D: usize>(q: &Config<D>, target: &Config<D>, gain: f64, out: &mut [f64]) {
    use std::f64::consts::PI;
    const K_ALPHA: f64 = 3.0;
    const K_THETA: f64 = 1.5;
    let (ex, ey) = (target.base[0] - q.base[0], target.base[1] - q.base[1]);
    let rho = ex.hypot(ey);
    let yaw = q.joints[0];
    let goal_yaw = target.joints[0];
    if rho <= UNICYCLE_ARRIVE {
        out[0] = 0.0;
        out[1] = gain * wrap_angle(goal_yaw - yaw);
        return;
    }
    let bearing = ey.atan2(ex);
    let mut alpha = wrap_angle(bearing - yaw);
    let mut theta = wrap_angle(bearing - goal_yaw);
    let mut sign = 1.0;
    if alpha.abs() > PI / 2.0 {
        // backwards: the same law for the reversed heading and target heading
        alpha = wrap_angle(alpha + PI);
        theta = wrap_angle(theta + PI);
        sign = -1.0;
    }
    let sinc_cos = if alpha.abs() < 1e-9 {
        1.0
    } else {
        alpha.sin() / alpha * alpha.cos()
    };
    out[0] = sign * gain * rho * alpha.cos();
    out[1] = gain * (K_ALPHA * alpha + sinc_cos * (alpha + K_THETA * theta));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Robot, Serial, SerialJoint, SerialPoint};
    use nalgebra::Vector3;

    /// A unicycle with an edge point ahead of its axle.
    fn unicycle() -> Robot<3> {
        let yaw = SerialJoint::base_yaw();
        let points = vec![
            SerialPoint {
                frame: 0,
                offset: Vector3::zeros(),
            },
            SerialPoint {
                frame: 1,
                offset: Vector3::new(0.4, 0.0, 0.0),
            },
        ];
        let s = Serial::new("urdf", vec![0, 1], vec![yaw], points)
            .unwrap()
            .with_unicycle()
            .unwrap();
        Robot::serial(s).unwrap()
    }

    /// From poses all round the target (ahead, behind, beside, facing away), the unicycle
    /// reaches the target's position and heading.
    #[test]
    fn the_unicycle_reaches_position_and_heading_from_every_side() {
        let r = unicycle();
        let target = Config::new(Vector3::new(0.0, 0.0, 0.0), vec![0.3]);
        let mut u = [0.0; 2];
        for k in 0..16 {
            let a = k as f64 * std::f64::consts::TAU / 16.0;
            for yaw in [-2.5, 0.0, 1.0, 3.0] {
                let mut q = Config::new(Vector3::new(1.5 * a.cos(), 1.5 * a.sin(), 0.0), vec![yaw]);
                for _ in 0..4000 {
                    proportional(&r, &q, &target, 1.0, &mut u);
                    r.integrate(&mut q, &u, 0.01);
                }
                let (d, h) = (q.base.norm(), wrap_angle(q.joints[0] - 0.3).abs());
                assert!(
                    d < 1e-3 && h < 1e-3,
                    "from {a} yaw {yaw}: {d} m, {h} rad off"
                );
            }
        }
    }
}
