//! The `robot` table of scenario files and of `safe-mra filter` input.

use crate::error::{Error, Result, check_finite};
use crate::kinematics::{Joint, Model, Mra, Robot, Rod, Serial};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The most edge points (and joints) a robot may have: the dense reference path and the
/// planner's per-link work grow with the square of it, and a 256-point arm already plans in
/// seconds. Larger inputs are rejected up front instead of exhausting memory.
pub const MAX_EDGE_POINTS: usize = 256;

/// The kinematic models a scenario can name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    /// The 2D rod of Sec. IV-A.
    Rod,
    /// The paper's 3D MRA of Sec. IV-B.
    Mra,
    /// A serial chain of revolute joints given by axes and links.
    Chain,
}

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
    pub model: ModelKind,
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
        match self.model {
            ModelKind::Rod => Some(2),
            ModelKind::Mra => Some(3),
            ModelKind::Chain => None,
        }
    }

    /// Builds and validates the kinematic model for a `D`-dimensional workspace.
    pub fn build<const D: usize>(&self) -> Result<Robot<D>> {
        if !self.radius.is_finite() || self.radius < 0.0 {
            return Err(Error::invalid(
                "robot.radius",
                "must be a finite number >= 0",
            ));
        }
        let count = self.links.len().max(self.joints.len());
        if count + 1 > MAX_EDGE_POINTS {
            return Err(Error::invalid(
                "robot",
                format!(
                    "{} edge points; at most {MAX_EDGE_POINTS} are supported",
                    count + 1
                ),
            ));
        }
        check_finite("robot.links", &self.links)?;
        let model = match self.model {
            ModelKind::Rod => {
                if self.links.len() != 1 {
                    return Err(Error::invalid(
                        "robot.links",
                        format!("the rod has exactly one link, got {}", self.links.len()),
                    ));
                }
                self.no_chain_keys()?;
                Model::Rod(Rod::new(self.links[0])?)
            }
            ModelKind::Mra => {
                self.no_chain_keys()?;
                Model::Mra(Mra::new(self.links.clone())?)
            }
            ModelKind::Chain => {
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
                if let Some(bad) = axes.iter().position(|&a| a >= D) {
                    return Err(Error::invalid(
                        format!("robot.base_axes[{bad}]"),
                        format!("axis {} does not exist in a {D}D workspace", axes[bad]),
                    ));
                }
                Model::Serial(Serial::chain(axes, joints)?)
            }
        };
        Robot::new(model)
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
