//! What a run reports, as data and text (no I/O): `summary.json`, `trajectory.csv`,
//! `regions.json`. The CLI writes them; the Python package returns them.

use crate::geometry::Vector;
use crate::kinematics::{Config, Kinematics};
use crate::pipeline::Outcome;
use crate::regions::Region;
use crate::route::Plan;
use crate::scenario::Problem;
use crate::sim::Trajectory;
use serde::{Deserialize, Serialize};

fn is_zero_count(n: &usize) -> bool {
    *n == 0
}
use serde_json::{Value, json};
use std::fmt::Write as _;

/// Longest scenario name kept in reports and figure captions (characters).
pub const MAX_NAME: usize = 80;

/// The scenario name for reports: control characters replaced, at most [`MAX_NAME`]
/// characters.
pub fn display_name(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| if c.is_control() { '?' } else { c })
        .take(MAX_NAME)
        .collect();
    if name.chars().count() > MAX_NAME {
        s.push('…');
    }
    s
}

/// The scenario's name as one directory name, never a path.
pub fn dir_name(name: &str) -> String {
    let safe: String = name
        .chars()
        .take(MAX_NAME)
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    if safe.is_empty() || safe.chars().all(|c| c == '.') {
        "scenario".to_string()
    } else {
        safe
    }
}

/// A number for JSON: `null` when it is not finite (no obstacle: no clearance).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// QP statistics of a run.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Qp {
    /// Median filter time per step (µs).
    pub median_us: f64,
    /// Largest (µs).
    pub max_us: f64,
    /// Steps whose QP was infeasible (the arm stopped).
    pub infeasible: usize,
}

/// `summary.json`'s `per_body`: the configuration-space route and the per-body sets.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PerBodySummary {
    /// Segments of the path (each with a set per group).
    pub segments: usize,
    /// Groups of bodies with sets of their own (a link's bodies, or one body).
    pub groups: usize,
    /// The path's length (configuration-space distance: radians and metres alike).
    pub path_length: f64,
    /// Wall time of the path (RRT-Connect, shortcutting) in ms.
    pub path_ms: f64,
    /// Tree nodes the planner grew (0: the straight segment was free).
    pub path_nodes: usize,
    /// Wall time of the per-body sets in ms.
    pub regions_ms: f64,
}

/// `summary.json`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Summary {
    /// Scenario name (control characters replaced, capped).
    pub scenario: String,
    /// `ellipsoid` or `polytope`.
    pub safe_set: String,
    /// With `auto`: why the ellipsoid plan failed, when polytopes were used (or, with
    /// `safe_sets = "auto"`, why the whole-robot plan failed, when per-body sets were used).
    pub fallback_reason: Option<String>,
    /// `whole` (the paper's: the whole robot in one set at a time) or `per_body`.
    pub safe_sets: String,
    /// Per-body plans: the configuration-space route and its sets (`null` otherwise).
    pub per_body: Option<PerBodySummary>,
    /// Whether every edge point reached the goal.
    pub reached_goal: bool,
    /// Control steps.
    pub steps: usize,
    /// Simulated time (s).
    pub sim_time_s: f64,
    /// Route regions.
    pub regions: usize,
    /// Regions built.
    pub regions_built: usize,
    /// Smallest barrier value against the region in force.
    pub min_barrier: Option<f64>,
    /// A lower bound on the smallest clearance over the continuous motion (m); `null`
    /// without obstacles.
    pub min_clearance: Option<f64>,
    /// The smallest clearance at the recorded samples (m).
    pub min_clearance_at_samples: Option<f64>,
    /// Samples with a collision (independent check).
    pub collisions: usize,
    /// URDF robots: the smallest clearance of the true collision geometry (meshes, primitives)
    /// at the samples, by the verifier's own FK (`null` for the paper's models).
    pub true_geometry_min_clearance: Option<f64>,
    /// URDF robots: its certified lower bound between samples.
    pub true_geometry_min_clearance_continuous: Option<f64>,
    /// URDF robots: samples where the true geometry meets an obstacle.
    pub true_geometry_collisions: usize,
    /// URDF robots: samples where two parts of the robot that may not touch meet (pairs
    /// disabled by the SRDF exempt; without one, links joined by a joint and pairs touching at
    /// the start).
    pub self_collision_steps: usize,
    /// URDF robots: the smallest clearance between such a pair, at the samples.
    pub min_self_clearance: Option<f64>,
    /// URDF robots: its certified lower bound between samples.
    pub min_self_clearance_continuous: Option<f64>,
    /// The floor the base stands on (its height), when the base's own bodies reach below the
    /// workspace's lower face: every other body keeps its radius above it, and the verifier
    /// checks the true geometry against it. `null`: the lower face bounds every body.
    pub floor_z: Option<f64>,
    /// A two-wheeled base (`diff_drive`): steps where the base moved more than 1e-9 m across
    /// its mean heading (motion it cannot drive; any such step fails verification).
    pub sideways_steps: usize,
    /// A two-wheeled base: the largest such motion in one step (m), `null` for other bases.
    pub max_sideways: Option<f64>,
    /// The independent verifier's verdict: no sample in collision, the clearance bound between
    /// samples not negative, every joint within its limits
    /// ([`Verdict::is_safe`](crate::verify::Verdict::is_safe)).
    pub verified_safe: bool,
    /// Steps with a joint outside its position limits (independent check).
    pub joint_limit_steps: usize,
    /// The largest distance a joint was outside its limits (rad or m; 0: always inside).
    pub max_joint_limit_excess: f64,
    /// With moving obstacles: the smallest clearance of any body from one, over the motion
    /// (a lower bound between samples; `null` without moving obstacles).
    pub moving_min_clearance: Option<f64>,
    /// Contacts with a moving obstacle that are not excused (the run is then unsafe; see
    /// `verify::moving` for what is excused).
    pub moving_contacts: usize,
    /// Contacts excused: an obstacle faster than the robot can flee ran into it while it stood
    /// still or moved away.
    pub moving_contacts_excused: usize,
    /// The filter's timing.
    pub qp: Qp,
    /// Steps the sampled-data guard scaled.
    pub guard_scaled_steps: usize,
    /// Steps the guard stopped.
    pub guard_stopped_steps: usize,
    /// Stalls detected.
    pub stalls: usize,
    /// Stalls recovered from.
    pub recoveries: usize,
    /// With moving obstacles: the wall time of each regrowth of the route ahead (ms; see
    /// `pipeline::regrowth`), including those that found no route.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub regrow_ms: Vec<f64>,
    /// Regrowths that found no route (the robot went on with the one it had).
    #[serde(default, skip_serializing_if = "is_zero_count")]
    pub regrow_failed: usize,
    /// Every how many steps `trajectory.csv` has a row (1 unless the run was very long).
    pub recorded_every: usize,
    /// Wall time of planning (s).
    pub plan_time_s: f64,
    /// Wall time of simulation and verification (s).
    pub sim_wall_time_s: f64,
    /// Total wall time (s).
    pub wall_time_s: f64,
    /// What happened.
    pub message: String,
    /// Warnings about the input that did not stop the run (a URDF link without collision
    /// geometry, a joint off the chain held outside its limits).
    #[serde(default)]
    pub warnings: Vec<String>,
}

impl Summary {
    /// Whether the run succeeded: goal reached and the independent verifier found it safe at
    /// every sample and between samples.
    pub fn ok(&self) -> bool {
        self.reached_goal
            && self.verified_safe
            && self.collisions == 0
            && self.joint_limit_steps == 0
    }

    /// Why the run failed, one reason per line (`None` when [`ok`](Self::ok)).
    pub fn failure(&self) -> Option<String> {
        if self.ok() {
            return None;
        }
        let num = |v: Option<f64>| v.map_or("-inf or NaN".into(), |v| format!("{v:.4}"));
        let mut why = Vec::new();
        if self.collisions > 0 {
            why.push(format!(
                "the independent check found {} colliding steps (min clearance {} m)",
                self.collisions,
                num(self.min_clearance_at_samples)
            ));
        }
        if self.joint_limit_steps > 0 {
            why.push(format!(
                "the independent check found {} steps with a joint outside its limits (by up to {:.3e})",
                self.joint_limit_steps, self.max_joint_limit_excess
            ));
        }
        if self.true_geometry_collisions > 0 {
            why.push(format!(
                "the independent check of the true collision geometry (own FK, meshes and primitives) found {} colliding steps (min clearance {} m)",
                self.true_geometry_collisions,
                num(self.true_geometry_min_clearance)
            ));
        }
        if self.self_collision_steps > 0 {
            why.push(format!(
                "the independent check found {} steps where the robot meets itself (min self clearance {} m)",
                self.self_collision_steps,
                num(self.min_self_clearance)
            ));
        }
        if self.moving_contacts > 0 {
            why.push(format!(
                "the independent check found {} steps where a moving obstacle touched the robot it could have avoided (min clearance {} m)",
                self.moving_contacts,
                num(self.moving_min_clearance)
            ));
        }
        if self.sideways_steps > 0 {
            why.push(format!(
                "the independent check found {} steps where the two-wheeled base moved sideways (by up to {} m)",
                self.sideways_steps,
                num(self.max_sideways)
            ));
        }
        if self.collisions == 0
            && self.moving_contacts == 0
            && self.sideways_steps == 0
            && self.joint_limit_steps == 0
            && self.true_geometry_collisions == 0
            && self.self_collision_steps == 0
            && !self.verified_safe
        {
            why.push(format!(
                "the independent check cannot certify the motion between samples: its clearance bound is {} m (fitted bodies) and {} m (true geometry) (negative or not finite)",
                num(self.min_clearance),
                num(self.true_geometry_min_clearance_continuous)
            ));
        }
        if !self.reached_goal {
            why.push(self.message.clone());
        }
        Some(why.join("\n"))
    }
}

/// The summary of one run.
pub fn summary_of<const D: usize>(p: &Problem<D>, o: &Outcome<D>, wall_time_s: f64) -> Summary {
    Summary {
        scenario: display_name(&p.name),
        safe_set: o.plan.safe_set.name().into(),
        fallback_reason: o.plan.fallback.as_ref().map(|e| e.to_string()),
        safe_sets: if o.plan.per_body.is_some() {
            "per_body"
        } else {
            "whole"
        }
        .into(),
        per_body: o.plan.per_body.as_ref().map(|pb| PerBodySummary {
            segments: pb.sets.len(),
            groups: pb.members.iter().map(|m| m.group + 1).max().unwrap_or(0),
            path_length: pb.path_length,
            path_ms: pb.path_ms,
            path_nodes: pb.path_nodes,
            regions_ms: pb.regions_ms,
        }),
        reached_goal: o.report.reached_goal(),
        steps: o.report.steps,
        sim_time_s: o.report.sim_time_s,
        regions: o.plan.route.len(),
        regions_built: o.plan.regions.len(),
        min_barrier: finite(o.report.min_barrier),
        min_clearance: finite(o.verdict.min_clearance_continuous),
        min_clearance_at_samples: finite(o.verdict.min_clearance),
        collisions: o.verdict.colliding_steps,
        verified_safe: o.verdict.is_safe(),
        true_geometry_min_clearance: o
            .verdict
            .geometry
            .as_ref()
            .and_then(|g| finite(g.min_clearance)),
        true_geometry_min_clearance_continuous: o
            .verdict
            .geometry
            .as_ref()
            .and_then(|g| finite(g.min_clearance_continuous)),
        true_geometry_collisions: o.verdict.geometry.as_ref().map_or(0, |g| g.colliding_steps),
        self_collision_steps: o
            .verdict
            .geometry
            .as_ref()
            .map_or(0, |g| g.self_collision_steps),
        min_self_clearance: o
            .verdict
            .geometry
            .as_ref()
            .and_then(|g| finite(g.min_self_clearance)),
        min_self_clearance_continuous: o
            .verdict
            .geometry
            .as_ref()
            .and_then(|g| finite(g.min_self_clearance_continuous)),
        floor_z: p.floor.as_ref().map(|f| f.level()),
        sideways_steps: o.verdict.geometry.as_ref().map_or(0, |g| g.sideways_steps),
        max_sideways: (p.robot.base_drive() == crate::kinematics::BaseDrive::Unicycle)
            .then(|| o.verdict.geometry.as_ref().map(|g| g.max_sideways))
            .flatten(),
        joint_limit_steps: o.verdict.joint_limit_steps,
        max_joint_limit_excess: o.verdict.max_joint_limit_excess,
        moving_min_clearance: o
            .verdict
            .moving
            .as_ref()
            .and_then(|m| finite(m.min_clearance_continuous)),
        moving_contacts: o.verdict.moving.as_ref().map_or(0, |m| m.contacts),
        moving_contacts_excused: o.verdict.moving.as_ref().map_or(0, |m| m.excused),
        qp: Qp {
            median_us: o.report.qp_median_us,
            max_us: o.report.qp_max_us,
            infeasible: o.report.qp_infeasible,
        },
        guard_scaled_steps: o.report.guard_scaled,
        guard_stopped_steps: o.report.guard_stopped,
        stalls: o.report.stalls,
        recoveries: o.report.recoveries,
        regrow_ms: o.report.regrow_ms.clone(),
        regrow_failed: o.report.regrow_failed,
        recorded_every: o.trajectory.stride(),
        plan_time_s: o.plan_time_s,
        sim_wall_time_s: o.sim_time_s,
        wall_time_s,
        message: o.report.message(),
        warnings: p.warnings.clone(),
    }
}

fn vec_json<const D: usize>(v: &Vector<D>) -> Value {
    json!(v.as_slice())
}

fn config_json<const D: usize>(c: &Config<D>) -> Value {
    json!({"base": c.base.as_slice(), "angles": c.joints})
}

/// The `regions.json` document.
pub fn regions_json<const D: usize>(plan: &Plan<D>) -> Value {
    let regions: Vec<Value> = plan.regions.iter().map(region_json).collect();
    json!({
        "dim": D,
        "safe_set": plan.safe_set.name(),
        "regions": regions,
        "edges": plan.edges,
        "route": plan.route,
        "waypoints": plan.waypoints.iter().map(config_json).collect::<Vec<_>>(),
    })
}

/// One region's entry of `regions.json`: its seed, polytope `{x : a x <= b}`, ellipsoid
/// `{x : (x - c)^T B (x - c) <= 1}`, inflation time, iterations and MVIE gap.
pub fn region_json<const D: usize>(r: &Region<D>) -> Value {
    let m = r.ellipsoid.matrix();
    json!({
        "seed": r.seed.iter().map(vec_json).collect::<Vec<_>>(),
        "halfspaces": {
            "a": r.polytope.normals.iter().map(vec_json).collect::<Vec<_>>(),
            "b": r.polytope.offsets,
        },
        "ellipsoid": {
            "center": r.ellipsoid.center().as_slice(),
            "matrix": (0..D).map(|i| (0..D).map(|j| m[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
        },
        "time_ms": r.time_ms,
        "iterations": r.iterations,
        "mvie_gap": r.mvie_gap,
    })
}

/// Column names of the configuration in `trajectory.csv`: the base's coordinates
/// (`base_<axis>`; `base_x`, `base_y`, `base_z` for a URDF robot) then one per joint.
pub fn config_columns<const D: usize>(p: &Problem<D>) -> Vec<String> {
    let mut cols = p.base_names.clone();
    cols.extend(p.joint_names.iter().cloned());
    cols
}

/// `trajectory.csv`.
pub fn trajectory_csv<const D: usize>(p: &Problem<D>, traj: &Trajectory<D>) -> String {
    let (n, m) = (traj.n_ep, traj.m);
    let mut s = String::with_capacity(traj.len() * (n * 40 + 100));
    s.push_str("step,t,region");
    for c in config_columns(p) {
        let _ = write!(s, ",{c}");
    }
    for i in 1..=n {
        for k in 0..D {
            let _ = write!(s, ",x{i}_{k}");
        }
    }
    for j in 0..m {
        let _ = write!(s, ",u_{j}");
    }
    // a unicycle's inputs by name too: u_0 = v (m/s), u_1 = omega (rad/s)
    let unicycle = p.robot.base_drive() == crate::kinematics::BaseDrive::Unicycle;
    if unicycle {
        s.push_str(",v,omega");
    }
    for j in 0..m {
        let _ = write!(s, ",nominal_{j}");
    }
    for i in 1..=n {
        let _ = write!(s, ",H_{i}");
    }
    for i in 1..=n {
        let _ = write!(s, ",dist_{i}");
    }
    s.push_str(",qp_us,active\n");
    for st in 0..traj.len() {
        let _ = write!(s, "{},{:.6},{}", traj.step[st], traj.t[st], traj.region[st]);
        for k in 0..D {
            let _ = write!(s, ",{:.9}", traj.base[st][k]);
        }
        for v in traj.joints_at(st) {
            let _ = write!(s, ",{v:.9}");
        }
        for p in traj.points_at(st) {
            for k in 0..D {
                let _ = write!(s, ",{:.9}", p[k]);
            }
        }
        for v in &traj.u[st * m..(st + 1) * m] {
            let _ = write!(s, ",{v:.9}");
        }
        if unicycle {
            let _ = write!(s, ",{:.9},{:.9}", traj.u[st * m], traj.u[st * m + 1]);
        }
        for v in &traj.nominal[st * m..(st + 1) * m] {
            let _ = write!(s, ",{v:.9}");
        }
        for v in &traj.barrier[st * n..(st + 1) * n] {
            let _ = write!(s, ",{v:.9}");
        }
        for v in &traj.distance[st * n..(st + 1) * n] {
            let _ = write!(s, ",{v:.9}");
        }
        let act: Vec<String> = (0..n)
            .filter(|&i| traj.active[st * n + i])
            .map(|i| (i + 1).to_string())
            .collect();
        let _ = writeln!(s, ",{:.3},{}", traj.qp_us[st], act.join(" "));
    }
    s
}

#[cfg(test)]
mod tests {
    use crate::scenario::{Scenario, builtin};

    /// The exit code ignored the verifier's clearance bound between samples: a run with no
    /// colliding sample but a negative bound over the motion passed. It must fail, and say why.
    #[test]
    fn a_negative_bound_between_samples_fails_the_run() {
        let Some(Ok(Scenario::D2(p))) = builtin("maze2d") else {
            panic!("maze2d is built in")
        };
        let mut o = crate::pipeline::execute(&p, &mut |_, _| {}).unwrap();
        let s = super::summary_of(&p, &o, 0.0);
        assert!(s.ok() && s.failure().is_none(), "{s:?}");
        o.verdict.min_clearance_continuous = -1e-3;
        let s = super::summary_of(&p, &o, 0.0);
        assert_eq!(s.collisions, 0);
        assert!(!s.verified_safe && !s.ok());
        let why = s.failure().unwrap();
        assert!(why.contains("between samples"), "{why}");
        o.verdict.min_clearance_continuous = f64::NAN;
        assert!(!super::summary_of(&p, &o, 0.0).ok());
    }
}
