//! The `robot` table of scenario files and of `safe-mra filter` input.

use crate::error::{Error, Result, check_finite};
use crate::import::{CollisionBody, UrdfOptions, urdf};
use crate::kinematics::{BaseModel, Joint, Kinematics, Model, Mra, Robot, Rod, Serial};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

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
    /// A URDF robot's chain from `base_link` to `tip_link`.
    Urdf,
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
    /// Link radius in metres (default 0; for `urdf` it replaces the collision bodies fitted
    /// to the file's geometry).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Chain only: workspace axes the base translates along (default `[0, 1]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base_axes: Option<Vec<usize>>,
    /// Chain only: the joints.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub joints: Vec<JointSpec>,
    /// Urdf only: the URDF file, relative to the scenario file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// Urdf only: the link the mobile base moves.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base_link: Option<String>,
    /// Urdf only: the end of the actuated chain.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip_link: Option<String>,
    /// Urdf only: `fixed`, `holonomic` (x, y) or `holonomic_yaw` (x, y, yaw; default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<BaseModel>,
    /// Urdf only: folders holding package folders for `package://` mesh paths, relative to the
    /// scenario file.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub package_dirs: Vec<String>,
    /// Urdf only: the farthest (m) a fitted collision body may reach beyond its collision
    /// geometry's convex hull; a link is cut into more pieces until each is within it (at
    /// most [`crate::import::bounded_fit::MAX_BOUNDED_PIECES`] per collision element). Without
    /// it, each element gets the fit of the smallest volume in one to four pieces.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_excess: Option<f64>,
    /// Urdf only: an SRDF whose `<disable_collisions>` pairs are exempt from the
    /// self-collision check (relative to the scenario file). Without one, links joined by a
    /// joint and pairs in contact at the start are exempt.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub srdf: Option<String>,
    /// Urdf only: the file's text when it is embedded in the program (built-in scenarios);
    /// `file` then only names it.
    #[serde(skip)]
    pub embedded: Option<&'static str>,
}

/// A robot built from its spec, with what the rest of the scenario needs to know about it.
#[derive(Clone, Debug)]
pub struct BuiltRobot<const D: usize> {
    /// The kinematic model.
    pub robot: Robot<D>,
    /// The name of each joint coordinate (`theta_1 ..`, or `q_<URDF name>`), for
    /// `trajectory.csv`.
    pub joint_names: Vec<String>,
    /// URDF joint names as the file spells them (empty for the other models).
    pub urdf_names: Vec<String>,
    /// The collision bodies.
    pub bodies: Vec<CollisionBody>,
    /// The smallest body radius: every region keeps this far from obstacles (each edge point
    /// keeps its own body's excess over it: [`point_radii`](super::point_radii)).
    pub radius: f64,
    /// The URDF base model, if any.
    pub base: Option<BaseModel>,
    /// For a URDF robot: its true collision geometry, for the independent verifier.
    pub geometry: Option<crate::verify::geometry::TrueGeometry>,
    /// What the robot file says that a user should know ([`crate::import::UrdfRobot::warnings`]).
    pub warnings: Vec<String>,
    /// For a URDF robot: each body's chain frame and covered links
    /// ([`crate::import::UrdfRobot::body_links`]); empty for the paper's models, which have no
    /// self-collision model.
    pub body_links: Vec<(usize, Vec<String>)>,
    /// The SRDF's disabled self-collision pairs, if `[robot] srdf` names one.
    pub disabled_pairs: Option<Vec<(String, String)>>,
    /// For a URDF robot: the link pairs joined by a joint (exempt from self-collision without
    /// an SRDF).
    pub joined_links: Vec<(String, String)>,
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
            ModelKind::Mra | ModelKind::Urdf => Some(3),
            ModelKind::Chain => None,
        }
    }

    /// Builds and validates the robot for a `D`-dimensional workspace, with the bodies and
    /// names; a URDF file is read relative to `dir` (none: the current folder).
    pub fn build_robot<const D: usize>(&self, dir: Option<&Path>) -> Result<BuiltRobot<D>> {
        if self.model != ModelKind::Urdf {
            for (set, key) in [
                (self.file.is_some(), "file"),
                (self.base_link.is_some(), "base_link"),
                (self.tip_link.is_some(), "tip_link"),
                (self.base.is_some(), "base"),
                (!self.package_dirs.is_empty(), "package_dirs"),
                (self.srdf.is_some(), "srdf"),
            ] {
                if set {
                    return Err(Error::invalid(
                        format!("robot.{key}"),
                        "only a urdf robot has this key",
                    ));
                }
            }
            let robot = self.build::<D>()?;
            let r = self.radius.unwrap_or(0.0);
            let n = robot.edge_points();
            let joint_names = (1..=robot.joint_count())
                .map(|j| format!("theta_{j}"))
                .collect();
            return Ok(BuiltRobot {
                bodies: (0..n - 1)
                    .map(|i| CollisionBody {
                        a: i,
                        b: i + 1,
                        radius: r,
                    })
                    .collect(),
                robot,
                joint_names,
                urdf_names: vec![],
                geometry: None,
                warnings: vec![],
                radius: r,
                base: None,
                body_links: vec![],
                disabled_pairs: None,
                joined_links: vec![],
            });
        }
        if D != 3 {
            return Err(Error::invalid(
                "robot.model",
                "a urdf robot needs a 3D workspace",
            ));
        }
        if !self.links.is_empty() || !self.joints.is_empty() || self.base_axes.is_some() {
            return Err(Error::invalid(
                "robot",
                "a urdf robot takes its links and joints from the file: remove links, joints and base_axes",
            ));
        }
        let need = |v: &Option<String>, key: &str| {
            v.clone().ok_or_else(|| {
                Error::invalid(format!("robot.{key}"), "a urdf robot needs this key")
            })
        };
        let at = |p: &str| match dir {
            Some(d) => d.join(p),
            None => PathBuf::from(p),
        };
        let opt = UrdfOptions {
            file: at(&need(&self.file, "file")?),
            base_link: need(&self.base_link, "base_link")?,
            tip_link: need(&self.tip_link, "tip_link")?,
            base: self.base.unwrap_or(BaseModel::HolonomicYaw),
            package_dirs: self.package_dirs.iter().map(|d| at(d)).collect(),
            radius: self.radius,
            max_excess: self.max_excess,
        };
        let text = match self.embedded {
            Some(text) => text.to_string(),
            None => crate::input::read_text(&opt.file, crate::input::Kind::Robot)
                .map_err(|e| Error::invalid(opt.file.display().to_string(), e))?,
        };
        let u = urdf::load_text(&text, &opt)?;
        // the verifier's own model of the same file: its FK and the true geometry
        let disabled =
            match &self.srdf {
                Some(f) => {
                    let path = at(f);
                    Some(crate::import::srdf::disabled_pairs(&path).map_err(|e| {
                        Error::invalid(format!("robot.srdf ({})", path.display()), e)
                    })?)
                }
                None => None,
            };
        let geometry = crate::verify::geometry::TrueGeometry::from_urdf(
            &text,
            &opt.file,
            &opt.base_link,
            &opt.package_dirs,
            &u.joint_names,
            disabled.as_deref(),
        )
        .map_err(|e| Error::invalid(opt.file.display().to_string(), e))?;
        let geometry = if opt.base == BaseModel::DiffDrive {
            geometry.with_unicycle()
        } else {
            geometry
        };
        let joined_links = geometry.joined_links();
        let radius = u
            .bodies
            .iter()
            .map(|b| b.radius)
            .fold(f64::INFINITY, f64::min);
        let radius = if radius.is_finite() { radius } else { 0.0 };
        let robot = Robot::new(Model::Serial(u.serial))?;
        Ok(BuiltRobot {
            robot,
            joint_names: u
                .joint_names
                .iter()
                .map(|n| {
                    if n == "base_yaw" {
                        n.clone()
                    } else {
                        format!("q_{n}")
                    }
                })
                .collect(),
            urdf_names: u.joint_names.clone(),
            bodies: u.bodies,
            radius,
            base: Some(u.base),
            geometry: Some(geometry),
            warnings: u.warnings,
            body_links: u.body_links,
            joined_links,
            disabled_pairs: disabled,
        })
    }

    /// Builds and validates the kinematic model of a `rod`, `mra` or `chain` for a
    /// `D`-dimensional workspace (a `urdf` needs [`build_robot`](Self::build_robot)).
    pub fn build<const D: usize>(&self) -> Result<Robot<D>> {
        let radius = self.radius.unwrap_or(0.0);
        if !radius.is_finite() || radius < 0.0 {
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
            ModelKind::Urdf => {
                return Err(Error::invalid(
                    "robot.model",
                    "a urdf robot is loaded from its file (with the scenario's folder)",
                ));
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
