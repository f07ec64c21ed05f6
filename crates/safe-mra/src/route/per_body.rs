//! Per-body safe sets along a configuration-space path (issue 20): for every segment of the
//! path and every group of bodies that move together (a link's bodies; a paper model's capsule
//! on its own), an obstacle-free polytope that holds the group over the whole segment.
//!
//! # Regions
//! A group's region on segment `q_s -> q_{s+1}` is grown by IRIS ([`Inflator::inflate_bodies`])
//! from a seed of balls: every edge point of the group, with its radius, at configurations
//! spread along the segment so that no point moves more than [`PerBodySettings::sweep_step`]
//! between two of them. The region keeps the seed's hull inside (the body's sweep), with no
//! margin beyond the radii: every obstacle lies outside each face's plane, so a ball of its
//! radius around a point inside the shrunk polytope is clear ([`crate::control::per_body`]).
//! The seed's radii get [`SEED_ROOM`] more, so that the path's configurations sit a little
//! inside their sets (the filter keeps a margin from the boundary, and a body's arc between two
//! seeds bulges a little beyond their hull); where that does not fit, the segment is split, and
//! only a segment split [`PerBodySettings::tight_after`] times takes the exact radii.
//!
//! Every region is checked after it is grown: each seed ball must be inside it. Where a group's
//! sweep does not fit one region (an obstacle inside the sweep's hull: a forearm swinging
//! round a shelf's post), the segment is split at its middle configuration (free, as the whole
//! path is) and both halves are grown again, down to [`PerBodySettings::max_splits`] levels;
//! past that the plan fails naming the group.
//!
//! Consecutive segments share their waypoint, and each segment's sets hold every group at
//! both of its waypoints: at waypoint `s + 1` every group is inside its sets of segments `s`
//! and `s + 1`, so the switch there is Algorithm 1's (per body), and the straight segment
//! from waypoint to waypoint is what the nominal controller drives.

use super::cspace::{distance, interpolate};
use crate::control::per_body::Member;
use crate::error::{Error, PlanError, Result};
use crate::geometry::{Polytope, Vector};
use crate::kinematics::{Config, Kinematics};
use crate::regions::{Inflator, IrisSettings};
use crate::scene::Scene;
use crate::verify::Body;
use std::time::Instant;

/// Room added to every seed ball's radius when it fits (m): the path's configurations then lie
/// this deep inside their sets, beyond the filter's barrier margin.
pub const SEED_ROOM: f64 = 0.003;

/// Settings of the per-body regions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PerBodySettings {
    /// Largest motion of an edge point between two seed configurations of a segment (m).
    pub sweep_step: f64,
    /// Seed configurations per segment at most (a longer sweep is split first).
    pub max_samples: usize,
    /// How many times a segment may be halved.
    pub max_splits: usize,
    /// A segment split this many times may get sets that hold its seeds without
    /// [`SEED_ROOM`] (before, it is split again instead: where the sets are that tight, the
    /// body's arc between two seeds may bulge out of them and stop the robot).
    pub tight_after: usize,
    /// Region inflation (its margin is ignored: the seeds carry the radii).
    pub iris: IrisSettings,
}

impl Default for PerBodySettings {
    fn default() -> Self {
        PerBodySettings {
            sweep_step: 0.03,
            max_samples: 24,
            max_splits: 8,
            tight_after: 4,
            iris: IrisSettings {
                max_iterations: 4,
                growth_tol: 2e-2,
                keep_growing: false,
                // regions centred on their seeds (the sets then hug the body's sweep): on the
                // benchmark slice (data/mbm/fetch/slice) 20 of 21 problems pass with the
                // ellipsoid held, 16 letting it grow away (more deadlocks at set switches)
                seed_in_ellipsoid: true,
                margin: 0.0,
                ..IrisSettings::default()
            },
        }
    }
}

/// The groups of bodies that move together: bodies with the same `frame` (a URDF link's chain
/// frame) form one group; `frame = None` puts every body in a group of its own. Returns the
/// members (each edge point of a group with the widest radius of the group's bodies at it)
/// and the number of groups.
pub fn members(bodies: &[Body], frame: Option<&[usize]>) -> (Vec<Member>, usize) {
    let (m, of_body) = members_by_body(bodies, frame);
    (m, of_body.iter().map(|g| g + 1).max().unwrap_or(0))
}

/// [`members`], with each body's group in place of the count.
fn members_by_body(bodies: &[Body], frame: Option<&[usize]>) -> (Vec<Member>, Vec<usize>) {
    let mut of_body = Vec::with_capacity(bodies.len());
    let mut group_of_frame: Vec<(usize, usize)> = Vec::new();
    let mut out: Vec<Member> = Vec::new();
    let mut groups = 0;
    for (k, b) in bodies.iter().enumerate() {
        let group = match frame {
            Some(f) => match group_of_frame.iter().find(|(fr, _)| *fr == f[k]) {
                Some(&(_, g)) => g,
                None => {
                    group_of_frame.push((f[k], groups));
                    groups += 1;
                    groups - 1
                }
            },
            None => {
                groups += 1;
                groups - 1
            }
        };
        of_body.push(group);
        for point in [b.a, b.b] {
            match out
                .iter_mut()
                .find(|m| m.group == group && m.point == point)
            {
                Some(m) => m.radius = m.radius.max(b.radius),
                None => out.push(Member {
                    point,
                    group,
                    radius: b.radius,
                }),
            }
        }
    }
    (out, of_body)
}

/// The per-body plan: the path's configurations and each group's set on each segment.
#[derive(Clone, Debug)]
pub struct PerBodyPlan<const D: usize> {
    /// From the start to the goal (the path, with the configurations the splits added).
    pub waypoints: Vec<Config<D>>,
    /// The groups' edge points and radii.
    pub members: Vec<Member>,
    /// `sets[s][g]`: group `g`'s set on segment `s` (waypoint `s` to `s + 1`).
    pub sets: Vec<Vec<Polytope<D>>>,
    /// The path's length (configuration-space distance).
    pub path_length: f64,
    /// Wall time of the path (ms).
    pub path_ms: f64,
    /// Tree nodes the path's planner grew.
    pub path_nodes: usize,
    /// Wall time of the regions (ms).
    pub regions_ms: f64,
}

/// Waypoints and `sets[segment][group]`.
type Grown<const D: usize> = (Vec<Config<D>>, Vec<Vec<Polytope<D>>>);

/// Grows every group's set on every segment of `path` (see the module docs).
pub fn grow_sets<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    members: &[Member],
    groups: usize,
    path: &[Config<D>],
    settings: &PerBodySettings,
) -> Result<Grown<D>> {
    grow(
        scene,
        robot,
        members,
        groups,
        &vec![false; groups],
        path,
        settings,
    )
    .map_err(|e| e.into_error(settings))
}

/// Group `group` has no set on segment `segment`.
struct NoRegion {
    group: usize,
    segment: usize,
    /// the group has more than one body and was given up on early, to be split
    split: bool,
}

impl NoRegion {
    fn into_error(self, settings: &PerBodySettings) -> Error {
        Error::Plan(PlanError::Cspace(format!(
            "no obstacle-free region holds body group {} over segment {} of the path, even \
             split {} times",
            self.group, self.segment, settings.max_splits
        )))
    }
}

/// [`grow_sets`], and where a group of several bodies cannot be held by one set (a link's
/// bodies whose hull wraps round an obstacle: a palm over an object's top), the group is split
/// into its bodies, each then a group of its own, and the sets are grown again. `keys` as
/// [`members`]'s `frame` (`None`: every body alone). Returns the members with the sets.
pub fn grow_sets_splitting<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    bodies: &[Body],
    keys: Option<&[usize]>,
    path: &[Config<D>],
    settings: &PerBodySettings,
) -> Result<(Vec<Member>, Grown<D>)> {
    let mut keys: Vec<usize> = keys.map_or_else(|| (0..bodies.len()).collect(), <[usize]>::to_vec);
    if keys.len() != bodies.len() {
        return Err(Error::invalid("per-body groups", "one key per body"));
    }
    loop {
        let (members, of_body) = members_by_body(bodies, Some(&keys));
        let groups = of_body.iter().map(|g| g + 1).max().unwrap_or(0);
        let splittable: Vec<bool> = (0..groups)
            .map(|g| of_body.iter().filter(|&&b| b == g).count() > 1)
            .collect();
        match grow(scene, robot, &members, groups, &splittable, path, settings) {
            Ok(grown) => return Ok((members, grown)),
            Err(e) if e.split => {
                let fresh = keys.iter().max().map_or(0, |k| k + 1);
                let mut n = 0;
                for (k, g) in of_body.iter().enumerate() {
                    if *g == e.group {
                        keys[k] = fresh + n;
                        n += 1;
                    }
                }
            }
            Err(e) => return Err(e.into_error(settings)),
        }
    }
}

fn grow<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    members: &[Member],
    groups: usize,
    splittable: &[bool],
    path: &[Config<D>],
    settings: &PerBodySettings,
) -> std::result::Result<Grown<D>, NoRegion> {
    if path.len() < 2 {
        return Err(NoRegion {
            group: 0,
            segment: 0,
            split: false,
        });
    }
    let mut inflator = Inflator::<D>::new();
    let mut waypoints = vec![path[0].clone()];
    let mut sets = Vec::new();
    // a stack of segments still to grow: (from, to, splits so far), the next on top
    let mut todo: Vec<(Config<D>, Config<D>, usize)> = path
        .windows(2)
        .rev()
        .map(|w| (w[0].clone(), w[1].clone(), 0))
        .collect();
    let mut scratch = Scratch::new(robot.edge_points());
    while let Some((a, b, splits)) = todo.pop() {
        match segment_sets(
            scene,
            robot,
            members,
            groups,
            &a,
            &b,
            settings,
            if splits >= settings.tight_after {
                &[SEED_ROOM, 0.0]
            } else {
                &[SEED_ROOM]
            },
            &mut inflator,
            &mut scratch,
        ) {
            Ok(s) => {
                sets.push(s);
                waypoints.push(b);
            }
            // a group of several bodies that fits no set even on a short piece: split it
            Err(group) if splits >= settings.tight_after && splittable[group] => {
                return Err(NoRegion {
                    group,
                    segment: sets.len(),
                    split: true,
                });
            }
            Err(_) if splits < settings.max_splits && distance(robot, &a, &b) > 1e-9 => {
                let m = interpolate(robot, &a, &b, 0.5);
                todo.push((m.clone(), b, splits + 1));
                todo.push((a, m, splits + 1));
            }
            Err(group) => {
                return Err(NoRegion {
                    group,
                    segment: sets.len(),
                    split: false,
                });
            }
        }
    }
    Ok((waypoints, sets))
}

/// Per-segment buffers.
struct Scratch<const D: usize> {
    pts: Vec<Vector<D>>,
    samples: Vec<Vec<Vector<D>>>,
    seed: Vec<Vector<D>>,
    radii: Vec<f64>,
}

impl<const D: usize> Scratch<D> {
    fn new(n: usize) -> Self {
        Scratch {
            pts: vec![Vector::<D>::zeros(); n],
            samples: Vec::new(),
            seed: Vec::new(),
            radii: Vec::new(),
        }
    }
}

/// Every group's set on the segment `a -> b`, or the first group none holds.
#[allow(clippy::too_many_arguments)]
fn segment_sets<const D: usize, R: Kinematics<D>>(
    scene: &Scene<D>,
    robot: &R,
    members: &[Member],
    groups: usize,
    a: &Config<D>,
    b: &Config<D>,
    settings: &PerBodySettings,
    rooms: &[f64],
    inflator: &mut Inflator<D>,
    sc: &mut Scratch<D>,
) -> std::result::Result<Vec<Polytope<D>>, usize> {
    // the edge points at the ends, then enough samples that none moves more than a step
    let mut pa = vec![Vector::<D>::zeros(); sc.pts.len()];
    robot.positions(a, &mut pa);
    robot.positions(b, &mut sc.pts);
    let moved = pa
        .iter()
        .zip(&sc.pts)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max);
    let n = ((moved / settings.sweep_step).ceil() as usize).max(1);
    if n + 1 > settings.max_samples {
        return Err(0);
    }
    sc.samples.clear();
    for k in 0..=n {
        robot.positions(&interpolate(robot, a, b, k as f64 / n as f64), &mut sc.pts);
        sc.samples.push(sc.pts.clone());
    }
    let mut out = Vec::with_capacity(groups);
    for g in 0..groups {
        let mut grown = None;
        for &room in rooms {
            sc.seed.clear();
            sc.radii.clear();
            for sample in &sc.samples {
                for m in members.iter().filter(|m| m.group == g) {
                    sc.seed.push(sample[m.point]);
                    sc.radii.push(m.radius + room);
                }
            }
            let Ok(region) = inflator.inflate_bodies(scene, &sc.seed, &sc.radii, &settings.iris)
            else {
                continue;
            };
            let p = region.polytope;
            let holds = sc.seed.iter().zip(&sc.radii).all(|(x, r)| {
                (0..p.len()).all(|f| p.offsets[f] - p.normals[f].dot(x) >= *r - room)
            });
            if holds {
                grown = Some(p);
                break;
            }
        }
        match grown {
            Some(p) => out.push(p),
            None => return Err(g),
        }
    }
    Ok(out)
}

/// Times a closure (ms).
pub fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t0 = Instant::now();
    let v = f();
    (v, t0.elapsed().as_secs_f64() * 1e3)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::PerBodySets;
    use crate::kinematics::{Robot, Rod};
    use nalgebra::Vector2;

    /// A rod swinging past a post: every group set holds its points at every sample of its
    /// segment (checked here at 200 samples, finer than the seeds), and no set reaches into
    /// the post.
    #[test]
    fn sets_hold_the_sweep_and_stay_clear_of_the_post() {
        let rod = Robot::rod(Rod::new(1.0).unwrap());
        let mut scene = Scene::new(Vector2::new(-3.0, -3.0), Vector2::new(3.0, 3.0)).unwrap();
        scene
            .add_box(Vector2::new(0.8, 0.8), Vector2::new(1.0, 1.0), "post")
            .unwrap();
        let bodies = Body::chain(2, 0.05);
        let (members, groups) = members(&bodies, None);
        assert_eq!(groups, 1);
        let path = vec![
            Config::new(Vector2::new(0.0, 0.0), vec![0.0]),
            Config::new(Vector2::new(0.0, 0.0), vec![2.5]),
        ];
        let (waypoints, sets) = grow_sets(
            &scene,
            &rod,
            &members,
            groups,
            &path,
            &PerBodySettings::default(),
        )
        .unwrap();
        assert!(sets.len() >= 2, "the swing passes the post: split");
        let provider = PerBodySets::new(members.clone(), sets.clone()).unwrap();
        let mut pts = vec![Vector2::zeros(); 2];
        for (s, w) in waypoints.windows(2).enumerate() {
            for k in 0..=200 {
                rod.positions(&interpolate(&rod, &w[0], &w[1], k as f64 / 200.0), &mut pts);
                let h = provider.min_barrier_on(s, &pts);
                assert!(h > -5e-3, "segment {s} sample {k}: {h}");
            }
            // the post lies beyond one face's plane: the set is clear of it
            let p = &sets[s][0];
            let corners = [[0.8, 0.8], [1.0, 0.8], [0.8, 1.0], [1.0, 1.0]].map(Vector2::from);
            assert!(
                (0..p.len()).any(|f| corners
                    .iter()
                    .all(|c| p.normals[f].dot(c) >= p.offsets[f] - 1e-12)),
                "segment {s}'s set reaches into the post"
            );
        }
    }
}
