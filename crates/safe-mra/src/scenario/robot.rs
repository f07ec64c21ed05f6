//! The `robot` table of scenario files and of `safe-mra filter` input.

use crate::error::{Error, Result, check_finite};
use crate::kinematics::{Chain, Joint, Mra, Robot, Rod};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// A robot as written in a scenario file.
///
/// ```toml
/// [robot]
/// model = "mra"                  # "rod" | "mra" | "chain"
/// links = [1.0, 0.6, 0.6, 0.6]   # l_1 .. l_{N_ep-1} (rod, mra)
/// radius = 0.0                   # link radius (capsules); 0 = segments as in the paper
/// ```
///
/// A `chain` lists `base_axes` (default `[0, 1]`) and `[[robot.joints]]` with `axis` and `link`
/// 3-vectors instead of `links`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// `rod`, `mra` or `chain`.
    pub model: String,
    /// Link lengths (rod: exactly one; mra: one or more). Not used by `chain`.
    #[serde(default)]
    pub links: Vec<f64>,
    /// Link radius in metres (default 0).
    #[serde(default)]
    pub radius: f64,
    /// Chain only: workspace axes the base translates along (default `[0, 1]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base_axes: Option<Vec<usize>>,
    /// Chain only: the joints.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub joints: Vec<JointSpec>,
}

/// One joint of a `chain`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointSpec {
    /// Rotation axis (3-vector) in the previous link's frame.
    pub axis: [f64; 3],
    /// Link vector (3-vector) at zero angle.
    pub link: [f64; 3],
}

impl RobotSpec {
    /// The workspace dimension this robot implies, if the model fixes one (rod: 2, mra: 3).
    pub fn natural_dimension(&self) -> Option<usize> {
        match self.model.as_str() {
            "rod" => Some(2),
            "mra" => Some(3),
            _ => None,
        }
    }

    /// Builds and validates the kinematic model for a `dim`-dimensional workspace.
    pub fn build(&self, dim: usize) -> Result<Robot> {
        if !self.radius.is_finite() || self.radius < 0.0 {
            return Err(Error::invalid(
                "robot.radius",
                "must be a finite number >= 0",
            ));
        }
        check_finite("robot.links", &self.links)?;
        let robot = match self.model.as_str() {
            "rod" => {
                if self.links.len() != 1 {
                    return Err(Error::invalid(
                        "robot.links",
                        format!("the rod has exactly one link, got {}", self.links.len()),
                    ));
                }
                self.no_chain_keys()?;
                Robot::Rod(Rod::new(self.links[0])?)
            }
            "mra" => {
                self.no_chain_keys()?;
                Robot::Mra(Mra::new(self.links.clone())?)
            }
            "chain" => {
                if !self.links.is_empty() {
                    return Err(Error::invalid(
                        "robot.links",
                        "a chain takes its links from [[robot.joints]]; remove `links`",
                    ));
                }
                let joints = self
                    .joints
                    .iter()
                    .enumerate()
                    .map(|(j, js)| {
                        check_finite(&format!("robot.joints[{j}].axis"), &js.axis)?;
                        check_finite(&format!("robot.joints[{j}].link"), &js.link)?;
                        Ok(Joint {
                            axis: Vector3::from(js.axis),
                            link: Vector3::from(js.link),
                        })
                    })
                    .collect::<Result<Vec<_>>>()?;
                let axes = self.base_axes.clone().unwrap_or_else(|| vec![0, 1]);
                if let Some(bad) = axes.iter().position(|&a| a >= dim) {
                    return Err(Error::invalid(
                        format!("robot.base_axes[{bad}]"),
                        format!("axis {} does not exist in a {dim}D workspace", axes[bad]),
                    ));
                }
                Robot::Chain(Chain::new(axes, joints)?)
            }
            other => {
                return Err(Error::invalid(
                    "robot.model",
                    format!("unknown model \"{other}\" (expected \"rod\", \"mra\" or \"chain\")"),
                ));
            }
        };
        robot.check_dimension(dim)?;
        Ok(robot)
    }

    fn no_chain_keys(&self) -> Result<()> {
        if self.base_axes.is_some() {
            return Err(Error::invalid(
                "robot.base_axes",
                "only a chain has base_axes",
            ));
        }
        if !self.joints.is_empty() {
            return Err(Error::invalid("robot.joints", "only a chain has joints"));
        }
        Ok(())
    }
}
