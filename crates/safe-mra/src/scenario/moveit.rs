//! MoveIt planning scenes and motion-plan requests (the YAML MotionBenchMaker writes):
//! `world.collision_objects` as convex obstacles, and a request's start joint state and goal
//! joint constraints.
//!
//! # Primitives as obstacles
//! Every obstacle downstream is a convex polytope given by its vertices, so:
//! - a **box** (`dimensions` = full sizes `[x, y, z]`) is exact: its 8 corners;
//! - a **cylinder** (`[height, radius]`, axis along its local z) is the prism over the regular
//!   [`CYLINDER_SIDES`]-gon *circumscribing* its circle: it contains the cylinder and reaches at
//!   most `r (1 / cos(pi / 16) - 1) = 0.0196 r` beyond it (0.6 mm for a 3 cm can);
//! - a **sphere** (`[radius]`) is the regular icosahedron circumscribing it, at most
//!   `r (1 / 0.7947 - 1) = 0.258 r` beyond it (stated, not hidden; MotionBenchMaker's Fetch and
//!   Panda scenes use boxes and cylinders).
//!
//! Poses are `position` + `orientation` as `[x, y, z, w]` in the scene's frame; an object with
//! its own `pose` (newer MoveIt) composes it with each primitive's pose. Meshes, planes and
//! attached objects are refused with the object's name, never dropped.

use crate::input::{self, Kind};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use std::path::Path;
use yaml_rust2::{Yaml, YamlLoader};

/// Sides of the polygon that circumscribes a cylinder's circle.
pub const CYLINDER_SIDES: usize = 16;

/// One obstacle of a planning scene: the object's id and the vertices of a convex polytope
/// that contains the primitive.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneObstacle {
    /// `id` of the collision object, with the primitive's index when it has several.
    pub name: String,
    /// Vertices of the containing polytope (scene frame).
    pub vertices: Vec<Vector3<f64>>,
}

/// A request's joint values: start state and goal constraints, by joint name.
#[derive(Clone, Debug, PartialEq)]
pub struct Request {
    /// `start_state.joint_state`: `(name, position)`.
    pub start: Vec<(String, f64)>,
    /// `goal_constraints[0].joint_constraints`: `(name, position, tolerance below, above)`.
    pub goal: Vec<(String, f64, f64, f64)>,
}

fn num(y: &Yaml) -> Option<f64> {
    match y {
        Yaml::Real(s) => s.parse().ok(),
        Yaml::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

fn numbers(y: &Yaml, what: &str, len: Option<usize>) -> Result<Vec<f64>, String> {
    let v: Vec<f64> = y
        .as_vec()
        .ok_or_else(|| format!("`{what}` is missing or not a list"))?
        .iter()
        .map(num)
        .collect::<Option<_>>()
        .ok_or_else(|| format!("`{what}` must hold numbers"))?;
    if let Some(n) = len
        && v.len() != n
    {
        return Err(format!("`{what}` has {} numbers, expected {n}", v.len()));
    }
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(format!("`{what}[{i}]` is not finite"));
    }
    Ok(v)
}

fn load(path: &Path) -> Result<Yaml, String> {
    let text = input::read_text(path, Kind::MapYaml)?;
    input::check_yaml_expansion(&text, input::MAX_YAML_NODES)?;
    let docs = YamlLoader::load_from_str(&text).map_err(|e| format!("not valid YAML: {e}"))?;
    docs.into_iter()
        .next()
        .ok_or_else(|| "an empty YAML file".to_string())
}

/// A pose `{position: [x, y, z], orientation: [x, y, z, w]}` (identity where absent).
fn pose(y: &Yaml, what: &str) -> Result<Isometry3<f64>, String> {
    if y.is_badvalue() {
        return Ok(Isometry3::identity());
    }
    let p = match &y["position"] {
        Yaml::BadValue => vec![0.0; 3],
        v => numbers(v, &format!("{what}.position"), Some(3))?,
    };
    let o = match &y["orientation"] {
        Yaml::BadValue => vec![0.0, 0.0, 0.0, 1.0],
        v => numbers(v, &format!("{what}.orientation"), Some(4))?,
    };
    let q = Quaternion::new(o[3], o[0], o[1], o[2]);
    let n = q.norm();
    if !(n > 1e-9) {
        return Err(format!(
            "`{what}.orientation` is not a rotation (zero quaternion)"
        ));
    }
    Ok(Isometry3::from_parts(
        Translation3::new(p[0], p[1], p[2]),
        UnitQuaternion::from_quaternion(q / n),
    ))
}

/// The vertices of a polytope containing primitive `kind` with `dims`, in its own frame.
fn primitive_vertices(kind: &str, dims: &[f64], what: &str) -> Result<Vec<Vector3<f64>>, String> {
    let positive = |n: usize| -> Result<(), String> {
        if dims.len() != n {
            return Err(format!(
                "`{what}.dimensions`: a {kind} has {n}, got {}",
                dims.len()
            ));
        }
        if let Some(i) = dims.iter().position(|d| !(*d > 0.0)) {
            return Err(format!("`{what}.dimensions[{i}]` must be positive"));
        }
        Ok(())
    };
    Ok(match kind {
        "box" => {
            positive(3)?;
            let h = Vector3::new(dims[0], dims[1], dims[2]) / 2.0;
            (0..8)
                .map(|m| {
                    Vector3::new(
                        if m & 1 == 1 { h.x } else { -h.x },
                        if m & 2 == 2 { h.y } else { -h.y },
                        if m & 4 == 4 { h.z } else { -h.z },
                    )
                })
                .collect()
        }
        "cylinder" => {
            positive(2)?;
            let (half, r) = (dims[0] / 2.0, dims[1]);
            let n = CYLINDER_SIDES;
            let rv = r / (std::f64::consts::PI / n as f64).cos();
            let mut v = Vec::with_capacity(2 * n);
            for k in 0..n {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                for z in [-half, half] {
                    v.push(Vector3::new(rv * a.cos(), rv * a.sin(), z));
                }
            }
            v
        }
        "sphere" => {
            positive(1)?;
            // the icosahedron's inradius is 0.794654 of its circumradius
            let rv = dims[0] / 0.794_654_472_291_766_1;
            let g = (1.0 + 5f64.sqrt()) / 2.0;
            let s = rv / (1.0 + g * g).sqrt();
            let mut v = Vec::with_capacity(12);
            for a in [-1.0, 1.0] {
                for b in [-g, g] {
                    v.push(Vector3::new(0.0, a, b) * s);
                    v.push(Vector3::new(a, b, 0.0) * s);
                    v.push(Vector3::new(b, 0.0, a) * s);
                }
            }
            v
        }
        other => {
            return Err(format!(
                "`{what}.type` {other:?} is not supported (box, cylinder and sphere are)"
            ));
        }
    })
}

/// The obstacles of the planning scene at `path` (module docs). Errors name the file, the
/// object and the key.
pub fn read_scene(path: &Path) -> Result<Vec<SceneObstacle>, String> {
    let at = |e: String| format!("{}: {e}", path.display());
    let doc = load(path).map_err(at)?;
    let objects = &doc["world"]["collision_objects"];
    let list = match objects {
        Yaml::BadValue => return Ok(Vec::new()),
        y => y
            .as_vec()
            .ok_or_else(|| at("`world.collision_objects` is not a list".into()))?,
    };
    let mut out = Vec::new();
    for (i, obj) in list.iter().enumerate() {
        let id = obj["id"]
            .as_str()
            .map_or_else(|| format!("#{i}"), str::to_string);
        let what = format!("world.collision_objects[{i}] ({id})");
        for key in ["meshes", "planes"] {
            if obj[key].as_vec().is_some_and(|v| !v.is_empty()) {
                return Err(at(format!("{what}: `{key}` are not supported")));
            }
        }
        let object_pose = pose(&obj["pose"], &format!("{what}.pose")).map_err(at)?;
        let prims = obj["primitives"].as_vec().map(Vec::as_slice).unwrap_or(&[]);
        let poses = obj["primitive_poses"]
            .as_vec()
            .map(Vec::as_slice)
            .unwrap_or(&[]);
        if prims.len() != poses.len() {
            return Err(at(format!(
                "{what}: {} primitives but {} primitive_poses",
                prims.len(),
                poses.len()
            )));
        }
        for (k, (prim, p)) in prims.iter().zip(poses).enumerate() {
            let pw = format!("{what}.primitives[{k}]");
            let kind = prim["type"]
                .as_str()
                .ok_or_else(|| at(format!("`{pw}.type` is missing")))?;
            let dims =
                numbers(&prim["dimensions"], &format!("{pw}.dimensions"), None).map_err(at)?;
            let local = primitive_vertices(kind, &dims, &pw).map_err(at)?;
            let t = object_pose * pose(p, &format!("{what}.primitive_poses[{k}]")).map_err(at)?;
            out.push(SceneObstacle {
                name: if prims.len() > 1 {
                    format!("{id}[{k}]")
                } else {
                    id.clone()
                },
                vertices: local
                    .iter()
                    .map(|v| t * nalgebra::Point3::from(*v))
                    .map(|p| p.coords)
                    .collect(),
            });
        }
    }
    Ok(out)
}

/// The start state and the first goal's joint constraints of the request at `path`.
pub fn read_request(path: &Path) -> Result<Request, String> {
    let at = |e: String| format!("{}: {e}", path.display());
    let doc = load(path).map_err(at)?;
    let js = &doc["start_state"]["joint_state"];
    let names = js["name"]
        .as_vec()
        .ok_or_else(|| at("`start_state.joint_state.name` is missing".into()))?;
    let pos = numbers(
        &js["position"],
        "start_state.joint_state.position",
        Some(names.len()),
    )
    .map_err(at)?;
    let mut start = Vec::with_capacity(names.len());
    for (i, (n, p)) in names.iter().zip(pos).enumerate() {
        let n = n
            .as_str()
            .ok_or_else(|| at(format!("`start_state.joint_state.name[{i}]` is not a name")))?;
        start.push((n.to_string(), p));
    }
    let mut goal = Vec::new();
    if let Some(c) = doc["goal_constraints"][0]["joint_constraints"].as_vec() {
        for (i, jc) in c.iter().enumerate() {
            let what = format!("goal_constraints[0].joint_constraints[{i}]");
            let name = jc["joint_name"]
                .as_str()
                .ok_or_else(|| at(format!("`{what}.joint_name` is missing")))?;
            let position = num(&jc["position"])
                .filter(|v| v.is_finite())
                .ok_or_else(|| at(format!("`{what}.position` is missing or not finite")))?;
            let tol = |k: &str| match &jc[k] {
                Yaml::BadValue => Ok(1e-3),
                y => num(y)
                    .filter(|v| v.is_finite() && *v >= 0.0)
                    .ok_or_else(|| at(format!("`{what}.{k}` must be a number >= 0"))),
            };
            goal.push((
                name.to_string(),
                position,
                tol("tolerance_below")?,
                tol("tolerance_above")?,
            ));
        }
    }
    Ok(Request { start, goal })
}

/// The robot's reach around its base (m) the workspace of [`benchmark_scenario`] holds
/// besides the obstacles.
pub const BENCHMARK_REACH: [f64; 3] = [1.5, 1.5, 2.0];
/// Room around everything in that workspace (m).
pub const BENCHMARK_PAD: f64 = 0.3;
/// The nominal controller's gain there (1/s): the benchmark's motions are long in joint
/// space, and the joints' rate limits bound the speed anyway.
pub const BENCHMARK_GAIN: f64 = 4.0;
/// The CBF gain there (`alpha(h) = alpha h`, 1/s). A body's per-body set hugs its sweep, a few
/// centimetres from it, and with the default 1 a body may close on a face at only `h` per
/// second: on 20 benchmark problems (`--count 3`) the median run took 2,515 steps at 1 and
/// 1,606 at 4, all 20 still reached and verified. The step guard certifies every step
/// whatever alpha is.
pub const BENCHMARK_ALPHA: f64 = 10.0;
/// The nominal's least speed there ([`crate::sim::SimSettings::min_speed_fraction`]): the
/// joints' rate limits, so it does not crawl into each of the route's waypoints (with alpha
/// 10, the median run went from 1,603 steps to 749, all 20 still reached and verified).
pub const BENCHMARK_MIN_SPEED: f64 = 1.0;

/// The scenario of a MotionBenchMaker problem (`safe-mra mbm`): `robot` (its paths as the
/// caller resolves them), the planning scene `scene` as `[[obstacles]] moveit`, the request's
/// start and goal as `[start] moveit` and `[goal] moveit`, per-body safe sets
/// (`[regions] safe_sets = "per_body"`), `[controller]` `gain` [`BENCHMARK_GAIN`], `alpha`
/// [`BENCHMARK_ALPHA`] and `min_speed_fraction` [`BENCHMARK_MIN_SPEED`], and as
/// workspace the box around the scene's obstacles and [`BENCHMARK_REACH`] around the base,
/// [`BENCHMARK_PAD`] larger on every side; its lower face is the floor (z = 0, or below the
/// lowest obstacle if one reaches lower).
pub fn benchmark_scenario(
    name: &str,
    scene: &Path,
    request: &Path,
    robot: &crate::scenario::RobotSpec,
) -> Result<crate::scenario::ScenarioFile, String> {
    use crate::scenario::{ConfigSpec, ObstacleSpec, RegionsSpec, ScenarioFile, WorkspaceSpec};
    let obstacles = read_scene(scene)?;
    let mut lo = [-BENCHMARK_REACH[0], -BENCHMARK_REACH[1], 0.0];
    let mut hi = BENCHMARK_REACH;
    for v in obstacles.iter().flat_map(|o| &o.vertices) {
        for k in 0..3 {
            lo[k] = lo[k].min(v[k]);
            hi[k] = hi[k].max(v[k]);
        }
    }
    let mut min: Vec<f64> = lo.iter().map(|v| v - BENCHMARK_PAD).collect();
    // the floor stays at z = 0 unless an obstacle reaches below it
    min[2] = if lo[2] < 0.0 {
        lo[2] - BENCHMARK_PAD
    } else {
        0.0
    };
    let max: Vec<f64> = hi.iter().map(|v| v + BENCHMARK_PAD).collect();
    let path = |p: &Path| p.to_string_lossy().to_string();
    Ok(ScenarioFile {
        name: name.to_string(),
        workspace: WorkspaceSpec {
            min,
            max,
            floor: None,
        },
        obstacles: vec![ObstacleSpec {
            moveit: Some(path(scene)),
            ..Default::default()
        }],
        robot: robot.clone(),
        start: ConfigSpec {
            moveit: Some(path(request)),
            ..Default::default()
        },
        goal: ConfigSpec {
            moveit: Some(path(request)),
            ..Default::default()
        },
        controller: crate::sim::SimSettings {
            gain: BENCHMARK_GAIN,
            alpha: BENCHMARK_ALPHA,
            min_speed_fraction: BENCHMARK_MIN_SPEED,
            ..Default::default()
        },
        regions: RegionsSpec {
            safe_sets: Some(crate::route::SetScope::PerBody),
            ..Default::default()
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(name: &str, text: &str) -> std::path::PathBuf {
        let p = std::env::temp_dir().join(format!("safe_mra_moveit_{}_{name}", std::process::id()));
        std::fs::write(&p, text).unwrap();
        p
    }

    /// A rotated box's corners, a cylinder's prism containing its circle within the stated
    /// bound, and the request's start and goal.
    #[test]
    fn reads_primitives_poses_and_requests() {
        let scene = write(
            "scene.yaml",
            "world:\n  collision_objects:\n    - id: Cube\n      primitives:\n        - type: box\n          dimensions: [0.2, 0.4, 0.6]\n      primitive_poses:\n        - position: [1, 2, 3]\n          orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]\n    - id: Can\n      primitives:\n        - type: cylinder\n          dimensions: [0.12, 0.03]\n      primitive_poses:\n        - position: [0, 0, 1]\n          orientation: [0, 0, 0, 1]\n",
        );
        let obs = read_scene(&scene).unwrap();
        assert_eq!(obs.len(), 2);
        // the box turned 90 degrees about z: x half-size 0.2, y half-size 0.1
        let (lo, hi) = obs[0].vertices.iter().fold(
            (
                Vector3::repeat(f64::INFINITY),
                Vector3::repeat(f64::NEG_INFINITY),
            ),
            |(a, b), v| (a.inf(v), b.sup(v)),
        );
        assert!((lo - Vector3::new(0.8, 1.9, 2.7)).norm() < 1e-12, "{lo:?}");
        assert!((hi - Vector3::new(1.2, 2.1, 3.3)).norm() < 1e-12, "{hi:?}");
        // every point of the can's circle is inside the prism's polygon, none farther than the bound
        let rv = obs[1]
            .vertices
            .iter()
            .map(|v| v.xy().norm())
            .fold(0.0, f64::max);
        assert!((0.03..=0.03 * 1.0196).contains(&rv), "{rv}");
        let inner = rv * (std::f64::consts::PI / CYLINDER_SIDES as f64).cos();
        assert!((inner - 0.03).abs() < 1e-12);
        let req = write(
            "request.yaml",
            "start_state:\n  joint_state:\n    name: [a, b]\n    position: [0.1, 0.2]\ngoal_constraints:\n  - joint_constraints:\n      - joint_name: b\n        position: 0.5\n        tolerance_above: 0.01\n        tolerance_below: 0.02\n",
        );
        let r = read_request(&req).unwrap();
        assert_eq!(
            r.start,
            vec![("a".to_string(), 0.1), ("b".to_string(), 0.2)]
        );
        assert_eq!(r.goal, vec![("b".to_string(), 0.5, 0.02, 0.01)]);
        let _ = std::fs::remove_file(scene);
        let _ = std::fs::remove_file(req);
    }

    /// Unsupported or broken objects are refused with the object's name, never dropped.
    #[test]
    fn refuses_what_it_cannot_read() {
        for (text, needle) in [
            (
                "world:\n  collision_objects:\n    - id: M\n      meshes: [{}]\n",
                "`meshes`",
            ),
            (
                "world:\n  collision_objects:\n    - id: C\n      primitives:\n        - type: cone\n          dimensions: [1, 1]\n      primitive_poses:\n        - position: [0, 0, 0]\n",
                "cone",
            ),
            (
                "world:\n  collision_objects:\n    - id: B\n      primitives:\n        - type: box\n          dimensions: [1, -1, 1]\n      primitive_poses:\n        - position: [0, 0, 0]\n",
                "dimensions[1]",
            ),
            (
                "world:\n  collision_objects:\n    - id: B\n      primitives:\n        - type: box\n          dimensions: [1, 1, 1]\n      primitive_poses: []\n",
                "primitive_poses",
            ),
        ] {
            let p = write("bad.yaml", text);
            let e = read_scene(&p).unwrap_err();
            assert!(e.contains(needle), "{e}");
            let _ = std::fs::remove_file(p);
        }
    }
}

/// Joint values within this much of a limit are clamped to it; farther outside is refused. The
/// benchmark writes pi where its URDFs say 3.14159, 2.7e-6 rad apart, so the slack is 1e-5 rad
/// (a hundredth of a millimetre at a 1 m reach).
pub const LIMIT_SLACK: f64 = 1e-5;

/// How one configuration of a problem fares under the controller's body model.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseCheck {
    /// The smallest clearance of a body to an obstacle (m; negative: overlap).
    pub clearance: f64,
    /// The body and obstacle that give it (body index, obstacle name).
    pub closest: Option<(usize, String)>,
    /// The smallest clearance between two bodies of a checked self pair (m).
    pub self_clearance: f64,
    /// The bodies that give it.
    pub self_closest: Option<(usize, usize)>,
    /// Why the configuration cannot be built (a joint far outside its limits), if so.
    pub refused: Option<String>,
    /// The links' true collision geometry's smallest clearance to an obstacle, by the
    /// verifier's own kinematics (`None` when not computed).
    pub true_clearance: Option<f64>,
}

impl PoseCheck {
    /// What the scenario loader accepts: built, and every body clear of every obstacle. A self
    /// pair whose fitted bodies overlap here is not a refusal: the loader keeps such a pair from
    /// overlapping deeper ([`crate::scenario::self_pairs`], the issue's "pairs in contact at the
    /// start are exempt") and the verifier checks the links' true geometry; see
    /// [`PoseCheck::self_overlap`].
    pub fn accepted(&self) -> bool {
        self.refused.is_none() && self.clearance > 0.0
    }

    /// Two bodies of a checked self pair overlap (or the check is not finite).
    pub fn self_overlap(&self) -> bool {
        self.refused.is_none() && !(self.self_clearance > 0.0)
    }
}

/// The configuration of `robot` (its joint coordinates named `names`, URDF spelling) with the
/// values `given` (name, value) and the base at the origin; joints not given are 0. Values
/// within [`LIMIT_SLACK`] outside a limit are clamped.
pub fn configuration(
    robot: &crate::kinematics::Robot<3>,
    names: &[String],
    given: &[(String, f64)],
) -> Result<crate::kinematics::Config<3>, String> {
    use crate::kinematics::Kinematics;
    let mut joints = vec![0.0; names.len()];
    for (j, n) in names.iter().enumerate() {
        let Some(&(_, v)) = given.iter().find(|(g, _)| g == n) else {
            continue;
        };
        let [lo, hi] = robot.joint_limits(j);
        if v < lo - LIMIT_SLACK || v > hi + LIMIT_SLACK {
            return Err(format!(
                "joint {n} = {v} is outside its limits [{lo}, {hi}]"
            ));
        }
        joints[j] = v.clamp(lo, hi);
    }
    Ok(crate::kinematics::Config::new(
        nalgebra::Vector3::zeros(),
        joints,
    ))
}

/// Checks configuration `q` of `robot`: every body of `bodies` against every obstacle, and the
/// self pairs of `pairs`.
pub fn check_pose(
    robot: &crate::kinematics::Robot<3>,
    bodies: &[crate::import::CollisionBody],
    pairs: &crate::control::SelfCollision<3>,
    obstacles: &[(String, crate::verify::VerifyObstacle<3>)],
    q: &crate::kinematics::Config<3>,
) -> PoseCheck {
    use crate::kinematics::Kinematics;
    let mut pts = vec![nalgebra::Vector3::zeros(); robot.edge_points()];
    robot.positions(q, &mut pts);
    let mut clearance = f64::INFINITY;
    let mut closest = None;
    for (k, b) in bodies.iter().enumerate() {
        for (name, ob) in obstacles {
            let c = crate::verify::segment_clearance(&pts[b.a], &pts[b.b], b.radius, ob);
            if !(c >= clearance) {
                clearance = c;
                closest = Some((k, name.clone()));
            }
        }
    }
    let (self_clearance, self_closest) = match pairs.closest_pair(&pts) {
        Some((k, h)) => (h, Some(pairs.pairs()[k])),
        None => (f64::INFINITY, None),
    };
    PoseCheck {
        clearance,
        closest,
        self_clearance,
        self_closest,
        refused: None,
        true_clearance: None,
    }
}

/// The true geometry's smallest clearance to `obstacles` at configuration `q` (base at the
/// origin; `q`'s joints in the verifier's coordinate order), by the verifier's own kinematics
/// and the links' collision meshes and primitives ([`crate::verify::geometry`]).
pub fn true_clearance(
    geometry: &crate::verify::geometry::TrueGeometry,
    obstacles: &[crate::verify::geometry::GeometryObstacle],
    q: &crate::kinematics::Config<3>,
) -> f64 {
    let mut check =
        crate::verify::geometry::GeometryChecker::new(geometry, obstacles, f64::INFINITY);
    check.check(0, false, &q.base, &q.joints);
    check.sample().0
}
