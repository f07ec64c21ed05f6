//! The fitted bodies against the true collision geometry, robot by robot: one URDF of every
//! robot package of example-robot-data (fetched by `tools/fetch_robots.sh`) and the two
//! MotionBenchMaker robots (`data/mbm`, meshes).
//!
//! - **Cover**: at 1,000 random configurations within the joint limits, every vertex of every
//!   collision element's convex hull (placed by the verifier's own forward kinematics, which
//!   shares no code with the importer's chain) lies inside a fitted body of its link (placed by
//!   the controller's kinematics).
//! - **Tight**, two measures, printed per robot (`cargo test fitted_bodies -- --nocapture`):
//!   - *summed*: the fitted bodies' total volume (overlaps count twice) over the elements'
//!     hulls' total volume;
//!   - *union*: the volume of the union of the fitted bodies over the volume of the union of
//!     the hulls, both at the same configurations ([`union_volume`], exact volumes per shape and
//!     a sampled overlap). This is the space the model takes beyond the robot's, and the
//!     measure issue 19's 1.5x is read against.
//!
//!   Each is taken for the default fit (one to four capsules per element) and for
//!   `[robot] max_excess` at the smallest of [`EXCESS_BOUNDS`] whose pieces fit in a robot's
//!   edge points. The hulls are `parry3d-f64`'s, in `f64`.
//!   The assertion is the measured level ([`MAX_VOLUME_RATIO`], [`MAX_UNION_RATIO`]), a guard
//!   against the fit getting looser; the benchmark robots' bounded pieces must meet 1.5x
//!   ([`bounded_excess_bodies_of_the_benchmark_robots_cover_every_hull`]).

use nalgebra::Vector3;
use safe_mra::import::fit::seg_dist;
use safe_mra::import::{UrdfOptions, urdf};
use safe_mra::kinematics::{BaseModel, Config, Kinematics, Model, Robot};
use safe_mra::verify::geometry::TrueGeometry;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The largest summed fitted-to-hull volume ratio a robot may have (measured: 7.19 for the
/// iris quadrotor's boxes; the goal is 1.5).
const MAX_VOLUME_RATIO: f64 = 7.5;

/// The largest ratio of the fitted bodies' union to the hulls' union a robot may have, with or
/// without `max_excess` (measured: 6.53, the hextilt's thin arms at 1 cm; see BENCHMARKS.md).
const MAX_UNION_RATIO: f64 = 7.5;

/// Random configurations per robot.
const CONFIGS: usize = 1000;

/// Random configurations per robot with `max_excess` in the every-robot test (the benchmark
/// robots' bounded pieces are checked at [`CONFIGS`] in their own test).
const BOUNDED_CONFIGS: usize = 200;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The root link of `robot` and its leaf with the longest chain.
fn longest_chain(robot: &urdf_rs::Robot) -> Option<(String, String)> {
    let parent: BTreeMap<&str, &str> = robot
        .joints
        .iter()
        .map(|j| (j.child.link.as_str(), j.parent.link.as_str()))
        .collect();
    let root = robot
        .links
        .iter()
        .find(|l| !parent.contains_key(l.name.as_str()))?;
    fn depth<'a>(parent: &BTreeMap<&str, &'a str>, mut l: &'a str) -> usize {
        let mut d = 0;
        while let Some(p) = parent.get(l) {
            l = p;
            d += 1;
            if d > 10_000 {
                break;
            }
        }
        d
    }
    let leaf = robot
        .links
        .iter()
        .max_by_key(|l| depth(&parent, l.name.as_str()))?;
    Some((root.name.clone(), leaf.name.clone()))
}

/// One URDF per robot package of example-robot-data (the first in name order whose longest
/// chain loads), then the benchmark Fetch and Panda.
fn robots(root: &Path) -> Vec<(PathBuf, Vec<PathBuf>)> {
    let mut packages: BTreeMap<PathBuf, Vec<PathBuf>> = BTreeMap::new();
    for pkg in std::fs::read_dir(root.join("example-robot-data"))
        .unwrap()
        .flatten()
    {
        let mut stack = vec![pkg.path()];
        while let Some(d) = stack.pop() {
            let Ok(entries) = std::fs::read_dir(&d) else {
                continue;
            };
            for e in entries.flatten() {
                let p = e.path();
                if p.is_dir() {
                    stack.push(p);
                } else if p.extension().is_some_and(|x| x == "urdf") {
                    packages.entry(pkg.path()).or_default().push(p);
                }
            }
        }
    }
    let mut out: Vec<(PathBuf, Vec<PathBuf>)> = packages
        .into_values()
        .filter_map(|mut files| {
            files.sort();
            files.into_iter().find(|f| load(f, &[], None).is_some())
        })
        .map(|f| (f, vec![]))
        .collect();
    for (dir, file) in [("fetch", "fetch.urdf"), ("panda", "panda.urdf")] {
        let d = repo().join("data/mbm").join(dir);
        out.push((d.join(file), vec![d]));
    }
    out
}

fn load(file: &Path, package_dirs: &[PathBuf], max_excess: Option<f64>) -> Option<urdf::UrdfRobot> {
    let text = std::fs::read_to_string(file).ok()?;
    let parsed = urdf_rs::read_from_string(&text).ok()?;
    let (base, tip) = longest_chain(&parsed)?;
    urdf::load(&UrdfOptions {
        file: file.to_path_buf(),
        base_link: base,
        tip_link: tip,
        base: BaseModel::Fixed,
        package_dirs: package_dirs.to_vec(),
        radius: None,
        max_excess,
    })
    .ok()
}

/// A convex hull's corners and the corners' indices of its triangles.
type Hull = (Vec<Vector3<f64>>, Vec<[u32; 3]>);

/// The convex hull of `vertices` by `parry3d-f64`: its corners and triangles, `None`
/// for a flat or degenerate set. (The `quickhull` crate used before works in `f32`, left
/// vertices up to 7 mm outside some of the meshes' hulls, and its `volume` sums the
/// tetrahedra to the origin unsigned, which overstates every hull that does not hold the
/// origin: a 23 x 4 x 1 cm box 7 cm off it came out 5.7 times its volume.)
fn parry_hull(vertices: &[Vector3<f64>]) -> Option<Hull> {
    use parry3d_f64::math::Vector3 as P;
    let pts: Vec<P> = vertices.iter().map(|v| P::new(v.x, v.y, v.z)).collect();
    let (corners, triangles) = parry3d_f64::transformation::try_convex_hull(&pts).ok()?;
    let corners = corners
        .iter()
        .map(|c| Vector3::new(c.x, c.y, c.z))
        .collect();
    (triangles.len() >= 4).then_some((corners, triangles))
}

/// The vertices of `vertices`' convex hull (all of them where the hull cannot be built).
fn hull_vertices(vertices: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    if vertices.len() < 8 {
        return vertices.to_vec();
    }
    match parry_hull(vertices) {
        Some((corners, _)) => corners,
        None => vertices.to_vec(),
    }
}

/// Configurations at which the unions' volumes are estimated (the largest ratio counts).
const UNION_CONFIGS: usize = 3;

/// Uniform samples per shape in [`union_volume`].
const UNION_SAMPLES: usize = 4000;

/// A convex set of the union estimator: a capsule (segment and radius) or a polytope (its
/// faces' outward unit normals and offsets, `n . x <= c` inside), with its bounding box.
struct Shape {
    kind: ShapeKind,
    lo: Vector3<f64>,
    hi: Vector3<f64>,
    volume: f64,
}

enum ShapeKind {
    Capsule(Vector3<f64>, Vector3<f64>, f64),
    /// the faces `(n, c)`, and the tetrahedra from the centroid to each face with their
    /// running volumes (for sampling)
    Polytope(Vec<(Vector3<f64>, f64)>, Vec<([Vector3<f64>; 4], f64)>),
}

impl Shape {
    fn capsule(a: Vector3<f64>, b: Vector3<f64>, r: f64) -> Shape {
        let rr = Vector3::repeat(r);
        Shape {
            lo: a.inf(&b) - rr,
            hi: a.sup(&b) + rr,
            volume: safe_mra::import::fit::Piece {
                p: a,
                q: b,
                radius: r,
            }
            .volume(),
            kind: ShapeKind::Capsule(a, b, r),
        }
    }

    /// An element's hull: a ball or capsule for one or two vertices, else the polytope of
    /// the vertices' triangulated hull (radius 0); `None` for a flat or empty hull. Built once
    /// in the element's own frame, then [`placed`](Self::placed) per configuration.
    fn hull(vertices: &[Vector3<f64>], radius: f64) -> Option<Shape> {
        match vertices {
            [] => None,
            [a] => Some(Shape::capsule(*a, *a, radius)),
            [a, b] => Some(Shape::capsule(*a, *b, radius)),
            _ => {
                let (corners, triangles) = parry_hull(vertices)?;
                let centroid: Vector3<f64> =
                    corners.iter().sum::<Vector3<f64>>() / corners.len() as f64;
                let v3 = |i: u32| corners[i as usize];
                let planes: Vec<(Vector3<f64>, f64)> = triangles
                    .iter()
                    .filter_map(|&[i, j, k]| {
                        let (a, b, c) = (v3(i), v3(j), v3(k));
                        // a sliver's normal is rounding: its neighbours bound the hull there
                        let edge = (b - a).norm().max((c - a).norm()).max((c - b).norm());
                        let n = (b - a).cross(&(c - a));
                        if n.norm() <= 1e-6 * edge * edge {
                            return None;
                        }
                        let n = n.normalize();
                        // outward: the centroid is inside
                        let n = if n.dot(&(centroid - a)) > 0.0 { -n } else { n };
                        Some((n, n.dot(&a)))
                    })
                    .collect();
                // the tetrahedra from the centroid to each face: the hull's volume in f64
                let mut volume = 0.0;
                let tets: Vec<([Vector3<f64>; 4], f64)> = triangles
                    .iter()
                    .map(|&[i, j, k]| {
                        let t = [centroid, v3(i), v3(j), v3(k)];
                        volume += (t[1] - t[0])
                            .dot(&(t[2] - t[0]).cross(&(t[3] - t[0])))
                            .abs()
                            / 6.0;
                        (t, volume)
                    })
                    .collect();
                let shape = Shape {
                    lo: vertices
                        .iter()
                        .fold(Vector3::repeat(f64::INFINITY), |m, v| m.inf(v)),
                    hi: vertices
                        .iter()
                        .fold(Vector3::repeat(f64::NEG_INFINITY), |m, v| m.sup(v)),
                    volume,
                    kind: ShapeKind::Polytope(planes, tets),
                };
                // the triangulation is the hull: it holds every vertex
                assert!(
                    vertices.iter().all(|v| shape.contains(v)),
                    "a hull of {} vertices leaves some outside",
                    vertices.len()
                );
                (volume > 0.0).then_some(shape)
            }
        }
    }

    /// The shape moved by `pose`.
    fn placed(&self, pose: &nalgebra::Isometry3<f64>) -> Shape {
        let place = |v: &Vector3<f64>| (pose * nalgebra::Point3::from(*v)).coords;
        match &self.kind {
            ShapeKind::Capsule(a, b, r) => Shape::capsule(place(a), place(b), *r),
            ShapeKind::Polytope(planes, tets) => {
                let planes = planes
                    .iter()
                    .map(|(n, c)| {
                        let n = pose.rotation * n;
                        (n, c + n.dot(&pose.translation.vector))
                    })
                    .collect();
                let tets: Vec<([Vector3<f64>; 4], f64)> = tets
                    .iter()
                    .map(|(t, v)| (t.map(|x| place(&x)), *v))
                    .collect();
                let corners = || tets.iter().flat_map(|(t, _)| t.iter());
                Shape {
                    lo: corners().fold(Vector3::repeat(f64::INFINITY), |m, v| m.inf(v)),
                    hi: corners().fold(Vector3::repeat(f64::NEG_INFINITY), |m, v| m.sup(v)),
                    volume: self.volume,
                    kind: ShapeKind::Polytope(planes, tets),
                }
            }
        }
    }

    fn contains(&self, x: &Vector3<f64>) -> bool {
        // a micrometre, for rounding
        const TOL: f64 = 1e-6;
        if (0..3).any(|i| x[i] < self.lo[i] - TOL || x[i] > self.hi[i] + TOL) {
            return false;
        }
        match &self.kind {
            ShapeKind::Capsule(a, b, r) => seg_dist(x, a, b) <= r + TOL,
            ShapeKind::Polytope(planes, _) => planes.iter().all(|(n, c)| n.dot(x) <= c + TOL),
        }
    }

    /// A uniform point of the shape: a capsule's cylinder or its two half balls in proportion
    /// to their volumes, a polytope's tetrahedra in proportion to theirs (Dirichlet weights of
    /// a tetrahedron's corners are uniform in it).
    fn sample(&self, rng: &mut safe_mra::rng::SplitMix) -> Vector3<f64> {
        use std::f64::consts::PI;
        match &self.kind {
            ShapeKind::Capsule(a, b, r) => {
                let axis = b - a;
                let len = axis.norm();
                let cylinder = PI * r * r * len;
                if rng.range(0.0, self.volume) < cylinder {
                    let d = axis / len;
                    let e1 = if d.x.abs() < 0.9 {
                        Vector3::x()
                    } else {
                        Vector3::y()
                    };
                    let e1 = (e1 - d * d.dot(&e1)).normalize();
                    let e2 = d.cross(&e1);
                    let (rho, phi) = (r * rng.range(0.0, 1.0).sqrt(), rng.range(0.0, 2.0 * PI));
                    a + axis * rng.range(0.0, 1.0) + (e1 * phi.cos() + e2 * phi.sin()) * rho
                } else {
                    let x = loop {
                        let x = Vector3::from_fn(|_, _| rng.range(-1.0, 1.0));
                        if x.norm_squared() <= 1.0 {
                            break x * *r;
                        }
                    };
                    // the half ball away from the axis' other end
                    if x.dot(&axis) < 0.0 { a + x } else { b + x }
                }
            }
            ShapeKind::Polytope(_, tets) => {
                let pick = rng.range(0.0, self.volume);
                let t = tets.partition_point(|(_, v)| *v < pick).min(tets.len() - 1);
                let w: Vec<f64> = (0..4).map(|_| -(1.0 - rng.range(0.0, 1.0)).ln()).collect();
                let sum: f64 = w.iter().sum();
                (0..4).map(|i| tets[t].0[i] * (w[i] / sum)).sum()
            }
        }
    }
}

/// The volume of the union of `shapes`, estimated by sampling each shape uniformly and
/// weighting every sample by one over the number of shapes that hold it: `sum_k vol(S_k)
/// E_{x in S_k}[1 / #{j : x in S_j}]` is exactly the union's volume (each point of the union
/// is counted once over the shapes that hold it), and every shape's own volume is exact, so
/// a few thousand samples a shape give the union to a fraction of a per cent.
fn union_volume(shapes: &[Shape], rng: &mut safe_mra::rng::SplitMix) -> f64 {
    shapes
        .iter()
        .filter(|s| s.volume > 0.0)
        .map(|s| {
            let weight: f64 = (0..UNION_SAMPLES)
                .map(|_| {
                    let x = s.sample(rng);
                    let holders = shapes.iter().filter(|t| t.contains(&x)).count().max(1);
                    1.0 / holders as f64
                })
                .sum();
            s.volume * weight / UNION_SAMPLES as f64
        })
        .sum()
}

/// An element's link, hull vertices (link frame), swept radius, the bodies of its link and
/// its hull as a [`Shape`] (link frame).
type Placed = (usize, Vec<Vector3<f64>>, f64, Vec<usize>, Option<Shape>);

struct Measured {
    fitted: f64,
    hull: f64,
    /// the union of the fitted bodies over the union of the hulls (estimated, [`union_volume`])
    union_ratio: f64,
    elements: usize,
    bodies: usize,
}

/// Fits `file` and checks at [`CONFIGS`] random configurations that every hull vertex, and
/// `hull_points` random points of each element's hull (convex combinations of four vertices),
/// lie inside a fitted body of the element's link.
fn measure(
    file: &Path,
    package_dirs: &[PathBuf],
    max_excess: Option<f64>,
    hull_points: usize,
) -> Measured {
    let u = load(file, package_dirs, max_excess).unwrap();
    measure_loaded(&u, file, package_dirs, CONFIGS, hull_points)
}

/// [`measure`] of the fit `u` of `file`, at `configs` configurations.
fn measure_loaded(
    u: &urdf::UrdfRobot,
    file: &Path,
    package_dirs: &[PathBuf],
    configs: usize,
    hull_points: usize,
) -> Measured {
    let robot = Robot::<3>::new(Model::Serial(u.serial.clone())).unwrap();
    let text = std::fs::read_to_string(file).unwrap();
    let base_link = {
        let parsed = urdf_rs::read_from_string(&text).unwrap();
        longest_chain(&parsed).unwrap().0
    };
    let geo = TrueGeometry::from_urdf(&text, file, &base_link, package_dirs, &u.joint_names, None)
        .unwrap();
    let name = file.display();
    // each element's hull vertices (with its radius), and the bodies of its link
    let elements: Vec<Placed> = (0..geo.element_count())
        .map(|e| {
            let (link, vertices, radius) = geo.element(e);
            let link_name = geo.link_name(link);
            let bodies: Vec<usize> = (0..u.bodies.len())
                .filter(|&k| u.body_links[k].1.iter().any(|l| l == link_name))
                .collect();
            let corners = hull_vertices(vertices);
            let shape = Shape::hull(&corners, radius);
            (link, corners, radius, bodies, shape)
        })
        .collect();
    let hull: f64 = elements
        .iter()
        .filter_map(|e| e.4.as_ref())
        .map(|h| h.volume)
        .sum();
    let mut rng = safe_mra::rng::SplitMix::new(19);
    let mut pts = vec![Vector3::zeros(); robot.edge_points()];
    let mut poses = Vec::new();
    let mut fitted: f64 = 0.0;
    let mut union_ratio: f64 = 0.0;
    for c in 0..configs {
        let joints: Vec<f64> = (0..robot.joint_count())
            .map(|j| {
                let [lo, hi] = robot.joint_limits(j);
                rng.range(lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI))
            })
            .collect();
        let q = Config::new(Vector3::zeros(), joints.clone());
        robot.positions(&q, &mut pts);
        geo.link_poses(&Vector3::zeros(), &joints, &mut poses);
        // a chain capsule across a prismatic joint changes length: the largest total counts
        let volume: f64 = u
            .bodies
            .iter()
            .map(|b| {
                safe_mra::import::fit::Piece {
                    p: pts[b.a],
                    q: pts[b.b],
                    radius: b.radius,
                }
                .volume()
            })
            .sum();
        fitted = fitted.max(volume);
        if c < UNION_CONFIGS {
            let bodies: Vec<Shape> = u
                .bodies
                .iter()
                .map(|b| Shape::capsule(pts[b.a], pts[b.b], b.radius))
                .collect();
            let hulls: Vec<Shape> = elements
                .iter()
                .filter_map(|(link, _, _, _, shape)| Some(shape.as_ref()?.placed(&poses[*link])))
                .collect();
            let ratio = union_volume(&bodies, &mut rng) / union_volume(&hulls, &mut rng);
            union_ratio = union_ratio.max(ratio);
        }
        for (e, (link, vertices, radius, bodies, _)) in elements.iter().enumerate() {
            let mixed: Vec<Vector3<f64>> = (0..if vertices.is_empty() { 0 } else { hull_points })
                .map(|_| {
                    let w: Vec<f64> = (0..4).map(|_| rng.range(0.0, 1.0)).collect();
                    let sum: f64 = w.iter().sum();
                    w.iter()
                        .map(|wk| {
                            let i = (rng.range(0.0, vertices.len() as f64) as usize)
                                .min(vertices.len() - 1);
                            vertices[i] * (wk / sum)
                        })
                        .sum()
                })
                .collect();
            for v in vertices.iter().chain(&mixed) {
                let w = poses[*link] * nalgebra::Point3::from(*v);
                let inside = bodies.iter().any(|&k| {
                    let b = &u.bodies[k];
                    seg_dist(&w.coords, &pts[b.a], &pts[b.b]) + radius <= b.radius + 1e-6
                });
                assert!(
                    inside,
                    "{name}: a point of the hull of {} at {w} is outside every body of its link at {joints:?}",
                    geo.element_name(e)
                );
            }
        }
    }
    Measured {
        fitted,
        hull,
        union_ratio,
        elements: elements.len(),
        bodies: u.bodies.len(),
    }
}

/// The bounds `[robot] max_excess` is tried at, smallest first, for each robot (the first whose
/// pieces fit in the edge points a robot may have counts).
const EXCESS_BOUNDS: [f64; 5] = [0.01, 0.015, 0.02, 0.03, 0.05];

#[test]
fn fitted_bodies_cover_every_hull_and_stay_within_the_volume_bound() {
    let Some(root) = crate::urdf_robots::robots_root() else {
        return;
    };
    let list = robots(&root);
    assert!(list.len() >= 30, "{} robots", list.len());
    let mut failures = Vec::new();
    let mut below = 0;
    for (file, dirs) in &list {
        let m = measure(file, dirs, None, 0);
        if m.elements == 0 {
            continue;
        }
        let short = file
            .strip_prefix(&root)
            .or_else(|_| file.strip_prefix(repo()))
            .unwrap_or(file)
            .display()
            .to_string();
        let summed = m.fitted / m.hull;
        // the same robot with pieces within the smallest bound that fits
        let bounded = EXCESS_BOUNDS
            .iter()
            .find_map(|&e| Some((e, load(file, dirs, Some(e))?)))
            .map(|(e, u)| (e, measure_loaded(&u, file, dirs, BOUNDED_CONFIGS, 0)));
        let (bound, tight) = bounded
            .as_ref()
            .map_or((f64::NAN, f64::NAN), |(e, b)| (*e, b.union_ratio));
        eprintln!(
            "{short:70} {:3} elements {:3} bodies  fitted/hull: summed {summed:.3} union {:.3}  \
             max_excess {bound} m: {} bodies union {tight:.3}",
            m.elements,
            m.bodies,
            m.union_ratio,
            bounded.as_ref().map_or(0, |(_, b)| b.bodies)
        );
        for (what, ratio, limit) in [
            ("summed", summed, MAX_VOLUME_RATIO),
            ("union", m.union_ratio, MAX_UNION_RATIO),
            ("bounded union", tight, MAX_UNION_RATIO),
        ] {
            // NaN: no bound's pieces fit in a robot's edge points
            if ratio.is_nan() || ratio > limit {
                failures.push(format!("{short}: {what} {ratio:.3}"));
            }
        }
        below += usize::from(tight <= 1.5);
    }
    eprintln!("{below} robots within 1.5x with bounded pieces");
    assert!(
        failures.is_empty(),
        "fitted volume above the measured levels: {failures:?}"
    );
}

/// `[robot] max_excess` (pieces within a bound of each mesh's hull: 1 cm as
/// `examples/robots/panda_meshes.toml` asks, 1.5 cm for the Fetch, whose 1 cm fit needs more
/// than the 256 edge points a robot may have): the two benchmark robots' meshes are cut into
/// more pieces, and those cover every hull vertex at every configuration as the one-to-four
/// piece fit does, and so do random points of the hulls (a part that lost its share of the hull
/// at a cut fails here: every vertex stays covered then). Their union is at most 1.5 times the
/// hulls' union, as issue 19 asks (measured 1.31 and 1.26); the summed ratio, printed too,
/// counts the pieces' overlaps twice.
#[test]
fn bounded_excess_bodies_of_the_benchmark_robots_cover_every_hull() {
    for (dir, file, bound) in [
        ("panda", "panda.urdf", 0.01),
        ("fetch", "fetch.urdf", 0.015),
    ] {
        let d = repo().join("data/mbm").join(dir);
        let free = load(&d.join(file), std::slice::from_ref(&d), None).unwrap();
        let m = measure(&d.join(file), std::slice::from_ref(&d), Some(bound), 8);
        eprintln!(
            "{dir:6} bounded to {bound} m: {} bodies ({} without the bound), fitted/hull volume {:.3}",
            m.bodies,
            free.bodies.len(),
            m.fitted / m.hull
        );
        eprintln!(
            "{dir:6} union of the pieces over the union of the hulls {:.3}",
            m.union_ratio
        );
        assert!(m.bodies > free.bodies.len(), "{dir}: no piece was cut");
        // issue 19's bound, met by the bounded pieces of the benchmark robots
        assert!(
            m.union_ratio <= 1.5,
            "{dir}: the pieces' union is {:.3}x the hulls'",
            m.union_ratio
        );
    }
}

/// The volume measures against exact values: a box far from the origin (the hull's volume;
/// `quickhull`'s own made this one 5.7 times too large), two unit balls 1 apart (the union is
/// two balls less their lens, `pi (4r + d)(2r - d)^2 / 12`) and a unit cube with a ball of
/// radius 0.5 on a corner (the cube, built elsewhere and placed there, and seven eighths of the
/// ball), and a capsule with a
/// ball inside one of its end caps (the capsule).
#[test]
fn volume_measures_match_exact_values() {
    use std::f64::consts::PI;
    let corners = |lo: Vector3<f64>, size: Vector3<f64>| -> Vec<Vector3<f64>> {
        (0..8)
            .map(|k| lo + Vector3::from_fn(|i, _| if k >> i & 1 == 1 { size[i] } else { 0.0 }))
            .collect()
    };
    let plate = corners(
        Vector3::new(-0.204, -0.02, 0.07),
        Vector3::new(0.2295, 0.04, 0.01),
    );
    let exact = 0.2295 * 0.04 * 0.01;
    let volume = Shape::hull(&plate, 0.0).unwrap().volume;
    assert!((volume - exact).abs() < 1e-12 * exact.max(1.0));
    let mut rng = safe_mra::rng::SplitMix::new(7);
    let ball = |c: Vector3<f64>, r: f64| Shape::capsule(c, c, r);
    let balls = [ball(Vector3::zeros(), 1.0), ball(Vector3::x(), 1.0)];
    let lens = PI * 5.0 / 12.0;
    let two = 2.0 * 4.0 / 3.0 * PI - lens;
    // the unit cube turned a quarter about z and moved 1 along x: the unit cube again
    let turn = nalgebra::Isometry3::new(Vector3::x(), Vector3::z() * (PI / 2.0));
    let cube = Shape::hull(&corners(Vector3::zeros(), Vector3::repeat(1.0)), 0.0)
        .unwrap()
        .placed(&turn);
    let cornered = [cube, ball(Vector3::zeros(), 0.5)];
    let with_ball = 1.0 + 7.0 / 8.0 * 4.0 / 3.0 * PI * 0.125;
    let capped = [
        Shape::capsule(Vector3::zeros(), Vector3::x(), 0.5),
        ball(Vector3::x() * -0.25, 0.25),
    ];
    let capsule = PI * 0.25 + 4.0 / 3.0 * PI * 0.125;
    for (shapes, exact) in [
        (&balls[..], two),
        (&cornered[..], with_ball),
        (&capped[..], capsule),
    ] {
        let got = union_volume(shapes, &mut rng);
        assert!(
            (got - exact).abs() < 0.01 * exact,
            "union {got} where it is {exact}"
        );
    }
}
