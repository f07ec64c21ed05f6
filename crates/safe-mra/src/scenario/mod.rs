//! Scenario files (TOML): what the user describes — workspace, obstacles, robot, start, goal,
//! controller and region options. [`parse`] turns text into a validated [`Scenario`]; reading
//! files is the caller's business. Unknown keys are errors; every optional key has a default.
//!
//! ```toml
//! name = "maze2d"
//! [workspace]                 # its dimension (2 or 3) is the scene's dimension
//! min = [0.0, 0.0]
//! max = [10.0, 10.0]
//! [[obstacles]]               # an axis-aligned box ...
//! min = [2.0, 0.0]
//! max = [2.5, 6.0]
//! [[obstacles]]               # ... or a convex polytope by its vertices
//! vertices = [[6.0, 6.0], [7.0, 6.0], [6.5, 7.0]]
//! [robot]
//! model = "rod"               # "rod" | "mra" | "chain"
//! links = [1.0]
//! [start]
//! base = [1.0, 1.0]
//! angles = [1.5708]
//! [goal]
//! base = [9.0, 9.0]
//! angles = [1.5708]
//! ```

mod builtin;
pub mod moveit;
pub mod moving;
mod robot;
mod sensors;
pub use sensors::live_cloud_boxes;

pub use builtin::{BUILTINS, builtin, mra3d_with};
pub use robot::{JointSpec, MAX_EDGE_POINTS, ModelKind, RobotSpec};

use crate::error::{Error, Result, check_finite};
use crate::geometry::Vector;
use crate::import::CollisionBody;
use crate::kinematics::{Config, Kinematics, Robot};
use crate::regions::IrisSettings;
use crate::route::RouteSettings;
use crate::scene::Scene;
use crate::sim::SimSettings;
use crate::verify::{VerifyObstacle, segment_clearance};
use serde::{Deserialize, Serialize};

/// The file as written.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Name (used for the output directory).
    #[serde(default = "default_name")]
    pub name: String,
    /// The workspace box.
    pub workspace: WorkspaceSpec,
    /// Obstacles (default none).
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
    /// The robot.
    pub robot: RobotSpec,
    /// Start configuration.
    pub start: ConfigSpec,
    /// Goal configuration.
    pub goal: ConfigSpec,
    /// Controller options (`[controller]`, every key optional; see [`SimSettings`]).
    #[serde(default)]
    pub controller: SimSettings,
    /// Region options.
    #[serde(default)]
    pub regions: RegionsSpec,
}

/// A scene on its own (`safe-mra regions --seeds`): the scenario format in which the robot,
/// start and goal are optional (and only the robot's `radius` is read).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// Name.
    #[serde(default = "default_name")]
    pub name: String,
    /// The workspace box.
    pub workspace: WorkspaceSpec,
    /// Obstacles (default none).
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
    /// The robot, if any (its `radius` is the regions' margin).
    #[serde(default)]
    pub robot: Option<toml::Table>,
    /// Ignored here.
    #[serde(default)]
    pub start: Option<toml::Table>,
    /// Ignored here.
    #[serde(default)]
    pub goal: Option<toml::Table>,
    /// Ignored here.
    #[serde(default)]
    pub controller: Option<toml::Table>,
    /// Ignored here.
    #[serde(default)]
    pub regions: Option<toml::Table>,
}

/// A scene of either dimension.
#[derive(Clone, Debug)]
pub enum AnyScene {
    /// 2D.
    D2(Scene<2>),
    /// 3D.
    D3(Scene<3>),
}

/// Reads a scene file (a scenario whose robot, start and goal may be missing): its name, the
/// scene, and the robot's `radius` if it gives one.
pub fn parse_scene_file(path: &std::path::Path) -> Result<(String, AnyScene, Option<f64>)> {
    let text = crate::input::read_text(path, crate::input::Kind::Scenario)
        .map_err(|e| Error::invalid(path.display().to_string(), e))?;
    let file: SceneFile = toml::from_str(&text).map_err(|e| {
        Error::invalid(
            path.display().to_string(),
            format!("malformed scene: {}", e.message()),
        )
    })?;
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let radius = file
        .robot
        .as_ref()
        .and_then(|r| r.get("radius"))
        .and_then(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)));
    let scene = match file.workspace.min.len() {
        2 => AnyScene::D2(scene_of::<2>(&file.workspace, &file.obstacles, Some(dir))?.0),
        3 => AnyScene::D3(scene_of::<3>(&file.workspace, &file.obstacles, Some(dir))?.0),
        d => {
            return Err(Error::invalid(
                "workspace.min",
                format!("has {d} entries; 2 or 3 are supported"),
            ));
        }
    };
    Ok((file.name, scene, radius))
}

fn default_name() -> String {
    "scenario".into()
}

/// `[workspace]`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorkspaceSpec {
    /// Lower corner.
    pub min: Vec<f64>,
    /// Upper corner.
    pub max: Vec<f64>,
    /// Whether the lower face of a 3D workspace is a floor the base stands on (default true):
    /// the bodies the base carries rigidly may reach below it (wheels, a base plate), every
    /// other body keeps its radius above it ([`crate::control::Floor`]). `false` for a robot
    /// with no floor (a drone arm): the lower face is a bound like the others.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub floor: Option<bool>,
}

/// One `[[obstacles]]` entry: a box (`min`, `max`), a convex polytope (`vertices`), a point
/// cloud (`cloud`, `voxel`, `transform`) or an occupancy map (`map`, `height`).
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    /// Box lower corner.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Vec<f64>>,
    /// Box upper corner.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Vec<f64>>,
    /// Polytope vertices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<Vec<Vec<f64>>>,
    /// A point cloud file (PLY, PCD, .xyz/.csv), relative to the scenario file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cloud: Option<String>,
    /// Cloud only: each point is an occupied cube of this side (m), centred on it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub voxel: Option<f64>,
    /// Cloud only: the sensor's pose (the cloud's frame in the workspace).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transform: Option<TransformSpec>,
    /// A ROS map_server map (its YAML), relative to the scenario file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map: Option<String>,
    /// Map in a 3D scene only: occupied cells become walls from the workspace's floor up to
    /// this z (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// A MoveIt planning scene (YAML, relative to the scenario file; 3D only): its collision
    /// objects' boxes, cylinders and spheres as obstacles ([`moveit::read_scene`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moveit: Option<String>,
    /// A sphere (a moving obstacle when it has `motion`; [`moving`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sphere: Option<moving::SphereSpec>,
    /// A capsule (a person, an arm; [`moving`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub capsule: Option<moving::CapsuleSpec>,
    /// How a `sphere` or `capsule` moves.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motion: Option<moving::MotionSpec>,
}

/// A rigid transform: `translation`, then roll-pitch-yaw (`R = Rz(yaw) Ry(pitch) Rx(roll)`,
/// as in URDF).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TransformSpec {
    /// Translation (m).
    pub translation: [f64; 3],
    /// Roll, pitch, yaw (rad).
    pub rpy: [f64; 3],
}

/// `[start]` / `[goal]`.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConfigSpec {
    /// Edge point 1 (the base); for `mra` its z stays fixed. A `urdf` robot gives x, y, z of
    /// `base_link`, and its yaw unless `base = "holonomic"` or `"fixed"` (with `moveit`, the
    /// default is the origin).
    #[serde(default)]
    pub base: Vec<f64>,
    /// `theta_1 .. theta_{N_ep-1}` in radians (`rod`, `mra`, `chain`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub angles: Vec<f64>,
    /// A `urdf` robot's joints by URDF name (the others start at 0, clamped into their limits).
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub joints: std::collections::BTreeMap<String, f64>,
    /// A MoveIt motion-plan request (YAML, relative to the scenario file; `urdf` robots): in
    /// `[start]` its start joint state, in `[goal]` its goal joint constraints over the start
    /// state. Joints on the chain only; values within [`moveit::LIMIT_SLACK`] outside a limit
    /// are clamped. `joints` given beside it override it; `base` defaults to the origin.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moveit: Option<String>,
}

/// `[regions]`; every key optional.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RegionsSpec {
    /// Explicit seed points (default: automatic seeding along a grid path).
    pub seeds: Option<Vec<Vec<f64>>>,
    /// Barrier margin of transition states (default 0.02).
    pub margin: Option<f64>,
    /// Regions at most with automatic seeding (default 120).
    pub max_regions: Option<usize>,
    /// Distance between automatic seeds (m; default half the arm's length).
    pub seed_spacing: Option<f64>,
    /// Safe sets of the CBF: `"auto"` (default: the paper's ellipsoids, and the regions'
    /// polytopes if no route exists with ellipsoids), `"ellipsoid"` or `"polytope"`.
    pub safe_set: Option<crate::route::SafeSetKind>,
    /// Cells of the seed-path grid along the longest driven axis (default: automatic, 120 for
    /// a planar base, refined while no path exists).
    pub grid_cells: Option<usize>,
    /// Whose safe sets: `"whole"` (default: the paper's, the whole robot in one convex set at a
    /// time), `"per_body"` (each link's bodies in a set of their own along a
    /// configuration-space path; for reaching into shelves) or `"auto"` (`whole`, and
    /// `per_body` where no whole-robot route exists).
    pub safe_sets: Option<crate::route::SetScope>,
    /// Seed of the configuration-space planner (per-body sets; runs are reproducible).
    pub path_seed: Option<u64>,
}

/// The largest `[regions] max_regions`: region inflation and the graph's pairwise edge tests
/// grow with it (quadratically for the edges).
pub const MAX_REGIONS: usize = 5000;

/// A validated scenario in `D` dimensions.
#[derive(Clone, Debug)]
pub struct Problem<const D: usize> {
    /// Name.
    pub name: String,
    /// The scene.
    pub scene: Scene<D>,
    /// Obstacles as the independent verifier sees them.
    pub verify_obstacles: Vec<VerifyObstacle<D>>,
    /// The robot.
    pub robot: Robot<D>,
    /// The regions' margin from obstacles: the smallest body radius (each edge point keeps its
    /// own body's excess over it, [`Kinematics::point_radius`]).
    pub radius: f64,
    /// Start configuration.
    pub start: Config<D>,
    /// Goal configuration.
    pub goal: Config<D>,
    /// Explicit seeds, if any.
    pub seeds: Option<Vec<Vec<Vector<D>>>>,
    /// Saved regions to plan through instead of seeding (`safe-mra run --regions`; checked
    /// against the scene by [`crate::regions::saved::read_regions`]), if any.
    pub regions: Option<Vec<crate::regions::Region<D>>>,
    /// Column name of each joint coordinate in `trajectory.csv` (`theta_1 ..` for the rod, mra
    /// and chain; `base_yaw`, `q_<joint>` for a urdf robot).
    pub joint_names: Vec<String>,
    /// Column name of each base coordinate in `trajectory.csv` (`base_0 ..`; `base_x`,
    /// `base_y`, `base_z` for a urdf robot, whose `base_z` is base_link's fixed height).
    pub base_names: Vec<String>,
    /// The collision bodies the verifier checks (capsules between edge points, spheres).
    pub bodies: Vec<crate::verify::Body>,
    /// For a URDF robot in 3D: its true collision geometry and the obstacles as the geometry
    /// check sees them (the verifier's own FK; [`crate::verify::geometry`]).
    pub geometry: Option<(
        crate::verify::geometry::TrueGeometry,
        Vec<crate::verify::geometry::GeometryObstacle>,
    )>,
    /// Warnings about the input that do not stop the run (a URDF link without collision
    /// geometry, a joint held outside its limits); `summary.json` lists them.
    pub warnings: Vec<String>,
    /// Self-collision rows of the controller (URDF robots; `None` for the paper's models):
    /// the body pairs [`self_pairs`] keeps.
    pub self_collision: Option<crate::control::SelfCollision<D>>,
    /// Per body of `bodies`: its chain frame and the links it covers (URDF robots; empty for
    /// the paper's models).
    pub body_links: Vec<(usize, Vec<String>)>,
    /// The floor the base stands on, when a body it carries reaches below the workspace's
    /// lower face ([`floor_of`]): rows for every other point, and the regions grown down to
    /// hold the carried bodies. `None`: the lower face bounds every body, as before.
    pub floor: Option<crate::control::Floor<D>>,
    /// Obstacles that move (spheres and capsules, [`moving`]): kept away by the controller's
    /// time-varying rows and checked by the verifier at every step's time.
    pub moving: Vec<crate::control::MovingObstacle<D>>,
    /// Route settings.
    pub route: RouteSettings,
    /// Simulation settings.
    pub sim: SimSettings,
    /// The file as parsed (for reports).
    pub file: ScenarioFile,
}

/// A validated scenario of either dimension.
#[derive(Clone, Debug)]
pub enum Scenario {
    /// 2D.
    D2(Box<Problem<2>>),
    /// 3D.
    D3(Box<Problem<3>>),
}

impl Scenario {
    /// Its name.
    pub fn name(&self) -> &str {
        match self {
            Scenario::D2(p) => &p.name,
            Scenario::D3(p) => &p.name,
        }
    }
}

/// Reads, parses and validates a scenario file; files it names (a URDF) are relative to its
/// folder. Errors name the key (TOML errors also the line).
pub fn parse_file(path: &std::path::Path) -> Result<Scenario> {
    let text = crate::input::read_text(path, crate::input::Kind::Scenario)
        .map_err(|e| Error::invalid(path.display().to_string(), e))?;
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
    from_file_in(toml_file(&text)?, dir.or(Some(std::path::Path::new("."))))
}

/// A built-in scenario by name ([`builtin`]), else a scenario file ([`parse_file`]). Errors
/// name the file (or list the built-ins when `name` is neither).
pub fn load(name: &str) -> Result<Scenario> {
    if let Some(s) = builtin(name) {
        return s.map_err(|e| e.within(&format!("built-in {name}")));
    }
    let path = std::path::Path::new(name);
    if !path.exists() && !name.contains(['/', '.']) {
        let names: Vec<&str> = BUILTINS.iter().map(|b| b.0).collect();
        return Err(Error::invalid(
            name,
            format!(
                "no such file and no such built-in scenario (built-ins: {})",
                names.join(", ")
            ),
        ));
    }
    parse_file(path).map_err(|e| match e {
        // the file's own errors already name it
        Error::Invalid { ref field, .. } if field.starts_with(name) => e,
        e => e.within(name),
    })
}

fn toml_file(text: &str) -> Result<ScenarioFile> {
    toml::from_str(text).map_err(|e| {
        let msg = e.message().to_string();
        let loc = e.span().map(|s| {
            let line = text[..s.start.min(text.len())].matches('\n').count() + 1;
            format!("line {line}")
        });
        Error::invalid(
            loc.unwrap_or_else(|| "file".into()),
            format!("malformed scenario: {msg}"),
        )
    })
}

/// Parses and validates scenario text (files it names are relative to the current folder).
/// Errors name the key (TOML errors also the line).
pub fn parse(text: &str) -> Result<Scenario> {
    from_file(toml_file(text)?)
}

/// Validates a parsed file (files it names relative to the current folder).
pub fn from_file(file: ScenarioFile) -> Result<Scenario> {
    from_file_in(file, None)
}

/// Validates a parsed file whose named files are relative to `dir`.
pub fn from_file_in(file: ScenarioFile, dir: Option<&std::path::Path>) -> Result<Scenario> {
    let dim = file.workspace.min.len();
    if file.workspace.max.len() != dim {
        return Err(Error::invalid(
            "workspace.max",
            format!(
                "has {} entries but workspace.min has {dim}",
                file.workspace.max.len()
            ),
        ));
    }
    match dim {
        2 => Ok(Scenario::D2(Box::new(build::<2>(file, dir)?))),
        3 => Ok(Scenario::D3(Box::new(build::<3>(file, dir)?))),
        d => Err(Error::invalid(
            "workspace.min",
            format!("a {d}D workspace; only 2D and 3D are supported"),
        )),
    }
}

fn vector<const D: usize>(v: &[f64], field: &str) -> Result<Vector<D>> {
    if v.len() != D {
        return Err(Error::invalid(
            field,
            format!(
                "has {} entries, expected {D} (the workspace dimension)",
                v.len()
            ),
        ));
    }
    check_finite(field, v)?;
    Ok(Vector::<D>::from_column_slice(v))
}

fn positive(v: f64, field: &str) -> Result<f64> {
    if !(v > 0.0 && v.is_finite()) {
        return Err(Error::invalid(
            field,
            format!("must be a positive finite number, got {v}"),
        ));
    }
    Ok(v)
}

/// Workspace coordinates are at most this large (metres): geometry in single QPs stays well
/// conditioned, and a typo like `1e308` is caught here instead of deep inside a solver.
pub const MAX_COORDINATE: f64 = 1e6;
/// The workspace is at least this large along every axis (metres).
pub const MIN_EXTENT: f64 = 1e-6;
/// Obstacles at most (boxes and polytopes; point clouds and maps count their boxes).
pub const MAX_OBSTACLES: usize = 200_000;
/// Longest scenario name (bytes): names end up in directory names and figure captions.
pub const MAX_NAME_BYTES: usize = 4096;

fn workspace<const D: usize>(w: &WorkspaceSpec) -> Result<(Vector<D>, Vector<D>)> {
    let lo = vector::<D>(&w.min, "workspace.min")?;
    let hi = vector::<D>(&w.max, "workspace.max")?;
    for (v, what) in [(&lo, "workspace.min"), (&hi, "workspace.max")] {
        if let Some(k) = (0..D).find(|&k| v[k].abs() > MAX_COORDINATE) {
            return Err(Error::invalid(
                format!("{what}[{k}]"),
                format!(
                    "{} is beyond the supported range of +-{MAX_COORDINATE} m",
                    v[k]
                ),
            ));
        }
    }
    if let Some(k) = (0..D).find(|&k| hi[k] - lo[k] < MIN_EXTENT) {
        return Err(Error::invalid(
            format!("workspace.max[{k}]"),
            format!(
                "the workspace must extend at least {MIN_EXTENT} m along every axis (got [{}, {}])",
                lo[k], hi[k]
            ),
        ));
    }
    Ok((lo, hi))
}

/// Wraps the unbounded angles of `q` into `(-pi, pi]` (an angle of `1e300` is a legal but
/// useless way to write some angle; wrapped, the controller turns the joint the short way).
fn wrap_unbounded<const D: usize>(robot: &Robot<D>, q: &mut Config<D>) {
    for (j, v) in q.joints.iter_mut().enumerate() {
        if robot.joint_wraps(j) {
            *v = crate::kinematics::wrap_angle(*v);
        }
    }
}

/// Tolerances are in metres; one larger than a tenth of the arm's reach would accept a goal
/// the arm is nowhere near.
fn check_tolerances<const D: usize>(sim: &SimSettings, robot: &Robot<D>) -> Result<()> {
    let reach = robot.reach();
    for (v, field) in [
        (sim.goal_tolerance, "controller.goal_tolerance"),
        (sim.waypoint_tolerance, "controller.waypoint_tolerance"),
    ] {
        if v > 0.1 * reach {
            return Err(Error::invalid(
                field,
                format!(
                    "{v} m is more than a tenth of the arm's reach ({reach} m): every edge point \
                     would count as arrived far from its target; set it below {:.3e}",
                    0.1 * reach
                ),
            ));
        }
    }
    Ok(())
}

/// The scene of a workspace and its obstacles (files they name are relative to `dir`), and
/// the obstacles as the verifier sees them.
pub fn scene_of<const D: usize>(
    workspace_spec: &WorkspaceSpec,
    obstacles: &[ObstacleSpec],
    dir: Option<&std::path::Path>,
) -> Result<(Scene<D>, Vec<VerifyObstacle<D>>)> {
    if obstacles.len() > MAX_OBSTACLES {
        return Err(Error::invalid(
            "obstacles",
            format!("{} obstacles; at most {MAX_OBSTACLES}", obstacles.len()),
        ));
    }
    let (lo, hi) = workspace::<D>(workspace_spec)?;
    let mut scene = Scene::new(lo, hi)?;
    let mut verify_obstacles = Vec::new();
    for (i, o) in obstacles.iter().enumerate() {
        let field = format!("obstacles[{i}]");
        if let Some(file) = &o.moveit {
            let alone = ObstacleSpec {
                moveit: Some(file.clone()),
                ..Default::default()
            };
            if format!("{o:?}") != format!("{alone:?}") {
                return Err(Error::invalid(
                    field,
                    "a `moveit` planning scene takes no other key",
                ));
            }
            if D != 3 {
                return Err(Error::invalid(
                    format!("{field}.moveit"),
                    "a MoveIt planning scene needs a 3D workspace",
                ));
            }
            let path = dir.map_or_else(|| file.into(), |d| d.join(file));
            let objects = moveit::read_scene(&path)
                .map_err(|e| Error::invalid(format!("{field}.moveit"), e))?;
            for ob in objects {
                let pts: Vec<Vector<D>> = ob
                    .vertices
                    .iter()
                    .map(|v| Vector::<D>::from_fn(|k, _| v[k]))
                    .collect();
                scene.add_polytope(pts.clone(), &format!("{field} ({})", ob.name))?;
                verify_obstacles.push(VerifyObstacle::new(pts));
            }
            continue;
        }
        if moving::is_moving_shape(o) || o.motion.is_some() {
            // the controller's moving-obstacle rows, not the regions' ([`moving`])
            continue;
        }
        let sensor = o.cloud.is_some() || o.map.is_some();
        if !sensor && (o.voxel.is_some() || o.transform.is_some() || o.height.is_some()) {
            return Err(Error::invalid(
                field,
                "`voxel` and `transform` belong to a `cloud`, `height` to a `map`",
            ));
        }
        match (&o.min, &o.max, &o.vertices, sensor) {
            (Some(mn), Some(mx), None, false) => {
                let a = vector::<D>(mn, &format!("{field}.min"))?;
                let b = vector::<D>(mx, &format!("{field}.max"))?;
                scene.add_box(a, b, &field)?;
                verify_obstacles.push(VerifyObstacle::from_box(a, b));
            }
            (None, None, Some(vs), false) => {
                let pts = vs
                    .iter()
                    .enumerate()
                    .map(|(k, v)| vector::<D>(v, &format!("{field}.vertices[{k}]")))
                    .collect::<Result<Vec<_>>>()?;
                scene.add_polytope(pts.clone(), &field)?;
                verify_obstacles.push(VerifyObstacle::new(pts));
            }
            (None, None, None, true) => {
                for shape in sensors::obstacles::<D>(o, &field, dir, &lo, &hi)? {
                    if scene.obstacles.len() >= MAX_OBSTACLES {
                        return Err(Error::invalid(
                            field,
                            format!(
                                "the scene has more than {MAX_OBSTACLES} obstacles after merging the sensor data; use a larger voxel or map cells"
                            ),
                        ));
                    }
                    match shape {
                        sensors::Shape::Box(a, b) => {
                            scene.add_box(a, b, &field)?;
                            verify_obstacles.push(VerifyObstacle::from_box(a, b));
                        }
                        sensors::Shape::Hull(pts) => {
                            scene.add_polytope(pts.clone(), &field)?;
                            verify_obstacles.push(VerifyObstacle::new(pts));
                        }
                    }
                }
            }
            _ => {
                return Err(Error::invalid(
                    field,
                    "an obstacle is a box (`min` and `max`), a polytope (`vertices`), a point cloud (`cloud` and `voxel`) or a map (`map`)",
                ));
            }
        }
    }
    Ok((scene, verify_obstacles))
}

fn build<const D: usize>(file: ScenarioFile, dir: Option<&std::path::Path>) -> Result<Problem<D>> {
    if file.name.len() > MAX_NAME_BYTES {
        return Err(Error::invalid(
            "name",
            format!(
                "is {} bytes long; at most {MAX_NAME_BYTES}",
                file.name.len()
            ),
        ));
    }
    let (mut scene, verify_obstacles) = scene_of::<D>(&file.workspace, &file.obstacles, dir)?;
    let moving = moving::moving_obstacles::<D>(&file.obstacles)?;
    let built = file.robot.build_robot::<D>(dir)?;
    // each body its own radius: the regions keep the smallest from obstacles, and every edge
    // point stays as much deeper inside its safe set as its widest body exceeds that
    let radius = built.radius;
    let robot = built.robot.clone().with_point_radii(point_radii(
        &built.bodies,
        built.robot.edge_points(),
        radius,
    ))?;
    let config = |c: &ConfigSpec, what: &str| -> Result<Config<D>> {
        let nj = robot.joint_count();
        let Some(base_kind) = built.base else {
            if c.moveit.is_some() {
                return Err(Error::invalid(
                    format!("{what}.moveit"),
                    "a MoveIt request names URDF joints: only a urdf robot takes one",
                ));
            }
            let base = vector::<D>(&c.base, &format!("{what}.base"))?;
            if !c.joints.is_empty() {
                return Err(Error::invalid(
                    format!("{what}.joints"),
                    "only a urdf robot names its joints; give `angles`",
                ));
            }
            if c.angles.len() != nj {
                return Err(Error::invalid(
                    format!("{what}.angles"),
                    format!(
                        "has {} entries, expected {nj} (one per joint)",
                        c.angles.len()
                    ),
                ));
            }
            check_finite(&format!("{what}.angles"), &c.angles)?;
            return Ok(Config::new(base, c.angles.clone()));
        };
        // a urdf robot: x, y, z (and yaw) of base_link, joints by name
        let yaw = matches!(
            base_kind,
            crate::kinematics::BaseModel::HolonomicYaw | crate::kinematics::BaseModel::DiffDrive
        );
        let want = if yaw { D + 1 } else { D };
        let given = moveit_joints(c, what, dir, &robot, &built.urdf_names)?;
        let origin = vec![0.0; want];
        let base_given = if c.base.is_empty() && c.moveit.is_some() {
            &origin
        } else {
            &c.base
        };
        let c = &ConfigSpec {
            base: base_given.clone(),
            angles: c.angles.clone(),
            joints: given,
            moveit: None,
        };
        if c.base.len() != want {
            return Err(Error::invalid(
                format!("{what}.base"),
                format!(
                    "has {} entries, expected {want} (x, y, z of base_link{})",
                    c.base.len(),
                    if yaw { ", then its yaw" } else { "" }
                ),
            ));
        }
        check_finite(&format!("{what}.base"), &c.base)?;
        if !c.angles.is_empty() {
            return Err(Error::invalid(
                format!("{what}.angles"),
                "a urdf robot names its joints: give `joints = { name = value }`",
            ));
        }
        let mut q = vec![0.0; nj];
        for (j, v) in q.iter_mut().enumerate() {
            let [lo, hi] = robot.joint_limits(j);
            *v = 0.0f64.clamp(lo, hi);
        }
        if yaw {
            q[0] = c.base[D];
        }
        for (name, v) in &c.joints {
            let Some(j) = built.urdf_names.iter().position(|n| n == name) else {
                return Err(Error::invalid(
                    format!("{what}.joints.{name}"),
                    format!(
                        "no actuated joint of that name on the chain (joints: {})",
                        built.urdf_names.join(", ")
                    ),
                ));
            };
            if !v.is_finite() {
                return Err(Error::invalid(
                    format!("{what}.joints.{name}"),
                    "must be finite",
                ));
            }
            q[j] = *v;
        }
        Ok(Config::new(Vector::<D>::from_column_slice(&c.base[..D]), q))
    };
    let mut start = config(&file.start, "start")?;
    let mut goal = config(&file.goal, "goal")?;
    wrap_unbounded(&robot, &mut start);
    wrap_unbounded(&robot, &mut goal);
    for (q, what) in [(&start, "start"), (&goal, "goal")] {
        for j in 0..robot.joint_count() {
            let [lo, hi] = robot.joint_limits(j);
            if !(lo..=hi).contains(&q.joints[j]) {
                // name the field the way the file gave it
                let field = match built.urdf_names.get(j) {
                    Some(n) if n == "base_yaw" => format!("{what}.base[{D}] (the yaw)"),
                    Some(n) => format!("{what}.joints.{n}"),
                    None => format!("{what}.angles[{j}]"),
                };
                return Err(Error::invalid(
                    field,
                    format!("{} is outside the joint's limits [{lo}, {hi}]", q.joints[j]),
                ));
            }
        }
    }
    // a base axis the robot cannot drive must agree between start and goal
    for k in 0..D {
        if !robot.base_axes().contains(&k) && (start.base[k] - goal.base[k]).abs() > 1e-12 {
            return Err(Error::invalid(
                "goal.base",
                format!("the base cannot move along axis {k}, but start and goal differ there"),
            ));
        }
    }
    let bodies: Vec<crate::verify::Body> = built
        .bodies
        .iter()
        .map(|b| crate::verify::Body {
            a: b.a,
            b: b.b,
            radius: b.radius,
        })
        .collect();
    // the floor needs the verifier's true geometry to be checked: URDF robots in 3D
    let floor = if file.workspace.floor.unwrap_or(true) && built.geometry.is_some() {
        floor_of(
            &mut scene,
            &robot,
            &bodies,
            &[(&start, "start"), (&goal, "goal")],
        )?
    } else {
        None
    };
    for (q, what) in [(&start, "start"), (&goal, "goal")] {
        check_free(&scene, &verify_obstacles, &robot, &bodies, q, what)?;
    }
    file.controller.validate()?;
    check_tolerances(&file.controller, &robot)?;
    let r = &file.regions;
    let mut route = RouteSettings {
        iris: IrisSettings {
            margin: radius,
            ..IrisSettings::for_route()
        },
        ..Default::default()
    };
    if let Some(m) = r.margin {
        if !(m > 0.0 && m < 1.0) {
            return Err(Error::invalid("regions.margin", "must be in (0, 1)"));
        }
        route.transition.margin = m;
    }
    if let Some(m) = r.max_regions {
        if !(2..=MAX_REGIONS).contains(&m) {
            return Err(Error::invalid(
                "regions.max_regions",
                format!("must be between 2 and {MAX_REGIONS}, got {m}"),
            ));
        }
        route.max_regions = m;
    }
    if let Some(s) = r.seed_spacing {
        route.seed_spacing = Some(positive(s, "regions.seed_spacing")?);
    }
    if let Some(k) = r.safe_set {
        route.safe_set = k;
    }
    if let Some(k) = r.safe_sets {
        route.scope = k;
    }
    if let Some(seed) = r.path_seed {
        route.cspace.seed = seed;
    }
    if let Some(c) = r.grid_cells {
        if !(4..=20_000).contains(&c) {
            return Err(Error::invalid(
                "regions.grid_cells",
                format!("must be between 4 and 20000, got {c}"),
            ));
        }
        route.grid_cells = c;
    }
    let seeds = match &r.seeds {
        None => None,
        Some(list) => {
            let mut out = Vec::new();
            for (i, s) in list.iter().enumerate() {
                let p = vector::<D>(s, &format!("regions.seeds[{i}]"))?;
                scene
                    .point_clearance(&p, radius)
                    .map_err(|e| Error::invalid(format!("regions.seeds[{i}]"), e))?;
                out.push(vec![p]);
            }
            Some(out)
        }
    };
    let mut sim = file.controller;
    if sim.goal_joint_tolerance.is_none() {
        sim.goal_joint_tolerance = moveit_goal_tolerance(&file.goal, dir)?;
    }
    let joint_names = built.joint_names;
    let base_names = if built.base.is_some() {
        ["base_x", "base_y", "base_z"][..D]
            .iter()
            .map(|s| s.to_string())
            .collect()
    } else {
        (0..D).map(|k| format!("base_{k}")).collect()
    };
    let mut warnings = built.warnings;
    let body_links = built.body_links.clone();
    let self_collision = (!built.body_links.is_empty()).then(|| {
        let (sc, notes) = self_pairs(
            &built.bodies,
            &built.body_links,
            built
                .disabled_pairs
                .as_deref()
                .unwrap_or(&built.joined_links),
            &robot,
            &[&start, &goal],
        );
        warnings.extend(notes);
        sc
    });
    let geometry = match (D, built.geometry) {
        (3, Some(g)) => {
            let obstacles = verify_obstacles
                .iter()
                .map(|o| {
                    crate::verify::geometry::GeometryObstacle::new(
                        o.vertices()
                            .iter()
                            .map(|v| nalgebra::Vector3::from_fn(|k, _| v[k]))
                            .collect(),
                    )
                })
                .collect();
            let g = match &floor {
                Some(f) => g.with_floor(f.level()),
                None => g,
            };
            Some((g, obstacles))
        }
        _ => None,
    };
    Ok(Problem {
        moving,
        floor,
        geometry,
        warnings,
        self_collision,
        body_links,
        joint_names,
        base_names,
        bodies,
        name: file.name.clone(),
        scene,
        verify_obstacles,
        robot,
        radius,
        start,
        goal,
        seeds,
        regions: None,
        route,
        sim,
        file,
    })
}

/// Goals given as MoveIt joint constraints are reached when every joint is within the
/// constraint's tolerance, and at least this (rad or m): a controller that converges
/// exponentially reaches a zero tolerance only in infinite time.
pub const MIN_GOAL_JOINT_TOLERANCE: f64 = 1e-3;

/// The joint values of `c` by URDF name: its `moveit` request's (the start state in `[start]`,
/// the goal constraints over it in `[goal]`; joints off the chain are skipped, values within
/// [`moveit::LIMIT_SLACK`] outside a limit clamped), then its `joints`.
fn moveit_joints<const D: usize>(
    c: &ConfigSpec,
    what: &str,
    dir: Option<&std::path::Path>,
    robot: &Robot<D>,
    names: &[String],
) -> Result<std::collections::BTreeMap<String, f64>> {
    let mut out = std::collections::BTreeMap::new();
    if let Some(file) = &c.moveit {
        let field = format!("{what}.moveit");
        let path = dir.map_or_else(|| file.into(), |d| d.join(file));
        let req = moveit::read_request(&path).map_err(|e| Error::invalid(&field, e))?;
        let mut values = req.start.clone();
        if what == "goal" {
            if req.goal.is_empty() {
                return Err(Error::invalid(
                    field,
                    "the request has no joint goal constraints",
                ));
            }
            for (n, v, _, _) in &req.goal {
                values.retain(|(g, _)| g != n);
                values.push((n.clone(), *v));
            }
        }
        for (n, v) in values {
            let Some(j) = names.iter().position(|m| *m == n) else {
                continue;
            };
            let [lo, hi] = robot.joint_limits(j);
            if !(v >= lo - moveit::LIMIT_SLACK && v <= hi + moveit::LIMIT_SLACK) {
                return Err(Error::invalid(
                    format!("{field} ({})", path.display()),
                    format!("joint {n} = {v} is outside its limits [{lo}, {hi}]"),
                ));
            }
            out.insert(n, v.clamp(lo, hi));
        }
    }
    out.extend(c.joints.iter().map(|(k, v)| (k.clone(), *v)));
    Ok(out)
}

/// The tolerance of a goal given as MoveIt joint constraints: the tightest constraint's, at
/// least [`MIN_GOAL_JOINT_TOLERANCE`] (`None` without a request).
fn moveit_goal_tolerance(c: &ConfigSpec, dir: Option<&std::path::Path>) -> Result<Option<f64>> {
    let Some(file) = &c.moveit else {
        return Ok(None);
    };
    let path = dir.map_or_else(|| file.into(), |d| d.join(file));
    let req = moveit::read_request(&path).map_err(|e| Error::invalid("goal.moveit", e))?;
    let tightest = req
        .goal
        .iter()
        .flat_map(|(_, _, below, above)| [*below, *above])
        .fold(f64::INFINITY, f64::min);
    Ok(Some(if tightest.is_nan() {
        MIN_GOAL_JOINT_TOLERANCE
    } else {
        tightest.clamp(MIN_GOAL_JOINT_TOLERANCE, 1.0)
    }))
}

/// Room (m) below the lowest body the base carries when the regions are grown down past the
/// floor for it.
pub const FLOOR_ROOM: f64 = 0.05;

/// The floor under a robot that stands on the workspace's lower face (3D URDF robots, whose
/// true geometry the verifier checks against it): when a body
/// whose both ends the base carries rigidly ([`Robot::carried_by_base`]) reaches below that
/// face at the start or goal, the scene's lower bound moves down to hold it (by
/// [`FLOOR_ROOM`]), and the floor becomes rows for every other edge point, each keeping its
/// widest body's radius above it. A body the base does not carry that reaches below the floor
/// is an error naming it. `None` when every body is above the face already: the face then keeps
/// every body inside, as it always did.
pub fn floor_of<const D: usize>(
    scene: &mut Scene<D>,
    robot: &Robot<D>,
    bodies: &[crate::verify::Body],
    poses: &[(&Config<D>, &str)],
) -> Result<Option<crate::control::Floor<D>>> {
    if D != 3 {
        return Ok(None);
    }
    let level = scene.lower[D - 1];
    let carried =
        |b: &crate::verify::Body| robot.carried_by_base(b.a) && robot.carried_by_base(b.b);
    let mut pts = vec![Vector::<D>::zeros(); robot.edge_points()];
    let mut lowest = f64::INFINITY;
    for (q, _) in poses {
        robot.positions(q, &mut pts);
        for b in bodies.iter().filter(|b| carried(b)) {
            lowest = lowest.min(pts[b.a][D - 1].min(pts[b.b][D - 1]) - b.radius);
        }
    }
    let tol = 1e-6 * scene.extent();
    if !(lowest < level + tol) {
        return Ok(None);
    }
    // every other body keeps its radius above the floor: one row per edge point, its widest
    let mut radius = vec![f64::NEG_INFINITY; robot.edge_points()];
    for b in bodies.iter().filter(|b| !carried(b)) {
        for i in [b.a, b.b] {
            radius[i] = radius[i].max(b.radius);
        }
    }
    for (q, what) in poses {
        robot.positions(q, &mut pts);
        for (i, r) in radius.iter().enumerate() {
            if r.is_finite() && !(pts[i][D - 1] - r > level + tol) {
                return Err(Error::invalid(
                    *what,
                    format!(
                        "edge point {} at {:?} is below the floor z = {level} (with its body radius {r}); only the bodies the base carries may reach below it",
                        i + 1,
                        pts[i].as_slice()
                    ),
                ));
            }
        }
    }
    let watched: Vec<(usize, f64)> = radius
        .iter()
        .enumerate()
        .filter(|(_, r)| r.is_finite())
        .map(|(i, r)| (i, *r))
        .collect();
    scene.lower[D - 1] = lowest - FLOOR_ROOM;
    Ok(Some(crate::control::Floor::new(level, watched)))
}

/// The configuration must lie strictly inside the workspace and every body clear of every
/// obstacle.
///
/// (See [`point_radii`] for how each body keeps its own radius afterwards.)
fn check_free<const D: usize>(
    scene: &Scene<D>,
    obstacles: &[VerifyObstacle<D>],
    robot: &Robot<D>,
    bodies: &[crate::verify::Body],
    q: &Config<D>,
    what: &str,
) -> Result<()> {
    let mut pts = vec![Vector::<D>::zeros(); robot.edge_points()];
    robot.positions(q, &mut pts);
    let tol = 1e-6 * scene.extent();
    for b in bodies {
        for i in [b.a, b.b] {
            let p = pts[i];
            for k in 0..D {
                if p[k] - b.radius < scene.lower[k] || p[k] + b.radius > scene.upper[k] {
                    return Err(Error::invalid(
                        what,
                        format!(
                            "edge point {} at {:?} is outside the workspace (with the body radius {})",
                            i + 1,
                            p.as_slice(),
                            b.radius
                        ),
                    ));
                }
                if p[k] - b.radius < scene.lower[k] + tol || p[k] + b.radius > scene.upper[k] - tol
                {
                    return Err(Error::invalid(
                        what,
                        format!(
                            "edge point {} at {:?} touches the workspace boundary along axis {k}; move it inside",
                            i + 1,
                            p.as_slice()
                        ),
                    ));
                }
            }
        }
    }
    for (l, b) in bodies.iter().enumerate() {
        for (o, ob) in obstacles.iter().enumerate() {
            let c = segment_clearance(&pts[b.a], &pts[b.b], b.radius, ob);
            if c <= 0.0 {
                return Err(Error::invalid(
                    what,
                    format!(
                        "the {what} configuration is in collision: body {} (edge points {} to {}) hits obstacle {o} (clearance {c:.4})",
                        l + 1,
                        b.a + 1,
                        b.b + 1
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Each edge point's depth inside its safe set ([`Kinematics::point_radius`]): the largest
/// radius of a body ending at it, less the regions' `margin` (the smallest radius). A body
/// whose two ends keep their depth is clear (the argument at
/// [`SafeSet::barrier_margin`](crate::geometry::SafeSet::barrier_margin)).
pub fn point_radii(bodies: &[CollisionBody], n_ep: usize, margin: f64) -> Vec<f64> {
    let mut r = vec![0.0f64; n_ep];
    for b in bodies {
        for i in [b.a, b.b] {
            if let Some(v) = r.get_mut(i) {
                *v = v.max(b.radius - margin);
            }
        }
    }
    r
}

/// The controller's self-collision pairs of a URDF robot's `bodies` (with their frames and
/// covered links, `links`), and the warnings to show. A pair is left out when
/// - both bodies move with one chain frame (they never move relative to each other);
/// - every pair of links the two bodies cover is in `exempt` (the SRDF's disabled pairs,
///   MoveIt's allowed-collision matrix; without an SRDF, the links joined by a joint, as the
///   verifier has it) or is one link.
///
/// A pair whose fitted bodies already overlap in one of `keep_clear` (the start and the goal:
/// the fitted capsules are wider than the links) is kept from overlapping deeper than there
/// ([`SelfCollision::with_allowance`](crate::control::SelfCollision::with_allowance), [`SELF_START_SLACK`] of room); each is a warning, and the
/// verifier still checks those links' true geometry.
pub fn self_pairs<const D: usize>(
    bodies: &[CollisionBody],
    links: &[(usize, Vec<String>)],
    exempt: &[(String, String)],
    robot: &Robot<D>,
    keep_clear: &[&Config<D>],
) -> (crate::control::SelfCollision<D>, Vec<String>) {
    use crate::control::{Capsule, SelfCollision};
    let capsules: Vec<Capsule> = bodies
        .iter()
        .map(|b| Capsule {
            a: b.a,
            b: b.b,
            radius: b.radius,
        })
        .collect();
    let is_exempt = |x: &str, y: &str| {
        x == y
            || exempt
                .iter()
                .any(|(a, b)| (a == x && b == y) || (a == y && b == x))
    };
    let mut pairs = Vec::new();
    for i in 0..bodies.len() {
        for j in i + 1..bodies.len() {
            let ((fi, li), (fj, lj)) = (&links[i], &links[j]);
            if fi == fj {
                continue;
            }
            if !li.iter().all(|x| lj.iter().all(|y| is_exempt(x, y))) {
                pairs.push((i, j));
            }
        }
    }
    let mut pts = vec![Vector::<D>::zeros(); robot.edge_points()];
    let mut notes = Vec::new();
    let name = |k: usize| links[k].1.join("+");
    let mut allowances = Vec::new();
    for (k, &(i, j)) in pairs.iter().enumerate() {
        let one = SelfCollision::<D>::new(capsules.clone(), vec![pairs[k]]);
        let mut lowest = f64::INFINITY;
        for q in keep_clear {
            robot.positions(q, &mut pts);
            lowest = lowest.min(one.min_barrier(&pts));
        }
        if !(lowest > 0.0) {
            notes.push(format!(
                "the fitted bodies of {} and {} overlap by {:.3} m at the start or the goal: the \
                 controller keeps them from overlapping deeper (the verifier checks the links' \
                 true geometry)",
                name(i),
                name(j),
                -lowest
            ));
            allowances.push((k, -lowest + SELF_START_SLACK));
        }
    }
    // the bodies one frame carries are one group of the pairs' broad phase
    let mut sc =
        SelfCollision::new(capsules, pairs).with_groups(links.iter().map(|l| l.0).collect());
    for (k, a) in allowances {
        sc = sc.with_allowance(k, a);
    }
    (sc, notes)
}

/// How much room a pair whose fitted bodies overlap at the start or the goal gets beyond that
/// overlap (m): the barrier is this much positive there.
pub const SELF_START_SLACK: f64 = 0.02;
