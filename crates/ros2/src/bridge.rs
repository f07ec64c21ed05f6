//! Between ROS messages and the filter's configurations and inputs (no I/O).
//!
//! - The configuration: the base's position from `/odom` along the axes the base drives (the
//!   others, such as a URDF base's height, stay the scenario's start), the heading joint
//!   `base_yaw` from the odometry's orientation, every other joint from `/joint_states` by
//!   name (the scenario's names: a URDF robot's joint names, `theta_1 ..` for the paper's
//!   models).
//! - The inputs `u = (base inputs, joint rates)`: `cmd_vel` is in the base's own frame, as
//!   ROS bases take it. A unicycle's `(v, omega)` are `linear.x` and `angular.z`; an
//!   omnidirectional base's world velocity is `cmd_vel`'s linear part turned by the measured
//!   heading, its heading rate `angular.z`. Joint rates are in the scenario's joint order,
//!   `base_yaw` excluded (its rate is `angular.z`).

use crate::msg::{Float64MultiArray, JointState, Odometry, Twist, Vector3};
use safe_mra::kinematics::{BaseDrive, Config, Kinematics};
use std::fmt;

/// The joint name whose value is the base's heading (odometry's yaw), not a joint state.
pub const HEADING_JOINT: &str = "base_yaw";

/// What an incoming message lacked.
#[derive(Clone, Debug, PartialEq)]
pub enum BridgeError {
    /// `/joint_states` has no position for this joint.
    MissingJoint(String),
    /// A value is not finite.
    NotFinite(&'static str),
    /// The nominal joint velocities have the wrong length.
    NominalLength {
        /// Values received.
        got: usize,
        /// Joints of the scenario (its order, `base_yaw` excluded).
        expected: usize,
    },
}

impl fmt::Display for BridgeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BridgeError::MissingJoint(j) => write!(f, "joint_states has no position for {j}"),
            BridgeError::NotFinite(what) => write!(f, "{what} is not finite"),
            BridgeError::NominalLength { got, expected } => write!(
                f,
                "nominal joint velocities: {got} values, the scenario has {expected} joints"
            ),
        }
    }
}

/// How the scenario's robot maps onto the messages.
#[derive(Clone, Debug)]
pub struct Layout<const D: usize> {
    unicycle: bool,
    base_axes: Vec<usize>,
    base_inputs: usize,
    inputs: usize,
    heading: Option<usize>,
    /// `(joint index, name)` of every joint read from `/joint_states`.
    arm: Vec<(usize, String)>,
    template: Config<D>,
}

impl<const D: usize> Layout<D> {
    /// The layout of `robot`, whose joints the scenario names `joint_names` (its
    /// `trajectory.csv` columns: `q_<joint>` for a URDF robot's), started at `start`.
    pub fn new(robot: &impl Kinematics<D>, joint_names: &[String], start: &Config<D>) -> Self {
        let heading = joint_names.iter().position(|n| n == HEADING_JOINT);
        let arm = joint_names
            .iter()
            .enumerate()
            .filter(|(j, _)| Some(*j) != heading)
            .map(|(j, n)| (j, n.strip_prefix("q_").unwrap_or(n).to_string()))
            .collect();
        Layout {
            unicycle: robot.base_drive() == BaseDrive::Unicycle,
            base_axes: robot.base_axes().to_vec(),
            base_inputs: robot.base_inputs(),
            inputs: robot.inputs(),
            heading,
            arm,
            template: start.clone(),
        }
    }

    /// Whether the base moves (then `/odom` is needed and `cmd_vel` is published).
    pub fn has_base(&self) -> bool {
        self.base_inputs > 0 || self.heading.is_some()
    }

    /// The joints read from `/joint_states` and commanded on the joint topic, in order.
    pub fn arm_names(&self) -> impl Iterator<Item = &str> {
        self.arm.iter().map(|(_, n)| n.as_str())
    }

    /// The number of inputs `u`.
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// The configuration from a joint state and, for a moving base, the odometry.
    pub fn config(
        &self,
        js: &JointState,
        odom: Option<&Odometry>,
        out: &mut Config<D>,
    ) -> Result<(), BridgeError> {
        out.copy_from(&self.template);
        for (j, name) in &self.arm {
            let k = js
                .name
                .iter()
                .position(|n| n == name)
                .filter(|&k| k < js.position.len())
                .ok_or_else(|| BridgeError::MissingJoint(name.clone()))?;
            out.joints[*j] = js.position[k];
        }
        if let Some(o) = odom {
            let p = &o.pose.pose.position;
            let xyz = [p.x, p.y, p.z];
            for &ax in &self.base_axes {
                if ax < D {
                    out.base[ax] = xyz[ax.min(2)];
                }
            }
            if let Some(h) = self.heading {
                out.joints[h] = o.pose.pose.orientation.yaw();
            }
        }
        if !out.is_finite() {
            return Err(BridgeError::NotFinite("the measured configuration"));
        }
        Ok(())
    }

    /// The nominal input from `cmd_vel` and the joint velocities (each `None`: zero), the base
    /// at heading `yaw`.
    pub fn nominal(
        &self,
        twist: Option<&Twist>,
        joints: Option<&Float64MultiArray>,
        yaw: f64,
        u: &mut [f64],
    ) -> Result<(), BridgeError> {
        u.iter_mut().for_each(|v| *v = 0.0);
        if let Some(t) = twist {
            if self.unicycle {
                u[0] = t.linear.x;
            } else {
                let (s, c) = yaw.sin_cos();
                let world = [
                    c * t.linear.x - s * t.linear.y,
                    s * t.linear.x + c * t.linear.y,
                    t.linear.z,
                ];
                for (k, &ax) in self.base_axes.iter().enumerate() {
                    u[k] = world[ax.min(2)];
                }
            }
            if let Some(h) = self.heading {
                u[self.base_inputs + h] = t.angular.z;
            }
        }
        if let Some(q) = joints {
            if q.data.len() != self.arm.len() {
                return Err(BridgeError::NominalLength {
                    got: q.data.len(),
                    expected: self.arm.len(),
                });
            }
            for ((j, _), v) in self.arm.iter().zip(&q.data) {
                u[self.base_inputs + j] = *v;
            }
        }
        if u.iter().any(|v| !v.is_finite()) {
            return Err(BridgeError::NotFinite("the nominal"));
        }
        Ok(())
    }

    /// The commands for input `u` at heading `yaw`: `cmd_vel` and the joint velocities.
    pub fn commands(&self, u: &[f64], yaw: f64, joints: &mut Vec<f64>) -> Twist {
        let mut t = Twist::default();
        if self.unicycle {
            t.linear.x = u[0];
        } else {
            let mut world = [0.0; 3];
            for (k, &ax) in self.base_axes.iter().enumerate() {
                world[ax.min(2)] = u[k];
            }
            let (s, c) = yaw.sin_cos();
            t.linear = Vector3 {
                x: c * world[0] + s * world[1],
                y: -s * world[0] + c * world[1],
                z: world[2],
            };
        }
        if let Some(h) = self.heading {
            t.angular.z = u[self.base_inputs + h];
        }
        joints.clear();
        joints.extend(self.arm.iter().map(|(j, _)| u[self.base_inputs + j]));
        t
    }

    /// The heading of configuration `q` (0 without a heading joint).
    pub fn yaw(&self, q: &Config<D>) -> f64 {
        self.heading.map_or(0.0, |h| q.joints[h])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msg::{Header, Quaternion};
    use safe_mra::scenario::{Scenario, builtin};

    fn mobile_arm() -> Box<safe_mra::scenario::Problem<3>> {
        let Some(Ok(Scenario::D3(p))) = builtin("mobile_arm") else {
            panic!("mobile_arm is a 3D built-in")
        };
        p
    }

    fn odom(x: f64, y: f64, yaw: f64) -> Odometry {
        let mut o = Odometry::default();
        o.pose.pose.position.x = x;
        o.pose.pose.position.y = y;
        o.pose.pose.orientation = Quaternion {
            x: 0.0,
            y: 0.0,
            z: (yaw / 2.0).sin(),
            w: (yaw / 2.0).cos(),
        };
        o
    }

    #[test]
    fn a_joint_state_and_odometry_give_the_configuration() {
        let p = mobile_arm();
        let layout = Layout::new(&p.robot, &p.joint_names, &p.start);
        let names: Vec<String> = layout.arm_names().map(str::to_string).collect();
        assert_eq!(names[0], "shoulder_pan_joint");
        assert!(!names.iter().any(|n| n == HEADING_JOINT));
        // the joints in another order than the scenario's
        let js = JointState {
            header: Header::default(),
            name: names.iter().rev().cloned().collect(),
            position: (0..names.len()).rev().map(|k| 0.1 * k as f64).collect(),
            ..Default::default()
        };
        let mut q = p.start.clone();
        layout
            .config(&js, Some(&odom(2.0, 3.5, 0.7)), &mut q)
            .unwrap();
        assert_eq!((q.base[0], q.base[1]), (2.0, 3.5));
        assert_eq!(
            q.base[2], p.start.base[2],
            "the height stays the scenario's"
        );
        assert!(
            (q.joints[0] - 0.7).abs() < 1e-12,
            "base_yaw from the odometry"
        );
        for (k, (j, _)) in layout.arm.iter().enumerate() {
            assert!((q.joints[*j] - 0.1 * k as f64).abs() < 1e-12);
        }
        let mut short = js.clone();
        short.name.pop();
        assert!(matches!(
            layout.config(&short, None, &mut q),
            Err(BridgeError::MissingJoint(_))
        ));
    }

    #[test]
    fn commands_and_nominals_are_each_others_inverse_in_the_base_frame() {
        let p = mobile_arm();
        let layout = Layout::new(&p.robot, &p.joint_names, &p.start);
        let m = layout.inputs();
        let u: Vec<f64> = (0..m).map(|k| 0.3 - 0.17 * k as f64).collect();
        let mut joints = Vec::new();
        for yaw in [0.0, 0.4, -2.9] {
            let twist = layout.commands(&u, yaw, &mut joints);
            let world = nalgebra::Vector2::new(u[0], u[1]);
            let body = nalgebra::Rotation2::new(-yaw) * world;
            assert!((twist.linear.x - body.x).abs() < 1e-12);
            assert!((twist.linear.y - body.y).abs() < 1e-12);
            let cmd = Float64MultiArray {
                data: joints.clone(),
                ..Default::default()
            };
            let mut back = vec![0.0; m];
            layout
                .nominal(Some(&twist), Some(&cmd), yaw, &mut back)
                .unwrap();
            for (a, b) in u.iter().zip(&back) {
                assert!((a - b).abs() < 1e-12, "{u:?} != {back:?}");
            }
        }
        let bad = Float64MultiArray {
            data: vec![0.0; 2],
            ..Default::default()
        };
        let mut back = vec![0.0; m];
        assert!(layout.nominal(None, Some(&bad), 0.0, &mut back).is_err());
    }
}
