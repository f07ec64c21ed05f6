//! The ellipsoid graph and the route through it (paper Sec. III-A, Remark 2).
//!
//! Nodes are regions. Two regions are joined when a transition state exists in the intersection
//! of their safe sets: a whole-arm configuration with every edge point inside both with a
//! margin (found by [`transition`](crate::transition)); the configuration found is kept as the
//! edge's witness (`graph.rs`). The route is the shortest path (by distance between ellipsoid
//! centres, a proxy for base travel) from the region built around the start configuration to
//! the one built around the goal configuration ([`arm_region`]); its transition states are then
//! solved in order by eq. 8, each closest to the previous one, and the goal configuration
//! closes the list.
//!
//! Seeds are explicit, or automatic ([`seeding`]: body seeds along grid paths of the base,
//! refined where the chain breaks, then sampled). With `safe_set = "auto"` the paper's
//! ellipsoids are tried first and the regions' polytopes only if no ellipsoid route exists;
//! the plan then records why ([`Plan::fallback`]).

mod arm_region;
pub mod cspace;
mod graph;
mod grid;
mod intersect;
mod nearest;
pub mod per_body;
pub mod rigid_fit;
pub mod seeding;

pub use arm_region::arm_region;
pub use grid::Grid;
pub use intersect::{deepest_point, deepest_polytope_point};
pub use seeding::{body_offsets, body_seed};

use crate::control::SelfCollision;
use crate::error::{Error, PlanError, Result};
use crate::geometry::Vector;
use crate::kinematics::{Config, Kinematics};
use crate::regions::{IrisSettings, Region};
use crate::scene::Scene;
use crate::transition::TransitionSettings;
use graph::Graph;
use seeding::Seeder;

/// Every setting of route planning, with the default of each.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RouteSettings {
    /// Region inflation (its `margin` is the link radius).
    pub iris: IrisSettings,
    /// Transition states (eq. 8); `transition.margin` is `[regions] margin`.
    pub transition: TransitionSettings,
    /// Regions at most with automatic seeding (`[regions] max_regions`, default 120).
    pub max_regions: usize,
    /// Distance between automatic seeds along the path; `None`: half the arm's reach, at least
    /// two grid cells (`[regions] seed_spacing`).
    pub seed_spacing: Option<f64>,
    /// Grid cells along the longest driven axis for the seed path; 0: automatic (120 for a
    /// planar base, 40 for a base driving three axes, refined while no path exists)
    /// (`[regions] grid_cells`).
    pub grid_cells: usize,
    /// Automatic refinement stops before the grid has more cells than this.
    pub max_grid_cells: usize,
    /// Which safe sets the CBF keeps the edge points in (`[regions] safe_set`).
    pub safe_set: SafeSetKind,
    /// Clearances (as fractions of the arm's reach, above the link radius) of the grid paths
    /// tried in turn: roomy corridors first, then tighter ones into the same graph.
    pub path_clearances: [f64; 4],
    /// A seed whose body midpoint has at least this barrier value in an existing region reuses
    /// that region.
    pub covered_barrier: f64,
    /// Axes the base cannot drive are clipped to this many reaches around the base.
    pub reach_bound_factor: f64,
    /// Intermediate regions are clipped, along axes the base cannot drive, to the body seed's
    /// span plus this fraction of it (and the link radius) on either side (see [`seeding`]).
    pub body_cap: f64,
    /// Automatic body seeds are raised by this fraction of their span along those axes.
    pub body_lift: f64,
    /// Witness poses of neighbouring edges tried as transition templates, per region.
    pub witness_templates: usize,
    /// Seeded random poses tried as transition templates.
    pub random_templates: usize,
    /// Sampled seeds tried per region of budget in the last stage.
    pub sample_tries_per_region: usize,
    /// Seed of the last stage's sampler (runs are reproducible).
    pub sample_seed: u64,
    /// Whole-robot sets (the paper's) or per-body sets (`[regions] safe_sets`).
    pub scope: SetScope,
    /// The configuration-space planner of per-body routes.
    pub cspace: cspace::CspaceSettings,
    /// The per-body regions along its path.
    pub per_body: per_body::PerBodySettings,
}

/// The safe sets of the CBF (`[regions] safe_set` in scenario files: `"auto"`, `"ellipsoid"`,
/// `"polytope"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SafeSetKind {
    /// The paper's ellipsoids `H = 1 - (x-c)^T B (x-c)` (the MVIE of each region).
    Ellipsoid,
    /// The regions' polytopes, one linear barrier per face (`H_f = b_f - a_f x`, metres): larger
    /// sets that overlap more, at the price of more constraints per step.
    Polytope,
    /// Ellipsoids; if no route exists with them, polytopes. For a robot whose bodies have
    /// different radii ([`Kinematics::point_radius`] > 0 somewhere) the other way round:
    /// shrinking a polytope by a body's radius is exact, an ellipsoid's is conservative.
    Auto,
}

impl SafeSetKind {
    /// The name scenario files and reports use.
    pub fn name(&self) -> &'static str {
        match self {
            SafeSetKind::Ellipsoid => "ellipsoid",
            SafeSetKind::Polytope => "polytope",
            SafeSetKind::Auto => "auto",
        }
    }
}

impl Default for RouteSettings {
    fn default() -> Self {
        RouteSettings {
            iris: IrisSettings::for_route(),
            transition: TransitionSettings::default(),
            max_regions: 120,
            seed_spacing: None,
            grid_cells: 0,
            max_grid_cells: 4_000_000,
            safe_set: SafeSetKind::Auto,
            path_clearances: [0.5, 0.3, 0.15, 0.0],
            covered_barrier: 0.3,
            reach_bound_factor: 1.2,
            body_cap: 0.2,
            body_lift: 0.3,
            witness_templates: 4,
            random_templates: 4,
            sample_tries_per_region: 20,
            sample_seed: 0x005e_ed0f_5eed,
            scope: SetScope::Whole,
            cspace: cspace::CspaceSettings::default(),
            per_body: per_body::PerBodySettings::default(),
        }
    }
}

/// Regions, the route through them and its transition states.
#[derive(Clone, Debug)]
pub struct Plan<const D: usize> {
    /// Every region built (index 0 holds the start, index 1 the goal).
    pub regions: Vec<Region<D>>,
    /// Edges of the region graph whose transition state was found. Edges are checked lazily
    /// (`route/graph.rs`): two overlapping regions no route search needed are not listed.
    pub edges: Vec<(usize, usize)>,
    /// Region indices from start to goal.
    pub route: Vec<usize>,
    /// Transition states between consecutive route regions, then the goal.
    pub waypoints: Vec<Config<D>>,
    /// The safe sets the route was planned for (never `Auto`).
    pub safe_set: SafeSetKind,
    /// With `auto`: why the ellipsoids did not give a route, when polytopes were used.
    pub fallback: Option<PlanError>,
    /// Per-body safe sets along a configuration-space path (`[regions] safe_sets =
    /// "per_body"`): then `regions` holds the workspace box alone, `route` names it once per
    /// segment, and every group of bodies keeps its own set on each segment
    /// ([`per_body`]). `None`: the paper's one set for the whole robot.
    pub per_body: Option<per_body::PerBodyPlan<D>>,
}

/// Whose safe set the CBF keeps the bodies in (`[regions] safe_sets`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SetScope {
    /// The paper's: the whole robot in one convex set at a time (the default).
    #[default]
    Whole,
    /// Each group of bodies (a link's) in a set of its own along a configuration-space path.
    PerBody,
    /// `whole`, and `per_body` when no whole-robot route exists.
    Auto,
}

/// Builds regions, the graph, the route and its transition states for moving `robot` from
/// `start` to `goal` in `scene`. `seeds`: explicit region seeds (each one point or several), or
/// `None` for automatic seeding.
pub fn plan<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    start: &Config<D>,
    goal: &Config<D>,
    seeds: Option<&[Vec<Vector<D>>]>,
    settings: &RouteSettings,
) -> Result<Plan<D>> {
    let between = match seeds {
        Some(s) => Between::Seeds(s),
        None => Between::Automatic,
    };
    plan_between(scene, robot, start, goal, between, settings, None)
}

/// [`plan`] (through `regions` when given, as [`plan_through`]) whose transition states also
/// keep the controller's self-collision `pairs` apart (by the transition margin), so that the
/// filter, which keeps them apart at every step, can reach each one.
#[allow(clippy::too_many_arguments)]
pub fn plan_avoiding_self<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    start: &Config<D>,
    goal: &Config<D>,
    seeds: Option<&[Vec<Vector<D>>]>,
    regions: Option<&[Region<D>]>,
    settings: &RouteSettings,
    pairs: Option<&SelfCollision<D>>,
) -> Result<Plan<D>> {
    let keep = KeepRows {
        self_pairs: pairs.cloned(),
        floor: None,
    };
    plan_keeping(scene, robot, start, goal, seeds, regions, settings, &keep)
}

/// The rows beyond the safe sets that every transition state respects, so that the filter,
/// which keeps them at every step, can reach it.
#[derive(Clone, Debug)]
pub struct KeepRows<const D: usize> {
    /// The controller's self-collision pairs (kept apart by the transition margin).
    pub self_pairs: Option<SelfCollision<D>>,
    /// The floor the base stands on.
    pub floor: Option<crate::control::Floor<D>>,
}

/// [`plan_avoiding_self`] with every row of `keep` (self-collision pairs, the floor).
#[allow(clippy::too_many_arguments)]
pub fn plan_keeping<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    start: &Config<D>,
    goal: &Config<D>,
    seeds: Option<&[Vec<Vector<D>>]>,
    regions: Option<&[Region<D>]>,
    settings: &RouteSettings,
    keep: &KeepRows<D>,
) -> Result<Plan<D>> {
    let between = match (regions, seeds) {
        (Some(r), _) => Between::Regions(r),
        (None, Some(s)) => Between::Seeds(s),
        (None, None) => Between::Automatic,
    };
    plan_between(scene, robot, start, goal, between, settings, Some(keep))
}

/// As [`plan`], through given regions (saved ones, checked against the scene by
/// [`crate::regions::saved`]): the start and goal regions are still grown around their poses,
/// the route runs through `regions` between them.
pub fn plan_through<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    start: &Config<D>,
    goal: &Config<D>,
    regions: &[Region<D>],
    settings: &RouteSettings,
) -> Result<Plan<D>> {
    plan_between(
        scene,
        robot,
        start,
        goal,
        Between::Regions(regions),
        settings,
        None,
    )
}

/// [`plan_keeping`] starting from `warm` regions (a regrowth's repair, issue 24): the route
/// runs through them (and the start's and goal's, grown anew) when it can; where it cannot,
/// automatic seeding fills the gaps, reusing every warm region that holds a seed.
/// `witnesses` are transition states known between warm regions `(a, b)` (indices into
/// `warm`; the old route's, where both its regions were kept): each one still inside both
/// regions' safe sets by the margin (checked) is that edge's, so its SQP is not solved again.
#[allow(clippy::too_many_arguments)]
pub fn plan_warm<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    start: &Config<D>,
    goal: &Config<D>,
    warm: &[Region<D>],
    witnesses: &[(usize, usize, Config<D>)],
    settings: &RouteSettings,
    keep: &KeepRows<D>,
) -> Result<Plan<D>> {
    plan_between(
        scene,
        robot,
        start,
        goal,
        Between::Warm(warm, witnesses),
        settings,
        Some(keep),
    )
}

/// Where the regions between the start's and the goal's come from.
#[derive(Clone, Copy)]
enum Between<'a, const D: usize> {
    Automatic,
    Seeds(&'a [Vec<Vector<D>>]),
    Regions(&'a [Region<D>]),
    /// Regions to start from (and transition states known between them), automatic seeding
    /// after.
    Warm(&'a [Region<D>], &'a [(usize, usize, Config<D>)]),
}

fn plan_between<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    start: &Config<D>,
    goal: &Config<D>,
    between: Between<'_, D>,
    settings: &RouteSettings,
    keep: Option<&KeepRows<D>>,
) -> Result<Plan<D>> {
    let with = |kind| plan_with(scene, robot, start, goal, between, settings, kind, keep);
    // bodies of different radii: a polytope shrunk by a body's radius is exact, an ellipsoid
    // shrunk about its centre is conservative (SafeSet::barrier_margin), so `auto` tries the
    // polytopes first for such robots
    let mixed_radii = (0..robot.edge_points()).any(|i| robot.point_radius(i) > 0.0);
    let (first, second) = if mixed_radii {
        (SafeSetKind::Polytope, SafeSetKind::Ellipsoid)
    } else {
        (SafeSetKind::Ellipsoid, SafeSetKind::Polytope)
    };
    match settings.safe_set {
        SafeSetKind::Auto => match with(first) {
            Err(Error::Plan(e1)) => match with(second) {
                Ok(mut p) => {
                    p.fallback = Some(e1);
                    Ok(p)
                }
                Err(Error::Plan(e2)) => {
                    let (ell, poly) = if mixed_radii { (e2, e1) } else { (e1, e2) };
                    Err(PlanError::BothSafeSets {
                        ellipsoid: Box::new(ell),
                        polytope: Box::new(poly),
                    }
                    .into())
                }
                Err(other) => Err(other),
            },
            done => done,
        },
        kind => with(kind),
    }
}

/// IRIS bounds that clip the axes the base cannot drive to `factor` reaches around the base.
fn reach_bounds<const D: usize>(
    robot: &impl Kinematics<D>,
    start: &Config<D>,
    goal: &Config<D>,
    factor: f64,
) -> Option<([f64; 3], [f64; 3])> {
    const { assert!(D <= 3, "workspaces are 2D or 3D") };
    if robot.base_axes().len() == D {
        return None;
    }
    let reach = robot.reach();
    let (mut lo, mut hi) = ([f64::NEG_INFINITY; 3], [f64::INFINITY; 3]);
    for k in 0..D {
        if !robot.base_axes().contains(&k) {
            lo[k] = start.base[k].min(goal.base[k]) - factor * reach;
            hi[k] = start.base[k].max(goal.base[k]) + factor * reach;
        }
    }
    Some((lo, hi))
}

#[allow(clippy::too_many_arguments)]
fn plan_with<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    start: &Config<D>,
    goal: &Config<D>,
    between: Between<'_, D>,
    settings: &RouteSettings,
    kind: SafeSetKind,
    keep: Option<&KeepRows<D>>,
) -> Result<Plan<D>> {
    let mut g = Graph::new(kind, scene, robot, start, goal, settings);
    g.solver.self_pairs = keep.and_then(|k| k.self_pairs.clone());
    g.solver.floor = keep.and_then(|k| k.floor.clone());
    let margin = settings.transition.margin;
    let mut iris: IrisSettings = settings.iris;
    if iris.bounds.is_none() {
        iris.bounds = reach_bounds(robot, start, goal, settings.reach_bound_factor);
    }
    // the start and goal regions hold their whole poses (with ellipsoid safe sets, inside the
    // ellipsoid with the transition margin)
    let ell_margin = (kind != SafeSetKind::Polytope).then_some(margin);
    for (q, what) in [(start, "start"), (goal, "goal")] {
        let r = arm_region(&mut g.inflator, scene, robot, q, &iris, ell_margin, what)?;
        g.add_region(r);
    }
    if let Between::Regions(given) | Between::Warm(given, _) = between {
        for r in given {
            g.add_region(r.clone());
        }
    }
    if let Between::Warm(_, witnesses) = between {
        // the warm regions follow the start's and the goal's
        for (a, b, w) in witnesses {
            g.add_witness(2 + a, 2 + b, w);
        }
    }
    if let (Between::Warm(..), Some(route)) = (between, g.found()) {
        return g.finish(route);
    }
    if let Between::Seeds(seeds) = between {
        for (i, s) in seeds.iter().enumerate() {
            let r = g.inflator.inflate(scene, s, &iris).map_err(|e| match e {
                Error::Plan(PlanError::SeedNotFree { point, why, .. }) => PlanError::SeedNotFree {
                    index: Some(i),
                    point,
                    why,
                }
                .into(),
                other => other,
            })?;
            g.add_region(r);
        }
    }
    if !matches!(between, Between::Automatic | Between::Warm(..)) {
        let route = g.found().ok_or_else(|| {
            let reached = g.reachable().iter().filter(|r| **r).count();
            PlanError::NoRoute {
                reached,
                regions: g.regions.len(),
            }
        })?;
        return g.finish(route);
    }
    // automatic seeding: body seeds along a path of the base
    let driven = robot.base_axes().to_vec();
    let (body, body_radii) = body_seed(robot, start);
    let mut inter = iris;
    let mut lift = Vector::<D>::zeros();
    if driven.len() < D {
        let (mut lo, mut hi) = inter
            .bounds
            .unwrap_or(([f64::NEG_INFINITY; 3], [f64::INFINITY; 3]));
        for k in 0..D {
            if driven.contains(&k) {
                continue;
            }
            let (bmin, bmax) = body
                .iter()
                .fold((0.0f64, 0.0f64), |(a, b), o| (a.min(o[k]), b.max(o[k])));
            let span = bmax - bmin;
            if span > 0.0 {
                // the cap clears the body seed's own radii too (each body its own radius)
                let widest = body_radii.iter().fold(0.0f64, |a, r| a.max(*r));
                let m = settings.body_cap * span + settings.iris.margin + widest;
                lo[k] = lo[k].max(start.base[k] + bmin - m);
                hi[k] = hi[k].min(start.base[k] + bmax + m);
                lift[k] = settings.body_lift * span;
            }
        }
        inter.bounds = Some((lo, hi));
    }
    let mut to = goal.base;
    for k in 0..D {
        if !driven.contains(&k) {
            to[k] = start.base[k];
        }
    }
    let uncapped = (inter != iris).then_some(iris);
    let route = Seeder {
        graph: &mut g,
        iris: inter,
        uncapped,
        lift,
        body,
        body_radii,
        driven,
        max_regions: settings.max_regions,
    }
    .run(&start.base, &to)?;
    g.finish(route)
}
